// Every optimizer the study files can name, on the analytic problems: each improves on where
// it started, and a seed gives the same run for 1 and 2 threads.
#include <gtest/gtest.h>

#include "gaitforge/opt/analytic.h"
#include "gaitforge/run/registry.h"
#include "optimizer_specs.h"

namespace gaitforge {
namespace {

using test_support::specFor;

TEST(Optimizers, EveryOptimizerImprovesOnItsStartOnEveryAnalyticFunction) {
  for (const auto& info : catalog().optimizers) {
    for (const auto& function : analyticFunctionNames()) {
      AnalyticProblem problem(function, 4, -3.0, 6.0);  // off-centre: no optimum (0 or 1) mid-box
      RunOptions options;
      options.budget = 600;
      options.seed = 5;
      const auto result = makeOptimizer(specFor(info))->run(problem, options);
      ASSERT_FALSE(result.history.empty()) << info.name;
      const double first = result.history.front().best;  // best of the first generation/chunk
      EXPECT_LE(result.evaluations, options.budget) << info.name;
      // Strictly better than the best of its first generation (or first NLopt chunk).
      EXPECT_GT(result.best_fitness, first) << info.name << " on " << function;
    }
  }
}

TEST(Optimizers, SameSeedSameRunForOneAndTwoThreads) {
  for (const auto& info : catalog().optimizers) {
    AnalyticProblem serial("rosenbrock", 4, -4.0, 6.0, 1);
    AnalyticProblem parallel("rosenbrock", 4, -4.0, 6.0, 2);
    RunOptions options;
    options.budget = 400;
    options.seed = 11;
    const auto a = makeOptimizer(specFor(info))->run(serial, options);
    const auto b = makeOptimizer(specFor(info))->run(parallel, options);
    EXPECT_EQ(a.best_fitness, b.best_fitness) << info.name;
    EXPECT_EQ(a.best_genes, b.best_genes) << info.name;
    EXPECT_EQ(a.evaluations, b.evaluations) << info.name;
    ASSERT_EQ(a.history.size(), b.history.size()) << info.name;
    for (std::size_t g = 0; g < a.history.size(); ++g)
      EXPECT_EQ(a.history[g].mean, b.history[g].mean) << info.name << " generation " << g;
  }
}

}  // namespace
}  // namespace gaitforge
