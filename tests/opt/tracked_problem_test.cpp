#include <gtest/gtest.h>

#include "gaitforge/opt/analytic.h"
#include "gaitforge/opt/tracked_problem.h"

namespace gaitforge {
namespace {

TEST(TrackedProblem, RecordsImprovementsTargetAndFailures) {
  AnalyticProblem sphere("sphere", 2, -5, 5);
  TrackedProblem tracked(sphere, -1.0);
  tracked.evaluate({{2, 0}, {3, 0}, {1, 1}});      // f = 4, 9, 2
  tracked.evaluate({{0.5, 0.5}, {0, 0}});          // f = 0.5 (reaches -1), 0
  EXPECT_EQ(tracked.evaluations(), 5);
  EXPECT_EQ(tracked.failed(), 0);
  const std::vector<std::pair<long, double>> expected = {{1, -4.0}, {3, -2.0}, {4, -0.5},
                                                         {5, 0.0}};
  EXPECT_EQ(tracked.improvements(), expected);
  ASSERT_TRUE(tracked.evaluationsToTarget().has_value());
  EXPECT_EQ(*tracked.evaluationsToTarget(), 4);

  TrackedProblem never(sphere, 1.0);  // fitness -f can never reach +1
  never.evaluate({{0, 0}});
  EXPECT_FALSE(never.evaluationsToTarget().has_value());
}

}  // namespace
}  // namespace gaitforge
