#include "gaitforge/functions/speed_sum.h"

#include "gaitforge/core/error.h"

namespace gaitforge {

SpeedSum::SpeedSum(std::unique_ptr<JointFunction> first, std::unique_ptr<JointFunction> second)
    : first_(std::move(first)), second_(std::move(second)) {
  GF_CHECK(first_ && second_, "SpeedSum: both speeds are needed");
}

std::unique_ptr<JointFunction> SpeedSum::clone() const {
  return std::make_unique<SpeedSum>(first_->clone(), second_->clone());
}

}  // namespace gaitforge
