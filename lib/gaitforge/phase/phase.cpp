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

namespace {

double metricOr(const PhaseOutcome& outcome, const std::string& name, double otherwise) {
  for (const auto& [key, value] : outcome.metrics)
    if (key == name) return value;
  return otherwise;
}

}  // namespace

void combineWithTrials(PhaseOutcome& outcome, const std::vector<PhaseOutcome>& trials, bool worst,
                       bool violations, double failure_fitness,
                       const std::vector<std::string>& fall_metrics) {
  const double nominal = outcome.evaluation.fitness;
  double sum = nominal, lowest = nominal;
  // The objectives combine as the fitness does, each on its own.
  std::vector<double> objective_sum = outcome.evaluation.objectives,
                      objective_lowest = outcome.evaluation.objectives;
  // And the constraint's violation, its mean or its largest (a failed trial: 2, a fall at 0 s).
  double violation_sum = outcome.evaluation.constraint_violation,
         violation_largest = outcome.evaluation.constraint_violation;
  int survived = 0;
  for (const PhaseOutcome& t : trials) {
    const bool failed = t.evaluation.countsAsFailed();
    const double f = failed ? failure_fitness : t.evaluation.fitness;
    sum += f;
    lowest = std::min(lowest, f);
    for (std::size_t k = 0; k < objective_sum.size(); ++k) {
      const double o = failed ? failure_fitness : t.evaluation.objectives[k];
      objective_sum[k] += o;
      objective_lowest[k] = std::min(objective_lowest[k], o);
    }
    const double v = failed ? 2.0 : t.evaluation.constraint_violation;
    violation_sum += v;
    violation_largest = std::max(violation_largest, v);
    bool fell = failed;
    for (const std::string& name : fall_metrics) fell = fell || metricOr(t, name, 1) > 0;
    survived += fell ? 0 : 1;
  }
  const double runs = static_cast<double>(trials.size() + 1);
  const double mean = sum / runs;
  outcome.evaluation.fitness = worst ? lowest : mean;
  for (std::size_t k = 0; k < objective_sum.size(); ++k)
    outcome.evaluation.objectives[k] = worst ? objective_lowest[k] : objective_sum[k] / runs;
  if (violations)
    outcome.evaluation.constraint_violation = worst ? violation_largest : violation_sum / runs;
  outcome.metrics.insert(outcome.metrics.end(),
                         {{"unperturbed_fitness", nominal},
                          {"trials_mean_fitness", mean},
                          {"trials_worst_fitness", lowest},
                          {"trials_survived", static_cast<double>(survived)}});
}

}  // namespace gaitforge
