// A push (sim/body_pushes.h) gives a free body exactly its impulse: delta v = J / m along it,
// and nothing outside its interval.
#include "gaitforge/sim/body_pushes.h"

#include <gtest/gtest.h>

#include "gaitforge/core/error.h"
#include "gaitforge/sim/mechanism.h"
#include "gaitforge/sim/simulation.h"

namespace gaitforge {
namespace {

using namespace SimTK;

// With each kind of integrator: Simbody's, CVODE's and ARKODE's (all land a step on the push's
// start, middle and end; a falling free body is smooth enough that any would step over 0.1 s).
class BodyPushesWith : public ::testing::TestWithParam<Integrator> {};

TEST_P(BodyPushesWith, AFreeBodyGainsTheImpulseOverItsMass) {
  Mechanism m;
  const double mass = 2.5;
  MobilizedBody::Free body(m.matter.Ground(), Transform(),
                           Body::Rigid(MassProperties(mass, Vec3(0), UnitInertia::brick(1, 1, 1))),
                           Transform());
  BodyPushes pushes(m, body);
  const Vec3 impulse(0.3, 0.0, -0.2);
  pushes.setPushes({{0.2, 0.1, impulse}});
  EXPECT_EQ(pushes.force(0.19), Vec3(0));
  EXPECT_EQ(pushes.force(0.31), Vec3(0));
  m.finalize([&](State& s) { body.setQToFitTranslation(s, Vec3(0, 10, 0)); });
  IntegratorSettings accurate;
  accurate.integrator = GetParam();
  accurate.accuracy = 1e-8;
  State end;
  ASSERT_FALSE(simulate(m, 0.5, accurate, {}, &end).failed());
  m.system.realize(end, Stage::Velocity);
  const Vec3 v = body.getBodyOriginVelocity(end);
  // To 1e-5 of the change (CVODE's error control is the looser of the two here).
  EXPECT_NEAR(v[0], impulse[0] / mass, 1e-5 * 0.12);
  EXPECT_NEAR(v[2], impulse[2] / mass, 1e-5 * 0.12);
  EXPECT_NEAR(v[1], -9.81 * 0.5, 1e-7);  // gravity alone, vertically
  EXPECT_THROW(pushes.setPushes({{0.0, 0.0, impulse}}), Error);
}

INSTANTIATE_TEST_SUITE_P(Integrators, BodyPushesWith,
                         ::testing::Values(Integrator::RungeKuttaMerson, Integrator::CvodeBdf,
                                           Integrator::ArkodeBs3, Integrator::ArkodeZonneveld4,
                                           Integrator::ArkodeDp5, Integrator::ArkodeRk4),
                         [](const auto& info) { return integratorName(info.param); });

}  // namespace
}  // namespace gaitforge
