#pragma once
// A single speed pulse (thesis Fig. 3.6): the speed ramps from 0 at t = 0 up to `amplitude`
// at t1, holds it until t2, and ramps back down to 0 at tEnd = t1 + t2, so both ramps last t1.
// It is zero before 0 and after tEnd; the joint turns by amplitude * t2 in total.
//
// The ramps are cosine ramps a (1 - cos(pi s)) / 2, s the fraction of the ramp done, rather
// than straight lines: the speed then has a continuous first derivative (zero at both ends of
// each ramp), which a velocity-level Simbody Motion needs to avoid infinite accelerations.
//
// Parameters: t1 > 0 (a zero-length ramp would be a speed step; refused with gaitforge::Error).
// If t2 < t1 the plateau would have negative length; t2 is then clamped to t1 (a plateau of
// zero length) and t2() reports the clamped value, so the pulse is always well formed and an
// optimizer may search t1 and t2 independently.
#include <memory>

#include "gaitforge/functions/joint_function.h"

namespace gaitforge {

class SmoothPulse : public JointFunction {
 public:
  SmoothPulse(double amplitude, double t1, double t2);

  double value(double t) const override;
  double derivative(double t) const override;
  double integral(double t) const override;
  std::unique_ptr<JointFunction> clone() const override;

  double amplitude() const { return amplitude_; }
  double t1() const { return t1_; }       // end of the ramp up (= length of each ramp)
  double t2() const { return t2_; }       // end of the plateau, after clamping to >= t1
  double tEnd() const { return t1_ + t2_; }  // end of the ramp down

 private:
  double amplitude_;
  double t1_;
  double t2_;
};

}  // namespace gaitforge
