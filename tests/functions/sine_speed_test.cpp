#include "gaitforge/functions/sine_speed.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "quadrature.h"

#include "gaitforge/core/error.h"

namespace gaitforge {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct SineParams {
  double amplitude, omega, phase;
};

// Mixed signs, slow and fast, so a sign or factor slip in any term shows up.
const std::vector<SineParams> kParamSets = {
    {1.0, 1.0, 0.0}, {2.5, 3.0, 0.4}, {-0.7, 12.0, -1.2}, {0.3, -0.5, 2.0}};

// Composite Simpson on [a, b] with n (even) intervals: an independent check of integral().
using test_support::simpson;

TEST(SineSpeed, ValueAtHandPoints) {
  SineSpeed f(2.0, 3.0, 0.4);
  EXPECT_NEAR(f.value(0), 2.0 * std::sin(0.4), 1e-15);
  EXPECT_NEAR(f.value((kPi / 2 - 0.4) / 3.0), 2.0, 1e-15);    // crest
  EXPECT_NEAR(f.value((kPi - 0.4) / 3.0), 0.0, 1e-15);        // zero crossing
  EXPECT_NEAR(f.derivative(0), 2.0 * 3.0 * std::cos(0.4), 1e-14);
  EXPECT_EQ(f.amplitude(), 2.0);
  EXPECT_EQ(f.omega(), 3.0);
  EXPECT_EQ(f.phase(), 0.4);
}

TEST(SineSpeed, DerivativeMatchesCentralDifferences) {
  for (const auto& p : kParamSets) {
    SineSpeed f(p.amplitude, p.omega, p.phase);
    const double scale = std::abs(p.amplitude * p.omega);
    const double h = 1e-5 / std::abs(p.omega);
    const double period = 2 * kPi / std::abs(p.omega);
    for (int i = 0; i <= 40; ++i) {
      const double t = -0.3 * period + i * (2.0 * period / 40);
      const double fd = (f.value(t + h) - f.value(t - h)) / (2 * h);
      EXPECT_NEAR(f.derivative(t), fd, 1e-8 * scale) << "omega " << p.omega << " t " << t;
    }
  }
}

TEST(SineSpeed, IntegralMatchesSimpson) {
  for (const auto& p : kParamSets) {
    SineSpeed f(p.amplitude, p.omega, p.phase);
    auto y = [&](double t) { return f.value(t); };
    for (double t : {0.1, 0.77, 1.9, 4.2, -1.3}) {
      const double reference = simpson(y, 0.0, t, 20000);
      EXPECT_NEAR(f.integral(t), reference, 1e-11 * std::abs(p.amplitude) * std::abs(t))
          << "omega " << p.omega << " t " << t;
    }
  }
}

TEST(SineSpeed, IntegralAtHandPoints) {
  SineSpeed f(2.0, 3.0, 0.4);
  EXPECT_EQ(f.integral(0), 0.0);
  // At the zero crossing omega t + phase = pi the angle peaks at (A / omega)(cos phase + 1).
  EXPECT_NEAR(f.integral((kPi - 0.4) / 3.0), 2.0 / 3.0 * (std::cos(0.4) + 1), 1e-14);
  // A full period brings the joint back: zero drift.
  EXPECT_NEAR(f.integral(2 * kPi / 3.0), 0.0, 1e-14);
  // Quarter period from phase 0: (A / omega)(1 - cos(pi / 2)) = A / omega.
  EXPECT_NEAR(SineSpeed(1.5, 2.0, 0.0).integral(kPi / 4), 0.75, 1e-15);
}

TEST(SineSpeed, ZeroOmegaIsConstantSpeed) {
  SineSpeed f(1.7, 0.0, 0.6);
  EXPECT_DOUBLE_EQ(f.value(3.0), 1.7 * std::sin(0.6));
  EXPECT_EQ(f.derivative(3.0), 0.0);
  EXPECT_DOUBLE_EQ(f.integral(5.0), 1.7 * 5.0 * std::sin(0.6));
  EXPECT_DOUBLE_EQ(f.integral(-2.0), -1.7 * 2.0 * std::sin(0.6));
}

TEST(SineSpeed, IntegralIsContinuousAsOmegaVanishes) {
  const double a = 1.7, phase = 0.6, t = 5.0;
  const double limit = a * t * std::sin(phase);
  EXPECT_DOUBLE_EQ(SineSpeed(a, 0.0, phase).integral(t), limit);
  // Around omega = 0 the angle is A t sin(phase) + A t^2 omega cos(phase) / 2 to first order
  // (the next term is ~1e-15 here): no jump on either side of 1e-9, and the right slope.
  for (double omega : {1e-12, -1e-10, 0.99e-9, 1.01e-9, -1.01e-9, 1e-8}) {
    const double expected = limit + a * t * t * omega * std::cos(phase) / 2;
    EXPECT_NEAR(SineSpeed(a, omega, phase).integral(t), expected, 1e-13) << "omega " << omega;
  }
  // Small but not tiny omega, where the plain quotient form cancels: compare with it in long
  // double (11 more bits), which is accurate to ~1e-14 relative here.
  for (double omega : {1e-6, 1e-4, 3e-3}) {
    const long double w = omega;
    const long double exact =
        (a / w) * (std::cos(static_cast<long double>(phase)) - std::cos(w * t + phase));
    EXPECT_NEAR(SineSpeed(a, omega, phase).integral(t), static_cast<double>(exact),
                1e-12 * std::abs(limit))
        << "omega " << omega;
  }
}

TEST(SineSpeed, CloneGivesEqualValues) {
  SineSpeed f(-0.7, 12.0, -1.2);
  std::unique_ptr<JointFunction> copy = f.clone();
  ASSERT_NE(dynamic_cast<SineSpeed*>(copy.get()), nullptr);
  for (double t : {-0.5, 0.0, 0.13, 2.7}) {
    EXPECT_EQ(copy->value(t), f.value(t));
    EXPECT_EQ(copy->derivative(t), f.derivative(t));
    EXPECT_EQ(copy->integral(t), f.integral(t));
  }
  EXPECT_NE(copy->value(0.13), 0.0);  // the comparison above is not vacuous
}

TEST(SineSpeed, NonFiniteParametersThrow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(SineSpeed(nan, 1, 0), Error);
  EXPECT_THROW(SineSpeed(1, inf, 0), Error);
  EXPECT_THROW(SineSpeed(1, 1, -inf), Error);
  EXPECT_NO_THROW(SineSpeed(0, 0, 0));
}

}  // namespace
}  // namespace gaitforge
