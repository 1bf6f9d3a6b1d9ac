#include "gaitforge/functions/fast_return.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "quadrature.h"

#include "gaitforge/core/error.h"
#include "gaitforge/functions/sine_speed.h"

namespace gaitforge {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct FastParams {
  double amplitude, omega, phase, skew;
};

// Mixed signs, slow and fast, mild and strong skew, and a negative (time-reversed) skew.
const std::vector<FastParams> kParamSets = {{1.0, 1.0, 0.0, 0.5},
                                            {2.5, 3.0, 0.4, 0.3},
                                            {-0.7, 12.0, -1.2, 0.9},
                                            {0.3, -0.5, 2.0, 0.6},
                                            {1.4, 5.0, 0.7, -0.5}};

using test_support::simpson;

double warpedPhase(double x, double k) { return x + k * (1 - std::cos(x)); }

TEST(FastReturn, ZeroSkewEqualsSineSpeed) {
  const std::vector<FastParams> sets = {
      {1.0, 1.0, 0.0, 0}, {2.5, 3.0, 0.4, 0}, {-0.7, 12.0, -1.2, 0}, {1.3, 0.0, 0.7, 0}};
  for (const auto& p : sets) {
    FastReturn fast(p.amplitude, p.omega, p.phase, 0.0);
    SineSpeed sine(p.amplitude, p.omega, p.phase);
    for (int i = 0; i <= 50; ++i) {
      const double t = -1.0 + i * 0.1;
      EXPECT_NEAR(fast.value(t), sine.value(t), 1e-12);
      EXPECT_NEAR(fast.derivative(t), sine.derivative(t), 1e-12);
      EXPECT_NEAR(fast.integral(t), sine.integral(t), 1e-12);
    }
  }
}

TEST(FastReturn, ValueAndIntegralAtHandPoints) {
  const double a = 1.8, k = 0.5;
  // Phase pi / 2 at t = 0: theta = pi / 2 + k, theta' = 1 + k, so y = A (1 + k) cos k.
  FastReturn f(a, 2.0, kPi / 2, k);
  EXPECT_NEAR(f.value(0), a * (1 + k) * std::cos(k), 1e-15);
  // theta'' = k cos x = 0 there, so dy/dt = A omega (1 + k)^2 cos(pi / 2 + k).
  EXPECT_NEAR(f.derivative(0), -a * 2.0 * (1 + k) * (1 + k) * std::sin(k), 1e-14);
  // From phase 0 to x = pi / 2: (A / omega)(cos 0 - cos(pi / 2 + k)) = (A / omega)(1 + sin k).
  FastReturn g(a, 2.0, 0.0, k);
  EXPECT_NEAR(g.integral(kPi / 4), a / 2.0 * (1 + std::sin(k)), 1e-14);
  // At x = pi: theta = pi + 2 k, angle (A / omega)(1 - cos(pi + 2 k)) = (A / omega)(1 + cos 2k).
  EXPECT_NEAR(g.integral(kPi / 2), a / 2.0 * (1 + std::cos(2 * k)), 1e-14);
  EXPECT_EQ(g.skew(), k);
  EXPECT_EQ(g.amplitude(), a);
  EXPECT_EQ(g.omega(), 2.0);
  EXPECT_EQ(g.phase(), 0.0);
  EXPECT_EQ(FastReturn(1, 1, 0).skew(), 0.5);  // the default
}

TEST(FastReturn, DerivativeMatchesCentralDifferences) {
  for (const auto& p : kParamSets) {
    FastReturn f(p.amplitude, p.omega, p.phase, p.skew);
    const double scale = std::abs(p.amplitude * p.omega);
    const double h = 1e-5 / std::abs(p.omega);
    const double period = 2 * kPi / std::abs(p.omega);
    for (int i = 0; i <= 60; ++i) {
      const double t = -0.3 * period + i * (2.0 * period / 60);
      const double fd = (f.value(t + h) - f.value(t - h)) / (2 * h);
      EXPECT_NEAR(f.derivative(t), fd, 1e-8 * scale) << "skew " << p.skew << " t " << t;
    }
  }
}

TEST(FastReturn, IntegralMatchesSimpson) {
  for (const auto& p : kParamSets) {
    FastReturn f(p.amplitude, p.omega, p.phase, p.skew);
    auto y = [&](double t) { return f.value(t); };
    for (double t : {0.1, 0.77, 1.9, 4.2, -1.3}) {
      const double reference = simpson(y, 0.0, t, 20000);
      EXPECT_NEAR(f.integral(t), reference, 1e-10 * std::abs(p.amplitude) * std::abs(t))
          << "skew " << p.skew << " t " << t;
    }
  }
}

TEST(FastReturn, IsPeriodicWithZeroDrift) {
  for (const auto& p : kParamSets) {
    FastReturn f(p.amplitude, p.omega, p.phase, p.skew);
    const double period = 2 * kPi / std::abs(p.omega);
    const double angleScale = std::abs(p.amplitude / p.omega);
    for (double t : {0.0, 0.21, 1.3, -0.8}) {
      EXPECT_NEAR(f.value(t + period), f.value(t), 1e-12 * std::abs(p.amplitude));
      EXPECT_NEAR(f.derivative(t + period), f.derivative(t),
                  1e-11 * std::abs(p.amplitude * p.omega));
      EXPECT_NEAR(f.integral(t + period), f.integral(t), 1e-12 * angleScale);
    }
    // The speed integrates to zero over a period: by the closed form and by quadrature.
    EXPECT_NEAR(f.integral(period), 0.0, 1e-12 * angleScale);
    auto y = [&](double t) { return f.value(t); };
    EXPECT_NEAR(simpson(y, 0.37, 0.37 + period, 20000), 0.0, 1e-10 * angleScale);
  }
}

TEST(FastReturn, AngleStaysBoundedOverManyCycles) {
  FastReturn f(1.5, 7.0, 0.3, 0.8);
  const double period = 2 * kPi / 7.0;
  double lowest = 0, highest = 0;
  for (int i = 0; i < 100000; ++i) {
    const double angle = f.integral(i * period * 0.01003);  // ~1000 periods, off-grid
    lowest = std::min(lowest, angle);
    highest = std::max(highest, angle);
  }
  // (A / omega)(cos theta(phase) - cos theta) spans at most 2 A / omega.
  EXPECT_LE(highest - lowest, 2 * 1.5 / 7.0 + 1e-12);
  EXPECT_GT(highest - lowest, 1.9 * 1.5 / 7.0);  // and it does swing, nearly fully
}

TEST(FastReturn, HalfCycleFraction) {
  EXPECT_NEAR(FastReturn::halfCycleFraction(0.0), 0.5, 1e-15);
  // Reference from Newton's method on x + k (1 - cos x) = pi, k = 0.5.
  EXPECT_NEAR(FastReturn::halfCycleFraction(0.5), 0.3670372518911284, 1e-13);
  double previous = 0.5;
  for (double k : {0.1, 0.3, 0.5, 0.8, 0.99}) {
    const double fraction = FastReturn::halfCycleFraction(k);
    EXPECT_LT(fraction, previous) << "skew " << k;  // more skew, faster half cycle
    EXPECT_NEAR(warpedPhase(2 * kPi * fraction, k), kPi, 1e-13) << "skew " << k;
    previous = fraction;
  }
}

TEST(FastReturn, FirstZeroOfSpeedIsAtHalfCycleFraction) {
  for (double k : {0.25, 0.5, 0.9}) {
    const double a = 1.7, omega = 2.3;
    FastReturn f(a, omega, 0.0, k);
    const double period = 2 * kPi / omega;
    // Scan for the first sign change after t = 0, then bisect on the speed itself.
    const int steps = 1000;
    double lo = 0, hi = 0;
    for (int i = 1; i <= steps; ++i) {
      const double t = i * period / steps;
      if (f.value(t) < 0) {
        lo = (i - 1) * period / steps;
        hi = t;
        break;
      }
    }
    ASSERT_GT(hi, 0.0) << "no zero found, skew " << k;
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (lo + hi);
      (f.value(mid) > 0 ? lo : hi) = mid;
    }
    const double fraction = FastReturn::halfCycleFraction(k);
    EXPECT_NEAR(lo / period, fraction, 1e-12) << "skew " << k;
    EXPECT_LT(fraction, 0.5);
    // The joint angle peaks there at its full swing (A / omega)(1 - cos pi) = 2 A / omega.
    EXPECT_NEAR(f.integral(fraction * period), 2 * a / omega, 1e-12);
    // Forward half positive, the slower return half negative.
    EXPECT_GT(f.value(0.5 * fraction * period), 0.0);
    EXPECT_LT(f.value((0.5 + 0.5 * fraction) * period), 0.0);
  }
}

TEST(FastReturn, IntegralIsContinuousAsOmegaVanishes) {
  const double a = 1.7, phase = 0.6, k = 0.4, t = 5.0;
  const double limit = a * t * (1 + k * std::sin(phase)) * std::sin(warpedPhase(phase, k));
  EXPECT_NEAR(FastReturn(a, 0.0, phase, k).integral(t), limit, 1e-14);
  EXPECT_NEAR(FastReturn(a, 0.0, phase, k).value(t), limit / t, 1e-15);
  // To first order in omega the angle grows by A omega t^2 / 2 times dy/dx at phase, where
  // dy/dx = A [k cos x sin(theta) + theta'^2 cos(theta)] (the next term is ~1e-15 here).
  const double rate = 1 + k * std::sin(phase);
  const double theta = warpedPhase(phase, k);
  const double slope = k * std::cos(phase) * std::sin(theta) + rate * rate * std::cos(theta);
  for (double omega : {1e-12, -1e-10, 0.99e-9, 1.01e-9, -1.01e-9, 1e-8}) {
    const double expected = limit + a * omega * t * t / 2 * slope;
    EXPECT_NEAR(FastReturn(a, omega, phase, k).integral(t), expected, 1e-13)
        << "omega " << omega;
  }
  // Against the quotient form in long double where it is still accurate.
  for (double omega : {1e-6, 1e-4, 3e-3}) {
    const long double w = omega;
    const long double x = w * t + phase;
    const long double start = phase + k * (1 - std::cos(static_cast<long double>(phase)));
    const long double end = x + k * (1 - std::cos(x));
    const long double exact = (a / w) * (std::cos(start) - std::cos(end));
    EXPECT_NEAR(FastReturn(a, omega, phase, k).integral(t), static_cast<double>(exact),
                1e-11 * std::abs(limit))
        << "omega " << omega;
  }
}

TEST(FastReturn, CloneGivesEqualValues) {
  FastReturn f(-0.7, 12.0, -1.2, 0.9);
  std::unique_ptr<JointFunction> copy = f.clone();
  auto* typed = dynamic_cast<FastReturn*>(copy.get());
  ASSERT_NE(typed, nullptr);
  EXPECT_EQ(typed->skew(), 0.9);
  for (double t : {-0.5, 0.0, 0.13, 2.7}) {
    EXPECT_EQ(copy->value(t), f.value(t));
    EXPECT_EQ(copy->derivative(t), f.derivative(t));
    EXPECT_EQ(copy->integral(t), f.integral(t));
  }
  EXPECT_NE(copy->value(0.13), 0.0);
}

// Played backward in time, -y(-t), the function is the one with phase and skew negated: the
// quadruped's backward replay relies on it (phase/quadruped.h).
TEST(FastReturn, NegatedPhaseAndSkewIsTheTimeReversal) {
  for (const auto& p : kParamSets) {
    const FastReturn f(p.amplitude, p.omega, p.phase, p.skew);
    const FastReturn reversed(p.amplitude, p.omega, -p.phase, -p.skew);
    const double scale = std::abs(p.amplitude) * (1 + std::abs(p.omega));
    for (double t : {-0.9, -0.2, 0.0, 0.31, 1.7, 4.4}) {
      EXPECT_NEAR(reversed.value(t), -f.value(-t), 1e-13 * scale) << "skew " << p.skew;
      EXPECT_NEAR(reversed.derivative(t), f.derivative(-t), 1e-12 * scale * std::abs(p.omega));
      // The reversed angle retraces the original's: its integral from 0 is F(-t).
      EXPECT_NEAR(reversed.integral(t), f.integral(-t), 1e-12 * scale * (1 + std::abs(t)));
    }
  }
}

TEST(FastReturn, PhaseWhereInvertsTheWarp) {
  for (double k : {-0.9, -0.5, 0.0, 0.3, 0.5, 0.95})
    for (double theta : {-2.0, 0.0, 0.5 * kPi, kPi, 5.0}) {
      const double x = FastReturn::phaseWhere(theta, k);
      EXPECT_NEAR(warpedPhase(x, k), theta, 1e-13) << "k " << k << " theta " << theta;
    }
  EXPECT_EQ(FastReturn::phaseWhere(kPi, 0.5) / (2 * kPi), FastReturn::halfCycleFraction(0.5));
  EXPECT_THROW(FastReturn::phaseWhere(1.0, 1.0), Error);
}

TEST(FastReturn, InvalidParametersThrow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(FastReturn(1, 1, 0, -1.0), Error);
  EXPECT_THROW(FastReturn(1, 1, 0, 1.0), Error);  // theta' would reach 0
  EXPECT_THROW(FastReturn(1, 1, 0, 1.5), Error);
  EXPECT_THROW(FastReturn(1, 1, 0, nan), Error);
  EXPECT_THROW(FastReturn(nan, 1, 0, 0.5), Error);
  EXPECT_THROW(FastReturn(1, inf, 0, 0.5), Error);
  EXPECT_THROW(FastReturn::halfCycleFraction(1.0), Error);
  EXPECT_THROW(FastReturn::halfCycleFraction(-0.5), Error);
  EXPECT_NO_THROW(FastReturn(1, 1, 0, 0.0));
  EXPECT_NO_THROW(FastReturn(1, 1, 0, -0.999));
  EXPECT_NO_THROW(FastReturn(1, 1, 0, 0.999));
}

}  // namespace
}  // namespace gaitforge
