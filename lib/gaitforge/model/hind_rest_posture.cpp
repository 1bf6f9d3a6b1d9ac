#include "gaitforge/model/hind_rest_posture.h"

#include <cmath>

#include "gaitforge/core/error.h"

namespace gaitforge {

namespace {
const double kDegree = 3.14159265358979323846 / 180.0;
}

HindRestPosture hindRestPosture(const ForelimbSpec& limb, double hip_height,
                                const HindRestPostureSpec& spec) {
  limb.validate();
  GF_CHECK(hip_height > 0 && std::isfinite(hip_height),
           "hind rest posture: hip_height must be positive, got " << hip_height);
  GF_CHECK(spec.theta_a_deg > -90 && spec.theta_a_deg < 90 && spec.theta_b_deg > -90 &&
               spec.theta_b_deg < 90,
           "hind rest posture: theta_a and theta_b must be within (-90, 90) degrees");
  HindRestPosture r;
  const double p = limb.scapulaSagittal();
  const double slant = limb.slant_deg * kDegree;

  // Eq. 6.1, angles from the downward vertical.
  r.c1 = {p * std::cos(slant) / 2, hip_height - p * std::sin(slant) / 2};
  r.a = std::hypot(r.c1.x, hip_height - r.c1.y);
  const double theta_1 = std::atan2(r.c1.x, hip_height - r.c1.y);
  const double theta_2 = theta_1 - spec.theta_a_deg * kDegree;
  r.theta_1_deg = theta_1 / kDegree;
  r.theta_2_deg = theta_2 / kDegree;
  r.c2 = {r.a * std::sin(theta_2), hip_height - r.a * std::cos(theta_2)};
  r.shoulder = {2 * r.c2.x, hip_height - 2 * r.a * std::cos(theta_2)};

  // Eq. 6.2: the elbow's height above the ground with the foot on it.
  const double theta_b = spec.theta_b_deg * kDegree;
  const double lower = limb.forearm_length + limb.spring_rest_length;  // elbow to foot centre
  r.elbow.y = limb.foot_radius + lower * std::cos(theta_b);

  // Eq. 6.3: the shoulder-elbow link runs back from the shoulder to the elbow's height.
  const double rise = r.elbow.y - r.shoulder.y;
  GF_CHECK(std::abs(rise) <= limb.humerus_length,
           "hind rest posture: with the hip at " << hip_height << " m the elbow ("
               << r.elbow.y << " m) is " << std::abs(rise)
               << " m from the shoulder's height, more than the shoulder-elbow link ("
               << limb.humerus_length << " m)");
  const double theta_shoulder = std::asin(rise / limb.humerus_length);
  r.theta_shoulder_deg = theta_shoulder / kDegree;
  r.elbow.x = r.shoulder.x - limb.humerus_length * std::cos(theta_shoulder);
  r.c3 = {(r.shoulder.x + r.elbow.x) / 2, (r.shoulder.y + r.elbow.y) / 2};
  r.c4 = {r.elbow.x + limb.forearm_length * std::sin(theta_b) / 2,
          r.elbow.y - limb.forearm_length * std::cos(theta_b) / 2};
  r.compliance = {r.elbow.x + lower * std::sin(theta_b), r.elbow.y - lower * std::cos(theta_b)};

  // As link directions from the downward vertical: the shoulder-elbow link points back and
  // theta_shoulder up from the horizontal.
  r.posture.scapula_slant_deg = 90.0 - r.theta_2_deg;
  r.posture.humerus_deg = -(90.0 + r.theta_shoulder_deg);
  r.posture.forearm_deg = spec.theta_b_deg;
  return r;
}

}  // namespace gaitforge
