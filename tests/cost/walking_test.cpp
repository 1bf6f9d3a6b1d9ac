#include <gtest/gtest.h>

#include <limits>

#include "gaitforge/cost/walking.h"

namespace gaitforge {
namespace {

TEST(WalkingTerms, ForwardSpeedPeaksAtTheReferenceAndFallsBeyondIt) {
  EXPECT_DOUBLE_EQ(forwardSpeedScore(0.15, 0.15), 1.0);
  EXPECT_DOUBLE_EQ(forwardSpeedScore(0.075, 0.15), 0.5);
  EXPECT_DOUBLE_EQ(forwardSpeedScore(0.225, 0.15), 0.5);  // too fast costs as too slow
  EXPECT_DOUBLE_EQ(forwardSpeedScore(-0.01, 0.15), 0.0);
}

// A required speed is met, not aimed at: past it the term stays full.
TEST(WalkingTerms, RequiredSpeedIsTheFractionReachedAndFullBeyond) {
  EXPECT_DOUBLE_EQ(requiredSpeedScore(0.03, 0.06), 0.5);
  EXPECT_DOUBLE_EQ(requiredSpeedScore(0.06, 0.06), 1.0);
  EXPECT_DOUBLE_EQ(requiredSpeedScore(0.12, 0.06), 1.0);
  EXPECT_DOUBLE_EQ(requiredSpeedScore(0.0, 0.06), 0.0);
  EXPECT_DOUBLE_EQ(requiredSpeedScore(-0.02, 0.06), 0.0);  // the wrong way
  EXPECT_DOUBLE_EQ(requiredSpeedScore(std::numeric_limits<double>::quiet_NaN(), 0.06), 0.0);
}

}  // namespace
}  // namespace gaitforge
