#include "gaitforge/core/rng.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace gaitforge {
namespace {

TEST(Rng, SameSeedGivesSameSequence) {
  Rng a(42);
  Rng b(42);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.nextU64(), b.nextU64()) << "draw " << i;
}

TEST(Rng, DifferentSeedsDiffer) {
  Rng a(1);
  Rng b(2);
  int equal = 0;
  for (int i = 0; i < 1000; ++i) equal += a.nextU64() == b.nextU64();
  EXPECT_EQ(equal, 0);
}

TEST(Rng, StreamsAreReproducibleAndDistinct) {
  Rng s0 = Rng::forStream(7, 0);
  Rng s0_again = Rng::forStream(7, 0);
  Rng s1 = Rng::forStream(7, 1);
  Rng plain = Rng(7);
  int equal_streams = 0;
  int equal_plain = 0;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t x = s0.nextU64();
    ASSERT_EQ(x, s0_again.nextU64());
    equal_streams += x == s1.nextU64();
    equal_plain += x == plain.nextU64();
  }
  EXPECT_EQ(equal_streams, 0);
  EXPECT_EQ(equal_plain, 0);
}

TEST(Rng, UniformIsInUnitIntervalWithMeanOneHalf) {
  Rng rng(123);
  const int n = 100000;
  double sum = 0.0;
  double sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum_sq += u * u;
  }
  const double mean = sum / n;
  // The mean of n uniforms has standard deviation sqrt(1/12/n).
  EXPECT_NEAR(mean, 0.5, 5.0 * std::sqrt(1.0 / 12.0 / n));
  // Variance 1/12 too, so a generator squeezed towards 0.5 would fail.
  EXPECT_NEAR(sum_sq / n - mean * mean, 1.0 / 12.0, 0.002);
}

TEST(Rng, UniformRangeStaysInside) {
  Rng rng(5);
  for (int i = 0; i < 10000; ++i) {
    const double x = rng.uniform(-0.25, 0.25);
    ASSERT_GE(x, -0.25);
    ASSERT_LT(x, 0.25);
  }
}

TEST(Rng, BelowCoversRangeEvenly) {
  Rng rng(99);
  const std::uint64_t n = 10;
  const int draws = 100000;
  std::vector<int> counts(n, 0);
  for (int i = 0; i < draws; ++i) {
    const std::uint64_t k = rng.below(n);
    ASSERT_LT(k, n);
    ++counts[k];
  }
  const double expected = static_cast<double>(draws) / n;
  double chi2 = 0.0;
  for (int c : counts) {
    EXPECT_GT(c, 0);
    chi2 += (c - expected) * (c - expected) / expected;
  }
  // 9 degrees of freedom: P(chi2 > 40) is about 7e-6.
  EXPECT_LT(chi2, 40.0);
}

TEST(Rng, BelowHandlesLargeAndTrivialBounds) {
  Rng rng(3);
  // Not a power of two and above 2^63: rejection must keep every value below n.
  const std::uint64_t n = (std::uint64_t{1} << 63) + 12345;
  int high = 0;
  for (int i = 0; i < 10000; ++i) {
    const std::uint64_t k = rng.below(n);
    ASSERT_LT(k, n);
    high += k >= n / 2;
    ASSERT_EQ(rng.below(1), 0u);
  }
  // Half the values should fall in the upper half: 5000 +- 5 sigma (sigma = 50).
  EXPECT_NEAR(high, 5000, 250);
}

TEST(Rng, BernoulliMatchesProbability) {
  Rng rng(11);
  const int n = 100000;
  int hits = 0;
  for (int i = 0; i < n; ++i) hits += rng.bernoulli(0.3);
  EXPECT_NEAR(static_cast<double>(hits) / n, 0.3, 5.0 * std::sqrt(0.3 * 0.7 / n));
  Rng never(12);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_FALSE(never.bernoulli(0.0));
    ASSERT_TRUE(never.bernoulli(1.0));
  }
}

}  // namespace
}  // namespace gaitforge
