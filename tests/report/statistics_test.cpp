#include "gaitforge/report/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "gaitforge/core/error.h"

namespace gaitforge {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- median, quantile, quartiles ----

TEST(StatisticsMedian, OddCountIsMiddleValue) {
  EXPECT_DOUBLE_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(median({7.0}), 7.0);
}

TEST(StatisticsMedian, EvenCountIsMeanOfMiddleTwo) {
  EXPECT_DOUBLE_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_DOUBLE_EQ(median({10.0, -10.0}), 0.0);
}

TEST(StatisticsMedian, EmptyOrNanThrows) {
  EXPECT_THROW(median({}), Error);
  EXPECT_THROW(median({1.0, kNan}), Error);
}

TEST(StatisticsQuantile, EndpointsAreMinimumAndMaximum) {
  const std::vector<double> values = {5.0, -2.0, 9.0, 0.5};
  EXPECT_DOUBLE_EQ(quantile(values, 0.0), -2.0);
  EXPECT_DOUBLE_EQ(quantile(values, 1.0), 9.0);
}

TEST(StatisticsQuantile, InterpolatesType7) {
  // Sorted {1, 2, 3, 4, 10}, n = 5: h = 4p.
  const std::vector<double> values = {10.0, 3.0, 1.0, 4.0, 2.0};
  EXPECT_DOUBLE_EQ(quantile(values, 0.25), 2.0);   // h = 1
  EXPECT_DOUBLE_EQ(quantile(values, 0.1), 1.4);    // h = 0.4: 1 + 0.4 * (2 - 1)
  EXPECT_DOUBLE_EQ(quantile(values, 0.9), 7.6);    // h = 3.6: 4 + 0.6 * (10 - 4)
  // Sorted {1, 2, 3, 4}, n = 4: h = 3p; p = 0.5 gives h = 1.5: 2 + 0.5 * 1 = 2.5.
  EXPECT_DOUBLE_EQ(quantile({4.0, 2.0, 1.0, 3.0}, 0.5), 2.5);
  // p = 1/3 gives h = 1 exactly (up to rounding of 1/3): 2.
  EXPECT_NEAR(quantile({4.0, 2.0, 1.0, 3.0}, 1.0 / 3.0), 2.0, 1e-12);
}

TEST(StatisticsQuantile, SingleValueIsEveryQuantile) {
  EXPECT_DOUBLE_EQ(quantile({3.5}, 0.0), 3.5);
  EXPECT_DOUBLE_EQ(quantile({3.5}, 0.37), 3.5);
  EXPECT_DOUBLE_EQ(quantile({3.5}, 1.0), 3.5);
}

TEST(StatisticsQuantile, InfiniteValuesDoNotBecomeNan) {
  // Failed runs may be scored +inf. Sorted {1, 2, 3, inf, inf}, h = 4p.
  const std::vector<double> values = {kInf, 1.0, kInf, 3.0, 2.0};
  EXPECT_DOUBLE_EQ(quantile(values, 0.25), 2.0);  // h = 1
  EXPECT_EQ(quantile(values, 0.625), kInf);       // h = 2.5, between 3 and inf
  EXPECT_EQ(quantile(values, 0.75), kInf);        // h = 3
  EXPECT_EQ(quantile(values, 0.875), kInf);       // h = 3.5, between inf and inf: not NaN
}

TEST(StatisticsQuantile, BadInputThrows) {
  EXPECT_THROW(quantile({}, 0.5), Error);
  EXPECT_THROW(quantile({1.0, 2.0}, -0.01), Error);
  EXPECT_THROW(quantile({1.0, 2.0}, 1.01), Error);
  EXPECT_THROW(quantile({1.0, 2.0}, kNan), Error);
  EXPECT_THROW(quantile({kNan, 2.0}, 0.5), Error);
}

TEST(StatisticsQuartiles, OddCount) {
  // Sorted {1, ..., 9}, h = 8p: q1 at h = 2 (3), median at h = 4 (5), q3 at h = 6 (7).
  const Quartiles q = quartiles({9.0, 1.0, 8.0, 2.0, 7.0, 3.0, 6.0, 4.0, 5.0});
  EXPECT_DOUBLE_EQ(q.q1, 3.0);
  EXPECT_DOUBLE_EQ(q.median, 5.0);
  EXPECT_DOUBLE_EQ(q.q3, 7.0);
}

TEST(StatisticsQuartiles, EvenCountInterpolates) {
  // Sorted {1, 2, 4, 8}, h = 3p: q1 at h = 0.75: 1 + 0.75 * 1 = 1.75; median at h = 1.5:
  // 2 + 0.5 * 2 = 3; q3 at h = 2.25: 4 + 0.25 * 4 = 5. R: quantile(c(1,2,4,8)) agrees.
  const Quartiles q = quartiles({8.0, 4.0, 2.0, 1.0});
  EXPECT_DOUBLE_EQ(q.q1, 1.75);
  EXPECT_DOUBLE_EQ(q.median, 3.0);
  EXPECT_DOUBLE_EQ(q.q3, 5.0);
}

TEST(StatisticsQuartiles, EmptyThrows) { EXPECT_THROW(quartiles({}), Error); }

// ---- Wilcoxon rank-sum ----

TEST(StatisticsWilcoxon, ExactCompleteSeparation3v3) {
  // U = 0, the most extreme of C(6, 3) = 20 equally likely splits; two-sided: 2/20. The normal
  // approximation would give 0.081, so equality also shows the exact path was taken.
  EXPECT_NEAR(wilcoxonRankSumPValue({1, 2, 3}, {4, 5, 6}), 0.1, 1e-15);
}

TEST(StatisticsWilcoxon, ExactCompleteSeparation5v5) {
  // U = 0 among C(10, 5) = 252 splits: 2/252.
  EXPECT_NEAR(wilcoxonRankSumPValue({1, 2, 3, 4, 5}, {6, 7, 8, 9, 10}), 2.0 / 252.0, 1e-15);
  EXPECT_NEAR(wilcoxonRankSumPValue({1, 2, 3, 4, 5}, {6, 7, 8, 9, 10}), 0.0079365, 1e-7);
}

TEST(StatisticsWilcoxon, ExactInterleaved) {
  // a = {1, 3, 5}, b = {2, 4, 6}: U = 0 + 1 + 2 = 3. Null counts of U = 0..9 over the 20
  // splits: 1 1 2 3 3 3 3 2 1 1, so P(U <= 3) = 7/20, P(U >= 3) = 16/20, p = 2 * 7/20 = 0.7.
  EXPECT_NEAR(wilcoxonRankSumPValue({1, 3, 5}, {2, 4, 6}), 0.7, 1e-15);
}

TEST(StatisticsWilcoxon, ExactUnequalSizes) {
  // a = {1, 2}, b = {3, 4, 5}: U = 0 among C(5, 2) = 10 splits: 2/10.
  EXPECT_NEAR(wilcoxonRankSumPValue({1, 2}, {3, 4, 5}), 0.2, 1e-15);
  // a = {1, 4}, b = {2, 3, 5}: U = 2. Counts of U = 0..6: 1 1 2 2 2 1 1, so P(U <= 2) = 4/10,
  // P(U >= 2) = 8/10, p = 0.8.
  EXPECT_NEAR(wilcoxonRankSumPValue({1, 4}, {2, 3, 5}), 0.8, 1e-15);
}

TEST(StatisticsWilcoxon, ExactAtLargestExactSize) {
  // 20 v 20, complete separation: 2 / C(40, 20) = 2 / 137846528820 = 1.45089e-11. The normal
  // approximation would say about 7e-8, four orders of magnitude off.
  std::vector<double> a;
  std::vector<double> b;
  for (int i = 1; i <= 20; ++i) a.push_back(i);
  for (int i = 21; i <= 40; ++i) b.push_back(i);
  EXPECT_NEAR(wilcoxonRankSumPValue(a, b), 2.0 / 137846528820.0, 1e-24);
}

TEST(StatisticsWilcoxon, IdenticalAndAllEqualSamplesGiveOne) {
  EXPECT_DOUBLE_EQ(wilcoxonRankSumPValue({1, 2, 3}, {1, 2, 3}), 1.0);
  EXPECT_DOUBLE_EQ(wilcoxonRankSumPValue({4, 4, 4}, {4, 4}), 1.0);
  EXPECT_DOUBLE_EQ(wilcoxonRankSumPValue({4}, {4}), 1.0);
}

TEST(StatisticsWilcoxon, SymmetricInItsArguments) {
  const std::vector<std::vector<double>> samples = {
      {1, 3, 5}, {2, 4, 6}, {1, 2}, {3, 4, 5}, {0.5, 2, 2, 7}, {2, 9, 9, 1, 3, 3}};
  for (const auto& a : samples) {
    for (const auto& b : samples) {
      EXPECT_DOUBLE_EQ(wilcoxonRankSumPValue(a, b), wilcoxonRankSumPValue(b, a));
    }
  }
}

TEST(StatisticsWilcoxon, SmallSampleWithTiesUsesNormalApproximation) {
  // a = {1, 2, 2}, b = {2, 3, 4}. Ranks: 1 -> 1, the three 2s -> 3, 3 -> 5, 4 -> 6.
  // W = 1 + 3 + 3 = 7, U = 7 - 6 = 1, mean = 4.5, tie term 3^3 - 3 = 24,
  // var = 9/12 * (7 - 24/30) = 4.65, z = (3.5 - 0.5) / sqrt(4.65) = 1.391217,
  // p = erfc(z / sqrt 2) = 0.164160 (R: wilcox.test(c(1,2,2), c(2,3,4)) gives 0.1642).
  EXPECT_NEAR(wilcoxonRankSumPValue({1, 2, 2}, {2, 3, 4}), 0.16415972847851523, 1e-12);
}

TEST(StatisticsWilcoxon, LargeSamplesWithTiesNormalApproximation) {
  // a: seven each of 1, 2, 3; b: seven each of 2, 3, 4 (21 v 21, N = 42).
  // Tie groups: 1 x7 (all a) ranks 1..7 -> 4; 2 x14 ranks 8..21 -> 14.5;
  // 3 x14 ranks 22..35 -> 28.5; 4 x7 (all b) ranks 36..42 -> 39.
  // W = 7 * (4 + 14.5 + 28.5) = 329, U = 329 - 21 * 22 / 2 = 98, mean = 21 * 21 / 2 = 220.5.
  // Tie term = 2 * (7^3 - 7) + 2 * (14^3 - 14) = 672 + 5460 = 6132; N (N - 1) = 1722;
  // var = 441/12 * (43 - 6132/1722) = 441/12 * 1617/41 = 237699/164 = 1449.384146,
  // z = (122.5 - 0.5) / sqrt(1449.384146) = 3.204558, p = erfc(z / sqrt 2) = 0.00135270.
  std::vector<double> a;
  std::vector<double> b;
  for (int k = 0; k < 7; ++k) {
    for (double v : {1.0, 2.0, 3.0}) a.push_back(v);
    for (double v : {2.0, 3.0, 4.0}) b.push_back(v);
  }
  EXPECT_NEAR(wilcoxonRankSumPValue(a, b), 0.0013527023775183051, 1e-12);
  EXPECT_NEAR(wilcoxonRankSumPValue(b, a), 0.0013527023775183051, 1e-12);
}

TEST(StatisticsWilcoxon, LargeSamplesWithoutTiesNormalApproximation) {
  // a = odd 1..49, b = even 2..50 (25 v 25, above the exact limit). The a value 2k - 1 is
  // above k - 1 b values, so U = 0 + 1 + ... + 24 = 300; mean = 312.5;
  // var = 625/12 * 51 = 2656.25; z = (12.5 - 0.5) / sqrt(2656.25) = 0.232834;
  // p = erfc(z / sqrt 2) = 0.815890.
  std::vector<double> a;
  std::vector<double> b;
  for (int k = 1; k <= 25; ++k) {
    a.push_back(2 * k - 1);
    b.push_back(2 * k);
  }
  EXPECT_NEAR(wilcoxonRankSumPValue(a, b), 0.8158901548607471, 1e-12);
}

TEST(StatisticsWilcoxon, BadInputThrows) {
  EXPECT_THROW(wilcoxonRankSumPValue({}, {1, 2}), Error);
  EXPECT_THROW(wilcoxonRankSumPValue({1, 2}, {}), Error);
  EXPECT_THROW(wilcoxonRankSumPValue({1, kNan}, {1, 2}), Error);
}

// ---- expected running time, success rate ----

// ---- ranks and Spearman's rank correlation ----

TEST(StatisticsAverageRanks, TiesShareTheMeanOfTheirRanks) {
  const std::vector<double> ranks = averageRanks({10.0, 30.0, 20.0, 20.0});
  const std::vector<double> expected = {1.0, 4.0, 2.5, 2.5};
  EXPECT_EQ(ranks, expected);
  EXPECT_THROW(averageRanks({1.0, kNan}), Error);
}

TEST(StatisticsSpearman, NoTiesMatchesTheSquaredRankDifferenceFormula) {
  // rho = 1 - 6 sum d^2 / (n (n^2 - 1)) = 1 - 6 * 4 / 120 = 0.8.
  EXPECT_NEAR(spearmanRankCorrelation({1, 2, 3, 4, 5}, {2, 1, 4, 3, 5}), 0.8, 1e-15);
}

TEST(StatisticsSpearman, MonotoneTransformsGivePlusOrMinusOne) {
  const std::vector<double> x = {0.3, -1.0, 2.0, 0.9};
  std::vector<double> up, down;
  for (double v : x) {
    up.push_back(std::exp(v));
    down.push_back(-v * v * v);
  }
  EXPECT_NEAR(spearmanRankCorrelation(x, up), 1.0, 1e-15);
  EXPECT_NEAR(spearmanRankCorrelation(x, down), -1.0, 1e-15);
}

TEST(StatisticsSpearman, TiesUseAverageRanks) {
  // ranks of y: {1, 2, 3.5, 5, 3.5}; Pearson of the ranks = 8 / sqrt(10 * 9.5).
  EXPECT_NEAR(spearmanRankCorrelation({1, 2, 3, 4, 5}, {5, 6, 7, 8, 7}),
              8.0 / std::sqrt(95.0), 1e-15);
}

TEST(StatisticsSpearman, BadInputThrows) {
  EXPECT_THROW(spearmanRankCorrelation({1, 2}, {1, 2, 3}), Error);
  EXPECT_THROW(spearmanRankCorrelation({1}, {1}), Error);
  EXPECT_THROW(spearmanRankCorrelation({1, 2, 3}, {4, 4, 4}), Error);
}

TEST(StatisticsExpectedRunningTime, FailedRunsChargedToSuccesses) {
  // COCO: all evaluations spent (100 + 200 + 1000) over the number of successes (2).
  EXPECT_DOUBLE_EQ(expectedRunningTime({100, 200, 1000}, {true, true, false}), 650.0);
  EXPECT_DOUBLE_EQ(expectedRunningTime({100, 300}, {true, true}), 200.0);
  EXPECT_DOUBLE_EQ(expectedRunningTime({500, 500, 500, 40}, {false, false, false, true}), 1540.0);
}

TEST(StatisticsExpectedRunningTime, NoSuccessIsInfinite) {
  EXPECT_EQ(expectedRunningTime({100, 200}, {false, false}), kInf);
}

TEST(StatisticsExpectedRunningTime, BadInputThrows) {
  EXPECT_THROW(expectedRunningTime({100, 200}, {true}), Error);
  EXPECT_THROW(expectedRunningTime({}, {}), Error);
  EXPECT_THROW(expectedRunningTime({100, -1}, {true, false}), Error);
}

TEST(StatisticsSuccessRate, FractionOfRuns) {
  EXPECT_DOUBLE_EQ(successRate({true, false, true, true}), 0.75);
  EXPECT_DOUBLE_EQ(successRate({false, false}), 0.0);
  EXPECT_DOUBLE_EQ(successRate({true}), 1.0);
  EXPECT_THROW(successRate({}), Error);
}

}  // namespace
}  // namespace gaitforge
