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
  ASSERT_EQ(integrators.choices.size(), 12u);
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
  settings.integrator = Integrator::ArkodeBs3;
  EXPECT_THROW(integratorSettingsTable().check(settings), Error);
}

// The settings that only some integrators have are refused with the others, naming why.
TEST(Simulation, SettingsOfOneIntegratorFamilyAreRefusedWithTheOthers) {
  auto problem = [](const IntegratorSettings& s) {
    try {
      integratorSettingsTable().check(s);
      return std::string();
    } catch (const Error& e) {
      return std::string(e.what());
    }
  };
  IntegratorSettings s;
  s.step_controller = StepController::Pi;
  EXPECT_NE(problem(s).find("step_controller is for the ARKODE_* integrators"), std::string::npos)
      << problem(s);
  s.integrator = Integrator::ArkodeDp5;
  EXPECT_EQ(problem(s), "");
  s.integrator = Integrator::CvodeBdf;
  EXPECT_NE(problem(s), "");
  s = IntegratorSettings();
  s.absolute_accuracy = 1e-3;
  EXPECT_NE(problem(s).find("absolute_accuracy is for CVODE and ARKODE"), std::string::npos)
      << problem(s);
  s.integrator = Integrator::CvodeAdams;
  EXPECT_EQ(problem(s), "");
  s.integrator = Integrator::ArkodeBs3;
  EXPECT_EQ(problem(s), "");
}

// ---- SUNDIALS CVODE (sim/sundials_simulation.h): CVODE and ARKODE ----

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

// The SUNDIALS methods, with RungeKuttaMerson as the control that the expectations are right.
class SundialsSimulation : public ::testing::TestWithParam<Integrator> {
 protected:
  IntegratorSettings settings(double accuracy) const {
    IntegratorSettings s;
    s.integrator = GetParam();
    s.accuracy = accuracy;
    return s;
  }
};

TEST_P(SundialsSimulation, SmallPendulumSwingsWithItsClosedFormPeriod) {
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

TEST_P(SundialsSimulation, SamplesAtTheOutputRateFromZeroToTheEnd) {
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

TEST_P(SundialsSimulation, PrescribedSpeedIsFollowed) {
  // Driven at 0.3 rad/s whatever gravity does: the angle grows by 0.3 rad per second.
  auto m = pendulum(1.0, 0.1, true);
  m->joints[0].motion->setFunction(0, std::make_unique<ConstantSpeed>(0.3));
  SimTK::State end;
  const auto status = simulate(*m, 1.0, settings(1e-6), {}, &end);
  ASSERT_EQ(status.outcome, SimulationOutcome::Completed) << status.failure;
  EXPECT_NEAR(end.getQ()[0], 0.1 + 0.3, 1e-6);
  EXPECT_NEAR(end.getU()[0], 0.3, 1e-12);
}

TEST_P(SundialsSimulation, FreeBodyFallsAndSpinsAndEndsInQuaternions) {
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

TEST_P(SundialsSimulation, NanSpeedIsAFailedRunNotAnException) {
  auto m = pendulum(1.0, 0.1, true);
  m->joints[0].motion->setFunction(0, std::make_unique<NanAfterHalfSecond>());
  SimulationStatus status;
  ASSERT_NO_THROW(status = simulate(*m, 2.0, settings(1e-4), {}));
  EXPECT_EQ(status.outcome, SimulationOutcome::Failed);
  EXPECT_FALSE(status.failure.empty());
  EXPECT_LT(status.end_time, 2.0);
}

INSTANTIATE_TEST_SUITE_P(EveryMethod, SundialsSimulation,
                         ::testing::Values(Integrator::CvodeBdf, Integrator::CvodeAdams,
                                           Integrator::ArkodeBs3,
                                           Integrator::ArkodeZonneveld4, Integrator::ArkodeDp5,
                                           Integrator::ArkodeRk4,
                                           Integrator::RungeKuttaMerson),
                         [](const auto& info) { return integratorName(info.param); });

// ---- ARKODE's explicit methods: what their tables and controllers promise ----

// The steps follow the error estimate of each table's embedded method: an embedding of order
// p estimates a local error of order h^(p+1), so on a smooth motion tightening the tolerance
// 1000 times multiplies the steps by about 1000^(1/(p+1)): 10 for BS3's (p = 2), 5.6 for
// Zonneveld's (p = 3), 4.0 for DP5's (p = 4). Another ratio would mean the table is not the
// one named.
TEST(ArkodeSimulation, StepsGrowWithTheToleranceAsTheEmbeddingsOrderSays) {
  auto m = pendulum(1.0, 0.5, false);
  auto growth = [&](Integrator integrator, double loose) {
    IntegratorSettings s;
    s.integrator = integrator;
    s.accuracy = loose;
    const auto a = simulate(*m, 2.0, s, {});
    s.accuracy = loose * 1e-3;
    const auto b = simulate(*m, 2.0, s, {});
    EXPECT_EQ(a.outcome, SimulationOutcome::Completed) << a.failure;
    EXPECT_EQ(b.outcome, SimulationOutcome::Completed) << b.failure;
    EXPECT_GT(a.steps, 10) << integratorName(integrator);
    return static_cast<double>(b.steps) / static_cast<double>(a.steps);
  };
  EXPECT_NEAR(growth(Integrator::ArkodeBs3, 1e-5), 10.0, 1.5);
  EXPECT_NEAR(growth(Integrator::ArkodeZonneveld4, 1e-6), 5.6, 1.0);
  EXPECT_NEAR(growth(Integrator::ArkodeDp5, 1e-6), 4.0, 0.7);
  // ARKODE_RK4's embedding is of order 3 and meets two of the four 4th-order conditions too:
  // between DP5's 4.0 and Zonneveld's 5.6 (4.2 measured).
  const double rk4 = growth(Integrator::ArkodeRk4, 1e-6);
  EXPECT_GT(rk4, 3.5);
  EXPECT_LT(rk4, 6.5);
}

// What each attempted step costs, counted by the Simbody system itself (every Acceleration
// realization, whoever asked for it). BS3 and DP5 are first-same-as-last: an accepted step's
// last stage is the next step's first, so an attempt costs 3 (BS3) and 6 (DP5) new
// realizations, not 4 and 7. Zonneveld's last stage is at 3/4 of the step, so ARKODE
// evaluates the derivative at the step's end anew: 5 stages' worth. ARKODE's count agrees.
TEST(ArkodeSimulation, RealizationsPerAttemptAreTheTablesNewStages) {
  auto m = pendulum(1.0, 0.5, false);
  auto perAttempt = [&](Integrator integrator) {
    IntegratorSettings s;
    s.integrator = integrator;
    s.accuracy = 1e-7;
    const int before = m->system.getNumRealizationsOfThisStage(Stage::Acceleration);
    const auto status = simulate(*m, 2.0, s, {});
    const int realized = m->system.getNumRealizationsOfThisStage(Stage::Acceleration) - before;
    EXPECT_EQ(status.outcome, SimulationOutcome::Completed) << status.failure;
    const double attempts = static_cast<double>(status.steps + status.rejected_steps);
    EXPECT_NEAR(status.integrator_realizations / attempts, realized / attempts, 0.05)
        << integratorName(integrator);
    return realized / attempts;
  };
  EXPECT_NEAR(perAttempt(Integrator::ArkodeBs3), 3.0, 0.05);
  EXPECT_NEAR(perAttempt(Integrator::ArkodeZonneveld4), 5.0, 0.1);
  EXPECT_NEAR(perAttempt(Integrator::ArkodeDp5), 6.0, 0.1);
  EXPECT_NEAR(perAttempt(Integrator::ArkodeRk4), 4.0, 0.1);  // first same as last too
}

// max_step bounds every step, for ARKODE, CVODE and Simbody's integrators alike: a 1 s run at
// 0.01 s takes at least 100 steps where the error control alone takes far fewer.
TEST(ArkodeSimulation, MaxStepBoundsTheSteps) {
  auto m = pendulum(1.0, 0.1, false);
  for (Integrator integrator :
       {Integrator::ArkodeBs3, Integrator::CvodeBdf, Integrator::RungeKuttaMerson}) {
    IntegratorSettings s;
    s.integrator = integrator;
    s.accuracy = 1e-3;
    const long free_steps = simulate(*m, 1.0, s, {}).steps;
    s.max_step = 0.01;
    const auto bounded = simulate(*m, 1.0, s, {});
    EXPECT_EQ(bounded.outcome, SimulationOutcome::Completed) << bounded.failure;
    EXPECT_LT(free_steps, 50) << integratorName(integrator);
    EXPECT_GE(bounded.steps, 100) << integratorName(integrator);
    EXPECT_LE(bounded.steps, 110) << integratorName(integrator);
  }
}

// Each controller reaches the same answer (the pendulum's period) at its own cost: the choice
// is the controller's, not a change of the problem.
TEST(ArkodeSimulation, EveryControllerKeepsTheClosedFormPeriod) {
  const double length = 0.5, q0 = 0.01;
  const double period = 2 * Pi * std::sqrt(length / 9.81);
  auto m = pendulum(length, q0, false);
  for (StepController controller : {StepController::Pid, StepController::Pi, StepController::I,
                                    StepController::ExplicitGustafsson}) {
    IntegratorSettings s;
    s.integrator = Integrator::ArkodeBs3;
    s.accuracy = 1e-9;
    s.step_controller = controller;
    SimTK::State end;
    const auto status = simulate(*m, period, s, {}, &end);
    ASSERT_EQ(status.outcome, SimulationOutcome::Completed) << status.failure;
    EXPECT_NEAR(end.getQ()[0], q0, 2e-6);
  }
}

}  // namespace
}  // namespace gaitforge
