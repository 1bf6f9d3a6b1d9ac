#pragma once
// A speed that moves from `from` to `to` over `duration` with a cosine ramp and then holds
// `to`: how a driven wheel takes up its speed at the start of a phase, from whatever it was
// turning at, with a continuous first derivative (a velocity-level Motion needs one).
#include "gaitforge/functions/joint_function.h"

namespace gaitforge {

class SpeedRamp : public JointFunction {
 public:
  SpeedRamp(double from, double to, double duration);  // duration > 0

  double value(double t) const override;
  double derivative(double t) const override;
  double integral(double t) const override;
  std::unique_ptr<JointFunction> clone() const override;

 private:
  double from_, to_, duration_;
};

}  // namespace gaitforge
