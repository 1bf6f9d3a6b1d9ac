// The quadruped (thesis chapter 6): the hind limbs' rest posture against eq. 6.1-6.3 worked out
// by hand, the built model's geometry, mass and mirror symmetry, and its rest on four feet.
#include <cmath>

#include <gtest/gtest.h>

#include "gaitforge/core/error.h"
#include "gaitforge/functions/sine_speed.h"
#include "gaitforge/model/quadruped.h"
#include "gaitforge/sim/simulation.h"
#include "expect_vec3.h"

namespace gaitforge {
namespace {

using SimTK::Vec3;

// By hand from the defaults (doc/models.md): p = sqrt(0.115^2 - 0.06^2) = 0.0981071 and the
// forelimbs' rest height h = 0.1703133 (tests/model/forelimb_test.cpp).
// Eq. 6.1: C1 = (p cos 54.7 / 2, -p sin 54.7 / 2) below O, a = p / 2 = 0.0490535,
// theta_1 = atan(0.0283463 / 0.0400344) = 35.3 deg, theta_2 = 15.3 deg;
// shoulder = 2 a (sin 15.3, -cos 15.3) from O = (0.0258878, -0.0946299), at height 0.0756834.
// Eq. 6.2: y_elbow = 0.015 + (0.1 + 0.02) cos 10 = 0.1331769.
// Eq. 6.3: theta_shoulder = asin((0.1331769 - 0.0756834) / 0.1) = 35.0951 deg,
// x_elbow = 0.0258878 - 0.1 cos 35.0951 = -0.0559321;
// C4 = (-0.0559321 + 0.05 sin 10, 0.1331769 - 0.05 cos 10) = (-0.0472497, 0.0839365);
// foot centre = (-0.0559321 + 0.12 sin 10, 0.1331769 - 0.12 cos 10) = (-0.0350943, 0.015).
TEST(HindRestPosture, MatchesEquations61To63ByHand) {
  const ForelimbSpec limb;
  const HindRestPosture r = hindRestPosture(limb, 0.1703133);
  EXPECT_NEAR(r.a, 0.0490535, 1e-6);
  EXPECT_NEAR(r.theta_1_deg, 35.3, 1e-6);
  EXPECT_NEAR(r.theta_2_deg, 15.3, 1e-6);
  EXPECT_NEAR(r.c2.x, 0.0129439, 1e-6);
  EXPECT_NEAR(r.shoulder.x, 0.0258878, 1e-6);
  EXPECT_NEAR(r.shoulder.y, 0.0756834, 1e-6);
  EXPECT_NEAR(r.elbow.y, 0.1331769, 1e-6);
  EXPECT_NEAR(r.theta_shoulder_deg, 35.0951, 1e-4);
  EXPECT_NEAR(r.elbow.x, -0.0559321, 1e-6);
  EXPECT_NEAR(r.c3.x, (0.0258878 - 0.0559321) / 2, 1e-6);
  EXPECT_NEAR(r.c4.x, -0.0472497, 1e-6);
  EXPECT_NEAR(r.c4.y, 0.0839365, 1e-6);
  EXPECT_NEAR(r.compliance.x, -0.0350943, 1e-6);
  EXPECT_NEAR(r.compliance.y, limb.foot_radius, 1e-6);  // the foot rests on the ground
  // The same chain as link directions closes at the hip's height.
  EXPECT_NEAR(limb.restHeight(r.posture), 0.1703133, 1e-6);
}

TEST(HindRestPosture, RefusesAHipTheLimbCannotReachDownFrom) {
  // At 0.4 m the shoulder is 0.305 m up and the elbow 0.133 m: 0.17 m apart, the link is 0.1 m.
  EXPECT_THROW(hindRestPosture(ForelimbSpec{}, 0.4), Error);
  EXPECT_THROW(hindRestPosture(ForelimbSpec{}, -0.1), Error);
}

TEST(Quadruped, RestGeometryMassAndJoints) {
  const QuadrupedSpec spec;
  // A 0.2 kg torso and four limbs of three 0.25 kg links and a 0.2 kg foot: 4 kg, as the two
  // fronts on the cart weighed together (doc/models.md).
  EXPECT_NEAR(spec.totalMass(), 0.2 + 4 * (3 * 0.25 + 0.2), 1e-12);
  Quadruped q = buildQuadruped(spec);
  const SimTK::State& s = q.mechanism->initialState();
  EXPECT_NEAR(q.mechanism->matter.calcSystemMass(s), 4.0, 1e-12);
  // 4 x (roll-pitch-yaw scapula, shoulder, elbow): 12 driven joints, 20 mobilities.
  int mobilities = 0;
  for (const auto& joint : q.mechanism->joints) mobilities += joint.motion->mobilities();
  EXPECT_EQ(q.mechanism->joints.size(), 12u);
  EXPECT_EQ(mobilities, 20);
  EXPECT_EQ(q.mechanism->feet.size(), 4u);

  const double h = 0.1703133;
  // Front right: the forelimb of tests/model/forelimb_test.cpp at (0.15, h, 0.05).
  const Vec3 A(0.15, h, 0.05);
  expectNear(q.frontRight().jointA(s), A, 1e-6);
  expectNear(q.frontRight().jointB(s), A + Vec3(0.0566925, -0.0800689, 0.06), 1e-6);
  // Hind right: eq. 6.1-6.3 above, from O = (-0.15, h, 0.05), B offset outboard by d.
  const Vec3 O(-0.15, h, 0.05);
  expectNear(q.hindRight().jointA(s), O, 1e-6);
  expectNear(q.hindRight().jointB(s), Vec3(-0.15 + 0.0258878, 0.0756834, 0.11), 1e-6);
  expectNear(q.hindRight().jointC(s), Vec3(-0.15 - 0.0559321, 0.1331769, 0.11), 1e-6);
  expectNear(q.hindRight().footCentre(s), Vec3(-0.15 - 0.0350943, 0.015, 0.11), 1e-6);
  for (const Forelimb& limb : q.legs)
    EXPECT_NEAR(limb.footCentre(s)[1], spec.limb().foot_radius, 1e-6) << limb.name;
  EXPECT_NEAR(q.frontHeight(s) - q.hindHeight(s), 0.0, 1e-9);  // level
}

TEST(Quadruped, LeftIsTheMirrorImageOfRightWhileMoving) {
  // Mirrored joint functions (roll and yaw are mirrored by the joint frames, so equal values
  // are mirror motions) must give mirrored positions: z negated, x and y equal.
  Quadruped q = buildQuadruped(QuadrupedSpec{});
  Mechanism& m = *q.mechanism;
  for (auto& joint : m.joints)
    for (int i = 0; i < joint.motion->mobilities(); ++i)
      joint.motion->setFunction(i, std::make_unique<SineSpeed>(0.5 + 0.1 * i, 5.0, 0.0));
  SimTK::State end;
  const SimulationStatus status = simulate(m, 0.5, IntegratorSettings{}, {}, &end);
  ASSERT_FALSE(status.failed()) << status.failure;
  m.system.realize(end, SimTK::Stage::Position);
  const auto mirrored = [](const Vec3& v) { return Vec3(v[0], v[1], -v[2]); };
  const std::pair<const Forelimb*, const Forelimb*> pairs[] = {
      {&q.frontLeft(), &q.frontRight()}, {&q.hindLeft(), &q.hindRight()}};
  for (const auto& [left, right] : pairs) {
    expectNear(left->jointB(end), mirrored(right->jointB(end)), 1e-6);
    expectNear(left->jointC(end), mirrored(right->jointC(end)), 1e-6);
    expectNear(left->footCentre(end), mirrored(right->footCentre(end)), 1e-6);
  }
  // And the motion was real: the feet moved.
  const SimTK::State& s0 = m.initialState();
  EXPECT_GT((q.hindRight().footCentre(end) - q.hindRight().footCentre(s0)).norm(), 0.01);
}

TEST(Quadruped, RestsOnFourFeetWithoutSliding) {
  // Joints held (zero speed): the rigid posture settles onto its springs and feet and stays.
  Quadruped q = buildQuadruped(QuadrupedSpec{});
  const Mechanism& m = *q.mechanism;
  SimTK::State end;
  const SimulationStatus status = simulate(m, 1.0, IntegratorSettings{}, {}, &end);
  ASSERT_FALSE(status.failed()) << status.failure;
  m.system.realize(end, SimTK::Stage::Velocity);
  const SimTK::State& s0 = m.initialState();
  for (const Forelimb& limb : q.legs) {
    const Vec3 slide = limb.footCentre(end) - limb.footCentre(s0);
    EXPECT_LT(std::hypot(slide[0], slide[2]), 1e-3) << limb.name;
  }
  EXPECT_LT(q.torso.getBodyOriginVelocity(end).norm(), 1e-3);
  // Level within a degree: front and hind sink alike.
  EXPECT_LT(std::abs(q.frontHeight(end) - q.hindHeight(end)), 0.3 * SimTK::Pi / 180);
}

// The foot and contact model's acceptance (doc/models.md, "Feet and contact"): standing on its
// four feet, joints held and no motor doing work, no foot sinks more than 1 mm into the ground,
// and none creeps more than 1 mm per second once it has settled.
TEST(Quadruped, StandingFeetSinkLessThanAMillimetreAndDoNotCreep) {
  Quadruped q = buildQuadruped(QuadrupedSpec{});
  const Mechanism& m = *q.mechanism;
  SimTK::State settled, later;
  IntegratorSettings accurate;
  accurate.accuracy = 1e-6;
  ASSERT_FALSE(simulate(m, 1.0, accurate, {}, &settled).failed());
  ASSERT_FALSE(simulate(m, 3.0, accurate, {}, &later).failed());
  m.system.realize(settled, SimTK::Stage::Velocity);
  m.system.realize(later, SimTK::Stage::Velocity);
  double weight_carried = 0.0;
  for (const Forelimb& limb : q.legs) {
    const Foot& foot = m.feet[static_cast<std::size_t>(limb.foot_index)];
    EXPECT_LT(-foot.heightAboveGround(later), 1e-3) << limb.name;  // sunk < 1 mm
    EXPECT_GT(-foot.heightAboveGround(later), 0.0) << limb.name;   // and standing on it
    const Vec3 creep = limb.footCentre(later) - limb.footCentre(settled);
    EXPECT_LT(std::hypot(creep[0], creep[2]) / 2.0, 1e-3) << limb.name;  // m per s
    weight_carried += m.ground.normalForce(later, static_cast<std::size_t>(limb.foot_index));
  }
  // The feet carry the whole weight.
  EXPECT_NEAR(weight_carried, QuadrupedSpec{}.totalMass() * 9.81, 1e-3);
}

TEST(Quadruped, RefusesInvalidSpecs) {
  QuadrupedSpec spec;
  spec.body.torso_mass = -1;
  EXPECT_THROW(buildQuadruped(spec), Error);
  spec = QuadrupedSpec{};
  spec.body.legs[2].limb.slant_deg = 95;
  EXPECT_THROW(buildQuadruped(spec), Error);
  spec = QuadrupedSpec{};
  spec.body.hip_height = 0.4;  // the hind limbs cannot reach the ground
  EXPECT_THROW(buildQuadruped(spec), Error);
}

}  // namespace
}  // namespace gaitforge
