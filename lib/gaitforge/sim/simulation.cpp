#include "gaitforge/sim/simulation.h"

#include <cmath>
#include <exception>

#include "gaitforge/core/error.h"
#include "gaitforge/sim/sundials_simulation.h"
#include "gaitforge/sim/simulation_guard.h"

namespace gaitforge {

namespace {

std::unique_ptr<SimTK::Integrator> makeIntegrator(const SimTK::System& system,
                                                  const IntegratorSettings& settings) {
  std::unique_ptr<SimTK::Integrator> integ;
  switch (settings.integrator) {
    case Integrator::RungeKuttaMerson:
      integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
      break;
    case Integrator::RungeKuttaFeldberg:
      integ = std::make_unique<SimTK::RungeKuttaFeldbergIntegrator>(system);
      break;
    case Integrator::RungeKutta3:
      integ = std::make_unique<SimTK::RungeKutta3Integrator>(system);
      break;
    case Integrator::SemiExplicitEuler2:
      integ = std::make_unique<SimTK::SemiExplicitEuler2Integrator>(system);
      break;
    case Integrator::Verlet: integ = std::make_unique<SimTK::VerletIntegrator>(system); break;
    case Integrator::CPodes:
      integ = std::make_unique<SimTK::CPodesIntegrator>(system, SimTK::CPodes::BDF,
                                                        SimTK::CPodes::Newton);
      break;
    case Integrator::CvodeBdf:
    case Integrator::CvodeAdams:
    case Integrator::ArkodeBs3:
    case Integrator::ArkodeZonneveld4:
    case Integrator::ArkodeDp5:
    case Integrator::ArkodeRk4:
      throw Error("not a Simbody integrator: " + integratorName(settings.integrator));
  }
  integ->setAccuracy(settings.accuracy);
  if (settings.fixed_step > 0) integ->setFixedStepSize(settings.fixed_step);
  if (settings.max_step > 0) integ->setMaximumStepSize(settings.max_step);
  // Every internal step is reported so costs see extremes between output samples.
  integ->setReturnEveryInternalStep(true);
  return integ;
}

}  // namespace

bool stateIsFinite(const SimTK::State& s) {
  for (int i = 0; i < s.getNQ(); ++i) if (!std::isfinite(s.getQ()[i])) return false;
  for (int i = 0; i < s.getNU(); ++i) if (!std::isfinite(s.getU()[i])) return false;
  return std::isfinite(s.getTime());
}

SimulationStatus simulate(const Mechanism& mechanism, double duration,
                          const IntegratorSettings& settings,
                          const std::vector<SimulationObserver*>& observers,
                          SimTK::State* final_state) {
  GF_CHECK(duration > 0, "simulation duration must be positive, got " << duration);
  GF_CHECK(settings.output_rate_hz > 0, "output rate must be positive");
  if (isSundialsIntegrator(settings.integrator))
    return simulateWithSundials(mechanism, duration, settings, observers, final_state);
  SimulationStatus status;
  const SimTK::System& system = mechanism.system;
  SimulationGuard guard(settings, duration);
  try {
    auto integ = makeIntegrator(system, settings);
    integ->setFinalTime(duration);
    integ->initialize(mechanism.initialState());
    const SimTK::State& s = integ->getState();
    system.realize(s, SimTK::Stage::Velocity);
    for (auto* o : observers) { o->onStep(s); o->onSample(s); }

    bool sampling = false;
    for (auto* o : observers) sampling = sampling || o->wantsSamples();
    const double sample_dt = 1.0 / settings.output_rate_hz;
    long next_sample = 1;
    auto sampleTime = [&](long k) {
      return sampling ? std::min(duration, k * sample_dt) : duration;
    };
    while (true) {
      const double report_time = sampleTime(next_sample);
      // The next step break ahead (Mechanism::step_breaks), else the end.
      double limit = duration;
      for (double t : mechanism.step_breaks)
        if (t > integ->getTime() + 1e-12 && t < duration) { limit = t; break; }
      const auto result = integ->stepTo(report_time, limit);
      const SimTK::State& now = integ->getState();
      if (!stateIsFinite(now)) {
        status.outcome = SimulationOutcome::Failed;
        status.failure = "state became NaN or infinite";
        break;
      }
      // Attempted steps: a run whose every step is rejected is stuck too.
      status.failure = guard.check(integ->getNumStepsAttempted(), now.getTime());
      if (!status.failure.empty()) {
        status.outcome = SimulationOutcome::Failed;
        break;
      }
      system.realize(now, SimTK::Stage::Velocity);
      const bool at_sample = result == SimTK::Integrator::ReachedReportTime ||
                             std::abs(now.getTime() - report_time) < 1e-12;
      // A report time inside a step returns an interpolated state: a sample, not a step. Only
      // steps reach onStep, so the costs see the same states whether or not a run samples
      // (an optimizer's evaluation and its recorded replay agree exactly). The end is always
      // a step: the integrator lands on its final time.
      const bool is_step = !at_sample || now.getTime() >= duration - 1e-12;
      bool stop = false;
      if (is_step) {
        for (auto* o : observers) {
          o->onStep(now);
          if (o->shouldTerminate(now)) stop = true;
        }
      }
      if (at_sample) {
        for (auto* o : observers) o->onSample(now);
        ++next_sample;
      }
      if (stop) { status.outcome = SimulationOutcome::Terminated; break; }
      if (at_sample && report_time >= duration) break;  // the last sample is the end
      if (integ->isSimulationOver()) {
        if (integ->getTerminationReason() != SimTK::Integrator::ReachedFinalTime) {
          status.outcome = SimulationOutcome::Failed;
          status.failure = SimTK::Integrator::getTerminationReasonString(
              integ->getTerminationReason());
        }
        break;
      }
    }
    status.end_time = integ->getTime();
    status.steps = integ->getNumStepsTaken();
    status.rejected_steps = integ->getNumErrorTestFailures();
    status.integrator_realizations = integ->getNumRealizations();
    if (final_state) *final_state = integ->getState();
  } catch (const std::exception& e) {
    status.outcome = SimulationOutcome::Failed;
    status.failure = e.what();
  }
  return status;
}

}  // namespace gaitforge
