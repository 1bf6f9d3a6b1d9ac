#include "gaitforge/opt/cmaes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <climits>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gaitforge/core/error.h"
#include "same_run.h"
#include "gaitforge/core/rng.h"
#include "gaitforge/opt/analytic.h"

namespace gaitforge {
namespace {

constexpr double kTarget = -1e-8;  // fitness = -f, so f < 1e-8

RunOptions options(long budget, std::uint64_t seed) {
  RunOptions o;
  o.budget = budget;
  o.seed = seed;
  return o;
}

// Evaluations at the end of the first generation whose best_so_far beat `target`; LONG_MAX if
// none did.
long evaluationsToTarget(const OptimizationResult& result, double target) {
  for (const GenerationRecord& r : result.history) {
    if (r.best_so_far > target) return r.evaluations;
  }
  return LONG_MAX;
}

// Forwards to another Problem and keeps every point it was asked to evaluate.
class RecordingProblem : public Problem {
 public:
  explicit RecordingProblem(Problem& inner) : inner_(inner) {}
  const std::vector<Gene>& genes() const override { return inner_.genes(); }
  double failureFitness() const override { return inner_.failureFitness(); }
  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& batch) override {
    batch_sizes.push_back(batch.size());
    points.insert(points.end(), batch.begin(), batch.end());
    return inner_.evaluate(batch);
  }

  std::vector<std::size_t> batch_sizes;
  std::vector<std::vector<double>> points;

 private:
  Problem& inner_;
};

// -sum x^2 on [-5, 5]^n, except that x0 > 2 fails with a tempting fitness the strategy must not
// believe, and x1 > 3 returns NaN without saying it failed.
class FailingSphere : public Problem {
 public:
  explicit FailingSphere(int dimension) {
    for (int i = 0; i < dimension; ++i) genes_.push_back({"x" + std::to_string(i), -5, 5, 0, ""});
  }
  const std::vector<Gene>& genes() const override { return genes_; }
  double failureFitness() const override { return -1e6; }
  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& batch) override {
    std::vector<Evaluation> out(batch.size());
    for (std::size_t i = 0; i < batch.size(); ++i) {
      const std::vector<double>& x = batch[i];
      if (x[0] > 2.0) {
        ++failures;
        out[i] = {1e9, true};
      } else if (x[1] > 3.0) {
        ++failures;
        out[i] = {std::nan(""), false};
      } else {
        for (double v : x) out[i].fitness -= v * v;
      }
    }
    return out;
  }
  long failures = 0;

 private:
  std::vector<Gene> genes_;
};

TEST(CmaesSettings, Validation) {
  EXPECT_NO_THROW(Cmaes());
  EXPECT_EQ(Cmaes().name(), "cmaes");
  EXPECT_NO_THROW(Cmaes({2, 0.3, 0}));
  EXPECT_NO_THROW(Cmaes({0, 2.0, 5}));
  EXPECT_THROW(Cmaes({1, 0.3, 0}), Error);
  EXPECT_THROW(Cmaes({-4, 0.3, 0}), Error);
  EXPECT_THROW(Cmaes({0, 0.0, 0}), Error);
  EXPECT_THROW(Cmaes({0, -0.1, 0}), Error);
  EXPECT_THROW(Cmaes({0, 2.5, 0}), Error);
  EXPECT_THROW(Cmaes({0, std::nan(""), 0}), Error);
  EXPECT_THROW(Cmaes({0, 0.3, -1}), Error);
}

TEST(CmaesSettings, ReadFromStudyValues) {
  auto read = [](std::map<std::string, double> numbers) {
    return cmaesSettingsTable().read({std::move(numbers), {}});
  };
  const CmaesSettings defaults = read({});
  EXPECT_EQ(defaults.population, 0);
  EXPECT_EQ(defaults.initial_step, 0.3);
  EXPECT_EQ(defaults.restarts, 0);
  const CmaesSettings s = read({{"population", 12}, {"initial_step", 0.5}, {"restarts", 3}});
  EXPECT_EQ(s.population, 12);
  EXPECT_EQ(s.initial_step, 0.5);
  EXPECT_EQ(s.restarts, 3);
  EXPECT_THROW(read({{"population", 12.5}}), Error);
  EXPECT_THROW(read({{"restarts", 1e12}}), Error);
  EXPECT_THROW(read({{"sigma", 0.3}}), Error);
  // The rule between settings: one parent cannot recombine.
  const auto broken = cmaesSettingsTable().schema().checkRules({{{"population", 1}}, {}});
  ASSERT_TRUE(broken.has_value());
  EXPECT_EQ(broken->key, "population");
}

TEST(CmaesParts, DefaultPopulation) {
  EXPECT_EQ(cmaesDefaultPopulation(1), 4);
  EXPECT_EQ(cmaesDefaultPopulation(2), 6);    // 4 + floor(2.08)
  EXPECT_EQ(cmaesDefaultPopulation(10), 10);  // 4 + floor(6.91)
  EXPECT_EQ(cmaesDefaultPopulation(100), 17); // 4 + floor(13.8)
  EXPECT_THROW(cmaesDefaultPopulation(0), Error);

  // And a run uses it: the first batch of a 10-gene problem has 10 points, as have the others.
  AnalyticProblem sphere("sphere", 10, -5, 5);
  RecordingProblem recording(sphere);
  const OptimizationResult result = Cmaes().run(recording, options(100, 1));
  ASSERT_EQ(recording.batch_sizes.size(), 10u);
  for (std::size_t size : recording.batch_sizes) EXPECT_EQ(size, 10u);
  EXPECT_EQ(result.evaluations, 100);
}

TEST(CmaesParts, ParametersFollowTheTutorial) {
  const cmaes::Parameters p = cmaes::parameters(10, 10);
  EXPECT_EQ(p.lambda, 10);
  ASSERT_EQ(p.mu, 5);
  double sum = 0.0;
  double sum_squares = 0.0;
  for (int i = 0; i < p.mu; ++i) {
    const double w = p.weights[static_cast<std::size_t>(i)];
    EXPECT_GT(w, 0.0);
    if (i > 0) EXPECT_LT(w, p.weights[static_cast<std::size_t>(i - 1)]);
    sum += w;
    sum_squares += w * w;
  }
  EXPECT_NEAR(sum, 1.0, 1e-15);
  EXPECT_NEAR(p.mu_eff, 1.0 / sum_squares, 1e-12);
  // w_1 / w_5 = (ln 5.5 - ln 1) / (ln 5.5 - ln 5).
  EXPECT_NEAR(p.weights[0] / p.weights[4], std::log(5.5) / std::log(1.1), 1e-12);
  EXPECT_NEAR(p.mu_eff, 3.1672, 1e-3);
  EXPECT_NEAR(p.c_sigma, (p.mu_eff + 2) / (10 + p.mu_eff + 5), 1e-15);
  EXPECT_NEAR(p.d_sigma, 1.0 + p.c_sigma, 1e-15);  // mu_eff - 1 < n + 1: no extra damping
  EXPECT_NEAR(p.c_c, (4 + p.mu_eff / 10) / (14 + 2 * p.mu_eff / 10), 1e-15);
  EXPECT_NEAR(p.c_1, 2 / (11.3 * 11.3 + p.mu_eff), 1e-15);
  EXPECT_NEAR(p.c_mu, 2 * (p.mu_eff - 2 + 1 / p.mu_eff) / (144 + p.mu_eff), 1e-15);
  EXPECT_NEAR(p.chi_n, 3.0847, 1e-4);  // E||N(0, I_10)|| = 3.0843; the series is close
  EXPECT_THROW(cmaes::parameters(10, 1), Error);
  EXPECT_THROW(cmaes::parameters(0, 10), Error);
}

TEST(CmaesParts, StandardNormalMoments) {
  Rng rng(7);
  cmaes::StandardNormal normal(rng);
  const int count = 200000;
  double sum = 0, squares = 0, fourth = 0;
  int beyond_two = 0;
  for (int i = 0; i < count; ++i) {
    const double x = normal();
    sum += x;
    squares += x * x;
    fourth += x * x * x * x;
    if (std::abs(x) > 2.0) ++beyond_two;
  }
  // Standard errors: mean 1/sqrt(N) = 0.0022, variance sqrt(2/N) = 0.0032, fourth moment
  // sqrt(96/N) = 0.022; bounds at about 5 of them.
  EXPECT_NEAR(sum / count, 0.0, 0.011);
  EXPECT_NEAR(squares / count, 1.0, 0.016);
  EXPECT_NEAR(fourth / count, 3.0, 0.11);
  EXPECT_NEAR(static_cast<double>(beyond_two) / count, 0.0455, 0.0025);

  Rng a(3), b(3);
  cmaes::StandardNormal na(a), nb(b);
  for (int i = 0; i < 101; ++i) EXPECT_EQ(na(), nb());
}

TEST(CmaesParts, ReflectIntoBox) {
  EXPECT_EQ(cmaes::reflectIntoBox(0.3), 0.3);
  EXPECT_EQ(cmaes::reflectIntoBox(1.0), 1.0);
  EXPECT_EQ(cmaes::reflectIntoBox(-1.0), -1.0);
  EXPECT_DOUBLE_EQ(cmaes::reflectIntoBox(1.25), 0.75);
  EXPECT_DOUBLE_EQ(cmaes::reflectIntoBox(-1.25), -0.75);
  EXPECT_DOUBLE_EQ(cmaes::reflectIntoBox(3.5), -0.5);   // off 1 by 2.5: back through the box
  EXPECT_DOUBLE_EQ(cmaes::reflectIntoBox(-3.5), 0.5);
  EXPECT_DOUBLE_EQ(cmaes::reflectIntoBox(5.25), 0.75);  // one period (4) further
  EXPECT_DOUBLE_EQ(cmaes::reflectIntoBox(3.0), -1.0);
  for (double e = -20.0; e <= 20.0; e += 0.0137) {
    const double r = cmaes::reflectIntoBox(e);
    EXPECT_GE(r, -1.0);
    EXPECT_LE(r, 1.0);
  }
  EXPECT_THROW(cmaes::reflectIntoBox(INFINITY), Error);
}

TEST(Cmaes, SphereReachesTargetQuickly) {
  // 10-D sphere on [-5, 5], default settings (lambda = 10, sigma0 = 0.3, no restarts).
  std::vector<long> needed;
  for (std::uint64_t seed = 1; seed <= 11; ++seed) {
    AnalyticProblem sphere("sphere", 10, -5, 5);
    const OptimizationResult result = Cmaes().run(sphere, options(2500, seed));
    needed.push_back(evaluationsToTarget(result, kTarget));
    std::printf("sphere seed %2d: %ld evaluations to f < 1e-8\n", static_cast<int>(seed),
                needed.back());
  }
  std::vector<long> sorted = needed;
  std::sort(sorted.begin(), sorted.end());
  std::printf("sphere median: %ld\n", sorted[5]);
  EXPECT_LT(sorted[5], 2500);
}

TEST(Cmaes, RosenbrockWithRestarts) {
  // 10-D Rosenbrock on [-5, 5] (optimum x = 1, encoded 0.2), default lambda and sigma0 with up
  // to 4 IPOP restarts, budget 10000.
  int successes = 0;
  for (std::uint64_t seed = 1; seed <= 11; ++seed) {
    AnalyticProblem rosenbrock("rosenbrock", 10, -5, 5);
    CmaesSettings settings;
    settings.restarts = 4;
    const OptimizationResult result = Cmaes(settings).run(rosenbrock, options(10000, seed));
    const long needed = evaluationsToTarget(result, kTarget);
    if (needed <= 10000) ++successes;
    std::printf("rosenbrock seed %2d: best f = %.3g, %ld evaluations to f < 1e-8\n",
                static_cast<int>(seed), -result.best_fitness, needed);
  }
  std::printf("rosenbrock successes: %d of 11\n", successes);
  EXPECT_GE(successes, 9);
}

TEST(Cmaes, SameSeedSameRunForAnyThreadCount) {
  CmaesSettings settings;
  settings.restarts = 2;
  AnalyticProblem one("rastrigin", 6, -5, 5, 1);
  AnalyticProblem two("rastrigin", 6, -5, 5, 2);
  const OptimizationResult a = Cmaes(settings).run(one, options(3000, 5));
  const OptimizationResult b = Cmaes(settings).run(two, options(3000, 5));
  test_support::expectSameRun(a, b);
}

TEST(Cmaes, DifferentSeedsDiffer) {
  AnalyticProblem p("sphere", 5, -5, 5);
  const OptimizationResult a = Cmaes().run(p, options(200, 1));
  const OptimizationResult b = Cmaes().run(p, options(200, 2));
  EXPECT_NE(a.best_encoded, b.best_encoded);
  EXPECT_NE(a.history[0].best, b.history[0].best);
}

TEST(Cmaes, NeverEvaluatesOutsideTheBox) {
  // The sphere's optimum (0) lies outside [1, 3]: the best point is the corner x = 1, so the
  // strategy presses against the lower bounds, and a large sigma0 makes most draws fall
  // outside from the start. Because decodeGene clamps, a point that left the box would show
  // up as a value exactly on a bound, which a continuous distribution practically never
  // gives: none may be there.
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    AnalyticProblem sphere("sphere", 8, 1, 3);
    RecordingProblem recording(sphere);
    CmaesSettings settings;
    settings.initial_step = 2.0;
    settings.restarts = 3;
    const OptimizationResult result = Cmaes(settings).run(recording, options(4000, seed));
    ASSERT_EQ(static_cast<long>(recording.points.size()), result.evaluations);
    long on_bound = 0;
    for (const auto& x : recording.points) {
      for (double v : x) {
        ASSERT_GE(v, 1.0);
        ASSERT_LE(v, 3.0);
        if (v == 1.0 || v == 3.0) ++on_bound;
      }
    }
    EXPECT_EQ(on_bound, 0);
    for (double e : result.best_encoded) {
      EXPECT_GE(e, -1.0);
      EXPECT_LE(e, 1.0);
    }
    EXPECT_EQ(result.best_genes, decodeGenes(sphere.genes(), result.best_encoded));
    // It still found the corner.
    EXPECT_GT(result.best_fitness, -8.0 - 1e-3);
  }
}

TEST(Cmaes, BudgetIsNeverExceeded) {
  for (long budget : {10L, 15L, 19L, 20L, 99L, 1001L, 5003L}) {
    AnalyticProblem rastrigin("rastrigin", 10, -5, 5);
    CmaesSettings settings;
    settings.restarts = 5;
    const OptimizationResult result = Cmaes(settings).run(rastrigin, options(budget, 3));
    EXPECT_LE(result.evaluations, budget);
    EXPECT_EQ(result.evaluations, rastrigin.evaluations());
    EXPECT_EQ(result.history.back().evaluations, result.evaluations);
    EXPECT_FALSE(result.stopped);
    // Whole generations only, and the run goes on while the next one fits.
    if (budget < 1000) EXPECT_GT(result.evaluations + 10, budget);
  }
  AnalyticProblem sphere("sphere", 10, -5, 5);
  EXPECT_THROW(Cmaes().run(sphere, options(9, 1)), Error);
  CmaesSettings big;
  big.population = 50;
  EXPECT_THROW(Cmaes(big).run(sphere, options(49, 1)), Error);
}

TEST(Cmaes, RestartsDoubleThePopulation) {
  // A budget far beyond convergence on the sphere: each descent ends on tolFun or tolX and the
  // next one has twice the points; after the last restart the run ends by itself.
  AnalyticProblem sphere("sphere", 4, -5, 5);
  RecordingProblem recording(sphere);
  CmaesSettings settings;
  settings.restarts = 2;
  const OptimizationResult result = Cmaes(settings).run(recording, options(1000000, 1));
  std::vector<std::size_t> sizes = recording.batch_sizes;
  sizes.erase(std::unique(sizes.begin(), sizes.end()), sizes.end());
  EXPECT_EQ(sizes, (std::vector<std::size_t>{8, 16, 32}));
  EXPECT_LT(result.evaluations, 1000000);
  EXPECT_FALSE(result.stopped);
  EXPECT_GT(result.best_fitness, -1e-12);
  ASSERT_EQ(result.history.size(), recording.batch_sizes.size());
  for (std::size_t g = 0; g < result.history.size(); ++g) {
    EXPECT_EQ(result.history[g].generation, static_cast<int>(g));  // continues across restarts
    if (g > 0) EXPECT_GE(result.history[g].best_so_far, result.history[g - 1].best_so_far);
  }
}

TEST(Cmaes, StopFlagEndsTheRunAfterTheGeneration) {
  AnalyticProblem sphere("sphere", 10, -5, 5);
  std::atomic<bool> stop{false};
  RunOptions o = options(100000, 1);
  o.stop = &stop;
  int seen = 0;
  o.on_generation = [&](const GenerationRecord& r) {
    EXPECT_EQ(r.generation, seen);
    ++seen;
    if (r.generation == 4) stop = true;
  };
  const OptimizationResult result = Cmaes().run(sphere, o);
  EXPECT_TRUE(result.stopped);
  EXPECT_EQ(seen, 5);
  EXPECT_EQ(result.history.size(), 5u);
  EXPECT_EQ(result.evaluations, 50);
  EXPECT_EQ(sphere.evaluations(), 50);
}

TEST(Cmaes, FailuresAreCountedAndNeverBest) {
  FailingSphere problem(5);
  CmaesSettings settings;
  settings.initial_step = 1.0;  // so that many draws land in the failing region
  const OptimizationResult result = Cmaes(settings).run(problem, options(2000, 2));
  EXPECT_GT(problem.failures, 0);
  EXPECT_EQ(result.failed_evaluations, problem.failures);
  EXPECT_EQ(result.history.back().failed, problem.failures);
  EXPECT_LE(result.best_fitness, 0.0);
  EXPECT_LE(result.best_genes[0], 2.0);
  EXPECT_LE(result.best_genes[1], 3.0);
  EXPECT_GT(result.best_fitness, -1e-6);  // and it still optimized
  for (const GenerationRecord& r : result.history) {
    EXPECT_FALSE(std::isnan(r.mean));
    EXPECT_GE(r.worst, -1e6);
  }
}

TEST(Cmaes, ImprovesOnTheInitialMeanOnEveryFunction) {
  for (const std::string& function : analyticFunctionNames()) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      AnalyticProblem problem(function, 10, -5, 5);
      const OptimizationResult result = Cmaes().run(problem, options(3000, seed));
      // The mean the run starts from, drawn as cmaes::initialMean documents.
      Rng rng(seed);
      const std::vector<double> mean = cmaes::initialMean(10, rng);
      const double start = -analyticValue(function, decodeGenes(problem.genes(), mean));
      EXPECT_GT(result.best_fitness, start) << function << " seed " << seed;
      // Clearly, not by luck: f at least 5 times smaller. Rastrigin's local optima keep it
      // near f = 10-16 from f ~ 150 at this budget, so no more is asked of any of them.
      EXPECT_GT(result.best_fitness, 0.2 * start) << function << " seed " << seed;
      std::printf("%-10s seed %d: f %.3g -> %.3g\n", function.c_str(), static_cast<int>(seed),
                  -start, -result.best_fitness);
    }
  }
}

}  // namespace
}  // namespace gaitforge
