#include <cmath>

#include <gtest/gtest.h>

#include "gaitforge/core/error.h"
#include "gaitforge/opt/analytic.h"

namespace gaitforge {
namespace {

TEST(Analytic, ValuesAtHandPoints) {
  EXPECT_DOUBLE_EQ(analyticValue("sphere", {1, -2, 3}), 14.0);
  // Ellipsoid, n = 3: weights 1, 1e3, 1e6.
  EXPECT_DOUBLE_EQ(analyticValue("ellipsoid", {1, 1, 1}), 1.0 + 1e3 + 1e6);
  EXPECT_DOUBLE_EQ(analyticValue("rosenbrock", {1, 1, 1}), 0.0);
  EXPECT_DOUBLE_EQ(analyticValue("rosenbrock", {0, 0}), 1.0);
  EXPECT_DOUBLE_EQ(analyticValue("rosenbrock", {-1, 1}), 4.0);
  EXPECT_NEAR(analyticValue("rastrigin", {0, 0}), 0.0, 1e-12);
  EXPECT_NEAR(analyticValue("rastrigin", {1, 0}), 1.0, 1e-12);    // 1 - 10 cos 2π + 10
  EXPECT_NEAR(analyticValue("rastrigin", {0.5, 0}), 20.25, 1e-12); // 0.25 + 10 + 10
  EXPECT_NEAR(analyticValue("ackley", {0, 0, 0}), 0.0, 1e-12);
  // Ackley at (1, 1): -20 e^{-0.2} - e^{1} + 20 + e = 20 (1 - e^{-0.2}).
  EXPECT_NEAR(analyticValue("ackley", {1, 1}), 20.0 * (1.0 - std::exp(-0.2)), 1e-12);
  EXPECT_THROW(analyticValue("himmelblau", {0, 0}), Error);
}

TEST(Analytic, ProblemFitnessIsMinusTheFunction) {
  AnalyticProblem problem("sphere", 3, -5, 5);
  ASSERT_EQ(problem.dimension(), 3u);
  EXPECT_EQ(problem.genes()[2].name, "x2");
  EXPECT_EQ(problem.genes()[0].min, -5.0);
  const auto results = problem.evaluate({{1, 2, 2}, {0, 0, 0}});
  EXPECT_DOUBLE_EQ(results[0].fitness, -9.0);
  EXPECT_DOUBLE_EQ(results[1].fitness, 0.0);
  EXPECT_FALSE(results[0].failed);
  EXPECT_EQ(problem.evaluations(), 2);
  EXPECT_LT(problem.failureFitness(), -1e299);
  EXPECT_THROW(AnalyticProblem("sphere", 0, -1, 1), Error);
  EXPECT_THROW(AnalyticProblem("sphere", 2, 1, -1), Error);
  EXPECT_THROW(AnalyticProblem("nope", 2, -1, 1), Error);
}

}  // namespace
}  // namespace gaitforge
