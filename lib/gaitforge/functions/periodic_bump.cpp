#include "gaitforge/functions/periodic_bump.h"

#include <cmath>

#include "gaitforge/core/error.h"

namespace gaitforge {

namespace {
// Checked before the ramps are built from it, so that a bad width gets this message.
double checkedWidth(double width, double period) {
  GF_CHECK(std::isfinite(period) && period > 0,
           "PeriodicBump: the period must be positive, got " << period);
  GF_CHECK(std::isfinite(width) && width > 0 && width <= period,
           "PeriodicBump: the width must be in (0, period], got " << width);
  return width;
}
// Each ramp lasts a quarter of the window and is one SmoothPulse with no plateau: an eighth up
// and an eighth down, turning the joint by amplitude * width / 8.
SmoothPulse ramp(double turn, double width) {
  return SmoothPulse(turn / (width / 8), width / 8, width / 8);
}
}  // namespace

PeriodicBump::PeriodicBump(double lift, double period, double start, double width)
    : period_(period),
      start_(start),
      width_(checkedWidth(width, period)),
      rise_(ramp(lift, width_)),
      fall_(ramp(-lift, width_)) {
  GF_CHECK(std::isfinite(lift), "PeriodicBump: the lift must be finite, got " << lift);
  GF_CHECK(std::isfinite(start) && start >= 0 && start < period,
           "PeriodicBump: the start must be in [0, period), got " << start);
}

double PeriodicBump::windowTime(double t) const {
  if (t < start_) return -1.0;
  return std::fmod(t - start_, period_);
}

double PeriodicBump::value(double t) const {
  const double u = windowTime(t);
  return u < 0 ? 0.0 : rise_.value(u) + fall_.value(u - 0.75 * width_);
}

double PeriodicBump::derivative(double t) const {
  const double u = windowTime(t);
  return u < 0 ? 0.0 : rise_.derivative(u) + fall_.derivative(u - 0.75 * width_);
}

// The angle returns to 0 at every window's end, so the integral from 0 is the angle within the
// latest window.
double PeriodicBump::integral(double t) const {
  const double u = windowTime(t);
  return u < 0 ? 0.0 : rise_.integral(u) + fall_.integral(u - 0.75 * width_);
}

std::unique_ptr<JointFunction> PeriodicBump::clone() const {
  return std::make_unique<PeriodicBump>(*this);
}

}  // namespace gaitforge
