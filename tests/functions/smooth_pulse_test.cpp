#include "gaitforge/functions/smooth_pulse.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "quadrature.h"

#include "gaitforge/core/error.h"

namespace gaitforge {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct PulseParams {
  double amplitude, t1, t2;
};

// Includes a zero-length plateau (t2 == t1) and a negative amplitude.
const std::vector<PulseParams> kParamSets = {
    {1.5, 0.3, 0.8}, {-2.0, 0.5, 0.5}, {0.8, 0.2, 1.5}, {3.0, 1.0, 2.0}};

using test_support::simpson;

TEST(SmoothPulse, ZeroBeforeStartAndAfterEnd) {
  for (const auto& p : kParamSets) {
    SmoothPulse f(p.amplitude, p.t1, p.t2);
    ASSERT_DOUBLE_EQ(f.tEnd(), p.t1 + p.t2);
    for (double t : {-5.0, -1e-9, 0.0, f.tEnd(), f.tEnd() + 1e-9, f.tEnd() + 7.0}) {
      EXPECT_EQ(f.value(t), 0.0) << "t " << t;
      EXPECT_EQ(f.derivative(t), 0.0) << "t " << t;
    }
    EXPECT_EQ(f.integral(-3.0), 0.0);
    // After the pulse the joint rests at its total turn, a t2.
    EXPECT_NEAR(f.integral(f.tEnd() + 7.0), p.amplitude * p.t2, 1e-14);
  }
}

TEST(SmoothPulse, PlateauEqualsAmplitude) {
  SmoothPulse f(1.5, 0.3, 0.8);
  for (double t : {0.3, 0.31, 0.55, 0.79, 0.8}) {
    EXPECT_EQ(f.value(t), 1.5) << "t " << t;
    EXPECT_EQ(f.derivative(t), 0.0) << "t " << t;
  }
  // Just inside the ramps the speed is below the amplitude.
  EXPECT_LT(f.value(0.29), 1.5);
  EXPECT_LT(f.value(0.81), 1.5);
}

TEST(SmoothPulse, RampMidpointsAndSlopes) {
  const double a = 1.5, t1 = 0.3, t2 = 0.8;
  SmoothPulse f(a, t1, t2);
  EXPECT_NEAR(f.value(t1 / 2), a / 2, 1e-15);
  EXPECT_NEAR(f.value(t2 + t1 / 2), a / 2, 1e-15);
  // Steepest slope, mid-ramp: a pi / (2 t1), positive going up, negative coming down.
  EXPECT_NEAR(f.derivative(t1 / 2), a * kPi / (2 * t1), 1e-13);
  EXPECT_NEAR(f.derivative(t2 + t1 / 2), -a * kPi / (2 * t1), 1e-13);
  // A quarter into the ramp up: a (1 - cos(pi / 4)) / 2.
  EXPECT_NEAR(f.value(t1 / 4), a * (1 - std::sqrt(0.5)) / 2, 1e-15);
}

TEST(SmoothPulse, IntegralAtHandPoints) {
  for (const auto& p : kParamSets) {
    const double a = p.amplitude, t1 = p.t1, t2 = p.t2;
    SmoothPulse f(a, t1, t2);
    EXPECT_EQ(f.integral(0), 0.0);
    // Half of the ramp up: a t1 (1/4 - 1/(2 pi)).
    EXPECT_NEAR(f.integral(t1 / 2), a * t1 * (0.25 - 0.5 / kPi), 1e-14);
    // A cosine ramp covers half its rectangle.
    EXPECT_NEAR(f.integral(t1), a * t1 / 2, 1e-14);
    // Plus the plateau a (t2 - t1).
    EXPECT_NEAR(f.integral(t2), a * (t2 - t1 / 2), 1e-14);
    // Half of the ramp down adds a t1 (1/4 + 1/(2 pi)).
    EXPECT_NEAR(f.integral(t2 + t1 / 2), a * (t2 - t1 / 2) + a * t1 * (0.25 + 0.5 / kPi),
                1e-14);
    // Both ramps a t1 / 2 each, plus the plateau: a t2.
    EXPECT_NEAR(f.integral(t1 + t2), a * t2, 1e-14);
  }
}

TEST(SmoothPulse, IntegralMatchesSimpson) {
  for (const auto& p : kParamSets) {
    SmoothPulse f(p.amplitude, p.t1, p.t2);
    auto y = [&](double t) { return f.value(t); };
    const double end = f.tEnd();
    for (double t : {0.37 * p.t1, p.t1, 0.5 * (p.t1 + p.t2), p.t2 + 0.61 * p.t1, end,
                     end + 0.4}) {
      const double reference = simpson(y, 0.0, t, 20000);
      EXPECT_NEAR(f.integral(t), reference, 1e-10 * std::abs(p.amplitude) * end)
          << "t1 " << p.t1 << " t2 " << p.t2 << " t " << t;
    }
  }
}

TEST(SmoothPulse, DerivativeMatchesCentralDifferences) {
  for (const auto& p : kParamSets) {
    SmoothPulse f(p.amplitude, p.t1, p.t2);
    const double scale = std::abs(p.amplitude) * kPi / (2 * p.t1);  // peak slope
    const double h = 1e-6 * p.t1;
    const std::vector<double> joins = {0.0, p.t1, p.t2, f.tEnd()};
    int checked = 0;
    for (int i = 0; i <= 200; ++i) {
      const double t = -0.1 + i * (f.tEnd() + 0.2) / 200;
      // Across a join the second derivative jumps, which a central difference of step h
      // smears into an O(h) error; those points are covered by the continuity test.
      bool nearJoin = false;
      for (double j : joins) nearJoin = nearJoin || std::abs(t - j) < 10 * h;
      if (nearJoin) continue;
      const double fd = (f.value(t + h) - f.value(t - h)) / (2 * h);
      EXPECT_NEAR(f.derivative(t), fd, 1e-6 * scale) << "t1 " << p.t1 << " t " << t;
      ++checked;
    }
    EXPECT_GT(checked, 180);
  }
}

TEST(SmoothPulse, ValueDerivativeAndIntegralAreContinuousAtJoins) {
  for (const auto& p : kParamSets) {
    SmoothPulse f(p.amplitude, p.t1, p.t2);
    const double eps = 1e-9 * p.t1;
    const double slope = std::abs(p.amplitude) * kPi / (2 * p.t1);
    for (double j : {0.0, p.t1, p.t2, f.tEnd()}) {
      EXPECT_NEAR(f.value(j - eps), f.value(j + eps), 1e-7 * std::abs(p.amplitude))
          << "join " << j;
      // C1: the ramps start and end with zero slope, matching the plateau and the rest.
      EXPECT_NEAR(f.derivative(j - eps), 0.0, 1e-7 * slope) << "join " << j;
      EXPECT_NEAR(f.derivative(j + eps), 0.0, 1e-7 * slope) << "join " << j;
      EXPECT_NEAR(f.integral(j - eps), f.integral(j + eps), 1e-8 * std::abs(p.amplitude))
          << "join " << j;
    }
  }
}

TEST(SmoothPulse, ShortPlateauIsClampedToZeroLength) {
  SmoothPulse f(1.2, 0.5, 0.2);
  SmoothPulse same(1.2, 0.5, 0.5);
  EXPECT_EQ(f.t2(), 0.5);
  EXPECT_EQ(f.tEnd(), 1.0);
  EXPECT_NEAR(f.value(0.5), 1.2, 1e-15);  // reaches the amplitude for an instant
  EXPECT_NEAR(f.integral(2.0), 1.2 * 0.5, 1e-15);
  for (double t : {0.1, 0.4, 0.5, 0.6, 0.9, 1.1}) {
    EXPECT_EQ(f.value(t), same.value(t));
    EXPECT_EQ(f.derivative(t), same.derivative(t));
    EXPECT_EQ(f.integral(t), same.integral(t));
  }
  // The speed never goes negative for a positive amplitude, as it would with an unclamped
  // ramp down starting before the ramp up ends.
  for (int i = 0; i <= 100; ++i) EXPECT_GE(f.value(i * 0.01), 0.0);
}

TEST(SmoothPulse, CloneGivesEqualValues) {
  SmoothPulse f(0.8, 0.2, 1.5);
  std::unique_ptr<JointFunction> copy = f.clone();
  ASSERT_NE(dynamic_cast<SmoothPulse*>(copy.get()), nullptr);
  for (double t : {-0.5, 0.05, 0.2, 1.0, 1.6, 2.0}) {
    EXPECT_EQ(copy->value(t), f.value(t));
    EXPECT_EQ(copy->derivative(t), f.derivative(t));
    EXPECT_EQ(copy->integral(t), f.integral(t));
  }
  EXPECT_NE(copy->derivative(0.05), 0.0);
}

TEST(SmoothPulse, InvalidParametersThrow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(SmoothPulse(1, 0.0, 1), Error);  // a speed step, not a ramp
  EXPECT_THROW(SmoothPulse(1, -0.1, 1), Error);
  EXPECT_THROW(SmoothPulse(1, nan, 1), Error);
  EXPECT_THROW(SmoothPulse(1, inf, 1), Error);
  EXPECT_THROW(SmoothPulse(1, 0.2, nan), Error);
  EXPECT_THROW(SmoothPulse(inf, 0.2, 1), Error);
  EXPECT_NO_THROW(SmoothPulse(1, 1e-6, 0));
}

}  // namespace
}  // namespace gaitforge
