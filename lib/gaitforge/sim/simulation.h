#pragma once
// Runs one Mechanism from its initial state for a phase's duration with a chosen integrator.
// Observers see the state after every internal integrator step (costs that need extremes,
// work integration) and at every output sample (recording); any observer can end the run
// early (a phase that can no longer succeed). A failed integration, a NaN in the state or an
// exception ends the run as Failed: it is reported, never thrown.
#include <memory>
#include <string>
#include <vector>

#include <Simbody.h>

#include "gaitforge/sim/integrator_settings.h"
#include "gaitforge/sim/mechanism.h"

namespace gaitforge {

class SimulationObserver {
 public:
  virtual ~SimulationObserver() = default;
  // After every internal step, and once at t = 0. State realized at least to Velocity.
  virtual void onStep(const SimTK::State&) {}
  // At t = 0 and every 1/output_rate_hz s after it, and at the end time: only when some
  // observer of the run wants samples (below).
  virtual void onSample(const SimTK::State&) {}
  // Whether this observer needs onSample. A run none of whose observers does (an optimizer's
  // evaluation) steps straight to the end: stopping at every report time cost Simbody's
  // integrators most of their time on the two-link model (doc/performance.md).
  virtual bool wantsSamples() const { return false; }
  // True ends the simulation now (checked after every step).
  virtual bool shouldTerminate(const SimTK::State&) { return false; }
};

enum class SimulationOutcome { Completed, Terminated, Failed };

struct SimulationStatus {
  SimulationOutcome outcome = SimulationOutcome::Completed;
  double end_time = 0.0;      // simulated time reached
  long steps = 0;             // internal integrator steps taken (0 when it threw)
  long rejected_steps = 0;    // steps tried and rejected by the error test (redone smaller)
  // Derivative evaluations the integrator itself asked for (its stages, error estimates and
  // retries; CVODE's right-hand-side calls). The system's count of Acceleration realizations
  // minus this is what observers, costs and controllers realized beside it.
  long integrator_realizations = 0;
  std::string failure;        // why it failed (empty unless Failed)
  bool failed() const { return outcome == SimulationOutcome::Failed; }
};

// False when a q, a u or the time is NaN or infinite (the run blew up).
bool stateIsFinite(const SimTK::State& s);

// Simulates `mechanism` from its initial state for `duration` seconds. Observers are called in
// the order given. When `final_state` is given it receives the state the run ended in (a
// later phase may start from it).
SimulationStatus simulate(const Mechanism& mechanism, double duration,
                          const IntegratorSettings& settings,
                          const std::vector<SimulationObserver*>& observers,
                          SimTK::State* final_state = nullptr);

}  // namespace gaitforge
