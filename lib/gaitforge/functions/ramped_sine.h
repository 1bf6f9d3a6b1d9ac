#pragma once
// A sine speed (functions/sine_speed.h) that grows from zero over its first `ramp` seconds:
//   y = r(t) A sin(omega t + phase),  r = (1 - cos(pi t / ramp)) / 2 for t < ramp, 1 after.
// A gait that starts at full speed jerks a standing robot: the prescribed speed jumps at t = 0
// and the motors must accelerate the whole body at once (a URDF quadruped's hips needed 43 N·m
// at 5 ms, past their 33.5; doc/urdf.md). Ramped, the speed starts at 0 and its derivative is
// continuous everywhere (at t = ramp, r' = 0).
//
// Exact integral: under the ramp, r sin(u) = sin(u) / 2 - [sin(u + k t) + sin(u - k t)] / 4
// with k = pi / ramp, three sines whose integrals SineSpeed gives exactly.
#include <memory>

#include "gaitforge/functions/joint_function.h"
#include "gaitforge/functions/sine_speed.h"

namespace gaitforge {

class RampedSine : public JointFunction {
 public:
  // ramp > 0 (Error otherwise); the other parameters as SineSpeed's.
  RampedSine(double amplitude, double omega, double phase, double ramp);
  double value(double t) const override;
  double derivative(double t) const override;
  double integral(double t) const override;
  std::unique_ptr<JointFunction> clone() const override;

 private:
  double ramp_;
  SineSpeed full_, faster_, slower_;  // A sin(u); the ramp's two terms, amplitude A / 4 each
};

}  // namespace gaitforge
