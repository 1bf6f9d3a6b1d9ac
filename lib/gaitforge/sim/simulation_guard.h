#pragma once
// What ends a simulation as failed besides a blow-up, checked after every integrator step by
// both simulate() loops: its step budget, its wall-time budget (IntegratorSettings), and a stop
// request (Ctrl-C) while an optimizer's evaluation runs on the thread. A failed simulation is
// scored as failed and counted; it never takes the run down.
#include <atomic>
#include <chrono>
#include <string>

#include "gaitforge/core/error.h"
#include "gaitforge/sim/integrator_settings.h"

namespace gaitforge {

// The step budget of a `duration`-second simulation: settings.max_steps, or when that is 0,
// kAutoStepsPerSecond per simulated second (at least kAutoStepsMinimum, and at least twice the
// fixed steps when fixed_step is set). Our models take 100-1000 steps per simulated second
// (doc/performance.md); a run that needs 20 times the 1 ms rate has lost its way (a joint
// driven at 1e6 rad/s, a contact gone stiff).
constexpr long kAutoStepsPerSecond = 20000;
constexpr long kAutoStepsMinimum = 10000;
long stepBudget(const IntegratorSettings& settings, double duration);

// While one lives, simulations on this thread end as failed ("interrupted") at their next step
// once *stop is true. The optimizer's evaluations run inside one (run/phase_problem.cpp), so
// that Ctrl-C does not wait for a generation; the best run's recording, outside, completes.
// `evaluate` and `replay` run inside one too (interruptible() below), hand-over chains included.
class EvaluationStopScope {
 public:
  explicit EvaluationStopScope(const std::atomic<bool>* stop);
  ~EvaluationStopScope();
  EvaluationStopScope(const EvaluationStopScope&) = delete;
  EvaluationStopScope& operator=(const EvaluationStopScope&) = delete;

 private:
  const std::atomic<bool>* previous_;
};

// Thrown by work that a stop request (Ctrl-C, SIGTERM) cut short and that has nothing whole
// to show for it: an evaluation whose simulation was interrupted is no result, and nothing of
// it is reported or written (main exits 130).
class Interrupted : public Error {
 public:
  Interrupted() : Error("stopped (Ctrl-C or SIGTERM) before the work was done; nothing written") {}
};

// Runs `work` inside an EvaluationStopScope of `stop`; throws Interrupted if *stop was set by
// the time it ended, whether the work then returned (a simulation ended as failed) or threw
// (a hand-over step's re-simulation failed).
template <typename Work>
auto interruptible(const std::atomic<bool>* stop, Work&& work) {
  const EvaluationStopScope scope(stop);
  const auto stopped = [stop] { return stop != nullptr && stop->load(); };
  try {
    auto result = work();
    if (stopped()) throw Interrupted();
    return result;
  } catch (const Interrupted&) {
    throw;
  } catch (...) {
    if (stopped()) throw Interrupted();
    throw;
  }
}

class SimulationGuard {
 public:
  SimulationGuard(const IntegratorSettings& settings, double duration);
  // After a step: empty to go on, else why the simulation fails (naming the budget).
  std::string check(long steps, double t);

 private:
  long max_steps_;
  double max_wall_seconds_;
  std::chrono::steady_clock::time_point start_;
  const std::atomic<bool>* stop_;
  long checks_ = 0;
};

}  // namespace gaitforge
