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
#include "gaitforge/study/trial_spec.h"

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
// For a recorded run: the energy metrics (phase.cpp: per driven mobility its energy, positive
// and negative work, peak torque and power; in all, positive and absolute work, the distance
// and the cost of transport) into the metrics, and the final state kept for a later phase.
void addRecordedResults(PhaseOutcome& outcome, const Recorder& recorder,
                        const SimTK::State& final_state);
// The fitness over the unperturbed run (`outcome`) and its robustness trials' runs: their mean,
// or with `worst` the lowest; each objective combined the same way on its own, and with
// `violations` the constraint violation (a failed trial's 2). A failed trial counts as
// `failure_fitness`. A trial survived unless it failed or any of `fall_metrics` is above 0 (a
// metric it lacks counts as a fall). Adds unperturbed_fitness, trials_mean_fitness,
// trials_worst_fitness and trials_survived to the metrics.
void combineWithTrials(PhaseOutcome& outcome, const std::vector<PhaseOutcome>& trials, bool worst,
                       bool violations, double failure_fitness,
                       const std::vector<std::string>& fall_metrics);
// The largest |torque| any driven mobility applied in a recorded run, N·m.
double peakTorque(const Recorder& recorder);

// One robustness trial's result (study/trial_spec.h): did the gait last, how fast and where
// it went.
constexpr double kCourseLimitDeg = 20.0;
struct TrialOutcome {
  std::string name;
  bool survived = false;         // no fall and no failure through the whole trial
  // Survived, went forward and ended heading within kCourseLimitDeg of where it started: a
  // gait that survives by turning away is not holding its course.
  bool kept_course = false;
  double end_time = 0.0;         // s: the fall, or the trial's end
  double forward_speed = 0.0;    // m/s, the torso's, from the start to end_time
  double heading_deg = 0.0;      // the torso's yaw averaged over the last whole cycle
  double max_yaw_deg = 0.0;      // the largest |yaw| on the way
  double lateral_drift_m = 0.0;  // the torso's sideways displacement at end_time
  std::string note;              // the fall or the failure, if any
};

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
  // `genes` replayed under each trial's conditions, from the phase's start. Throws
  // gaitforge::Error for a model that has no trials (only the quadruped has them).
  virtual std::vector<TrialOutcome> runTrials(const std::vector<double>& genes,
                                              const std::vector<TrialSpec>& trials);
};

}  // namespace gaitforge
