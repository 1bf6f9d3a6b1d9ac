#include "gaitforge/functions/ramped_sine.h"

#include <cmath>

#include <gtest/gtest.h>

#include "quadrature.h"

#include "gaitforge/core/error.h"

namespace gaitforge {
namespace {

constexpr double kPi = 3.141592653589793;

TEST(RampedSine, GrowsFromRestToTheSineItRampsAndIsThatSineAfter) {
  const double A = 3.0, w = 2 * kPi * 2.0, phase = 0.7, ramp = 0.5;
  const RampedSine f(A, w, phase, ramp);
  const SineSpeed sine(A, w, phase);
  EXPECT_EQ(f.value(0.0), 0.0);         // starts at rest, though sin(phase) is not 0
  EXPECT_NEAR(f.derivative(0.0), 0.0, 1e-12);
  // Half-way up the cosine ramp the speed is half the sine's.
  EXPECT_NEAR(f.value(ramp / 2), sine.value(ramp / 2) / 2, 1e-12);
  // At the ramp's end value and derivative join the sine's (r = 1, r' = 0).
  EXPECT_NEAR(f.value(ramp - 1e-12), sine.value(ramp), 1e-9);
  EXPECT_NEAR(f.derivative(ramp - 1e-12), sine.derivative(ramp), 1e-9);
  for (double t : {0.5, 0.9, 3.3}) EXPECT_EQ(f.value(t), sine.value(t)) << t;
}

TEST(RampedSine, DerivativeAndIntegralAreExact) {
  const RampedSine f(-2.0, 2 * kPi * 1.5, -1.2, 1 / 1.5);
  const double h = 1e-6;
  for (double t : {0.01, 0.2, 0.4, 0.66, 1.0, 2.5})
    EXPECT_NEAR(f.derivative(t), (f.value(t + h) - f.value(t - h)) / (2 * h), 1e-5) << t;
  for (double t : {0.1, 0.3, 2.0 / 3.0, 1.0, 4.0})
    EXPECT_NEAR(f.integral(t),
                test_support::simpson([&](double x) { return f.value(x); }, 0.0, t, 20000), 1e-8)
        << t;
}

TEST(RampedSine, RefusesARampThatIsNotPositive) {
  EXPECT_THROW(RampedSine(1, 1, 0, 0), Error);
  EXPECT_THROW(RampedSine(1, 1, 0, -1), Error);
}

}  // namespace
}  // namespace gaitforge
