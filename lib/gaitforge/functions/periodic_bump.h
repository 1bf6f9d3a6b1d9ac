#pragma once
// A speed that, once a period, turns its joint out by `lift` and back: the angle rises over
// the first quarter of a window of `width` seconds, holds `lift` through its middle half and
// returns to 0 over its last quarter, and is 0 for the rest of the period. The hind elbows'
// swing lift (phase/quadruped/settings.h hind_elbow_lift) adds it on top of their trot speed,
// so that the lift bends the leg only while the window lasts and leaves the stance as it was.
//
// Each ramp is a SmoothPulse pair (functions/smooth_pulse.h, cosine ramps, no plateau), so the
// speed has a continuous first derivative, which a velocity-level Motion needs. The windows
// start at `start` + k period, k = 0, 1, ...; the speed is 0 before the first, so that a
// joint whose window would be open at t = 0 does not start turned out by part of a lift (it
// would then stand that much off its posture for the whole run). The angle, the integral
// from 0, is then exactly 0 outside the windows: no drift over any number of periods.
#include <memory>

#include "gaitforge/functions/joint_function.h"
#include "gaitforge/functions/smooth_pulse.h"

namespace gaitforge {

class PeriodicBump : public JointFunction {
 public:
  // period > 0, 0 < width <= period, start in [0, period), lift finite (Error otherwise).
  PeriodicBump(double lift, double period, double start, double width);

  double value(double t) const override;
  double derivative(double t) const override;
  double integral(double t) const override;
  std::unique_ptr<JointFunction> clone() const override;

 private:
  double windowTime(double t) const;  // time since the latest window's start; < 0 before any
  double period_, start_, width_;
  SmoothPulse rise_, fall_;  // fall_ runs from 3/4 of the window
};

}  // namespace gaitforge
