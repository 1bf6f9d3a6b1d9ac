#include "gaitforge/model/quadruped.h"

#include <cmath>

#include "gaitforge/core/error.h"
#include "gaitforge/model/inertia.h"

namespace gaitforge {

using namespace SimTK;

void QuadrupedSpec::validate() const {
  limb.validate();
  for (const auto& [value, field] :
       {std::pair{torso_length, "torso_length"}, {torso_width, "torso_width"},
        {torso_height, "torso_height"}, {torso_mass, "torso_mass"}}) {
    GF_CHECK(value > 0 && std::isfinite(value),
             "quadruped: " << field << " must be positive, got " << value);
  }
  GF_CHECK(hip_height >= 0 && std::isfinite(hip_height),
           "quadruped: hip_height must not be negative (0 = the forelimbs' rest height), got "
               << hip_height);
  hindPosture();  // throws if the hind limbs cannot reach the ground from the hip height
}

double QuadrupedSpec::hipHeight() const {
  return hip_height > 0 ? hip_height : limb.restHeight();
}

double QuadrupedSpec::totalMass() const { return torso_mass + 4 * limb.limbMass(); }

HindRestPosture QuadrupedSpec::hindPosture() const {
  return hindRestPosture(limb, hipHeight(), hind);
}

double Quadruped::frontHeight(const State& s) const {
  return (front_left.jointA(s)[1] + front_right.jointA(s)[1]) / 2;
}

double Quadruped::hindHeight(const State& s) const {
  return (hind_left.jointA(s)[1] + hind_right.jointA(s)[1]) / 2;
}

double Quadruped::standingHeight(const State& s) const {
  return (frontHeight(s) + hindHeight(s)) / 2;
}

Vec3 Quadruped::massCenter(const State& s) const {
  return mechanism->matter.calcSystemMassCenterLocationInGround(s);
}

Quadruped buildQuadruped(const QuadrupedSpec& spec) {
  spec.validate();
  ForelimbSpec limb = spec.limb;
  limb.scapula_joint = ScapulaJoint::RollPitchYaw;  // 5 active joints per limb (Fig. 6.9)
  Quadruped model;
  model.mechanism = std::make_unique<Mechanism>(spec.limb.contact);
  Mechanism& m = *model.mechanism;

  const Vec3 torso_size(spec.torso_length, spec.torso_height, spec.torso_width);
  model.torso = MobilizedBody::Free(
      m.matter.Ground(), Transform(),
      Body::Rigid(MassProperties(spec.torso_mass, Vec3(0),
                                 cuboidInertia(spec.torso_mass, torso_size[0], torso_size[1],
                                               torso_size[2]))),
      Transform());
  m.shapes.push_back({"torso", model.torso, Transform(), torso_size / 2, false});
  m.attitudes.push_back({"torso", model.torso});

  const double x = spec.torso_length / 2, z = spec.torso_width / 2;
  const LimbRestPosture front = limb.forelimbRestPosture();
  const LimbRestPosture hind = spec.hindPosture().posture;
  model.front_left = addLimb(m, model.torso, Vec3(x, 0, -z), -1, "front_left", limb, front);
  model.front_right = addLimb(m, model.torso, Vec3(x, 0, z), +1, "front_right", limb, front);
  model.hind_left = addLimb(m, model.torso, Vec3(-x, 0, -z), -1, "hind_left", limb, hind);
  model.hind_right = addLimb(m, model.torso, Vec3(-x, 0, z), +1, "hind_right", limb, hind);

  model.pushes.emplace(m, model.torso);
  if (spec.limb_clocks) {
    GF_CHECK(spec.limb.contact.model == ContactModel::FrictionSpring,
             "quadruped: the limb clocks read the feet's loads from the friction-spring contact");
    std::array<std::size_t, 4> spheres{};
    const auto limbs = model.limbs();
    for (std::size_t i = 0; i < 4; ++i) spheres[i] = static_cast<std::size_t>(limbs[i]->foot_index);
    // Front right and hind left lead the trot (phase/quadruped/rig.h): offset 0; the others pi.
    model.clocks.emplace(m.forces, m.ground, spheres, std::array<double, 4>{Pi, 0.0, 0.0, Pi},
                         spec.totalMass() * m.gravity.getDefaultMagnitude() / 4);
  }

  // The torso at the scapula-body joints' rest height: the forelimbs' and, with hip_height 0,
  // the hind limbs' too, so it rests level. Another hip height pitches the torso, and the
  // limbs with it, so their feet then start a little off the ground and settle.
  const MobilizedBody torso = model.torso;
  const double front_height = limb.restHeight(front);
  const double hind_height = limb.restHeight(hind);
  m.finalize([&](State& s) {
    const double pitch = std::asin((front_height - hind_height) / spec.torso_length);
    torso.setQToFitTransform(s, Transform(Rotation(pitch, ZAxis),
                                          Vec3(0, (front_height + hind_height) / 2, 0)));
  });
  return model;
}

}  // namespace gaitforge
