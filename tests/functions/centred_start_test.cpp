#include "gaitforge/functions/centred_start.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "quadrature.h"

#include "gaitforge/core/error.h"
#include "gaitforge/functions/fast_return.h"
#include "gaitforge/functions/sine_speed.h"

namespace gaitforge {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kOmega = 2 * kPi * 0.8;
constexpr double kPeriod = 1.25;
constexpr double kSkew = 0.5;

struct Range {
  double lowest, highest;
};
Range sampledRange(const JointFunction& f, double from, double to) {
  Range r{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (int i = 0; i <= 20000; ++i) {
    const double a = f.integral(from + (to - from) * i / 20000);
    r.lowest = std::min(r.lowest, a);
    r.highest = std::max(r.highest, a);
  }
  return r;
}

// The trot's second-pair elbow: half a period after one that starts mid-swing.
FastReturn secondPairElbow(double amplitude) {
  return FastReturn(amplitude, kOmega, FastReturn::phaseWhere(kPi / 2, kSkew) + kPi, kSkew);
}

TEST(CentredStart, TheRangeCentreOfAFastReturnIsItsClosedForm) {
  const FastReturn f = secondPairElbow(2.0);
  const double x = f.phase();
  const double theta = x + kSkew * (1 - std::cos(x));
  const double exact = 2.0 / kOmega * std::cos(theta);
  EXPECT_GT(std::abs(exact), 0.1);  // the offset this file is for: 0.13 rad here
  EXPECT_NEAR(angleRange(f, kPeriod).centre(), exact, 1e-8);
}

TEST(CentredStart, TheCentredAngleOscillatesAboutItsStartFromTheSecondPeriodOn) {
  for (double lead : {0.0, -kPi / 2, kPi / 2}) {
    const FastReturn plain(-1.7, kOmega, FastReturn::phaseWhere(kPi / 2, kSkew) + kPi + lead,
                           kSkew);
    const auto centred = centredOnStart(plain.clone(), kPeriod);
    for (int period : {1, 4}) {
      const Range r = sampledRange(*centred, period * kPeriod, (period + 1) * kPeriod);
      EXPECT_NEAR(r.highest, -r.lowest, 1e-5) << "lead " << lead << " period " << period;
      const Range before = sampledRange(plain, period * kPeriod, (period + 1) * kPeriod);
      EXPECT_NEAR(r.highest - r.lowest, before.highest - before.lowest, 1e-9);  // same swing
    }
    // The speed itself is the plain one's after the first period, and within it the sum's
    // derivative and integral are exact (against a central difference and Simpson's rule).
    for (double t : {1.3, 2.0, 3.7}) EXPECT_EQ(centred->value(t), plain.value(t));
    for (double t : {0.1, 0.4, 0.625, 0.9, 1.2}) {
      const double h = 1e-6;
      EXPECT_NEAR(centred->derivative(t),
                  (centred->value(t + h) - centred->value(t - h)) / (2 * h), 1e-6);
      EXPECT_NEAR(centred->integral(t),
                  test_support::simpson([&](double s) { return centred->value(s); }, 0, t, 2000),
                  1e-9);
    }
    // Continuous where the pulse starts and ends.
    EXPECT_NEAR(centred->value(1e-9), plain.value(1e-9), 1e-8);
    EXPECT_NEAR(centred->value(kPeriod - 1e-9), plain.value(kPeriod - 1e-9), 1e-8);
  }
}

TEST(CentredStart, ASpeedAlreadyCentredIsReturnedAsItWas) {
  auto sine = std::make_unique<SineSpeed>(1.2, kOmega, kPi / 2);
  const JointFunction* raw = sine.get();
  EXPECT_EQ(centredOnStart(std::move(sine), kPeriod).get(), raw);
  auto elbow = std::make_unique<FastReturn>(1.2, kOmega, FastReturn::phaseWhere(kPi / 2, kSkew),
                                            kSkew);
  raw = elbow.get();
  EXPECT_EQ(centredOnStart(std::move(elbow), kPeriod).get(), raw);
}

TEST(CentredStart, RefusesANonPositivePeriod) {
  EXPECT_THROW(centredOnStart(std::make_unique<SineSpeed>(1.0, kOmega, 0.0), 0.0), Error);
}

}  // namespace
}  // namespace gaitforge
