// Gait patterns for any number of legs (control/gait_pattern.h) against the gaits as the
// literature draws them: which feet land together and in what order.
#include "gaitforge/control/gait_pattern.h"

#include <gtest/gtest.h>

#include "gaitforge/core/error.h"

namespace gaitforge {
namespace {

// Left and right legs of `rows` rows, front to back: L1, R1, L2, R2, ...
std::vector<LegPlace> pairs(int rows) {
  std::vector<LegPlace> legs;
  for (int k = 0; k < rows; ++k) {
    legs.push_back({k, false});
    legs.push_back({k, true});
  }
  return legs;
}

TEST(GaitPattern, TheQuadrupedsTrotIsTheThesissDiagonalPairs) {
  // Front left, front right, hind left, hind right: front right and hind left first (Table
  // 6.1), the other pair half a cycle later.
  EXPECT_EQ(patternOffsets("trot", pairs(2)), (std::vector<double>{0.5, 0.0, 0.0, 0.5}));
  EXPECT_EQ(patternOffsets("pace", pairs(2)), (std::vector<double>{0.5, 0.0, 0.5, 0.0}));
  EXPECT_EQ(patternOffsets("bound", pairs(2)), (std::vector<double>{0.0, 0.0, 0.5, 0.5}));
  // The lateral-sequence walk: left hind, left fore, right hind, right fore.
  EXPECT_EQ(patternOffsets("walk", pairs(2)), (std::vector<double>{0.25, 0.75, 0.0, 0.5}));
  EXPECT_EQ(patternsFor(pairs(2)),
            (std::vector<std::string>{"alternating", "trot", "pace", "bound", "walk"}));
  EXPECT_EQ(patternOffsets("alternating", pairs(2)), patternOffsets("trot", pairs(2)));
}

TEST(GaitPattern, TheHexapodsTripodRippleAndWave) {
  // L1 R1 L2 R2 L3 R3 = legs 0..5.
  EXPECT_EQ(patternGroups(patternOffsets("tripod", pairs(3))),
            (std::vector<std::vector<int>>{{1, 2, 5}, {0, 3, 4}}));  // R1 L2 R3, then L1 R2 L3
  // Ripple (tetrapod): three pairs a third apart, each a leg and the diagonal neighbour one
  // row ahead: L3 with R2, then L2 with R1, then L1 with R3.
  EXPECT_EQ(patternGroups(patternOffsets("ripple", pairs(3))),
            (std::vector<std::vector<int>>{{3, 4}, {1, 2}, {0, 5}}));
  // Wave: one leg at a time, a sixth apart, back to front on the left, then on the right.
  const std::vector<double> wave = patternOffsets("wave", pairs(3));
  EXPECT_DOUBLE_EQ(wave[4], 0.0);        // L3
  EXPECT_DOUBLE_EQ(wave[2], 1.0 / 6);    // L2
  EXPECT_DOUBLE_EQ(wave[0], 2.0 / 6);    // L1
  EXPECT_DOUBLE_EQ(wave[5], 3.0 / 6);    // R3
  EXPECT_DOUBLE_EQ(wave[3], 4.0 / 6);    // R2
  EXPECT_DOUBLE_EQ(wave[1], 5.0 / 6);    // R1
  EXPECT_EQ(patternGroups(wave).size(), 6u);
}

TEST(GaitPattern, TheOctopodsAlternatingTetrapodAndWave) {
  EXPECT_EQ(patternGroups(patternOffsets("tetrapod", pairs(4))),
            (std::vector<std::vector<int>>{{1, 2, 5, 6}, {0, 3, 4, 7}}));
  EXPECT_EQ(patternGroups(patternOffsets("wave", pairs(4))).size(), 8u);
}

TEST(GaitPattern, RefusesAPatternTheLegsCannotWalk) {
  EXPECT_THROW(patternOffsets("tripod", pairs(2)), Error);
  try {
    patternOffsets("gallop", pairs(3));
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("alternating, tripod, ripple, wave"), std::string::npos)
        << e.what();
  }
  // Three legs, or two on one side of a row, are not left-right pairs.
  EXPECT_TRUE(patternsFor({{0, false}, {0, true}, {1, false}}).empty());
  EXPECT_TRUE(patternsFor({{0, false}, {0, false}, {1, true}, {1, true}}).empty());
}

}  // namespace
}  // namespace gaitforge
