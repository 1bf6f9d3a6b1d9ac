#include "gaitforge/functions/speed_ramp.h"

#include <gtest/gtest.h>

#include "quadrature.h"

#include "gaitforge/core/error.h"

namespace gaitforge {
namespace {

TEST(SpeedRamp, HoldsItsEndsAndRampsMonotonically) {
  SpeedRamp f(1.0, 3.5, 0.2);
  EXPECT_EQ(f.value(-1.0), 1.0);
  EXPECT_EQ(f.value(0.0), 1.0);
  EXPECT_EQ(f.value(0.2), 3.5);
  EXPECT_EQ(f.value(50.0), 3.5);
  EXPECT_NEAR(f.value(0.1), 2.25, 1e-12);  // half-way at half the ramp
  for (double t = 0; t < 0.2; t += 0.01) EXPECT_LE(f.value(t), f.value(t + 0.01));
  EXPECT_EQ(f.derivative(0.0), 0.0);
  EXPECT_EQ(f.derivative(0.2), 0.0);
}

TEST(SpeedRamp, DerivativeAndIntegralAreExact) {
  SpeedRamp f(-0.5, 2.0, 0.3);
  const double h = 1e-6;
  for (double t : {0.01, 0.1, 0.15, 0.29}) {
    EXPECT_NEAR(f.derivative(t), (f.value(t + h) - f.value(t - h)) / (2 * h), 1e-6) << t;
  }
  for (double t : {0.05, 0.3, 1.0, 4.0}) {
    EXPECT_NEAR(f.integral(t), test_support::simpson([&](double x) { return f.value(x); }, 0.0, t, 2000),
                1e-9)
        << t;
  }
}

TEST(SpeedRamp, RefusesAZeroDuration) { EXPECT_THROW(SpeedRamp(0, 1, 0), Error); }

}  // namespace
}  // namespace gaitforge
