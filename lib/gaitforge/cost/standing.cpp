#include "gaitforge/cost/standing.h"

#include <cmath>

#include "gaitforge/core/error.h"
#include "gaitforge/cost/target_score.h"

namespace gaitforge {

StandingTerms standingTerms(const SimTK::State& s, const std::vector<const Forelimb*>& limbs,
                            const ForelimbSpec& spec, const SimTK::Vec3& center_of_mass) {
  GF_CHECK(!limbs.empty(), "standingTerms needs at least one limb");
  const double max_upper = (spec.scapulaSagittal() + spec.humerus_length) / 2;
  const double max_lower = (spec.humerus_length + spec.forearm_length) / 2;
  const double target_upper = kScapulaStretchTarget * max_upper;
  const double target_lower = kHumerusStretchTarget * max_lower;
  StandingTerms terms;
  SimTK::Vec3 feet(0);
  for (const Forelimb* limb : limbs) {
    const double yA = limb->jointA(s)[1], yB = limb->jointB(s)[1], yC = limb->jointC(s)[1],
                 yE = limb->forearmEnd(s)[1];
    const double scapula_centre = (yA + yB) / 2, humerus_centre = (yB + yC) / 2,
                 forearm_centre = (yC + yE) / 2;
    terms.scapula_stretch +=
        targetScore(scapula_centre - humerus_centre, target_upper, target_upper);
    terms.humerus_stretch +=
        targetScore(humerus_centre - forearm_centre, target_lower, target_lower);
    const SimTK::Vec3 v = limb->scapula.getBodyOriginVelocity(s);
    terms.stillness += targetScore(std::hypot(v[0], v[1]), 0.0, kStillSpeedScale);
    feet += limb->footCentre(s);
  }
  const double n = static_cast<double>(limbs.size());
  terms.scapula_stretch /= n;
  terms.humerus_stretch /= n;
  terms.stillness /= n;
  feet /= n;
  // The contact point lies under the foot's centre on the ground (y = 0).
  const double angle = std::atan2(center_of_mass[0] - feet[0], center_of_mass[1]);
  terms.balance = targetScore(angle, 0.0, kBalanceAngleScale);
  return terms;
}

}  // namespace gaitforge
