#include "gaitforge/phase/phase.h"

#include <algorithm>
#include <cmath>

#include "gaitforge/core/error.h"
#include "gaitforge/sim/work_meter.h"

namespace gaitforge {

PhaseOutcome failedOutcome(double failure_fitness, const std::string& why) {
  PhaseOutcome outcome;
  outcome.evaluation = {failure_fitness, true};
  outcome.status.outcome = SimulationOutcome::Failed;
  outcome.status.failure = why;
  return outcome;
}

double peakTorque(const Recorder& recorder) {
  double peak = 0.0;
  for (const Recorder::MobilityEnergy& e : recorder.mobilityEnergies())
    peak = std::max(peak, e.peak_torque_Nm);
  return peak;
}

void addRecordedResults(PhaseOutcome& outcome, const Recorder& recorder,
                        const SimTK::State& final_state) {
  double positive = 0.0, absolute = 0.0;
  for (const Recorder::MobilityEnergy& e : recorder.mobilityEnergies()) {
    outcome.metrics.insert(outcome.metrics.end(),
                           {{e.name + "_energy_J", e.energy()},
                            {e.name + "_positive_work_J", e.positive_work_J},
                            {e.name + "_negative_work_J", e.negative_work_J},
                            {e.name + "_peak_torque_Nm", e.peak_torque_Nm},
                            {e.name + "_peak_power_W", e.peak_power_W}});
    positive += e.positive_work_J;
    absolute += e.energy();
  }
  outcome.metrics.insert(outcome.metrics.end(), {{"positive_work_J", positive},
                                                 {"absolute_work_J", absolute},
                                                 {"peak_torque_Nm", peakTorque(recorder)}});
  // Mechanical cost of transport (doc/models.md "Energy"): work over weight times the
  // distance the centre of mass moved over the ground, start to end.
  if (recorder.rows().size() >= 2) {
    const auto& first = recorder.rows().front();
    const auto& last = recorder.rows().back();
    const std::size_t x = recorder.column("com_x_m"), z = recorder.column("com_z_m");
    const double distance = std::hypot(last[x] - first[x], last[z] - first[z]);
    outcome.metrics.push_back({"distance_m", distance});
    // Below kLeastTransportDistance (sim/work_meter.h) the costs of transport are left out.
    if (distance >= kLeastTransportDistance && recorder.mass() * recorder.gravity() > 0) {
      outcome.metrics.push_back(
          {"cot_positive", costOfTransport(positive, recorder.mass(), recorder.gravity(), distance)});
      outcome.metrics.push_back(
          {"cot_absolute", costOfTransport(absolute, recorder.mass(), recorder.gravity(), distance)});
    }
  }
  outcome.final_state = final_state;
}

std::vector<TrialOutcome> Phase::runTrials(const std::vector<double>&,
                                           const std::vector<TrialSpec>&) {
  throw Error("robustness trials need a quadruped phase: this model has none");
}

}  // namespace gaitforge
