#include "gaitforge/opt/problem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "gaitforge/core/error.h"
#include "gaitforge/opt/optimizer.h"

namespace gaitforge {
namespace {

Gene makeGene(double min, double max, double resolution = 0.0) {
  Gene gene;
  gene.name = "g";
  gene.min = min;
  gene.max = max;
  gene.resolution = resolution;
  return gene;
}

TEST(Problem, DecodeEndpointsAndMidpoint) {
  const Gene gene = makeGene(-2.0, 6.0);
  EXPECT_DOUBLE_EQ(decodeGene(gene, -1.0), -2.0);
  EXPECT_DOUBLE_EQ(decodeGene(gene, 1.0), 6.0);
  EXPECT_DOUBLE_EQ(decodeGene(gene, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(decodeGene(gene, 0.5), 4.0);
  EXPECT_DOUBLE_EQ(decodeGene(gene, -0.75), -1.0);
}

TEST(Problem, EncodeEndpointsAndMidpoint) {
  const Gene gene = makeGene(-2.0, 6.0);
  EXPECT_DOUBLE_EQ(encodeGene(gene, -2.0), -1.0);
  EXPECT_DOUBLE_EQ(encodeGene(gene, 6.0), 1.0);
  EXPECT_DOUBLE_EQ(encodeGene(gene, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(encodeGene(gene, 5.0), 0.75);
}

TEST(Problem, DecodeRoundsToResolutionCountedFromMin) {
  // min 0.1, step 0.25: the grid is 0.1, 0.35, 0.6, ..., 1.85 (2.1 is past max).
  const Gene gene = makeGene(0.1, 2.0, 0.25);
  // e = -0.6842... gives 0.4 raw: nearest grid point 0.35 (a grid from 0 would give 0.5).
  EXPECT_NEAR(decodeGene(gene, encodeGene(gene, 0.4)), 0.35, 1e-12);
  EXPECT_NEAR(decodeGene(gene, encodeGene(gene, 0.5)), 0.6, 1e-12);
  EXPECT_NEAR(decodeGene(gene, encodeGene(gene, 1.8)), 1.85, 1e-12);
  // 1.99 is nearer 2.1 than 1.85: rounded past max, then clamped back to max.
  EXPECT_DOUBLE_EQ(decodeGene(gene, encodeGene(gene, 1.99)), 2.0);
  EXPECT_DOUBLE_EQ(decodeGene(gene, -1.0), 0.1);
  EXPECT_DOUBLE_EQ(decodeGene(gene, 1.0), 2.0);
}

TEST(Problem, DecodeIntegerResolution) {
  const Gene gene = makeGene(0.0, 10.0, 1.0);
  for (int k = -100; k <= 100; ++k) {
    const double v = decodeGene(gene, k / 100.0);
    EXPECT_EQ(v, std::round(v)) << "e = " << k / 100.0;
    EXPECT_LE(std::abs(v - 5.0 * (k / 100.0 + 1.0)), 0.5 + 1e-12);
  }
}

TEST(Problem, DecodeClampsOutsideEncodingAndRejectsNaN) {
  const Gene gene = makeGene(1.0, 3.0);
  EXPECT_DOUBLE_EQ(decodeGene(gene, 1.5), 3.0);
  EXPECT_DOUBLE_EQ(decodeGene(gene, -7.0), 1.0);
  EXPECT_THROW(decodeGene(gene, std::numeric_limits<double>::quiet_NaN()), Error);
}

TEST(Problem, RoundTripWithoutResolution) {
  const Gene gene = makeGene(-0.3, 12.7);
  for (int k = -100; k <= 100; ++k) {
    const double e = k / 100.0;
    EXPECT_NEAR(encodeGene(gene, decodeGene(gene, e)), e, 1e-12);
  }
  for (double v : {-0.3, 0.0, 1.234, 12.7}) {
    EXPECT_NEAR(decodeGene(gene, encodeGene(gene, v)), v, 1e-12);
  }
}

TEST(Problem, RoundTripOnResolutionGrid) {
  const Gene gene = makeGene(0.1, 2.0, 0.25);
  for (int k = 0; k <= 7; ++k) {
    const double v = 0.1 + 0.25 * k;
    EXPECT_NEAR(decodeGene(gene, encodeGene(gene, v)), v, 1e-12);
  }
}

TEST(Problem, FixedGeneEncodesToMiddle) {
  const Gene gene = makeGene(4.0, 4.0);
  EXPECT_EQ(encodeGene(gene, 4.0), 0.0);
  EXPECT_EQ(decodeGene(gene, 0.7), 4.0);
}

TEST(Problem, DecodeGenesPerGeneAndChecksSize) {
  const std::vector<Gene> genes = {makeGene(0.0, 1.0), makeGene(-10.0, 10.0, 5.0)};
  const std::vector<double> decoded = decodeGenes(genes, {0.0, 0.2});
  ASSERT_EQ(decoded.size(), 2u);
  EXPECT_DOUBLE_EQ(decoded[0], 0.5);
  EXPECT_DOUBLE_EQ(decoded[1], 0.0);  // raw 2.0 rounds to 0 on the 5-grid from -10
  EXPECT_THROW(decodeGenes(genes, {0.0}), Error);
}

TEST(SummarizeGeneration, OddCount) {
  const GenerationRecord r = summarizeGeneration(3, {2.0, -1.0, 5.0, 0.0, 4.0});
  EXPECT_EQ(r.generation, 3);
  EXPECT_EQ(r.best, 5.0);
  EXPECT_EQ(r.worst, -1.0);
  EXPECT_DOUBLE_EQ(r.mean, 2.0);
  EXPECT_EQ(r.median, 2.0);
  EXPECT_EQ(r.best_so_far, 5.0);
}

TEST(SummarizeGeneration, EvenCountAveragesMiddlePair) {
  const GenerationRecord r = summarizeGeneration(0, {10.0, 1.0, 3.0, -6.0});
  EXPECT_EQ(r.best, 10.0);
  EXPECT_EQ(r.worst, -6.0);
  EXPECT_DOUBLE_EQ(r.mean, 2.0);
  EXPECT_DOUBLE_EQ(r.median, 2.0);  // (1 + 3) / 2
  const GenerationRecord one = summarizeGeneration(1, {-4.5});
  EXPECT_EQ(one.best, -4.5);
  EXPECT_EQ(one.worst, -4.5);
  EXPECT_EQ(one.median, -4.5);
  EXPECT_THROW(summarizeGeneration(0, {}), Error);
}

}  // namespace
}  // namespace gaitforge
