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

// pycma's defaults (opt/cmaes_parameters.cpp cites each), n = 10, lambda = 10.
TEST(CmaesParts, ParametersFollowPycma) {
  const cmaes::Parameters p = cmaes::parameters(10, 10);
  EXPECT_EQ(p.lambda, 10);
  ASSERT_EQ(p.mu, 5);
  ASSERT_EQ(p.weights.size(), 10u);
  double sum = 0.0, sum_squares = 0.0;
  for (int i = 0; i < p.mu; ++i) {
    const double w = p.weights[std::size_t(i)];
    EXPECT_GT(w, 0.0);
    if (i > 0) EXPECT_LT(w, p.weights[std::size_t(i - 1)]);
    sum += w;
    sum_squares += w * w;
  }
  EXPECT_NEAR(sum, 1.0, 1e-15);
  EXPECT_NEAR(p.mu_eff, 1.0 / sum_squares, 1e-12);
  // w_1 / w_5 = (ln 5.5 - ln 1) / (ln 5.5 - ln 5).
  EXPECT_NEAR(p.weights[0] / p.weights[4], std::log(5.5) / std::log(1.1), 1e-12);
  EXPECT_NEAR(p.mu_eff, 3.1672, 1e-3);
  EXPECT_NEAR(p.c_sigma, (p.mu_eff + 2) / (10 + p.mu_eff + 3), 1e-15);
  EXPECT_NEAR(p.c_sigma, 0.320, 1e-3);  // the figure for pycma at n = 10
  EXPECT_NEAR(p.d_sigma, 1.0 + p.c_sigma, 1e-15);  // mu_eff - 1 < n + 1: no extra damping
  EXPECT_NEAR(p.c_c, (4 + p.mu_eff / 10) / (14 + 2 * p.mu_eff / 10), 1e-15);
  EXPECT_NEAR(p.c_1, 2 / (11.3 * 11.3 + p.mu_eff), 1e-15);  // lambda >= 6: min(1, 10/6) = 1
  EXPECT_NEAR(p.c_mu, 2 * (p.mu_eff - 1.75 + 1 / p.mu_eff) / (144 + p.mu_eff), 1e-15);
  EXPECT_NEAR(p.c_mu, 0.0236, 1e-4);  // the figure for pycma
  EXPECT_NEAR(p.chi_n, 3.0847, 1e-4);  // E||N(0, I_10)|| = 3.0843; the series is close

  // Active: the worst half negative, summing to -min(1 + c1/cmu, 1 + 2 mu_eff-/(mu_eff + 2),
  // (1 - c1 - cmu) / (n cmu)); the first bound binds here, so C does not decay.
  double negative = 0.0;
  for (std::size_t i = 5; i < 10; ++i) {
    EXPECT_LT(p.weights[i], 0.0) << i;
    if (i > 5) EXPECT_LT(p.weights[i], p.weights[i - 1]) << i;
    negative += p.weights[i];
  }
  const double expected = std::min({1 + p.c_1 / p.c_mu, 1 + 2 * p.mu_eff_minus / (p.mu_eff + 2),
                                    (1 - p.c_1 - p.c_mu) / (10 * p.c_mu)});
  EXPECT_NEAR(-negative, expected, 1e-12);
  EXPECT_NEAR(p.c_1 + p.c_mu * (1.0 + negative), 0.0, 1e-12);  // zero decay
  // Without the active update they are zero; lambda = 4 has c_1 scaled by 4/6.
  for (std::size_t i = 5; i < 10; ++i) EXPECT_EQ(cmaes::parameters(10, 10, false).weights[i], 0.0);
  const cmaes::Parameters small = cmaes::parameters(10, 4);
  EXPECT_NEAR(small.c_1, 4.0 / 6.0 * 2 / (11.3 * 11.3 + small.mu_eff), 1e-15);
  // sep-CMA's learning rates are about n times larger.
  const cmaes::Parameters sep = cmaes::parameters(10, 10, true, CmaesCovariance::Diagonal);
  EXPECT_NEAR(sep.c_1, 1 / (10 + 2 * std::sqrt(10.0) + p.mu_eff / 10), 1e-15);
  EXPECT_GT(sep.c_mu, 3 * p.c_mu);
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

namespace gaitforge {
namespace {

// The median over `seeds` runs of the evaluations to f < 1e-8 (LONG_MAX counts as a failure).
long medianToTarget(const std::string& function, int n, double lo, double hi,
                    const CmaesSettings& settings, long budget, int seeds, int* successes) {
  std::vector<long> evaluations;
  *successes = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    AnalyticProblem problem(function, n, lo, hi);
    const long e =
        evaluationsToTarget(Cmaes(settings).run(problem, options(budget, std::uint64_t(seed))),
                            kTarget);
    if (e != LONG_MAX) ++*successes;
    evaluations.push_back(e);
  }
  std::sort(evaluations.begin(), evaluations.end());
  return evaluations[evaluations.size() / 2];
}

// Known behaviour of the active update (Jastrebski and Arnold 2006; the tutorial): on an
// ill-conditioned ellipsoid it learns C faster. 10-D, 9 seeds: about 4000 evaluations to 1e-8
// against about 5600 without it.
TEST(CmaesActive, LearnsTheEllipsoidWithFewerEvaluations) {
  CmaesSettings active, positive;
  positive.active = false;
  int ok_active = 0, ok_positive = 0;
  const long with = medianToTarget("ellipsoid", 10, -4, 6, active, 20000, 9, &ok_active);
  const long without = medianToTarget("ellipsoid", 10, -4, 6, positive, 20000, 9, &ok_positive);
  EXPECT_EQ(ok_active, 9);
  EXPECT_EQ(ok_positive, 9);
  EXPECT_LT(with, 0.85 * without) << with << " against " << without;
  EXPECT_LT(with, 4500);
}

// A plateau: every point of the first descent scores the same (as a gait whose every trial
// falls at once), so the best quarter is flat and the descent ends after kFlatGenerations
// generations instead of waiting for TolFun; the restart finds the slope.
class Plateau : public Problem {
 public:
  Plateau() : genes_(4, Gene{"x", -1, 1, 0, ""}) {
    for (std::size_t i = 0; i < genes_.size(); ++i) genes_[i].name = "x" + std::to_string(i);
  }
  const std::vector<Gene>& genes() const override { return genes_; }
  double failureFitness() const override { return -1e9; }
  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& batch) override {
    std::vector<Evaluation> out;
    // Flat (the fallen value) but for a corner no small step from a random mean reaches.
    for (const auto& x : batch) out.push_back({x[0] > 0.99 ? x[0] : 0.0, false});
    return out;
  }

 private:
  std::vector<Gene> genes_;
};

TEST(Cmaes, APlateauEndsTheDescentWithinAFewGenerations) {
  CmaesSettings settings;
  settings.initial_step = 0.05;
  settings.restarts = 5;
  for (std::uint64_t seed : {1, 2, 3}) {
    Plateau plateau;
    RecordingProblem recording(plateau);
    Cmaes(settings).run(recording, options(400, seed));
    // The first descent (lambda 8 for n = 4) stops after its flat generations, and a doubled
    // population follows; without the rule it would sit there for TolFunHist's 18.
    std::size_t first = 0;
    while (first < recording.batch_sizes.size() && recording.batch_sizes[first] == 8) ++first;
    EXPECT_EQ(first, std::size_t(cmaes::kFlatGenerations)) << "seed " << seed;
    ASSERT_GT(recording.batch_sizes.size(), first);
    EXPECT_EQ(recording.batch_sizes[first], 16u);
  }
}

// restart_mean: each descent's first generation is centred on its start mean, the first
// descent's with "start" (pycma's fixed x0), a new draw in the box with "random".
TEST(Cmaes, RestartMeanIsTheStartOrANewDraw) {
  AnalyticProblem sphere("sphere", 4, -5, 5);
  CmaesSettings settings;
  settings.initial_step = 0.05;  // 0.125 in genes: a batch's centroid is within ~0.1 of its mean
  settings.restarts = 2;
  auto firstBatchCentroids = [&](CmaesRestartMean mean) {
    settings.restart_mean = mean;
    RecordingProblem recording(sphere);
    Cmaes(settings).run(recording, options(1000000, 3));
    std::vector<std::vector<double>> centroids;
    std::size_t at = 0;
    for (std::size_t g = 0; g < recording.batch_sizes.size(); ++g) {
      const std::size_t size = recording.batch_sizes[g];
      if (g == 0 || size != recording.batch_sizes[g - 1]) {
        std::vector<double> c(4, 0.0);
        for (std::size_t k = 0; k < size; ++k)
          for (std::size_t i = 0; i < 4; ++i) c[i] += recording.points[at + k][i] / double(size);
        centroids.push_back(c);
      }
      at += size;
    }
    return centroids;
  };
  auto distance = [](const std::vector<double>& a, const std::vector<double>& b) {
    double d = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
    return d;
  };
  const auto start = firstBatchCentroids(CmaesRestartMean::Start);
  ASSERT_EQ(start.size(), 3u);
  EXPECT_LT(distance(start[1], start[0]), 0.5);
  EXPECT_LT(distance(start[2], start[0]), 0.5);
  const auto random = firstBatchCentroids(CmaesRestartMean::Random);
  ASSERT_EQ(random.size(), 3u);
  EXPECT_LT(distance(random[0], start[0]), 1e-12);  // the same first descent
  EXPECT_GT(distance(random[1], random[0]), 0.5);
  EXPECT_GT(distance(random[2], random[1]), 0.5);
}

// BIPOP's small regime: after the first (default) descent, populations below twice the
// default appear beside the doubled ones, with smaller steps.
TEST(Cmaes, BipopInterleavesSmallAndLargePopulations) {
  AnalyticProblem rastrigin("rastrigin", 10, -4.12, 6.12);
  RecordingProblem recording(rastrigin);
  CmaesSettings settings;
  settings.restarts = 30;
  settings.restart_strategy = CmaesRestarts::Bipop;
  Cmaes(settings).run(recording, options(60000, 1));
  std::vector<std::size_t> descents = {recording.batch_sizes.front()};
  for (std::size_t size : recording.batch_sizes)
    if (size != descents.back()) descents.push_back(size);
  ASSERT_GE(descents.size(), 4u);
  EXPECT_EQ(descents[0], 10u);
  const bool small = std::any_of(descents.begin() + 1, descents.end(),
                                 [](std::size_t l) { return l < 20; });
  const bool large = std::any_of(descents.begin() + 1, descents.end(),
                                 [](std::size_t l) { return l >= 40; });
  EXPECT_TRUE(small);
  EXPECT_TRUE(large);
  // And IPOP only doubles.
  RecordingProblem ipop_recording(rastrigin);
  settings.restart_strategy = CmaesRestarts::Ipop;
  Cmaes(settings).run(ipop_recording, options(60000, 1));
  std::size_t last = ipop_recording.batch_sizes.front();
  for (std::size_t size : ipop_recording.batch_sizes) {
    EXPECT_TRUE(size == last || size == 2 * last) << size << " after " << last;
    last = size;
  }
}

// sep-CMA learns a separable problem's n scales about n times faster: the 30-D ellipsoid in
// about 7300 evaluations against about 27 500 with a full covariance.
TEST(Cmaes, DiagonalCovarianceSolvesTheSeparableEllipsoidFaster) {
  CmaesSettings full, diagonal;
  diagonal.covariance = CmaesCovariance::Diagonal;
  int ok_full = 0, ok_diagonal = 0;
  const long sep = medianToTarget("ellipsoid", 30, -4, 6, diagonal, 60000, 3, &ok_diagonal);
  const long dense = medianToTarget("ellipsoid", 30, -4, 6, full, 60000, 3, &ok_full);
  EXPECT_EQ(ok_diagonal, 3);
  EXPECT_EQ(ok_full, 3);
  EXPECT_LT(sep, dense / 2) << sep << " against " << dense;
}

}  // namespace
}  // namespace gaitforge
