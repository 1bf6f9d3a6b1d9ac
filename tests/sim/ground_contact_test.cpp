// The sphere-ground contact (sim/ground_contact.h) against closed forms: Hertz depth under a
// weight, no creep under a tangential load below the friction limit (where Simbody's Stribeck
// friction creeps), Coulomb sliding beyond it, rolling without resistance, and every joule
// accounted for.
#include "gaitforge/sim/ground_contact.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gaitforge/core/error.h"
#include "gaitforge/sim/simulation.h"

namespace gaitforge {
namespace {

using namespace SimTK;

constexpr double kMass = 1.0, kRadius = 0.02, kG = 9.81;

ContactSpec springContact() {
  ContactSpec c;
  c.model = ContactModel::FrictionSpring;
  c.material.stiffness = 1e7;
  c.material.dissipation = 2.0;
  c.material.friction_static = 0.8;
  c.material.friction_dynamic = 0.6;
  c.material.tangential_stiffness = 2e4;
  c.material.tangential_damping = 2 * std::sqrt(2e4 * kMass);  // critical for the ball
  return c;
}

struct Ball {
  std::unique_ptr<Mechanism> m;
  MobilizedBody body;
};

// A solid ball of kMass and kRadius resting on the ground (its lowest point at y = 0), free to
// translate only (no rotation) or, with `free`, to roll too; `push` is a constant horizontal
// force on its centre, N.
Ball ball(const ContactSpec& contact, bool free, double push = 0.0, double height = 0.0) {
  Ball b;
  b.m = std::make_unique<Mechanism>(contact);
  const Body::Rigid body(MassProperties(kMass, Vec3(0), UnitInertia::sphere(kRadius)));
  if (free)
    b.body = MobilizedBody::Free(b.m->matter.Ground(), Transform(), body, Transform());
  else
    b.body = MobilizedBody::Translation(b.m->matter.Ground(), Transform(), body, Transform());
  b.m->addGroundSphere(b.body, Vec3(0), kRadius, contact.material);
  if (push != 0.0) Force::ConstantForce(b.m->forces, b.body, Vec3(0), Vec3(push, 0, 0));
  const MobilizedBody body_handle = b.body;
  b.m->finalize([&](State& s) {
    body_handle.setQToFitTranslation(s, Vec3(0, kRadius + height, 0));
  });
  return b;
}

IntegratorSettings accurate() {
  IntegratorSettings s;
  s.accuracy = 1e-6;
  return s;
}

// Simulated for t s; `end` receives the final state, realized to Velocity.
Vec3 centreAt(const Ball& b, double t, SimTK::State* end = nullptr) {
  SimTK::State own;
  SimTK::State& state = end ? *end : own;
  const SimulationStatus status = simulate(*b.m, t, accurate(), {}, &state);
  EXPECT_FALSE(status.failed()) << status.failure;
  b.m->system.realize(state, Stage::Velocity);
  return b.body.getBodyOriginLocation(state);
}

TEST(GroundContact, RestsAtTheHertzDepthOfItsWeight) {
  const Ball b = ball(springContact(), false);
  State end;
  const Vec3 centre = centreAt(b, 1.0, &end);
  // k d^(3/2) = m g with k = 4/3 E sqrt(r).
  const double k = 4.0 / 3.0 * 1e7 * std::sqrt(kRadius);
  const double depth = std::pow(kMass * kG / k, 2.0 / 3.0);
  EXPECT_NEAR(kRadius - centre[1], depth, 1e-3 * depth);
  EXPECT_NEAR(b.m->ground.normalForce(end, 0), kMass * kG, 1e-3);
  // Stored: 2/5 k d^(5/2).
  EXPECT_NEAR(b.m->ground.storedEnergy(end), 0.4 * k * std::pow(depth, 2.5), 1e-6);
}

// Half the static limit pushes the ball: it deflects the friction spring F / k_t and then holds,
// however long it is pushed.
TEST(GroundContact, ATangentialLoadBelowTheLimitHoldsWithoutCreep) {
  const double push = 0.4 * kMass * kG;
  const Ball b = ball(springContact(), false, push);
  State at1, at3;
  const Vec3 one = centreAt(b, 1.0, &at1);
  const Vec3 three = centreAt(b, 3.0, &at3);
  // (It slid a little while it settled into the ground, its normal force still small.)
  EXPECT_NEAR(b.m->ground.deflection(at1, 0)[0], push / 2e4, 1e-7);  // the spring's deflection
  EXPECT_LT(std::abs(three[0] - one[0]), 1e-7);  // no creep in 2 s
  EXPECT_NEAR(b.m->ground.frictionForce(at3, 0)[0], -push, 1e-6);

  // Simbody's Stribeck friction under the same load creeps at about push * v_t / (mu N).
  ContactSpec compliant = springContact();
  compliant.model = ContactModel::SimbodyCompliant;
  compliant.transition_speed = 0.03;
  const Ball creeping = ball(compliant, false, push);
  const double creep = centreAt(creeping, 3.0)[0] - centreAt(creeping, 1.0)[0];
  EXPECT_GT(creep / 2.0, 1e-3);  // more than 1 mm/s
}

// Beyond the limit it slides: F - mu_d m g accelerates it.
TEST(GroundContact, ALoadBeyondTheLimitSlidesAtTheDynamicCoefficient) {
  const double push = 1.0 * kMass * kG;
  const Ball b = ball(springContact(), false, push);
  State at1, at2;
  centreAt(b, 1.0, &at1);
  centreAt(b, 2.0, &at2);
  const double v1 = b.body.getBodyOriginVelocity(at1)[0];
  const double v2 = b.body.getBodyOriginVelocity(at2)[0];
  EXPECT_NEAR(v2 - v1, (push - 0.6 * kMass * kG) / kMass, 1e-3);
  EXPECT_NEAR(b.m->ground.frictionForce(at2, 0)[0], -0.6 * kMass * kG, 1e-3);
}

// A trial's friction (setFrictionScale) scales the sliding coefficient: half of 0.6.
TEST(GroundContact, AScaledFrictionSlidesAtTheScaledCoefficient) {
  const double push = 1.0 * kMass * kG;
  const Ball b = ball(springContact(), false, push);
  b.m->ground.setFrictionScale(0.5);
  State at1, at2;
  centreAt(b, 1.0, &at1);
  centreAt(b, 2.0, &at2);
  const double v1 = b.body.getBodyOriginVelocity(at1)[0];
  const double v2 = b.body.getBodyOriginVelocity(at2)[0];
  EXPECT_NEAR(v2 - v1, (push - 0.3 * kMass * kG) / kMass, 1e-3);
  EXPECT_THROW(b.m->ground.setFrictionScale(0.0), Error);
}

// On a bump's crest the ground is `height` higher: the ball rests at the Hertz depth below it.
TEST(GroundContact, ABallOnABumpRestsOnItsCrest) {
  const Ball flat = ball(springContact(), false);
  const double flat_y = centreAt(flat, 1.0)[1];
  const Ball b = ball(springContact(), false, 0.0, 0.01);
  b.m->ground.setRidges({{-0.1, 0.2, 0.01}});  // crest at x = 0
  EXPECT_NEAR(b.m->ground.groundHeight(0.0), 0.01, 1e-12);
  EXPECT_NEAR(b.m->ground.groundHeight(-0.05), 0.005, 1e-12);  // half way up: 1 - cos = 1
  EXPECT_EQ(b.m->ground.groundHeight(0.2), 0.0);
  EXPECT_NEAR(centreAt(b, 1.0)[1], flat_y + 0.01, 1e-7);
}

// A ball rolling without slipping strains no friction spring: it keeps its speed (a spring
// anchored to the ground under the centre would brake it).
TEST(GroundContact, ARollingBallKeepsItsSpeed) {
  const Ball b = ball(springContact(), true);
  State start = b.m->initialState();
  const double v = 0.5;
  b.body.setUToFitLinearVelocity(start, Vec3(v, 0, 0));
  b.body.setUToFitAngularVelocity(start, Vec3(0, 0, -v / kRadius));  // rolls along +x
  b.m->setInitialState(start);
  // Sinking into the ground it first settles on its rolling radius r - d/2 (v and w trade a
  // little momentum, d / 2r < 1 %); from then on nothing slows it.
  State half, later;
  centreAt(b, 0.5, &half);
  centreAt(b, 1.5, &later);
  const double v_half = b.body.getBodyOriginVelocity(half)[0];
  EXPECT_NEAR(v_half, v, 0.01 * v);
  EXPECT_NEAR(b.body.getBodyOriginVelocity(later)[0], v_half, 1e-5 * v);
  EXPECT_LT(b.m->ground.deflection(later, 0).norm(), 1e-6);
}

// Dropped from 5 cm it bounces and settles: kinetic + gravitational + stored + dissipated
// energy stays what it was at the start.
TEST(GroundContact, EveryJouleOfABounceIsStoredOrDissipated) {
  const Ball b = ball(springContact(), true, 0.0, 0.05);
  State start = b.m->initialState();
  b.body.setUToFitLinearVelocity(start, Vec3(0.3, 0, 0));  // lands sliding
  b.m->setInitialState(start);
  const MultibodySystem& system = b.m->system;
  system.realize(start, Stage::Velocity);
  const double total0 = system.calcEnergy(start);
  State end;
  centreAt(b, 1.0, &end);
  const double dissipated = b.m->contactDissipatedEnergy(end);
  EXPECT_GT(dissipated, 0.1);  // the bounce and the sliding lost energy
  EXPECT_NEAR(system.calcEnergy(end) + dissipated, total0, 1e-4 * total0);
}

}  // namespace
}  // namespace gaitforge
