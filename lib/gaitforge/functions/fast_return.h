#pragma once
// A periodic speed that completes its first half cycle faster than a sine of the same
// frequency and spends the time saved on the return half (thesis Fig. 5.1, used for the
// elbows). The figure is not available, so the shape is our own choice:
//
//   x = omega t + phase,  theta(x) = x + k (1 - cos x)   (k = skew, |k| < 1)
//   y = A theta'(x) sin(theta(x)) = A (1 + k sin x) sin(x + k (1 - cos x))
//
// i.e. a sine of a warped phase, scaled by the warp's rate. Why this shape:
// - smooth: y is analytic, so its exact derivative
//   dy/dt = A omega [k cos x sin(theta) + (1 + k sin x)^2 cos(theta)] exists everywhere;
// - exact integral: y dt = (A / omega) sin(theta) dtheta, so the joint angle is
//   (A / omega)(cos theta(phase) - cos theta(omega t + phase)), in closed form;
// - zero drift: theta' = 1 + k sin x > 0 and theta(x + 2 pi) = theta(x) + 2 pi, so y is
//   periodic with zero mean and the angle stays bounded over any number of cycles.
// The first half cycle (theta from 0 to pi) ends at x_h < pi (halfCycleFraction); k = 0
// gives exactly SineSpeed.
//
// integral() uses a product form of the difference of cosines that is exact for every omega
// and reduces continuously to the limit A t theta'(phase) sin(theta(phase)) at omega = 0.
#include <memory>

#include "gaitforge/functions/joint_function.h"

namespace gaitforge {

class FastReturn : public JointFunction {
 public:
  // skew must be in (-1, 1): at +-1 the warp's rate theta' reaches 0 and the phase would
  // stall. A negative skew gives the time-reversed function: -y(-t) with (A, w, p, k) equals
  // y(t) with (A, w, -p, -k), slow first half and fast return.
  FastReturn(double amplitude, double omega, double phase, double skew = 0.5);

  double value(double t) const override;
  double derivative(double t) const override;
  double integral(double t) const override;
  std::unique_ptr<JointFunction> clone() const override;

  double amplitude() const { return amplitude_; }
  double omega() const { return omega_; }
  double phase() const { return phase_; }
  double skew() const { return skew_; }

  // x_h / (2 pi), where theta(x_h) = pi: the fraction of the period the first half cycle
  // takes (0.5 for a sine, smaller as skew grows). Found by bisection; skew in [0, 1).
  static double halfCycleFraction(double skew);
  // The phase x with theta(x) = theta, for skew in (-1, 1) (bisection). With
  // phase = phaseWhere(pi / 2, k) the angle starts in the middle of its range.
  static double phaseWhere(double theta, double skew);

 private:
  double amplitude_;
  double omega_;
  double phase_;
  double skew_;
};

}  // namespace gaitforge
