#pragma once
// The thesis's basic joint speed (eq. 2.2): y = A sin(omega t + phase), A and omega in rad/s,
// phase in rad. Its integral, the joint angle, is (A / omega)(cos phase - cos(omega t + phase)).
//
// That closed form cancels catastrophically as omega -> 0 and is undefined at omega = 0, so
// integral() uses the equivalent product form A t sin(phase + omega t / 2) sinc(omega t / 2).
// It is exact for every omega, needs no threshold, and at omega = 0 reduces to the limit
// A t sin(phase) continuously (no jump where a threshold would switch formulas).
#include <memory>

#include "gaitforge/functions/joint_function.h"

namespace gaitforge {

class SineSpeed : public JointFunction {
 public:
  // Parameters must be finite (an optimizer that produces NaN should fail loudly here).
  SineSpeed(double amplitude, double omega, double phase);

  double value(double t) const override;
  double derivative(double t) const override;
  double integral(double t) const override;
  std::unique_ptr<JointFunction> clone() const override;

  double amplitude() const { return amplitude_; }
  double omega() const { return omega_; }
  double phase() const { return phase_; }

 private:
  double amplitude_;
  double omega_;
  double phase_;
};

}  // namespace gaitforge
