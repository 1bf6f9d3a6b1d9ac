#include "gaitforge/phase/phase.h"

#include "gaitforge/core/error.h"

namespace gaitforge {

PhaseOutcome failedOutcome(double failure_fitness, const std::string& why) {
  PhaseOutcome outcome;
  outcome.evaluation = {failure_fitness, true};
  outcome.status.outcome = SimulationOutcome::Failed;
  outcome.status.failure = why;
  return outcome;
}

void addRecordedResults(PhaseOutcome& outcome, const Recorder& recorder,
                        const SimTK::State& final_state) {
  for (const auto& [name, energy] : recorder.jointEnergies())
    outcome.metrics.push_back({name + "_energy_J", energy});
  outcome.final_state = final_state;
}

std::vector<TrialOutcome> Phase::runTrials(const std::vector<double>&,
                                           const std::vector<TrialSpec>&) {
  throw Error("robustness trials need a quadruped phase: this model has none");
}

}  // namespace gaitforge
