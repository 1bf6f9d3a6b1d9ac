#include "gaitforge/cost/walking.h"

#include <algorithm>
#include <cmath>

#include "gaitforge/cost/target_score.h"

namespace gaitforge {

double standingHeightScore(double height, double standing_height) {
  return targetScore(height, standing_height, standing_height);
}

double liftedFootScore(double foot_height, double standing_height) {
  const double target = kLiftFraction * standing_height;
  return targetScore(foot_height, target, target);
}

double forwardSpeedScore(double speed, double reference_speed) {
  return targetScore(speed, reference_speed, reference_speed);
}

double requiredSpeedScore(double speed, double required_speed) {
  if (!std::isfinite(speed)) return 0.0;
  return std::clamp(speed / required_speed, 0.0, 1.0);
}

}  // namespace gaitforge
