#pragma once
// Standing up (thesis section 3.3, reused by 4.2 and 6.2.2): the average of four terms taken
// at the end of the run, each 1 at its target (cost/target_score.h for the shape):
//  1. the vertical distance between the centres of the scapula and shoulder-elbow links, 1 at
//     70 % of its largest possible value (both links upright: (p + L2) / 2);
//  2. the same between the shoulder-elbow and elbow-foot links, 1 at 80 % of (L2 + L3) / 2;
//  3. stillness of the scapula's top (joint A): 1 at zero speed in x-y, 0 at kStillSpeedScale;
//  4. balance: the angle between the vertical and the line from the foot's ground contact to
//     the centre of mass, 1 at zero, 0 at kBalanceAngleScale.
// With several limbs, terms 1-3 are averaged over the limbs and term 4 uses the mid-point of
// their feet.
#include <vector>

#include "gaitforge/model/forelimb.h"

namespace gaitforge {

constexpr double kScapulaStretchTarget = 0.7;   // section 3.3, term 1
constexpr double kHumerusStretchTarget = 0.8;   // section 3.3, term 2
constexpr double kStillSpeedScale = 0.1;        // m/s: a limb's length in a second
constexpr double kBalanceAngleScale = 0.7853981633974483;  // rad (45 degrees): fallen over

struct StandingTerms {
  double scapula_stretch = 0.0;
  double humerus_stretch = 0.0;
  double stillness = 0.0;
  double balance = 0.0;
  double fitness() const { return (scapula_stretch + humerus_stretch + stillness + balance) / 4; }
};

// `center_of_mass` is the standing part's (the limbs', with what they carry), in Ground.
// Stage::Velocity.
StandingTerms standingTerms(const SimTK::State& s, const std::vector<const Forelimb*>& limbs,
                            const ForelimbSpec& spec, const SimTK::Vec3& center_of_mass);

}  // namespace gaitforge
