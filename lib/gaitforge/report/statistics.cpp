#include "gaitforge/report/statistics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>

#include "gaitforge/core/error.h"

namespace gaitforge {
namespace {

// Above this size per sample the exact count is still cheap, but the normal approximation is
// already accurate to the digits anyone reads off a comparison table.
constexpr std::size_t kExactMaxSampleSize = 20;

void checkNoNan(const std::vector<double>& values, const char* what) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    GF_CHECK(!std::isnan(values[i]), what << ": value " << i << " is NaN");
  }
}

// Type 7 on already sorted, non-empty values.
double sortedQuantile(const std::vector<double>& sorted, double p) {
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  const double fraction = h - static_cast<double>(lo);
  // Skipping the interpolation when it has no effect keeps infinite values (failed runs are
  // often scored +inf) from turning into inf - inf = NaN.
  if (fraction == 0.0 || sorted[lo] == sorted[lo + 1]) return sorted[lo];
  return sorted[lo] + fraction * (sorted[lo + 1] - sorted[lo]);
}

std::vector<double> sortedForQuantiles(std::vector<double> values, const char* what) {
  GF_CHECK(!values.empty(), what << ": no values");
  checkNoNan(values, what);
  std::sort(values.begin(), values.end());
  return values;
}

// counts[u] = number of orderings of na values of one sample and nb of the other, all
// distinct, in which U (pairs with the first sample's value above the second's) equals u.
// Recurrence on the largest value: if it belongs to the first sample it exceeds all nb values
// of the second, contributing nb to U; otherwise it contributes nothing:
//   f(i, j, u) = f(i - 1, j, u - j) + f(i, j - 1, u),   f(0, j, 0) = f(i, 0, 0) = 1.
// The largest count, C(40, 20) ~ 1.4e11, fits easily in 64 bits and converts to double exactly.
std::vector<std::uint64_t> exactUCounts(std::size_t na, std::size_t nb) {
  // row[j] holds f(i, j, .) for the current i; previous row is f(i - 1, j, .).
  std::vector<std::vector<std::uint64_t>> previous(nb + 1, std::vector<std::uint64_t>{1});
  for (std::size_t i = 1; i <= na; ++i) {
    std::vector<std::vector<std::uint64_t>> row(nb + 1);
    row[0] = {1};
    for (std::size_t j = 1; j <= nb; ++j) {
      std::vector<std::uint64_t>& f = row[j];
      f.assign(i * j + 1, 0);
      const std::vector<std::uint64_t>& top_is_a = previous[j];  // i - 1, j: range 0..(i-1)j
      const std::vector<std::uint64_t>& top_is_b = row[j - 1];   // i, j - 1: range 0..i(j-1)
      for (std::size_t u = 0; u < top_is_a.size(); ++u) f[u + j] += top_is_a[u];
      for (std::size_t u = 0; u < top_is_b.size(); ++u) f[u] += top_is_b[u];
    }
    previous = std::move(row);
  }
  return previous[nb];
}

}  // namespace

double quantile(std::vector<double> values, double p) {
  GF_CHECK(p >= 0.0 && p <= 1.0, "quantile: p must be in [0, 1], got " << p);
  return sortedQuantile(sortedForQuantiles(std::move(values), "quantile"), p);
}

double median(std::vector<double> values) {
  return sortedQuantile(sortedForQuantiles(std::move(values), "median"), 0.5);
}

Quartiles quartiles(std::vector<double> values) {
  const std::vector<double> sorted = sortedForQuantiles(std::move(values), "quartiles");
  return {sortedQuantile(sorted, 0.25), sortedQuantile(sorted, 0.5), sortedQuantile(sorted, 0.75)};
}

std::vector<double> averageRanks(const std::vector<double>& values) {
  checkNoNan(values, "averageRanks");
  const std::size_t n = values.size();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t l, std::size_t r) { return values[l] < values[r]; });
  std::vector<double> ranks(n);
  for (std::size_t start = 0; start < n;) {
    std::size_t end = start + 1;
    while (end < n && values[order[end]] == values[order[start]]) ++end;
    // Ranks start+1 .. end (1-based) average to (start + 1 + end) / 2.
    const double average_rank = 0.5 * static_cast<double>(start + 1 + end);
    for (std::size_t k = start; k < end; ++k) ranks[order[k]] = average_rank;
    start = end;
  }
  return ranks;
}

double spearmanRankCorrelation(const std::vector<double>& x, const std::vector<double>& y) {
  GF_CHECK(x.size() == y.size(), "spearmanRankCorrelation: samples differ in length");
  GF_CHECK(x.size() >= 2, "spearmanRankCorrelation: needs at least 2 pairs");
  const std::vector<double> rx = averageRanks(x);
  const std::vector<double> ry = averageRanks(y);
  const double n = static_cast<double>(x.size());
  const double mean = (n + 1.0) / 2.0;  // the mean of any average ranking of n values
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < rx.size(); ++i) {
    sxy += (rx[i] - mean) * (ry[i] - mean);
    sxx += (rx[i] - mean) * (rx[i] - mean);
    syy += (ry[i] - mean) * (ry[i] - mean);
  }
  GF_CHECK(sxx > 0.0 && syy > 0.0, "spearmanRankCorrelation: a sample is constant");
  return sxy / std::sqrt(sxx * syy);
}

double wilcoxonRankSumPValue(const std::vector<double>& a, const std::vector<double>& b) {
  GF_CHECK(!a.empty(), "wilcoxonRankSumPValue: first sample is empty");
  GF_CHECK(!b.empty(), "wilcoxonRankSumPValue: second sample is empty");
  checkNoNan(a, "wilcoxonRankSumPValue (first sample)");
  checkNoNan(b, "wilcoxonRankSumPValue (second sample)");

  const std::size_t na = a.size();
  const std::size_t nb = b.size();
  const std::size_t n = na + nb;

  std::vector<double> pooled(a);
  pooled.insert(pooled.end(), b.begin(), b.end());
  const std::vector<double> ranks = averageRanks(pooled);
  double rank_sum_a = 0.0;
  for (std::size_t i = 0; i < na; ++i) rank_sum_a += ranks[i];

  std::sort(pooled.begin(), pooled.end());
  double tie_term = 0.0;  // sum over tie groups of t^3 - t
  for (std::size_t start = 0; start < n;) {
    std::size_t end = start + 1;
    while (end < n && pooled[end] == pooled[start]) ++end;
    const double t = static_cast<double>(end - start);
    tie_term += t * t * t - t;
    start = end;
  }

  const double dna = static_cast<double>(na);
  const double dnb = static_cast<double>(nb);
  const double dn = static_cast<double>(n);
  const double u = rank_sum_a - dna * (dna + 1.0) / 2.0;

  // One tie group spanning everything: all values equal, nothing to tell the samples apart.
  if (tie_term == dn * dn * dn - dn) return 1.0;

  if (tie_term == 0.0 && na <= kExactMaxSampleSize && nb <= kExactMaxSampleSize) {
    const std::vector<std::uint64_t> counts = exactUCounts(na, nb);
    // Without ties every rank is an integer, so U is too.
    const std::size_t observed = static_cast<std::size_t>(std::llround(u));
    std::uint64_t at_or_below = 0;
    std::uint64_t total = 0;
    for (std::size_t k = 0; k < counts.size(); ++k) {
      total += counts[k];
      if (k <= observed) at_or_below += counts[k];
    }
    const std::uint64_t at_or_above = total - at_or_below + counts[observed];
    const double tail = static_cast<double>(std::min(at_or_below, at_or_above)) /
                        static_cast<double>(total);
    return std::min(1.0, 2.0 * tail);
  }

  const double mean = dna * dnb / 2.0;
  const double variance = dna * dnb / 12.0 * ((dn + 1.0) - tie_term / (dn * (dn - 1.0)));
  // The continuity correction moves |U - mean| half a step towards the mean; it never crosses
  // it, so a U at (or half a step from) the mean gives p = 1.
  const double distance = std::max(0.0, std::fabs(u - mean) - 0.5);
  const double z = distance / std::sqrt(variance);
  // 2 (1 - Phi(z)) = erfc(z / sqrt 2), computed without cancellation in the far tail.
  return std::min(1.0, std::erfc(z / std::sqrt(2.0)));
}

double expectedRunningTime(const std::vector<long>& evaluations_used,
                           const std::vector<bool>& succeeded) {
  GF_CHECK(evaluations_used.size() == succeeded.size(),
           "expectedRunningTime: " << evaluations_used.size() << " evaluation counts but "
                                   << succeeded.size() << " success flags");
  GF_CHECK(!succeeded.empty(), "expectedRunningTime: no runs");
  // Summed in long double: counts of many long runs can exceed the 2^53 a double holds exactly
  // well before they overflow a long.
  long double total = 0.0L;
  std::size_t successes = 0;
  for (std::size_t i = 0; i < succeeded.size(); ++i) {
    GF_CHECK(evaluations_used[i] >= 0, "expectedRunningTime: run " << i << " used "
                                           << evaluations_used[i] << " evaluations");
    total += static_cast<long double>(evaluations_used[i]);
    if (succeeded[i]) ++successes;
  }
  if (successes == 0) return std::numeric_limits<double>::infinity();
  return static_cast<double>(total / static_cast<long double>(successes));
}

double successRate(const std::vector<bool>& succeeded) {
  GF_CHECK(!succeeded.empty(), "successRate: no runs");
  const auto successes = std::count(succeeded.begin(), succeeded.end(), true);
  return static_cast<double>(successes) / static_cast<double>(succeeded.size());
}

}  // namespace gaitforge
