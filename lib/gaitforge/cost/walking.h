#pragma once
// The terms of the intermediate (thesis section 4.3) and walking (5.2, 6.2.3) phases, each 1 at
// its target with the linear shape of cost/target_score.h:
// - standing height: the height of the scapula-body joints, 1 at the standing height;
// - lifted foot: the higher foot's lowest point, 1 at kLiftFraction of the standing height;
// - forward speed: mean speed along X over the phase, 1 at the reference speed;
// - required speed: a one-sided term for a speed that must be reached, not aimed at: the
//   fraction of the required speed reached, 1 at or beyond it, 0 at standstill or the other way.
// The reference speed comes from a walking Froude number Fr = V^2 / (g l) (section 5.2):
// Fr = 0.01 and l = 0.24 m give V = 0.153 m/s, which the thesis rounds to 0.15 m/s.
namespace gaitforge {

constexpr double kLiftFraction = 0.15;          // section 4.3
constexpr double kReferenceSpeed = 0.15;        // m/s, section 5.2
constexpr double kStandingHeight = 0.24;        // m, l of section 5.2 (hip to ground)

double standingHeightScore(double height, double standing_height);
double liftedFootScore(double foot_height, double standing_height);
double forwardSpeedScore(double speed, double reference_speed);
double requiredSpeedScore(double speed, double required_speed);

}  // namespace gaitforge
