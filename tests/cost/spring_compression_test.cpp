#include <gtest/gtest.h>

#include "gaitforge/cost/spring_compression.h"

namespace gaitforge {
namespace {

TEST(SpringCompression, FitnessIsEquation2_3) {
  EXPECT_DOUBLE_EQ(springCompressionFitness(1.0), 0.3);   // untouched spring
  EXPECT_DOUBLE_EQ(springCompressionFitness(0.5), 0.8);
  EXPECT_DOUBLE_EQ(springCompressionFitness(0.31), 0.99);
  EXPECT_DOUBLE_EQ(springCompressionFitness(0.3), 1.0);   // the limit itself scores best
  EXPECT_DOUBLE_EQ(springCompressionFitness(0.2999), 0.0);
  EXPECT_DOUBLE_EQ(springCompressionFitness(0.05), 0.0);
}

}  // namespace
}  // namespace gaitforge
