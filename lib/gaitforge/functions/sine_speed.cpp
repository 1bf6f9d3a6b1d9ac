#include "gaitforge/functions/sine_speed.h"

#include <cmath>

#include "gaitforge/core/error.h"

namespace gaitforge {

namespace {

// sin(u) / u, with its series below 1e-4 where the quotient would be 0/0 at u = 0; the
// dropped u^4 / 120 term is below 1e-18 there.
double sinc(double u) {
  if (std::abs(u) < 1e-4) return 1.0 - u * u / 6.0;
  return std::sin(u) / u;
}

}  // namespace

SineSpeed::SineSpeed(double amplitude, double omega, double phase)
    : amplitude_(amplitude), omega_(omega), phase_(phase) {
  GF_CHECK(std::isfinite(amplitude) && std::isfinite(omega) && std::isfinite(phase),
           "SineSpeed parameters must be finite, got amplitude " << amplitude
               << ", omega " << omega << ", phase " << phase);
}

double SineSpeed::value(double t) const { return amplitude_ * std::sin(omega_ * t + phase_); }

double SineSpeed::derivative(double t) const {
  return amplitude_ * omega_ * std::cos(omega_ * t + phase_);
}

double SineSpeed::integral(double t) const {
  // cos(p) - cos(p + w t) = 2 sin(p + w t / 2) sin(w t / 2): dividing by w analytically
  // leaves t sinc(w t / 2), which stays accurate as w -> 0.
  const double half = 0.5 * omega_ * t;
  return amplitude_ * t * std::sin(phase_ + half) * sinc(half);
}

std::unique_ptr<JointFunction> SineSpeed::clone() const {
  return std::make_unique<SineSpeed>(*this);
}

}  // namespace gaitforge
