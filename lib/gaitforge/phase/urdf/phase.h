#pragma once
// A URDF robot's phases (issue 41, doc/urdf.md): model "urdf", costs stand and periodic_gait
// (settings.h), the robot from [phase.robot]. A periodic gait may start where a stand of the
// same robot ended (start_from): that stand is re-simulated once per worker, its final state
// every evaluation's start.
//
// Genes, per driven joint <j> (the robot's joint names):
// - stand: <j>_a (rad/s or m/s), <j>_t1 and <j>_t2 (s), the pulse of functions/smooth_pulse.h;
// - periodic_gait: <j>_amplitude (rad/s or m/s) and <j>_phase (rad);
// - closed_loop_gait: those, then the limb clocks' gains contact_gain (rad/s per unit load),
//   contact_phase (rad), coupling_gain (rad/s), and heading_gain and roll_gain (rad/s per rad)
//   where the robot has joints that take those corrections (phase/urdf/robot.h).
#include <string>
#include <vector>

#include "gaitforge/phase/descriptor.h"
#include "gaitforge/phase/gene_slots.h"
#include "gaitforge/phase/phase.h"
#include "gaitforge/phase/urdf/robot.h"
#include "gaitforge/phase/urdf/settings.h"

namespace gaitforge {

using UrdfPrelude = PreludeStep<UrdfPhaseSettings>;

// The genes of `task` on `model`'s robot, in canonical order.
std::vector<std::string> urdfGeneNames(UrdfPhaseSettings::Task task, const UrdfRobotModel& model);

class UrdfPhase : public Phase {
 public:
  // Throws gaitforge::Error if the robot cannot be built or a prelude step fails to simulate.
  UrdfPhase(UrdfPhaseSettings settings, const std::vector<std::string>& gene_order,
            const std::vector<UrdfPrelude>& prelude);

  PhaseOutcome run(const std::vector<double>& genes, Recorder* recorder) override;
  // `genes` replayed under each trial's push, slope, bumps and friction (study/trial_spec.h)
  // for the trial's duration, stopped at a fall (a touch, a tilt, a limit passed): for
  // `evaluate --trials`. A phase's own [[phase.trial]] tables enter its fitness (run()).
  std::vector<TrialOutcome> runTrials(const std::vector<double>& genes,
                                      const std::vector<TrialSpec>& trials) override;
  double failureFitness() const override { return 0.0; }
  const Mechanism& mechanism() const override { return *model_.body.mechanism; }
  const UrdfRobotModel& model() const { return model_; }

 private:
  // One run from the start with the joints' functions set, scored (under `trial`'s conditions
  // when given).
  PhaseOutcome runScored(Recorder* recorder, const TrialSpec* trial);

  UrdfPhaseSettings settings_;
  UrdfRobotModel model_;
  GeneSlots slots_;
  double start_height_ = 0.0;  // the root's, at the start
};

// Model "urdf", costs stand and periodic_gait, options from urdfSettingsTable().
PhaseDescriptor urdfDescriptor();

}  // namespace gaitforge
