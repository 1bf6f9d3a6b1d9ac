#include "gaitforge/functions/smooth_pulse.h"

#include <algorithm>
#include <cmath>

#include "gaitforge/core/error.h"

namespace gaitforge {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

SmoothPulse::SmoothPulse(double amplitude, double t1, double t2)
    : amplitude_(amplitude), t1_(t1), t2_(t2) {
  GF_CHECK(std::isfinite(amplitude), "SmoothPulse amplitude must be finite, got " << amplitude);
  GF_CHECK(std::isfinite(t1) && t1 > 0, "SmoothPulse t1 must be positive, got " << t1);
  GF_CHECK(std::isfinite(t2), "SmoothPulse t2 must be finite, got " << t2);
  t2_ = std::max(t2, t1);
}

// The ramp down mirrors the ramp up, so both use s in [0, 1] measured from their start.
double SmoothPulse::value(double t) const {
  if (t <= 0 || t >= tEnd()) return 0;
  if (t < t1_) return 0.5 * amplitude_ * (1 - std::cos(kPi * t / t1_));
  if (t <= t2_) return amplitude_;
  return 0.5 * amplitude_ * (1 + std::cos(kPi * (t - t2_) / t1_));
}

double SmoothPulse::derivative(double t) const {
  if (t <= 0 || t >= tEnd()) return 0;
  const double slope = 0.5 * amplitude_ * kPi / t1_;
  if (t < t1_) return slope * std::sin(kPi * t / t1_);
  if (t <= t2_) return 0;
  return -slope * std::sin(kPi * (t - t2_) / t1_);
}

double SmoothPulse::integral(double t) const {
  if (t <= 0) return 0;
  const double a = amplitude_;
  const double rampArea = 0.5 * a * t1_;  // each cosine ramp covers half its rectangle
  if (t < t1_) return 0.5 * a * (t - t1_ / kPi * std::sin(kPi * t / t1_));
  if (t <= t2_) return rampArea + a * (t - t1_);
  if (t < tEnd()) {
    const double tau = t - t2_;
    return rampArea + a * (t2_ - t1_) + 0.5 * a * (tau + t1_ / kPi * std::sin(kPi * tau / t1_));
  }
  return a * t2_;  // two half rectangles a t1 / 2 plus the plateau a (t2 - t1)
}

std::unique_ptr<JointFunction> SmoothPulse::clone() const {
  return std::make_unique<SmoothPulse>(*this);
}

}  // namespace gaitforge
