#pragma once
// The quadruped's phases (thesis sections 6.2-6.3): standing up, and trotting from where
// standing ended. One class runs both: the rig (rig.h) sets the joints' functions and
// simulates, the scores (scores.h) turn the scored state into a fitness, and a recorded trot
// adds its replays (replays.h).
//
// A body other than a foot touching the ground is a fall, scored as on the cart: halved and
// scaled by how long the run lasted; so is a torso pitched or rolled beyond max_tilt_deg
// (the trot's studies set 20 degrees: a dog keeps its torso level, doc/models.md). While
// optimizing, the run stops at the fall.
#include <string>
#include <vector>

#include "gaitforge/phase/descriptor.h"
#include "gaitforge/phase/gene_slots.h"
#include "gaitforge/phase/phase.h"
#include "gaitforge/phase/quadruped/rig.h"

namespace gaitforge {

class QuadrupedPhase : public Phase {
 public:
  // `gene_order`: the study's order of the task's genes (quadrupedGeneNames) and, with a body
  // of design genes (settings.designed_body), theirs among them.
  QuadrupedPhase(QuadrupedPhaseSettings settings, const std::vector<std::string>& gene_order,
                 const std::vector<QuadrupedPrelude>& prelude);

  PhaseOutcome run(const std::vector<double>& genes, Recorder* recorder) override;
  // Builds the design `genes` give, when it is not the one built (doc/bodies.md).
  const Mechanism& prepare(const std::vector<double>& genes) override;
  // phase/quadruped/trials.cpp.
  std::vector<TrialOutcome> runTrials(const std::vector<double>& genes,
                                      const std::vector<TrialSpec>& trials) override;
  double failureFitness() const override { return 0.0; }
  const Mechanism& mechanism() const override { return *rig_.model().mechanism; }
  const Quadruped& model() const { return rig_.model(); }
  const SimTK::State& startState() const { return rig_.start(); }

 private:
  // One run from the start, scored (under `trial`'s conditions when given; the recorder's
  // replays only for the unperturbed run).
  PhaseOutcome runScored(const std::vector<double>& canonical_genes, Recorder* recorder,
                         const TrialSpec* trial);

  // The task's genes of `genes` in canonical order, the rig rebuilt first for the design they
  // give (throws gaitforge::Error when that design cannot be built).
  std::vector<double> taskGenes(const std::vector<double>& genes);

  QuadrupedPhaseSettings settings_;
  std::vector<QuadrupedPrelude> prelude_;
  QuadrupedRig rig_;
  // The study's genes split: the task's (in slots_) and the design's, at these positions.
  struct GeneSplit {
    std::vector<std::size_t> task, design;
  };
  static GeneSplit splitGenes(const QuadrupedPhaseSettings& settings,
                              const std::vector<std::string>& order);
  GeneSplit split_;
  std::vector<double> design_;  // the design the rig is built with (empty: none)
  GeneSlots slots_;
};

// Model "quadruped", costs stand_up and trot, its options from quadrupedSettingsTable().
PhaseDescriptor quadrupedDescriptor();

}  // namespace gaitforge
