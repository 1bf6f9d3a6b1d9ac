#pragma once
// Statistics for comparing optimizers run on the same cost and budget over several seeds.
// A handful of seeds per optimizer is typical, so everything here is distribution-free (order
// statistics, a rank test) and exact where that is cheap. Pure math: no Simbody.
//
// All functions throw gaitforge::Error on empty input and on NaN values, because a NaN has
// no place in an ordering and would silently corrupt every rank and quantile after it.
#include <vector>

namespace gaitforge {

// The p-quantile, p in [0, 1], by linear interpolation between order statistics: with the
// values sorted as x[0] <= ... <= x[n-1], h = (n - 1) * p and
//   Q(p) = x[floor(h)] + (h - floor(h)) * (x[floor(h) + 1] - x[floor(h)]).
// This is Hyndman and Fan's type 7, the default of R's quantile() and of NumPy. Q(0) is the
// minimum, Q(1) the maximum. Throws Error when p is outside [0, 1].
double quantile(std::vector<double> values, double p);

// The middle value of the sorted values; the mean of the two middle ones when n is even.
// Equal to quantile(values, 0.5).
double median(std::vector<double> values);

struct Quartiles {
  double q1;      // quantile(values, 0.25)
  double median;  // quantile(values, 0.5)
  double q3;      // quantile(values, 0.75)
};

// The three quartiles, type 7 as in quantile().
Quartiles quartiles(std::vector<double> values);

// Two-sided p-value of the Wilcoxon rank-sum (Mann-Whitney U) test of "a and b come from the
// same distribution" against a shift either way. The pooled sample is ranked 1..N, ties
// getting the average of the ranks they span; W is the rank sum of a and
//   U = W - na (na + 1) / 2,
// the number of pairs (x from a, y from b) with x > y, ties counting one half.
//  - Exact, when na <= 20, nb <= 20 and the pooled sample has no ties: the null distribution
//    of U (all C(N, na) splits of the ranks equally likely) is counted by dynamic
//    programming and p = min(1, 2 * min(P(U' <= U), P(U' >= U))).
//  - Otherwise the normal approximation with tie correction and continuity correction:
//      mean = na nb / 2,
//      var = na nb / 12 * ((N + 1) - sum over tie groups (t^3 - t) / (N (N - 1))),
//      z = (|U - mean| - 1/2) / sqrt(var),   p = min(1, 2 (1 - Phi(z))),
//    which is what R's wilcox.test(a, b, exact = FALSE, correct = TRUE) reports.
// When every value of a and b is the same, there is no evidence of a difference: p = 1.
// The result does not depend on the order of the arguments. Throws Error when a or b is empty.
double wilcoxonRankSumPValue(const std::vector<double>& a, const std::vector<double>& b);

// The 1-based ranks of the values in their given order, ties getting the average of the ranks
// they span: {10, 30, 20, 20} -> {1, 4, 2.5, 2.5}. Throws Error on NaN.
std::vector<double> averageRanks(const std::vector<double>& values);

// Spearman's rank correlation of paired samples: the Pearson correlation of their average
// ranks, in [-1, 1]; 1 when both order the pairs the same way. Used to check that a cheaper
// integrator setting ranks gene vectors as the reference does. Throws Error when the lengths
// differ, there are fewer than 2 pairs, or a sample is constant (no ordering to compare).
double spearmanRankCorrelation(const std::vector<double>& x, const std::vector<double>& y);

// COCO's average running time (aRT, formerly ERT) of a set of runs on one target:
//   aRT = (sum over all runs of evaluations_used[i]) / (number of successful runs),
// where evaluations_used[i] is, for a successful run, the evaluations it took to reach the
// target and, for an unsuccessful run, all the evaluations it spent. That is COCO's
// definition ("total evaluations over successful runs" means the sum over all runs divided by
// the count of successes, not the sum over successful runs only): it charges the budget that
// failed runs burn to the ones that succeed, so it estimates the cost of one success with
// restarts. +infinity when no run succeeded. Throws Error when the vectors differ in length,
// are empty, or an evaluation count is negative.
double expectedRunningTime(const std::vector<long>& evaluations_used,
                           const std::vector<bool>& succeeded);

// The fraction of runs that succeeded, in [0, 1]. Throws Error when there are no runs.
double successRate(const std::vector<bool>& succeeded);

}  // namespace gaitforge
