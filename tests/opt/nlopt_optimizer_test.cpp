#include "gaitforge/opt/nlopt_optimizer.h"

#include <gtest/gtest.h>

#include <nlopt.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "gaitforge/core/error.h"
#include "same_run.h"
#include "gaitforge/opt/analytic.h"

namespace gaitforge {
namespace {

using test_support::expectSameRun;

// Not centred on any optimum: DIRECT evaluates the box's centre first, and on [-5, 5] that is
// already the optimum of sphere, ellipsoid, rastrigin and ackley, so it could not improve.
constexpr double kLower = -4.5;
constexpr double kUpper = 5.5;

bool isLocal(const std::string& algorithm) {
  return algorithm.compare(0, 3, "LN_") == 0 || algorithm.compare(0, 12, "GN_MLSL_LDS+") == 0 ||
         algorithm == "GN_MLSL_LDS";
}

// Forwards to another Problem and keeps what went through: every decoded point, every
// fitness, and whether each point was inside the genes' ranges.
class RecordingProblem : public Problem {
 public:
  explicit RecordingProblem(Problem& inner) : inner_(inner) {}
  const std::vector<Gene>& genes() const override { return inner_.genes(); }
  double failureFitness() const override { return inner_.failureFitness(); }

  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& batch) override {
    batch_sizes.push_back(batch.size());
    for (const auto& x : batch) {
      points.push_back(x);
      for (std::size_t i = 0; i < x.size(); ++i) {
        if (!(x[i] >= genes()[i].min && x[i] <= genes()[i].max)) ++outside;
      }
    }
    std::vector<Evaluation> out = inner_.evaluate(batch);
    for (const Evaluation& e : out) fitness.push_back(e.fitness);
    return out;
  }

  std::vector<std::vector<double>> points;
  std::vector<double> fitness;
  std::vector<std::size_t> batch_sizes;
  long outside = 0;

 private:
  Problem& inner_;
};

// Sphere on [-5, 5]^n whose evaluations misbehave when x0 > 0.5: `mode` says how.
class FailingProblem : public Problem {
 public:
  enum class Mode { kFlag, kNan, kThrow };
  FailingProblem(int dimension, Mode mode) : mode_(mode) {
    for (int i = 0; i < dimension; ++i) genes_.push_back({"x" + std::to_string(i), -5, 5, 0, ""});
  }
  const std::vector<Gene>& genes() const override { return genes_; }
  double failureFitness() const override { return -1e300; }

  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& batch) override {
    std::vector<Evaluation> out;
    for (const auto& x : batch) {
      ++calls;
      Evaluation e;
      for (double v : x) e.fitness -= v * v;
      if (x[0] > 0.5) {
        ++bad;
        if (mode_ == Mode::kThrow) throw Error("simulation blew up");
        if (mode_ == Mode::kNan) e.fitness = std::nan("");
        // A tempting value that must not be believed.
        if (mode_ == Mode::kFlag) e = {1e9, true};
      }
      out.push_back(e);
    }
    return out;
  }

  long calls = 0;
  long bad = 0;

 private:
  Mode mode_;
  std::vector<Gene> genes_;
};

OptimizationResult runOn(Problem& problem, const std::string& algorithm, long budget,
                         std::uint64_t seed = 1, NloptSettings settings = {}) {
  NloptOptimizer optimizer(algorithm, settings);
  RunOptions options;
  options.budget = budget;
  options.seed = seed;
  return optimizer.run(problem, options);
}

TEST(NloptOptimizer, NamesAndErrors) {
  const auto& names = nloptAlgorithmNames();
  for (const char* required :
       {"GN_CRS2_LM", "GN_ISRES", "GN_ESCH", "GN_DIRECT_L", "GN_DIRECT", "GN_DIRECT_L_RAND",
        "GN_MLSL_LDS", "GN_MLSL_LDS+LN_SBPLX", "GN_MLSL_LDS+LN_BOBYQA", "LN_SBPLX", "LN_BOBYQA",
        "LN_NELDERMEAD", "LN_COBYLA", "LN_NEWUOA_BOUND", "LN_PRAXIS"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
  }
  EXPECT_EQ(makeNloptOptimizer("LN_SBPLX", {})->name(), "nlopt:LN_SBPLX");
  EXPECT_EQ(makeNloptOptimizer("GN_MLSL_LDS+LN_BOBYQA", {})->name(),
            "nlopt:GN_MLSL_LDS+LN_BOBYQA");

  for (const char* bad : {"LN_SBPLEX", "", "nlopt:LN_SBPLX", "GN_MLSL_LDS+GN_ISRES", "LD_MMA"}) {
    try {
      makeNloptOptimizer(bad, {});
      ADD_FAILURE() << "no error for '" << bad << "'";
    } catch (const Error& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("valid"), std::string::npos) << message;
      for (const std::string& name : names) {
        EXPECT_NE(message.find(name), std::string::npos) << name << " not in: " << message;
      }
    }
  }

  NloptSettings s;
  s.local_algorithm = "GN_ISRES";
  EXPECT_THROW(NloptOptimizer("GN_MLSL_LDS", s), Error);
  s = {};
  s.initial_step = -0.1;
  EXPECT_THROW(NloptOptimizer("LN_SBPLX", s), Error);
  s.initial_step = std::nan("");
  EXPECT_THROW(NloptOptimizer("LN_SBPLX", s), Error);
  s = {};
  s.report_every = -1;
  EXPECT_THROW(NloptOptimizer("LN_SBPLX", s), Error);

  AnalyticProblem sphere("sphere", 3, -5, 5);
  EXPECT_THROW(runOn(sphere, "LN_SBPLX", 0), Error);
}

TEST(NloptOptimizer, SettingsReadFromStudyValues) {
  auto read = [](std::map<std::string, double> numbers) {
    return nloptSettingsTable().read({std::move(numbers), {}});
  };
  const NloptSettings s = read({{"initial_step", 0.25}, {"report_every", 7}});
  EXPECT_EQ(s.initial_step, 0.25);
  EXPECT_EQ(s.report_every, 7);
  EXPECT_EQ(s.local_algorithm, "LN_SBPLX");
  const NloptSettings defaults = read({});
  EXPECT_EQ(defaults.initial_step, 0.0);
  EXPECT_EQ(defaults.report_every, 0);
  EXPECT_THROW(read({{"report_every", 7.5}}), Error);
  EXPECT_THROW(read({{"initial_stp", 0.1}}), Error);
}

// Every algorithm, every analytic function, 5-D, 400 evaluations: better than where it
// started, exactly the budget, one point per batch, nothing outside the box.
TEST(NloptOptimizer, EveryAlgorithmImprovesOnEveryFunctionWithinTheExactBudget) {
  const long budget = 400;
  for (const std::string& algorithm : nloptAlgorithmNames()) {
    for (const std::string& function : analyticFunctionNames()) {
      SCOPED_TRACE(algorithm + " on " + function);
      AnalyticProblem analytic(function, 5, kLower, kUpper);
      RecordingProblem problem(analytic);
      const OptimizationResult r = runOn(problem, algorithm, budget);

      EXPECT_EQ(r.evaluations, budget);
      EXPECT_EQ(analytic.evaluations(), budget);
      EXPECT_EQ(static_cast<long>(problem.points.size()), budget);
      EXPECT_TRUE(std::all_of(problem.batch_sizes.begin(), problem.batch_sizes.end(),
                              [](std::size_t n) { return n == 1; }));
      EXPECT_EQ(problem.outside, 0);
      EXPECT_FALSE(r.stopped);
      EXPECT_EQ(r.failed_evaluations, 0);
      ASSERT_FALSE(problem.fitness.empty());
      EXPECT_GT(r.best_fitness, problem.fitness.front());
      EXPECT_EQ(r.best_fitness, *std::max_element(problem.fitness.begin(),
                                                  problem.fitness.end()));
      ASSERT_EQ(r.best_encoded.size(), 5u);
      for (double e : r.best_encoded) {
        EXPECT_GE(e, -1.0);
        EXPECT_LE(e, 1.0);
      }
      EXPECT_EQ(r.best_fitness, -analyticValue(function, r.best_genes));
      if (isLocal(algorithm) && function == "sphere") EXPECT_LT(-r.best_fitness, 1e-6);
    }
  }
}

TEST(NloptOptimizer, BudgetIsExactForOddBudgetsAndAfterRestarts) {
  for (const std::string& algorithm : nloptAlgorithmNames()) {
    // 1 and 7 stop inside the algorithms' initial designs; 3000 on sphere outlasts the local
    // methods' convergence, so they must restart to use it.
    for (long budget : {1L, 7L, 3000L}) {
      SCOPED_TRACE(algorithm + " budget " + std::to_string(budget));
      AnalyticProblem analytic("sphere", 4, -5, 5);
      const OptimizationResult r = runOn(analytic, algorithm, budget, 3);
      EXPECT_EQ(r.evaluations, budget);
      EXPECT_EQ(analytic.evaluations(), budget);
      ASSERT_FALSE(r.history.empty());
      EXPECT_EQ(r.history.back().evaluations, budget);
    }
  }
}

// A flat function makes every local search stop at once on its ftol: the restarts must still
// end at the budget rather than loop.
TEST(NloptOptimizer, FlatFunctionRestartsEndAtTheBudget) {
  class Flat : public Problem {
   public:
    Flat() : genes_{{"a", 0, 1, 0, ""}, {"b", 0, 1, 0, ""}, {"c", 0, 1, 0, ""}} {}
    const std::vector<Gene>& genes() const override { return genes_; }
    double failureFitness() const override { return -1e300; }
    std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& b) override {
      return std::vector<Evaluation>(b.size(), Evaluation{-3.0, false});
    }

   private:
    std::vector<Gene> genes_;
  };
  for (const std::string& algorithm : nloptAlgorithmNames()) {
    SCOPED_TRACE(algorithm);
    Flat flat;
    const OptimizationResult r = runOn(flat, algorithm, 500);
    EXPECT_EQ(r.evaluations, 500);
    EXPECT_EQ(r.best_fitness, -3.0);
  }
}

TEST(NloptOptimizer, SameSeedSameRunForAnyThreadCountAndTwiceInARow) {
  for (const std::string& algorithm : nloptAlgorithmNames()) {
    SCOPED_TRACE(algorithm);
    AnalyticProblem one("rastrigin", 4, -5, 5, 1);
    AnalyticProblem two("rastrigin", 4, -5, 5, 2);
    AnalyticProblem again("rastrigin", 4, -5, 5, 1);
    const OptimizationResult a = runOn(one, algorithm, 300, 11);
    const OptimizationResult b = runOn(two, algorithm, 300, 11);
    // Whatever seeded NLopt's generator before must not matter.
    nlopt::srand_time();
    const OptimizationResult c = runOn(again, algorithm, 300, 11);
    expectSameRun(a, b);
    expectSameRun(a, c);
  }
}

// The check above could pass with a generator that is never used; these two are randomized,
// so another seed must give another run.
TEST(NloptOptimizer, RandomizedAlgorithmsDependOnTheSeed) {
  for (const char* algorithm : {"GN_CRS2_LM", "GN_ISRES", "GN_ESCH", "LN_SBPLX"}) {
    SCOPED_TRACE(algorithm);
    AnalyticProblem p1("rastrigin", 4, -5, 5);
    AnalyticProblem p2("rastrigin", 4, -5, 5);
    const OptimizationResult a = runOn(p1, algorithm, 200, 1);
    const OptimizationResult b = runOn(p2, algorithm, 200, 2);
    EXPECT_NE(a.best_encoded, b.best_encoded);
  }
}

TEST(NloptOptimizer, FailuresAreCountedAndTheRunEndsNormally) {
  for (auto mode : {FailingProblem::Mode::kFlag, FailingProblem::Mode::kNan,
                    FailingProblem::Mode::kThrow}) {
    for (const std::string& algorithm : nloptAlgorithmNames()) {
      SCOPED_TRACE(algorithm + " mode " + std::to_string(static_cast<int>(mode)));
      FailingProblem problem(4, mode);
      const OptimizationResult r = runOn(problem, algorithm, 300, 5);
      EXPECT_EQ(r.evaluations, 300);
      EXPECT_EQ(problem.calls, 300);
      EXPECT_EQ(r.failed_evaluations, problem.bad);
      EXPECT_GT(r.failed_evaluations, 0);
      EXPECT_FALSE(r.stopped);
      EXPECT_EQ(r.history.back().failed, r.failed_evaluations);
      // The best is a real evaluation, never a failure (nor the tempting 1e9).
      ASSERT_EQ(r.best_genes.size(), 4u);
      EXPECT_LE(r.best_genes[0], 0.5);
      EXPECT_LE(r.best_fitness, 0.0);
      EXPECT_GT(r.best_fitness, -100.0);
    }
  }
}

TEST(NloptOptimizer, HistoryHasOneRowPerChunk) {
  AnalyticProblem problem("ellipsoid", 5, -5, 5);
  NloptSettings s;
  s.report_every = 30;
  std::vector<GenerationRecord> seen;
  NloptOptimizer optimizer("GN_CRS2_LM", s);
  RunOptions options;
  options.budget = 100;
  options.on_generation = [&](const GenerationRecord& r) { seen.push_back(r); };
  const OptimizationResult r = optimizer.run(problem, options);

  ASSERT_EQ(r.history.size(), 4u);
  ASSERT_EQ(seen.size(), 4u);
  const long expected[] = {30, 60, 90, 100};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(r.history[i].generation, static_cast<int>(i));
    EXPECT_EQ(r.history[i].evaluations, expected[i]);
    EXPECT_EQ(seen[i].evaluations, expected[i]);
    EXPECT_LE(r.history[i].best, r.history[i].best_so_far);
    EXPECT_LE(r.history[i].worst, r.history[i].median);
    if (i > 0) EXPECT_GE(r.history[i].best_so_far, r.history[i - 1].best_so_far);
  }
  EXPECT_EQ(r.history.back().best_so_far, r.best_fitness);

  // Default: a row every 10 * dimension evaluations.
  AnalyticProblem again("ellipsoid", 5, -5, 5);
  const OptimizationResult d = runOn(again, "LN_BOBYQA", 120);
  ASSERT_EQ(d.history.size(), 3u);
  EXPECT_EQ(d.history[0].evaluations, 50);
  EXPECT_EQ(d.history[1].evaluations, 100);
  EXPECT_EQ(d.history[2].evaluations, 120);
}

TEST(NloptOptimizer, StopFlagEndsTheRunAtAChunkBoundary) {
  for (const std::string& algorithm : nloptAlgorithmNames()) {
    SCOPED_TRACE(algorithm);
    AnalyticProblem problem("rosenbrock", 4, -5, 5);
    NloptSettings s;
    s.report_every = 25;
    NloptOptimizer optimizer(algorithm, s);
    std::atomic<bool> stop{false};
    RunOptions options;
    options.budget = 1000;
    options.stop = &stop;
    options.on_generation = [&](const GenerationRecord& r) {
      if (r.generation == 1) stop = true;
    };
    const OptimizationResult r = optimizer.run(problem, options);
    EXPECT_TRUE(r.stopped);
    EXPECT_EQ(r.evaluations, 50);
    EXPECT_EQ(problem.evaluations(), 50);
    EXPECT_EQ(r.history.size(), 2u);
  }

  // Stopping at the very end is a natural end, not a stop.
  AnalyticProblem problem("sphere", 4, -5, 5);
  std::atomic<bool> stop{true};
  NloptSettings s;
  s.report_every = 25;
  NloptOptimizer optimizer("LN_SBPLX", s);
  RunOptions options;
  options.budget = 25;
  options.stop = &stop;
  const OptimizationResult r = optimizer.run(problem, options);
  EXPECT_FALSE(r.stopped);
  EXPECT_EQ(r.evaluations, 25);
}

TEST(NloptOptimizer, InitialStepIsInTheEncoding) {
  // Nelder-Mead's first simplex is x0 plus one step along each axis in turn.
  AnalyticProblem analytic("sphere", 3, -5, 5);
  RecordingProblem problem(analytic);
  NloptSettings s;
  s.initial_step = 0.1;
  runOn(problem, "LN_NELDERMEAD", 4, 1, s);
  ASSERT_EQ(problem.points.size(), 4u);
  for (std::size_t k = 1; k < 4; ++k) {
    for (std::size_t i = 0; i < 3; ++i) {
      const double moved = std::abs(problem.points[k][i] - problem.points[0][i]);
      // 0.1 in the encoding is 0.5 on a range of width 10.
      EXPECT_NEAR(moved, i + 1 == k ? 0.5 : 0.0, 1e-12) << "point " << k << " gene " << i;
    }
  }
}

// NLopt's own refusals become Errors that say which optimizer refused.
TEST(NloptOptimizer, UnsupportedDimensionIsAnErrorNamingTheAlgorithm) {
  auto expectErrorNaming = [](const std::string& algorithm, int dimension) {
    AnalyticProblem problem("sphere", dimension, -5, 5);
    try {
      runOn(problem, algorithm, 50);
      ADD_FAILURE() << algorithm << " accepted dimension " << dimension;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("nlopt:" + algorithm), std::string::npos)
          << e.what();
    }
    EXPECT_EQ(problem.evaluations(), 0);
  };
  expectErrorNaming("LN_NEWUOA_BOUND", 1);

  // GN_AGS exists only in NLopt's C++ library; which NLopt is linked depends on the build.
  const auto& names = nloptAlgorithmNames();
  if (std::find(names.begin(), names.end(), "GN_AGS") != names.end()) {
    expectErrorNaming("GN_AGS", 11);
  } else {
    try {
      makeNloptOptimizer("GN_AGS", {});
      ADD_FAILURE() << "GN_AGS accepted without NLopt's C++ library";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("not available"), std::string::npos) << e.what();
    }
  }
}

TEST(NloptOptimizer, BrokenProblemIsAnErrorNotAFailure) {
  class TwoForOne : public Problem {
   public:
    TwoForOne() : genes_{{"a", 0, 1, 0, ""}, {"b", 0, 1, 0, ""}} {}
    const std::vector<Gene>& genes() const override { return genes_; }
    double failureFitness() const override { return -1e300; }
    std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>&) override {
      return std::vector<Evaluation>(2);
    }

   private:
    std::vector<Gene> genes_;
  };
  TwoForOne problem;
  EXPECT_THROW(runOn(problem, "LN_SBPLX", 50), Error);
  EXPECT_THROW(runOn(problem, "GN_ISRES", 50), Error);
}

}  // namespace
}  // namespace gaitforge
