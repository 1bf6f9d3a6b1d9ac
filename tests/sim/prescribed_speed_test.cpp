// Speed-controlled joints against closed forms: the angle a prescribed speed integrates to,
// and the torque that holds a link still against gravity.
#include <cmath>

#include <gtest/gtest.h>

#include "gaitforge/functions/sine_speed.h"
#include "gaitforge/functions/smooth_pulse.h"
#include "gaitforge/phase/quadruped/watchers.h"
#include "gaitforge/sim/mechanism.h"
#include "gaitforge/sim/recorder.h"
#include "gaitforge/sim/simulation.h"
#include "gaitforge/sim/work_meter.h"

namespace gaitforge {
namespace {

using namespace SimTK;

constexpr double kG = 9.81;

// One rigid link on a pin about Z at the origin, its centre of mass `com` from the pin.
std::unique_ptr<Mechanism> pinnedLink(double mass, Vec3 com, double q0) {
  auto m = std::make_unique<Mechanism>();
  MobilizedBody::Pin link(m->matter.Ground(), Transform(),
                          Body::Rigid(MassProperties(mass, com, UnitInertia::pointMassAt(com))),
                          Transform());
  m->joints.push_back({"pin", link, addPrescribedSpeed(link, 1), {"pitch"}});
  m->finalize([&](State& s) { link.setOneQ(s, MobilizerQIndex(0), q0); });
  return m;
}

TEST(PrescribedSpeed, SineSpeedIntegratesToTheAnalyticAngle) {
  const double q0 = 0.3;
  auto m = pinnedLink(1.0, Vec3(0.2, 0, 0), q0);
  const SineSpeed speed(1.5, 2.0, 0.4);
  m->joints[0].motion->setFunction(0, speed.clone());
  Recorder recorder(*m);
  IntegratorSettings settings;
  settings.accuracy = 1e-9;
  settings.output_rate_hz = 50;
  const auto status = simulate(*m, 3.0, settings, {&recorder});
  ASSERT_EQ(status.outcome, SimulationOutcome::Completed);

  const auto t = recorder.channel("time_s");
  const auto q = recorder.channel("pin_pitch_angle_rad");
  const auto u = recorder.channel("pin_pitch_speed_rad_s");
  ASSERT_EQ(t.size(), 151u);
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(q[i], q0 + speed.integral(t[i]), 1e-7) << "t = " << t[i];
    EXPECT_NEAR(u[i], speed.value(t[i]), 1e-12) << "t = " << t[i];
  }
}

TEST(PrescribedSpeed, SmoothPulseTurnsTheJointByItsArea) {
  auto m = pinnedLink(1.0, Vec3(0.2, 0, 0), 0.0);
  m->joints[0].motion->setFunction(0, std::make_unique<SmoothPulse>(0.8, 0.2, 0.7));
  Recorder recorder(*m);
  IntegratorSettings settings;
  settings.accuracy = 1e-9;
  simulate(*m, 1.5, settings, {&recorder});
  // After the pulse (t > t1 + t2 = 0.9 s) the joint has turned by amplitude * t2 and stopped.
  EXPECT_NEAR(recorder.channel("pin_pitch_angle_rad").back(), 0.8 * 0.7, 1e-7);
  EXPECT_NEAR(recorder.channel("pin_pitch_speed_rad_s").back(), 0.0, 1e-12);
}

TEST(PrescribedSpeed, HoldingTorqueOfAHorizontalLinkIsMgl) {
  // A 1.5 kg mass 0.4 m along +X: gravity (-Y) turns it clockwise, so the motor holding it
  // at zero speed applies +m g l about +Z.
  const double mass = 1.5, l = 0.4;
  auto m = pinnedLink(mass, Vec3(l, 0, 0), 0.0);
  State s = m->initialState();
  m->system.realize(s, Stage::Acceleration);
  EXPECT_NEAR(appliedJointTorque(s, m->joints[0].mobod, 0), mass * kG * l, 1e-9);

  // Turned by 60 degrees the lever arm is l cos 60.
  m->joints[0].mobod.setOneQ(s, MobilizerQIndex(0), Pi / 3);
  m->system.realize(s, Stage::Acceleration);
  EXPECT_NEAR(appliedJointTorque(s, m->joints[0].mobod, 0), mass * kG * l * 0.5, 1e-9);
  // Hanging straight down (-90 degrees) it needs no torque.
  m->joints[0].mobod.setOneQ(s, MobilizerQIndex(0), -Pi / 2);
  m->system.realize(s, Stage::Acceleration);
  EXPECT_NEAR(appliedJointTorque(s, m->joints[0].mobod, 0), 0.0, 1e-9);
}

TEST(PrescribedSpeed, TorqueAtConstantSpeedIsGravityOnlyAndPowerIsTorqueTimesSpeed) {
  // At constant speed there is no angular acceleration: the torque is m g l cos(q) at every
  // instant and the power torque * speed.
  const double mass = 2.0, l = 0.25, w = 0.9;
  auto m = pinnedLink(mass, Vec3(l, 0, 0), 0.0);
  m->joints[0].motion->setFunction(0, std::make_unique<SineSpeed>(w, 0.0, Pi / 2));
  Recorder recorder(*m);
  WorkMeter meter(*m);
  IntegratorSettings settings;
  settings.accuracy = 1e-9;
  simulate(*m, 2.0, settings, {&recorder, &meter});
  const auto q = recorder.channel("pin_pitch_angle_rad");
  const auto tau = recorder.channel("pin_pitch_torque_Nm");
  const auto power = recorder.channel("pin_pitch_power_W");
  for (std::size_t i = 0; i < q.size(); ++i) {
    EXPECT_NEAR(tau[i], mass * kG * l * std::cos(q[i]), 1e-7);
    EXPECT_NEAR(power[i], tau[i] * w, 1e-7);
  }
  // The work done lifting the mass equals its gain in potential energy. Work is integrated
  // with the trapezoid rule over pieces of at most one output interval (10 ms), whose error
  // here is about h²/12 |P'(T) - P'(0)| = 3e-5 J: the tolerance allows 1e-5 of the work.
  const auto work = recorder.channel("work_J");
  const double lift = mass * kG * l * std::sin(q.back());
  EXPECT_GT(lift, 1.0);
  EXPECT_NEAR(work.back(), lift, 1e-5 * lift);

  // The link passes the vertical at q = pi/2 (t = 1.75 s): the motor lifts it by m g l up to
  // there, then holds it back as it tips over (q = 1.8 at 2 s): negative work m g l (sin 1.8 - 1).
  // The torque peaks at the start (m g l), the power with it (m g l w). The split integrand
  // has a kink where the power changes sign: the tolerance allows 1e-4 of m g l.
  const double mgl = mass * kG * l;
  ASSERT_EQ(recorder.mobilityEnergies().size(), 1u);
  const Recorder::MobilityEnergy& e = recorder.mobilityEnergies()[0];
  EXPECT_EQ(e.name, "pin_pitch");
  EXPECT_NEAR(q.back(), 1.8, 1e-9);
  EXPECT_NEAR(e.positive_work_J, mgl, 1e-4 * mgl);
  EXPECT_NEAR(e.negative_work_J, mgl * (std::sin(1.8) - 1.0), 1e-4 * mgl);
  EXPECT_NEAR(e.energy(), mgl * (2.0 - std::sin(1.8)), 2e-4 * mgl);
  EXPECT_NEAR(e.peak_torque_Nm, mgl, 1e-9);
  EXPECT_NEAR(e.peak_power_W, mgl * w, 1e-9);
  EXPECT_NEAR(recorder.mass(), mass, 1e-12);
  // The meter of the optimizer's runs, over steps alone: the same positive work, to a step.
  EXPECT_NEAR(meter.positiveWorkUpTo(2.0), mgl, 2e-3 * mgl);
  EXPECT_NEAR(meter.positiveWorkUpTo(1.0), mgl * std::sin(w * 1.0), 2e-2 * mgl);
  EXPECT_NEAR(meter.mass(), mass, 1e-12);
  EXPECT_NEAR(recorder.gravity(), kG, 1e-12);
}

// A torque limit on a speed-controlled joint: a link lowered at constant speed w from the
// vertical needs m g l cos(q), rising from 0; the monitor stops the run at the first step past
// the limit L, at q = acos(L / m g l), t = (pi/2 - acos(L / m g l)) / w, to one step.
TEST(TorqueLimitMonitor, StopsWhereTheHoldingTorqueFirstExceedsTheLimit) {
  const double mass = 1.0, l = 0.3, w = 0.8, limit = 2.0;
  auto m = pinnedLink(mass, Vec3(l, 0, 0), Pi / 2);
  m->joints[0].motion->setFunction(0, std::make_unique<SineSpeed>(-w, 0.0, Pi / 2));
  TorqueLimitMonitor monitor(*m, limit, true);
  IntegratorSettings settings;
  settings.accuracy = 1e-6;
  settings.fixed_step = 1e-3;
  const SimulationStatus status = simulate(*m, 3.0, settings, {&monitor});
  ASSERT_TRUE(monitor.exceeded());
  EXPECT_EQ(status.outcome, SimulationOutcome::Terminated);
  const double expected = (Pi / 2 - std::acos(limit / (mass * kG * l))) / w;
  EXPECT_GE(monitor.exceededTime(), expected - 1e-9);
  EXPECT_LT(monitor.exceededTime(), expected + 2e-3);
  EXPECT_EQ(monitor.joint(), "pin_pitch");
  // A limit above m g l is never reached.
  TorqueLimitMonitor high(*m, 1.01 * mass * kG * l, true);
  simulate(*m, 1.9, settings, {&high});
  EXPECT_FALSE(high.exceeded());
}

}  // namespace
}  // namespace gaitforge
