// The forelimb and the models built from it: rest geometry against values worked out by hand
// from the spec's defaults, masses, inertias against Table 4.1, and the cart's rolling.
#include <cmath>

#include <gtest/gtest.h>

#include "gaitforge/core/error.h"
#include "gaitforge/model/forelimb_cart.h"
#include "gaitforge/model/single_forelimb.h"
#include "gaitforge/sim/recorder.h"
#include "gaitforge/sim/simulation.h"
#include "expect_vec3.h"

namespace gaitforge {
namespace {

using SimTK::Vec3;

// By hand, defaults: l = 0.115, d = 0.06 -> sagittal p = sqrt(0.115^2 - 0.06^2) = 0.0981071;
// theta = 54.7 deg (cos 0.5778576, sin 0.8161376); links 0.1 m at 70 deg from the vertical
// (sin 0.9396926, cos 0.3420201); spring 0.02 m; foot radius 0.015 m.
// A->B = (0.0566925, -0.0800689, 0.06); B->C = (0.0939693, -0.0342020, 0) (forward);
// C->E = (-0.0939693, -0.0342020, 0) (back); E->foot = (-0.0187939, -0.0068404, 0);
// rest height of A = 0.0800689 + 2 * 0.0342020 + 0.0068404 + 0.015 = 0.1703133.
TEST(SingleForelimb, RestGeometryMatchesHandComputedPositions) {
  const ForelimbSpec spec;
  EXPECT_NEAR(spec.restHeight(), 0.1703133, 1e-6);
  SingleForelimb model = buildSingleForelimb(spec);
  const SimTK::State& s = model.mechanism->initialState();
  const Forelimb& limb = model.limb;
  const Vec3 A(0, 0.1703133, 0);
  const Vec3 B = A + Vec3(0.0566925, -0.0800689, 0.06);
  const Vec3 C = B + Vec3(0.0939693, -0.0342020, 0);
  const Vec3 E = C + Vec3(-0.0939693, -0.0342020, 0);
  const Vec3 foot = E + Vec3(-0.0187939, -0.0068404, 0);
  expectNear(limb.jointA(s), A, 1e-6);
  expectNear(limb.jointB(s), B, 1e-6);
  expectNear(limb.jointC(s), C, 1e-6);
  expectNear(limb.forearmEnd(s), E, 1e-6);
  expectNear(limb.footCentre(s), foot, 1e-6);
  EXPECT_NEAR(limb.footCentre(s)[1] - spec.foot_radius, 0.0, 1e-6);  // resting on the ground
}

TEST(SingleForelimb, RecorderDrawsEachLinkFromJointToJoint) {
  // The stick-figure columns: the humerus shape runs from the shoulder B to the elbow C.
  SingleForelimb model = buildSingleForelimb(ForelimbSpec{});
  const SimTK::State& s = model.mechanism->initialState();
  Recorder recorder(*model.mechanism);
  recorder.onSample(s);
  std::string humerus;
  for (const auto& shape : model.mechanism->shapes)
    if (shape.name.find("humerus") != std::string::npos) humerus = shape.name;
  ASSERT_FALSE(humerus.empty());
  const Vec3 B = model.limb.jointB(s), C = model.limb.jointC(s);
  auto at = [&](const std::string& end) {
    return Vec3(recorder.channel(humerus + end + "_x_m")[0], recorder.channel(humerus + end + "_y_m")[0],
                recorder.channel(humerus + end + "_z_m")[0]);
  };
  const Vec3 from = at("_from"), to = at("_to");
  // Which end is "from" depends on the box's axis sign; the segment is B-C either way.
  const bool forward = (from - B).norm() < (from - C).norm();
  expectNear(forward ? from : to, B, 1e-9);
  expectNear(forward ? to : from, C, 1e-9);
  const Vec3 foot = model.limb.footCentre(s);
  const std::string foot_name = model.mechanism->feet.at(0).name;
  EXPECT_NEAR(recorder.channel(foot_name + "_x_m")[0], foot[0], 1e-12);
  EXPECT_NEAR(recorder.channel(foot_name + "_y_m")[0], foot[1], 1e-12);
  // The suspension runs from the forearm's end E to the foot's centre.
  const std::string spring = model.mechanism->springs.at(0).name;
  auto point = [&](const std::string& prefix) {
    return Vec3(recorder.channel(prefix + "_x_m")[0], recorder.channel(prefix + "_y_m")[0],
                recorder.channel(prefix + "_z_m")[0]);
  };
  expectNear(point(spring + "_top"), model.limb.forearmEnd(s), 1e-9);
  expectNear(point(spring + "_bottom"), foot, 1e-9);
}

TEST(SingleForelimb, MassIsTheLimbsOwn) {
  SingleForelimb model = buildSingleForelimb(ForelimbSpec{});
  // 3 links of 0.25 kg (Table 3.1) and a 0.2 kg foot; the support is massless.
  EXPECT_NEAR(model.mechanism->matter.calcSystemMass(model.mechanism->initialState()), 0.95,
              1e-12);
}

// Table 4.1, cuboid: about the link's axis m (w^2 + d^2) / 12, across it m (L^2 + d^2) / 12.
TEST(Forelimb, LinkInertiaIsTable41Cuboid) {
  const ForelimbSpec spec;
  SingleForelimb model = buildSingleForelimb(spec);
  const SimTK::MassProperties mp = model.limb.humerus.getBodyMassProperties(
      model.mechanism->initialState());
  EXPECT_NEAR(mp.getMass(), 0.25, 1e-15);
  const Vec3 axis = model.limb.p_humerus_C / model.limb.p_humerus_C.norm();
  expectNear(mp.getMassCenter(), model.limb.p_humerus_C / 2, 1e-15);
  const SimTK::Inertia central = mp.calcCentralInertia();
  const SimTK::Mat33 I = central.toMat33();
  const double along = ~axis * (I * axis);
  const Vec3 across_axis(0, 0, 1);  // the pitch axis is perpendicular to the link
  const double across = ~across_axis * (I * across_axis);
  EXPECT_NEAR(along, 0.25 * (0.01 * 0.01 + 0.01 * 0.01) / 12, 1e-12);  // 4.1667e-6
  EXPECT_NEAR(across, 0.25 * (0.1 * 0.1 + 0.01 * 0.01) / 12, 1e-12);   // 2.1042e-4
}

TEST(Forelimb, InvalidSpecsAreRefused) {
  ForelimbSpec spec;
  spec.humerus_length = 0;
  EXPECT_THROW(buildSingleForelimb(spec), Error);
  spec = ForelimbSpec{};
  spec.forearm_mass = -1;
  EXPECT_THROW(buildSingleForelimb(spec), Error);
  for (double slant : {0.0, 90.0, -10.0, 120.0}) {
    spec = ForelimbSpec{};
    spec.slant_deg = slant;
    EXPECT_THROW(buildSingleForelimb(spec), Error) << slant;
  }
  spec = ForelimbSpec{};
  spec.scapula_length = 0.05;  // shorter than its own lateral offset of 0.06 m
  EXPECT_THROW(buildSingleForelimb(spec), Error);
}

TEST(ForelimbCart, MassesAndWheelInertia) {
  const ForelimbCartSpec spec;
  ForelimbCart model = buildForelimbCart(spec);
  const SimTK::State& s = model.mechanism->initialState();
  // Cart 2 kg (0.4 body + 4 x 0.4 wheels) and the front 2 kg (girdle 0.4 + 2 x 0.8 limbs).
  EXPECT_NEAR(model.mechanism->matter.calcSystemMass(s), 4.0, 1e-12);
  EXPECT_NEAR(spec.totalMass(), 4.0, 1e-12);
  // Table 4.1, cylinder of 0.4 kg, r = 0.02, h = 0.01: axial m r^2 / 2 = 8e-5,
  // across m (3 r^2 + h^2) / 12 = 4.3333e-5.
  const SimTK::Inertia I = model.wheels[0].getBodyMassProperties(s).calcCentralInertia();
  EXPECT_NEAR(I.getMoments()[2], 8e-5, 1e-15);
  EXPECT_NEAR(I.getMoments()[0], 0.4 * (3 * 0.0004 + 0.0001) / 12, 1e-15);
  // At rest the wheels and feet stand on the ground and the limbs mirror each other.
  for (const auto& wheel : model.wheels) EXPECT_NEAR(wheel.getBodyOriginLocation(s)[1], 0.02, 1e-12);
  const Vec3 left = model.left.footCentre(s), right = model.right.footCentre(s);
  EXPECT_NEAR(left[1], spec.limb.foot_radius, 1e-9);
  EXPECT_NEAR(left[0], right[0], 1e-12);
  EXPECT_NEAR(left[2], -right[2], 1e-12);
  EXPECT_NEAR(right[2], spec.girdle_width / 2 + spec.limb.lateral_offset, 1e-12);
}

// The limbs lifted: a hinge 0.1 m higher holds the front off the ground, and a short torso
// puts the front's weight over the cart so that it does not tip forward.
ForelimbCart liftedCart() {
  ForelimbCartSpec spec;
  spec.torso_length = 0.01;
  spec.hinge_height = spec.limb.restHeight() + 0.1;
  return buildForelimbCart(spec);
}

// Locks the hinge level so that only the wheels touch the ground.
SimTK::State liftedStart(const ForelimbCart& model) {
  SimTK::State s = model.mechanism->initialState();
  model.girdle.lockAt(s, 0.0, SimTK::Motion::Position);
  model.mechanism->system.realize(s, SimTK::Stage::Position);
  return s;
}

// The cart's forward position at the output samples (every 0.1 s) of a simulation.
std::vector<double> cartPositions(const ForelimbCart& model, double duration) {
  IntegratorSettings settings;
  settings.accuracy = 1e-5;
  settings.output_rate_hz = 10;
  struct Sampler : SimulationObserver {
    const ForelimbCart& m;
    explicit Sampler(const ForelimbCart& m) : m(m) {}
    std::vector<double> x;
    void onSample(const SimTK::State& s) override { x.push_back(m.cart.getBodyOriginLocation(s)[0]); }
    bool wantsSamples() const override { return true; }
  } sampler(model);
  const SimulationStatus status = simulate(*model.mechanism, duration, settings, {&sampler});
  EXPECT_EQ(status.outcome, SimulationOutcome::Completed) << status.failure;
  return sampler.x;
}

TEST(ForelimbCart, PassiveCartRollsFreely) {
  ForelimbCart model = liftedCart();
  SimTK::State s = liftedStart(model);
  const double v = 0.1, r = 0.02;
  model.cart.setUToFitLinearVelocity(s, Vec3(v, 0, 0));
  for (const auto& wheel : model.wheels) wheel.setOneU(s, SimTK::MobilizerUIndex(0), v / r);
  model.mechanism->setInitialState(s);
  // Without a drive the cart keeps its speed: the mean speed over the second after the wheels
  // have settled (0.3 s) is within 1 % of the initial one.
  const std::vector<double> x = cartPositions(model, 1.3);
  ASSERT_EQ(x.size(), 14u);
  EXPECT_NEAR(x[13] - x[3], v * 1.0, 0.01 * v);
}

TEST(ForelimbCart, DrivenCartRollsAtWheelSpeedTimesRadius) {
  ForelimbCart model = liftedCart();
  SimTK::State s = liftedStart(model);
  model.setWheelsDriven(s, 3.5);
  model.mechanism->setInitialState(s);
  // After the 0.2 s ramp, the mean speed is within 1 %: the wheels' small sinking into the
  // ground shortens the rolling radius a little.
  const std::vector<double> x = cartPositions(model, 1.5);
  ASSERT_EQ(x.size(), 16u);
  EXPECT_NEAR((x[15] - x[5]) / 1.0, 3.5 * 0.02, 0.01 * 0.07);
}

}  // namespace
}  // namespace gaitforge
