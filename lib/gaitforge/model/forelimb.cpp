#include "gaitforge/model/forelimb.h"

#include <cmath>

#include "gaitforge/core/error.h"
#include "gaitforge/model/inertia.h"
#include "gaitforge/model/suspended_foot.h"

namespace gaitforge {

using namespace SimTK;

namespace {
const double kDegree = Pi / 180.0;

// The joint frame of a limb's mobilizers, on both sides of the joint. Right limb: the body's
// own axes (+X, +Y, +Z): roll about forward, yaw about up, pitch about right (nose up).
// Left limb: Rz(pi), axes (-X, -Y, +Z): the mirror image for roll and yaw, the same pitch.
Rotation jointFrame(int side) { return Rotation(side > 0 ? 0.0 : Pi, ZAxis); }

// A cuboid link from the body origin to `end` (body frame), cross-section w x d.
Body::Rigid linkBody(double mass, const Vec3& end, double w, double d) {
  const Rotation R_BS(UnitVec3(end), YAxis);  // the box's y axis along the link
  return Body::Rigid(
      shapeMassProperties(mass, end / 2, R_BS, cuboidInertia(mass, w, end.norm(), d)));
}

Shape linkShape(const std::string& name, const MobilizedBody& body, const Vec3& end, double w,
                double d) {
  return {name, body, Transform(Rotation(UnitVec3(end), YAxis), end / 2),
          Vec3(w / 2, end.norm() / 2, d / 2), false};
}
}  // namespace

void ForelimbSpec::validate() const {
  auto positive = [](double v, const char* field) {
    GF_CHECK(v > 0 && std::isfinite(v), "forelimb: " << field << " must be positive, got " << v);
  };
  positive(scapula_length, "scapula_length");
  positive(lateral_offset, "lateral_offset");
  positive(humerus_length, "humerus_length");
  positive(forearm_length, "forearm_length");
  positive(link_width, "link_width");
  positive(link_depth, "link_depth");
  positive(scapula_mass, "scapula_mass");
  positive(humerus_mass, "humerus_mass");
  positive(forearm_mass, "forearm_mass");
  positive(foot_mass, "foot_mass");
  positive(foot_radius, "foot_radius");
  positive(spring_rest_length, "spring_rest_length");
  positive(spring_stiffness, "spring_stiffness");
  GF_CHECK(slant_deg > 0 && slant_deg < 90,
           "forelimb: slant_deg must be in (0, 90) degrees, got " << slant_deg);
  GF_CHECK(scapula_length > lateral_offset,
           "forelimb: scapula_length (" << scapula_length << " m) must exceed lateral_offset ("
                                        << lateral_offset << " m)");
  GF_CHECK(spring_damping >= 0, "forelimb: spring_damping must not be negative");
  GF_CHECK(spring_min_fraction > 0 && spring_min_fraction < 1,
           "forelimb: spring_min_fraction must be in (0, 1), got " << spring_min_fraction);
  GF_CHECK(spring_max_fraction > 1, "forelimb: spring_max_fraction must exceed 1");
  GF_CHECK(std::abs(humerus_rest_deg) < 90 && std::abs(forearm_rest_deg) < 90,
           "forelimb: rest angles must be within (-90, 90) degrees of the vertical");
  contact.validate("forelimb");
}

double ForelimbSpec::scapulaSagittal() const {
  return std::sqrt(scapula_length * scapula_length - lateral_offset * lateral_offset);
}

double ForelimbSpec::limbMass() const {
  return scapula_mass + humerus_mass + forearm_mass + foot_mass;
}

LimbRestPosture ForelimbSpec::forelimbRestPosture() const {
  return {slant_deg, humerus_rest_deg, -forearm_rest_deg};
}

double ForelimbSpec::restHeight() const { return restHeight(forelimbRestPosture()); }

double ForelimbSpec::restHeight(const LimbRestPosture& posture) const {
  return scapulaSagittal() * std::sin(posture.scapula_slant_deg * kDegree) +
         humerus_length * std::cos(posture.humerus_deg * kDegree) +
         (forearm_length + spring_rest_length) * std::cos(posture.forearm_deg * kDegree) +
         foot_radius;
}

Vec3 Forelimb::jointA(const State& s) const { return scapula.getBodyOriginLocation(s); }
Vec3 Forelimb::jointB(const State& s) const {
  return scapula.findStationLocationInGround(s, p_scapula_B);
}
Vec3 Forelimb::jointC(const State& s) const {
  return humerus.findStationLocationInGround(s, p_humerus_C);
}
Vec3 Forelimb::forearmEnd(const State& s) const {
  return forearm.findStationLocationInGround(s, p_forearm_E);
}
Vec3 Forelimb::footCentre(const State& s) const { return foot.getBodyOriginLocation(s); }

Forelimb addForelimb(Mechanism& m, MobilizedBody& parent, const Vec3& p_PA, int side,
                     const std::string& name, const ForelimbSpec& spec) {
  return addLimb(m, parent, p_PA, side, name, spec, spec.forelimbRestPosture());
}

Forelimb addLimb(Mechanism& m, MobilizedBody& parent, const Vec3& p_PA, int side,
                 const std::string& name, const ForelimbSpec& spec,
                 const LimbRestPosture& posture) {
  spec.validate();
  GF_CHECK(side == 1 || side == -1, "limb: side must be +1 (right) or -1 (left)");
  Forelimb limb;
  limb.name = name;
  limb.side = side;
  // A unit vector in the sagittal plane, `deg` from the downward vertical, + forward.
  auto direction = [](double deg) {
    return Vec3(std::sin(deg * kDegree), -std::cos(deg * kDegree), 0);
  };
  const double p = spec.scapulaSagittal();
  const double w = spec.link_width, d = spec.link_depth;
  const double slant = posture.scapula_slant_deg * kDegree;
  limb.p_scapula_B =
      Vec3(p * std::cos(slant), -p * std::sin(slant), side * spec.lateral_offset);
  limb.p_humerus_C = spec.humerus_length * direction(posture.humerus_deg);
  limb.p_forearm_E = spec.forearm_length * direction(posture.forearm_deg);
  const Rotation R_J = jointFrame(side);

  // Scapula-body joint A.
  const Body::Rigid scapula_body = linkBody(spec.scapula_mass, limb.p_scapula_B, w, d);
  int scapula_mobilities = 1;
  if (spec.scapula_joint == ScapulaJoint::Pitch) {
    limb.scapula = MobilizedBody::Pin(parent, Transform(R_J, p_PA), scapula_body, Transform(R_J));
  } else {
    limb.scapula =
        MobilizedBody::Gimbal(parent, Transform(R_J, p_PA), scapula_body, Transform(R_J));
    scapula_mobilities = 3;
  }
  limb.humerus = MobilizedBody::Pin(limb.scapula, Transform(R_J, limb.p_scapula_B),
                                    linkBody(spec.humerus_mass, limb.p_humerus_C, w, d),
                                    Transform(R_J));
  limb.forearm = MobilizedBody::Pin(limb.humerus, Transform(R_J, limb.p_humerus_C),
                                    linkBody(spec.forearm_mass, limb.p_forearm_E, w, d),
                                    Transform(R_J));

  // Suspension along the forearm from its end.
  SuspendedFootSpec foot;
  foot.rest_length = spec.spring_rest_length;
  foot.stiffness = spec.spring_stiffness;
  foot.damping = spec.spring_damping;
  foot.min_fraction = spec.spring_min_fraction;
  foot.max_fraction = spec.spring_max_fraction;
  foot.foot_mass = spec.foot_mass;
  foot.foot_radius = spec.foot_radius;
  foot.material = spec.contact.material;
  limb.foot = addSuspendedFoot(m, limb.forearm, limb.p_forearm_E, UnitVec3(limb.p_forearm_E),
                               foot, name + "_spring", name + "_foot");
  limb.foot_index = static_cast<int>(m.feet.size()) - 1;

  const std::vector<std::string> scapula_axes =
      scapula_mobilities == 1 ? std::vector<std::string>{"pitch"}
                              : std::vector<std::string>{"roll", "yaw", "pitch"};
  const int scapula = static_cast<int>(m.joints.size());
  m.joints.push_back({name + "_scapula", limb.scapula,
                      addPrescribedSpeed(limb.scapula, scapula_mobilities), scapula_axes});
  if (scapula_mobilities == 1) {
    limb.scapula_pitch = {scapula, 0};
  } else {  // the Gimbal's body-fixed x, y, z: roll, yaw, pitch in the joint frame
    limb.scapula_roll = {scapula, 0};
    limb.scapula_yaw = {scapula, 1};
    limb.scapula_pitch = {scapula, 2};
  }
  limb.shoulder = {static_cast<int>(m.joints.size()), 0};
  m.joints.push_back(
      {name + "_shoulder", limb.humerus, addPrescribedSpeed(limb.humerus, 1), {"pitch"}});
  limb.elbow = {static_cast<int>(m.joints.size()), 0};
  m.joints.push_back(
      {name + "_elbow", limb.forearm, addPrescribedSpeed(limb.forearm, 1), {"pitch"}});
  m.shapes.push_back(linkShape(name + "_scapula", limb.scapula, limb.p_scapula_B, w, d));
  m.shapes.push_back(linkShape(name + "_humerus", limb.humerus, limb.p_humerus_C, w, d));
  m.shapes.push_back(linkShape(name + "_forearm", limb.forearm, limb.p_forearm_E, w, d));
  return limb;
}


}  // namespace gaitforge
