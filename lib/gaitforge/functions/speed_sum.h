#pragma once
// Two speeds driving one joint together: value, derivative and integral each the sum of the
// parts'. Used where a speed gets an addition of its own shape (the centring pulse of
// centred_start.h, the hind elbows' swing lift of periodic_bump.h).
#include <memory>

#include "gaitforge/functions/joint_function.h"

namespace gaitforge {

class SpeedSum : public JointFunction {
 public:
  SpeedSum(std::unique_ptr<JointFunction> first, std::unique_ptr<JointFunction> second);

  double value(double t) const override { return first_->value(t) + second_->value(t); }
  double derivative(double t) const override {
    return first_->derivative(t) + second_->derivative(t);
  }
  double integral(double t) const override { return first_->integral(t) + second_->integral(t); }
  std::unique_ptr<JointFunction> clone() const override;

 private:
  std::unique_ptr<JointFunction> first_, second_;
};

}  // namespace gaitforge
