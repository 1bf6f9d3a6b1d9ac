// The budgets and the stop request that end a simulation as failed (sim/simulation_guard.h).
#include "gaitforge/sim/simulation_guard.h"

#include <atomic>

#include <gtest/gtest.h>

#include "gaitforge/sim/simulation.h"

namespace gaitforge {
namespace {

using namespace SimTK;

std::unique_ptr<Mechanism> pendulum() {
  auto m = std::make_unique<Mechanism>();
  const Vec3 com(0, -1, 0);
  MobilizedBody::Pin bob(m->matter.Ground(), Transform(),
                         Body::Rigid(MassProperties(1.0, com, UnitInertia::pointMassAt(com))),
                         Transform());
  m->finalize([&](State& s) { bob.setOneQ(s, MobilizerQIndex(0), 0.3); });
  return m;
}

TEST(SimulationGuard, AutomaticStepBudgetScalesWithTheDurationAndTheFixedStep) {
  IntegratorSettings s;
  EXPECT_EQ(stepBudget(s, 0.1), kAutoStepsMinimum);
  EXPECT_EQ(stepBudget(s, 6.0), 6 * kAutoStepsPerSecond);
  s.fixed_step = 1e-5;  // 100 000 steps per second are asked for: twice that is allowed
  EXPECT_EQ(stepBudget(s, 6.0), 1200000);
  s.max_steps = 77;
  EXPECT_EQ(stepBudget(s, 6.0), 77);
}

// 10 s of pendulum swinging (5 periods) take 10 000 fixed steps, and several hundred of CVODE's
// at 1e-9; a budget of 100 ends the run as failed, naming the budget, for Simbody's integrators
// and CVODE alike.
TEST(SimulationGuard, AStepBudgetEndsTheRunAsFailed) {
  for (Integrator integrator : {Integrator::RungeKutta3, Integrator::CvodeAdams}) {
    auto m = pendulum();
    IntegratorSettings s;
    s.integrator = integrator;
    s.accuracy = 1e-9;  // many steps from CVODE too
    if (integrator == Integrator::RungeKutta3) s.fixed_step = 1e-3;
    s.max_steps = 100;
    const SimulationStatus status = simulate(*m, 10.0, s, {});
    EXPECT_EQ(status.outcome, SimulationOutcome::Failed) << integratorName(integrator);
    EXPECT_NE(status.failure.find("step budget exceeded"), std::string::npos) << status.failure;
    EXPECT_LT(status.end_time, 10.0);
    s.max_steps = 0;  // automatic: 200 000 steps are plenty
    EXPECT_EQ(simulate(*m, 10.0, s, {}).outcome, SimulationOutcome::Completed);
  }
}

TEST(SimulationGuard, AWallTimeBudgetEndsTheRunAsFailed) {
  auto m = pendulum();
  IntegratorSettings s;
  s.integrator = Integrator::RungeKutta3;
  s.fixed_step = 1e-5;  // 60 000 000 steps: minutes of work
  s.max_wall_time = 0.2;
  const SimulationStatus status = simulate(*m, 600.0, s, {});
  EXPECT_EQ(status.outcome, SimulationOutcome::Failed);
  EXPECT_NE(status.failure.find("wall-time budget exceeded"), std::string::npos)
      << status.failure;
  EXPECT_LT(status.end_time, 600.0);
}

// The stop request reaches only simulations run inside an EvaluationStopScope on this thread.
TEST(SimulationGuard, AStopRequestEndsOnlyTheScopedSimulations) {
  auto m = pendulum();
  const IntegratorSettings s;
  std::atomic<bool> stop{true};
  {
    const EvaluationStopScope scope(&stop);
    const SimulationStatus status = simulate(*m, 1.0, s, {});
    EXPECT_EQ(status.outcome, SimulationOutcome::Failed);
    EXPECT_NE(status.failure.find("interrupted"), std::string::npos) << status.failure;
  }
  EXPECT_EQ(simulate(*m, 1.0, s, {}).outcome, SimulationOutcome::Completed);
  stop = false;
  const EvaluationStopScope scope(&stop);
  EXPECT_EQ(simulate(*m, 1.0, s, {}).outcome, SimulationOutcome::Completed);
}

}  // namespace
}  // namespace gaitforge
