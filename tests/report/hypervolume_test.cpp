// The two-objective hypervolume against areas worked out by hand.
#include <gtest/gtest.h>

#include "gaitforge/report/hypervolume.h"

namespace gaitforge {
namespace {

TEST(Hypervolume2, AStaircaseIsTheSumOfItsSteps) {
  // (1, 3), (2, 2), (3, 1) above (0, 0): steps 3 x 1 + 2 x 1 + 1 x 1.
  EXPECT_DOUBLE_EQ(hypervolume2({{1, 3}, {2, 2}, {3, 1}}, {0, 0}), 6.0);
  // Order does not matter; a dominated point and a duplicate add nothing.
  EXPECT_DOUBLE_EQ(hypervolume2({{3, 1}, {1, 1}, {1, 3}, {2, 2}, {2, 2}}, {0, 0}), 6.0);
}

TEST(Hypervolume2, OnlyWhatBeatsTheReferenceCounts) {
  // From (1, 1): the point (3, 1) adds nothing (not above it), (2, 2) the unit square,
  // (0.5, 5) nothing (left of it).
  EXPECT_DOUBLE_EQ(hypervolume2({{3, 1}, {2, 2}, {0.5, 5}}, {1, 1}), 1.0);
  EXPECT_DOUBLE_EQ(hypervolume2({}, {0, 0}), 0.0);
  // Negative objectives (minimized costs, negated): (-1, -3) and (-2, -2) from (-4, -4).
  EXPECT_DOUBLE_EQ(hypervolume2({{-1, -3}, {-2, -2}}, {-4, -4}), 3.0 * 1.0 + 2.0 * 1.0);
}

}  // namespace
}  // namespace gaitforge
