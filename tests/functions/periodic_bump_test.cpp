#include "gaitforge/functions/periodic_bump.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "quadrature.h"

#include "gaitforge/core/error.h"
#include "gaitforge/functions/sine_speed.h"
#include "gaitforge/functions/speed_sum.h"

namespace gaitforge {
namespace {

using test_support::simpson;

// 0.3 rad out and back within 0.4375 s (126 degrees of a 1.25 s cycle) opening 0.25 s in.
constexpr double kLift = 0.3, kPeriod = 1.25, kStart = 0.25, kWidth = 0.4375;

TEST(PeriodicBump, AngleIsTheLiftThroughTheWindowsMiddleHalfAndZeroOutside) {
  PeriodicBump bump(kLift, kPeriod, kStart, kWidth);
  for (int cycle = 0; cycle < 4; ++cycle) {
    const double open = kStart + cycle * kPeriod;
    // Held: from a quarter to three quarters of the window the joint stays turned out.
    for (double f : {0.25, 0.4, 0.5, 0.6, 0.75}) {
      EXPECT_NEAR(bump.integral(open + f * kWidth), kLift, 1e-12) << cycle << " " << f;
      EXPECT_NEAR(bump.value(open + f * kWidth), 0.0, 1e-12) << cycle << " " << f;
    }
    // Half way up each ramp: half the lift (the cosine ramps are symmetric).
    EXPECT_NEAR(bump.integral(open + kWidth / 8), kLift / 2, 1e-12);
    EXPECT_NEAR(bump.integral(open + 7 * kWidth / 8), kLift / 2, 1e-12);
    // Out of the window, back on the unlifted angle: no drift cycle after cycle.
    for (double f : {1.0, 1.2, 1.6})
      EXPECT_NEAR(bump.integral(open + f * kWidth), 0.0, 1e-12) << cycle << " " << f;
    EXPECT_GT(bump.value(open + kWidth / 8), 0.0);
    EXPECT_LT(bump.value(open + 7 * kWidth / 8), 0.0);
  }
  for (double t : {0.0, 0.1, kStart}) {
    EXPECT_EQ(bump.value(t), 0.0);
    EXPECT_EQ(bump.integral(t), 0.0);
  }
}

// A window open at t = 0 (one that would have opened at -0.1 s) is skipped: the joint starts
// on its posture and turns out first in the window that opens at or after 0.
TEST(PeriodicBump, NoPartWindowAtTheStart) {
  PeriodicBump bump(kLift, kPeriod, kPeriod - 0.1, kWidth);
  for (double t : {0.0, 0.2, 0.3, kPeriod - 0.1}) EXPECT_EQ(bump.integral(t), 0.0) << t;
  EXPECT_NEAR(bump.integral(kPeriod - 0.1 + kWidth / 2), kLift, 1e-12);
}

TEST(PeriodicBump, IntegralMatchesSimpsonAndDerivativeTheDifferences) {
  PeriodicBump bump(-0.7, kPeriod, kStart, kWidth);
  auto speed = [&](double t) { return bump.value(t); };
  for (double t : {0.3, 0.31, 0.4, 0.55, 0.68, 1.0, 1.6, 2.9})
    EXPECT_NEAR(bump.integral(t), simpson(speed, 0.0, t, 40000), 1e-9) << t;
  // The ramps' steepest slope, a SmoothPulse's a pi / (2 t1) with t1 = width / 8 and
  // a = lift / t1: about 370 rad/s^2. Central differences of step h are within 1e-4 of it,
  // the joins (where the second derivative jumps) too.
  const double t1 = kWidth / 8, peak = 0.7 / t1 * M_PI / (2 * t1);
  const double h = 1e-6;
  double steepest = 0.0;
  for (int i = 0; i <= 300; ++i) {
    const double t = i * 3.0 / 300;
    const double fd = (bump.value(t + h) - bump.value(t - h)) / (2 * h);
    EXPECT_NEAR(bump.derivative(t), fd, 1e-4 * peak) << t;
    steepest = std::max(steepest, std::abs(bump.derivative(t)));
  }
  EXPECT_GT(steepest, 0.5 * peak);
}

TEST(PeriodicBump, SumWithATrotSpeedAddsItsAngle) {
  SpeedSum sum(std::make_unique<SineSpeed>(1.2, 5.0, 0.3),
               std::make_unique<PeriodicBump>(kLift, kPeriod, kStart, kWidth));
  const SineSpeed sine(1.2, 5.0, 0.3);
  const PeriodicBump bump(kLift, kPeriod, kStart, kWidth);
  for (double t : {0.1, 0.4, 0.47, 0.62, 2.0}) {
    EXPECT_DOUBLE_EQ(sum.value(t), sine.value(t) + bump.value(t));
    EXPECT_DOUBLE_EQ(sum.derivative(t), sine.derivative(t) + bump.derivative(t));
    EXPECT_DOUBLE_EQ(sum.integral(t), sine.integral(t) + bump.integral(t));
    EXPECT_DOUBLE_EQ(sum.clone()->integral(t), sum.integral(t));
  }
}

TEST(PeriodicBump, InvalidParametersThrow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(PeriodicBump(kLift, 0.0, 0.0, 0.1), Error);
  EXPECT_THROW(PeriodicBump(kLift, kPeriod, 0.0, 0.0), Error);
  EXPECT_THROW(PeriodicBump(kLift, kPeriod, 0.0, kPeriod + 0.1), Error);
  EXPECT_THROW(PeriodicBump(kLift, kPeriod, kPeriod, 0.1), Error);
  EXPECT_THROW(PeriodicBump(kLift, kPeriod, -0.1, 0.1), Error);
  EXPECT_THROW(PeriodicBump(nan, kPeriod, 0.0, 0.1), Error);
  EXPECT_NO_THROW(PeriodicBump(kLift, kPeriod, 0.0, kPeriod));
}

}  // namespace
}  // namespace gaitforge
