#pragma once
// Joint speed functions: the speed (rad/s) a speed-controlled joint is driven at, as a function
// of time. Pure math, no Simbody. Every function gives its value, its exact time derivative
// (Simbody's velocity-level Motion needs udot to be the exact derivative of u) and its
// integral from 0 to t (the joint angle it produces, starting from 0).
#include <memory>

namespace gaitforge {

class JointFunction {
 public:
  virtual ~JointFunction() = default;
  virtual double value(double t) const = 0;       // speed at time t
  virtual double derivative(double t) const = 0;  // d value / dt at t, exact
  virtual double integral(double t) const = 0;    // integral of value over [0, t]
  virtual std::unique_ptr<JointFunction> clone() const = 0;
};

}  // namespace gaitforge
