#pragma once
// A phase: one model, the mapping from genes to its joint functions, a cost and a duration,
// built once per worker thread and run for one gene vector at a time.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gaitforge/opt/problem.h"
#include "gaitforge/sim/recorder.h"
#include "gaitforge/sim/simulation.h"

namespace gaitforge {

struct PhaseOutcome {
  Evaluation evaluation;                               // fitness (maximized) or failed
  SimulationStatus status;
  std::vector<std::pair<std::string, double>> metrics; // physical results, in units named
  // The state the run ended in, for recorded runs of phases a later phase can start from.
  std::optional<SimTK::State> final_state;
  std::string note;  // what a reader should know, e.g. which body touched the ground when
};

// The outcome of a run that threw: a failed evaluation at `failure_fitness`, with the reason.
PhaseOutcome failedOutcome(double failure_fitness, const std::string& why);
// For a recorded run: each joint's energy (<joint>_<axis>_energy_J) into the metrics and the
// final state kept for a later phase.
void addRecordedResults(PhaseOutcome& outcome, const Recorder& recorder,
                        const SimTK::State& final_state);

class Phase {
 public:
  virtual ~Phase() = default;
  // Simulates `genes` (decoded values, in the order of the phase's gene list). Never throws:
  // any failure is reported as a failed evaluation with failureFitness(). When `recorder`
  // is given it records the run (it must have been made for mechanism()).
  virtual PhaseOutcome run(const std::vector<double>& genes, Recorder* recorder) = 0;
  virtual double failureFitness() const = 0;
  virtual const Mechanism& mechanism() const = 0;
  // The mechanism run(genes) will simulate: a recorder for that run must be made for it.
  // Phases whose genes change the model's geometry build it here.
  virtual const Mechanism& prepare(const std::vector<double>& /*genes*/) { return mechanism(); }
};

}  // namespace gaitforge
