#include "gaitforge/functions/fast_return.h"

#include <algorithm>
#include <cmath>

#include "gaitforge/core/error.h"

namespace gaitforge {

namespace {

constexpr double kPi = 3.14159265358979323846;

// sin(u) / u, with its series below 1e-4 where the quotient would be 0/0 at u = 0; the
// dropped u^4 / 120 term is below 1e-18 there.
double sinc(double u) {
  if (std::abs(u) < 1e-4) return 1.0 - u * u / 6.0;
  return std::sin(u) / u;
}

void checkSkew(double skew) {
  GF_CHECK(skew >= 0 && skew < 1, "FastReturn skew must be in [0, 1), got " << skew);
}

}  // namespace

FastReturn::FastReturn(double amplitude, double omega, double phase, double skew)
    : amplitude_(amplitude), omega_(omega), phase_(phase), skew_(skew) {
  GF_CHECK(std::isfinite(amplitude) && std::isfinite(omega) && std::isfinite(phase),
           "FastReturn parameters must be finite, got amplitude " << amplitude
               << ", omega " << omega << ", phase " << phase);
  // A negative skew is the time-reversed function (slow first half, fast return).
  GF_CHECK(skew > -1 && skew < 1, "FastReturn skew must be in (-1, 1), got " << skew);
}

double FastReturn::value(double t) const {
  const double x = omega_ * t + phase_;
  const double theta = x + skew_ * (1 - std::cos(x));
  return amplitude_ * (1 + skew_ * std::sin(x)) * std::sin(theta);
}

double FastReturn::derivative(double t) const {
  const double x = omega_ * t + phase_;
  const double theta = x + skew_ * (1 - std::cos(x));
  const double rate = 1 + skew_ * std::sin(x);  // theta'(x)
  return amplitude_ * omega_ *
         (skew_ * std::cos(x) * std::sin(theta) + rate * rate * std::cos(theta));
}

double FastReturn::integral(double t) const {
  // (A / w)(cos a - cos b) with a = theta(p), b = theta(p + w t) equals
  // A sin((a + b) / 2) ((b - a) / w) sinc((b - a) / 2). Both pieces are built from
  // h = w t / 2 and c = p + h without dividing by w, so nothing cancels as w -> 0:
  //   cos p - cos(p + w t) = w t sin(c) sinc(h),  cos p + cos(p + w t) = 2 cos(c) cos(h).
  const double k = skew_;
  const double half = 0.5 * omega_ * t;
  const double centre = phase_ + half;
  const double spanOverOmega = t * (1 + k * std::sin(centre) * sinc(half));  // (b - a) / w
  const double mid = centre + k * (1 - std::cos(centre) * std::cos(half));   // (a + b) / 2
  return amplitude_ * std::sin(mid) * spanOverOmega * sinc(0.5 * omega_ * spanOverOmega);
}

std::unique_ptr<JointFunction> FastReturn::clone() const {
  return std::make_unique<FastReturn>(*this);
}

double FastReturn::halfCycleFraction(double skew) {
  checkSkew(skew);
  return phaseWhere(kPi, skew) / (2 * kPi);
}

double FastReturn::phaseWhere(double theta, double skew) {
  GF_CHECK(skew > -1 && skew < 1, "FastReturn skew must be in (-1, 1), got " << skew);
  GF_CHECK(std::isfinite(theta), "FastReturn::phaseWhere needs a finite theta, got " << theta);
  // theta(x) - x = k (1 - cos x) lies between 0 and 2 k, and theta is increasing (|k| < 1),
  // so the root is bracketed by theta - 2 k and theta.
  double lo = std::min(theta, theta - 2 * skew);
  double hi = std::max(theta, theta - 2 * skew);
  for (int i = 0; i < 200 && hi - lo > 0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;  // interval down to adjacent doubles
    if (mid + skew * (1 - std::cos(mid)) < theta) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace gaitforge
