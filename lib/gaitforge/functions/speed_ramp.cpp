#include "gaitforge/functions/speed_ramp.h"

#include <cmath>

#include "gaitforge/core/error.h"

namespace gaitforge {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

SpeedRamp::SpeedRamp(double from, double to, double duration)
    : from_(from), to_(to), duration_(duration) {
  GF_CHECK(std::isfinite(from) && std::isfinite(to), "SpeedRamp: speeds must be finite");
  GF_CHECK(duration > 0, "SpeedRamp: duration must be positive, got " << duration);
}

double SpeedRamp::value(double t) const {
  if (t <= 0) return from_;
  if (t >= duration_) return to_;
  return from_ + (to_ - from_) * (1 - std::cos(kPi * t / duration_)) / 2;
}

double SpeedRamp::derivative(double t) const {
  if (t <= 0 || t >= duration_) return 0.0;
  return (to_ - from_) * kPi / (2 * duration_) * std::sin(kPi * t / duration_);
}

double SpeedRamp::integral(double t) const {
  if (t <= 0) return from_ * t;
  const double T = duration_;
  auto ramp = [&](double x) {  // integral of the ramp from 0 to x <= T
    return from_ * x + (to_ - from_) / 2 * (x - T / kPi * std::sin(kPi * x / T));
  };
  if (t <= T) return ramp(t);
  return ramp(T) + to_ * (t - T);
}

std::unique_ptr<JointFunction> SpeedRamp::clone() const {
  return std::make_unique<SpeedRamp>(*this);
}

}  // namespace gaitforge
