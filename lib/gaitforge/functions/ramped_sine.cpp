#include "gaitforge/functions/ramped_sine.h"

#include <cmath>

#include "gaitforge/core/error.h"

namespace gaitforge {

namespace {
constexpr double kPi = 3.141592653589793;
}  // namespace

RampedSine::RampedSine(double amplitude, double omega, double phase, double ramp)
    : ramp_(ramp),
      full_(amplitude, omega, phase),
      faster_(amplitude / 4, omega + kPi / ramp, phase),
      slower_(amplitude / 4, omega - kPi / ramp, phase) {
  GF_CHECK(ramp > 0 && std::isfinite(ramp), "RampedSine: the ramp must be positive, got " << ramp);
}

double RampedSine::value(double t) const {
  if (t >= ramp_ || t <= 0) return t <= 0 ? 0.0 : full_.value(t);
  return full_.value(t) / 2 - faster_.value(t) - slower_.value(t);
}

double RampedSine::derivative(double t) const {
  if (t >= ramp_ || t <= 0) return t <= 0 ? 0.0 : full_.derivative(t);
  return full_.derivative(t) / 2 - faster_.derivative(t) - slower_.derivative(t);
}

double RampedSine::integral(double t) const {
  if (t <= 0) return 0.0;
  const double under = std::min(t, ramp_);
  const double ramped = full_.integral(under) / 2 - faster_.integral(under) - slower_.integral(under);
  return t <= ramp_ ? ramped : ramped + full_.integral(t) - full_.integral(ramp_);
}

std::unique_ptr<JointFunction> RampedSine::clone() const {
  return std::make_unique<RampedSine>(*this);
}

}  // namespace gaitforge
