// The simulation loop: output samples, early termination, and failures that are reported
// instead of thrown.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "gaitforge/functions/sine_speed.h"
#include "gaitforge/sim/recorder.h"
#include "gaitforge/sim/simulation.h"

namespace gaitforge {
namespace {

using namespace SimTK;

// A free pendulum (no motion) on a pin: a passive system with a closed-form small-angle period.
std::unique_ptr<Mechanism> pendulum(double length, double q0, bool driven) {
  auto m = std::make_unique<Mechanism>();
  const Vec3 com(0, -length, 0);
  MobilizedBody::Pin bob(m->matter.Ground(), Transform(),
                         Body::Rigid(MassProperties(1.0, com, UnitInertia::pointMassAt(com))),
                         Transform());
  if (driven) m->joints.push_back({"pin", bob, addPrescribedSpeed(bob, 1), {"pitch"}});
  m->finalize([&](State& s) { bob.setOneQ(s, MobilizerQIndex(0), q0); });
  return m;
}

// Speed that turns into NaN after t = 0.5 s, as a broken joint function would.
class NanAfterHalfSecond : public JointFunction {
 public:
  double value(double t) const override {
    return t > 0.5 ? std::numeric_limits<double>::quiet_NaN() : 0.1;
  }
  double derivative(double) const override { return 0.0; }
  double integral(double t) const override { return 0.1 * t; }
  std::unique_ptr<JointFunction> clone() const override {
    return std::make_unique<NanAfterHalfSecond>();
  }
};

class StopAt : public SimulationObserver {
 public:
  explicit StopAt(double t) : t_(t) {}
  bool shouldTerminate(const State& s) override { return s.getTime() >= t_; }
 private:
  double t_;
};

TEST(Simulation, SamplesAtTheOutputRateFromZeroToTheEnd) {
  auto m = pendulum(1.0, 0.1, false);
  Recorder recorder(*m);
  IntegratorSettings settings;
  settings.output_rate_hz = 40;
  const auto status = simulate(*m, 1.0, settings, {&recorder});
  EXPECT_EQ(status.outcome, SimulationOutcome::Completed);
  EXPECT_NEAR(status.end_time, 1.0, 1e-12);
  const auto t = recorder.channel("time_s");
  ASSERT_EQ(t.size(), 41u);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(t[i], i / 40.0, 1e-12);
}

TEST(Simulation, SmallPendulumSwingsWithItsClosedFormPeriod) {
  // T = 2 pi sqrt(l / g): after one period a small swing is back where it started.
  const double length = 0.5, q0 = 0.01;
  const double period = 2 * Pi * std::sqrt(length / 9.81);
  auto m = pendulum(length, q0, false);
  Recorder recorder(*m);
  IntegratorSettings settings;
  settings.accuracy = 1e-9;
  settings.output_rate_hz = 1.0 / period;  // samples at 0 and at one period
  simulate(*m, period, settings, {&recorder});
  const auto& rows = recorder.rows();
  ASSERT_EQ(rows.size(), 2u);
  // The angle is not a channel of an undriven system; the centre of mass tells it.
  const double x_end = rows.back()[recorder.column("com_x_m")];
  EXPECT_NEAR(x_end, length * std::sin(q0), 1e-6);
  // Half a period later it would be on the other side: check the test could fail.
  EXPECT_GT(std::abs(x_end + length * std::sin(q0)), 1e-3);
}

TEST(Simulation, ObserverEndsTheRunEarly) {
  auto m = pendulum(1.0, 0.1, false);
  StopAt stop(0.3);
  const auto status = simulate(*m, 2.0, IntegratorSettings{}, {&stop});
  EXPECT_EQ(status.outcome, SimulationOutcome::Terminated);
  EXPECT_GE(status.end_time, 0.3);
  EXPECT_LT(status.end_time, 0.5);
}

TEST(Simulation, NanSpeedIsAFailedRunNotAnException) {
  auto m = pendulum(1.0, 0.1, true);
  m->joints[0].motion->setFunction(0, std::make_unique<NanAfterHalfSecond>());
  SimulationStatus status;
  ASSERT_NO_THROW(status = simulate(*m, 2.0, IntegratorSettings{}, {}));
  EXPECT_EQ(status.outcome, SimulationOutcome::Failed);
  EXPECT_FALSE(status.failure.empty());
  EXPECT_LT(status.end_time, 2.0);
}

TEST(Simulation, EveryIntegratorAStudyCanNameRuns) {
  const SettingsSchema schema = integratorSettingsTable().schema();
  const SettingInfo& integrators = *schema.find("integrator");
  ASSERT_EQ(integrators.choices.size(), 8u);
  for (const auto& name : integrators.choices) {
    auto m = pendulum(1.0, 0.2, false);
    SettingValues values;
    values.choices["integrator"] = name;
    values.numbers["accuracy"] = 1e-3;
    const IntegratorSettings settings = integratorSettingsTable().read(values);
    EXPECT_EQ(integratorName(settings.integrator), name);
    const auto status = simulate(*m, 0.5, settings, {});
    EXPECT_EQ(status.outcome, SimulationOutcome::Completed) << name << ": " << status.failure;
  }
}

// fixed_step turns the error control off: a 0.5 s run in 1 ms steps takes 500 of them, and
// CVODE, which chooses its own steps, refuses one.
TEST(Simulation, FixedStepTakesStepsOfThatLength) {
  auto m = pendulum(1.0, 0.2, false);
  IntegratorSettings settings;
  settings.integrator = Integrator::RungeKutta3;
  settings.fixed_step = 1e-3;
  const auto status = simulate(*m, 0.5, settings, {});
  EXPECT_EQ(status.outcome, SimulationOutcome::Completed) << status.failure;
  EXPECT_NEAR(status.steps, 500, 1);
  EXPECT_EQ(status.rejected_steps, 0);
  settings.integrator = Integrator::CvodeBdf;
  EXPECT_THROW(integratorSettingsTable().check(settings), Error);
}

// ---- SUNDIALS CVODE (sim/cvode_simulation.h), both methods ----

class ConstantSpeed : public JointFunction {
 public:
  explicit ConstantSpeed(double w) : w_(w) {}
  double value(double) const override { return w_; }
  double derivative(double) const override { return 0.0; }
  double integral(double t) const override { return w_ * t; }
  std::unique_ptr<JointFunction> clone() const override {
    return std::make_unique<ConstantSpeed>(w_);
  }
 private:
  double w_;
};

// The CVODE methods, with RungeKuttaMerson as the control that the expectations are right.
class CvodeSimulation : public ::testing::TestWithParam<Integrator> {
 protected:
  IntegratorSettings settings(double accuracy) const {
    IntegratorSettings s;
    s.integrator = GetParam();
    s.accuracy = accuracy;
    return s;
  }
};

TEST_P(CvodeSimulation, SmallPendulumSwingsWithItsClosedFormPeriod) {
  const double length = 0.5, q0 = 0.01;
  const double period = 2 * Pi * std::sqrt(length / 9.81);
  auto m = pendulum(length, q0, false);
  Recorder recorder(*m);
  IntegratorSettings s = settings(1e-9);
  s.output_rate_hz = 2.0 / period;  // samples at 0, half a period (interpolated) and one period
  const auto status = simulate(*m, period, s, {&recorder});
  ASSERT_EQ(status.outcome, SimulationOutcome::Completed) << status.failure;
  EXPECT_GT(status.steps, 10);
  const auto x = recorder.channel("com_x_m");
  ASSERT_EQ(x.size(), 3u);
  EXPECT_NEAR(x[1], -length * std::sin(q0), 1e-6);  // the other side
  EXPECT_NEAR(x[2], length * std::sin(q0), 1e-6);   // back where it started
}

TEST_P(CvodeSimulation, SamplesAtTheOutputRateFromZeroToTheEnd) {
  auto m = pendulum(1.0, 0.1, false);
  Recorder recorder(*m);
  IntegratorSettings s = settings(1e-4);
  s.output_rate_hz = 40;
  const auto status = simulate(*m, 1.0, s, {&recorder});
  EXPECT_EQ(status.outcome, SimulationOutcome::Completed) << status.failure;
  EXPECT_NEAR(status.end_time, 1.0, 1e-12);
  const auto t = recorder.channel("time_s");
  ASSERT_EQ(t.size(), 41u);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(t[i], i / 40.0, 1e-12);
}

TEST_P(CvodeSimulation, PrescribedSpeedIsFollowed) {
  // Driven at 0.3 rad/s whatever gravity does: the angle grows by 0.3 rad per second.
  auto m = pendulum(1.0, 0.1, true);
  m->joints[0].motion->setFunction(0, std::make_unique<ConstantSpeed>(0.3));
  SimTK::State end;
  const auto status = simulate(*m, 1.0, settings(1e-6), {}, &end);
  ASSERT_EQ(status.outcome, SimulationOutcome::Completed) << status.failure;
  EXPECT_NEAR(end.getQ()[0], 0.1 + 0.3, 1e-6);
  EXPECT_NEAR(end.getU()[0], 0.3, 1e-12);
}

TEST_P(CvodeSimulation, FreeBodyFallsAndSpinsAndEndsInQuaternions) {
  // A free ball thrown up and spinning about its own z axis: y = v t - g t^2 / 2 and the
  // rotation after t is z by w t. CVODE runs on Euler angles; the end state is handed back
  // with the quaternion (7 q) the other integrators use.
  auto m = std::make_unique<Mechanism>();
  MobilizedBody::Free ball(m->matter.Ground(), Transform(),
                           Body::Rigid(MassProperties(2.0, Vec3(0), UnitInertia(0.01))),
                           Transform());
  const double v = 3.0, w = 1.0, t = 0.8;
  m->finalize([&](State& s) {
    ball.setOneU(s, MobilizerUIndex(2), w);  // a Free's u: angular, then linear velocity
    ball.setOneU(s, MobilizerUIndex(4), v);
  });
  SimTK::State end;
  const auto status = simulate(*m, t, settings(1e-8), {}, &end);
  ASSERT_EQ(status.outcome, SimulationOutcome::Completed) << status.failure;
  ASSERT_EQ(end.getNQ(), 7);
  m->system.realize(end, Stage::Position);
  EXPECT_NEAR(ball.getBodyOriginLocation(end)[1], v * t - 0.5 * 9.81 * t * t, 1e-6);
  const Rotation expected(w * t, ZAxis);
  const Rotation error = ~expected * ball.getBodyRotation(end);
  EXPECT_LT(std::abs(error.convertRotationToAngleAxis()[0]), 1e-6);
}

TEST_P(CvodeSimulation, NanSpeedIsAFailedRunNotAnException) {
  auto m = pendulum(1.0, 0.1, true);
  m->joints[0].motion->setFunction(0, std::make_unique<NanAfterHalfSecond>());
  SimulationStatus status;
  ASSERT_NO_THROW(status = simulate(*m, 2.0, settings(1e-4), {}));
  EXPECT_EQ(status.outcome, SimulationOutcome::Failed);
  EXPECT_FALSE(status.failure.empty());
  EXPECT_LT(status.end_time, 2.0);
}

INSTANTIATE_TEST_SUITE_P(BothMethods, CvodeSimulation,
                         ::testing::Values(Integrator::CvodeBdf, Integrator::CvodeAdams,
                                           Integrator::RungeKuttaMerson),
                         [](const auto& info) { return integratorName(info.param); });

}  // namespace
}  // namespace gaitforge
