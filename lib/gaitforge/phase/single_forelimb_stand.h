#pragma once
// One forelimb standing up (thesis section 3.3): eleven genes, a smooth speed pulse (a, t1, t2;
// Fig. 3.6) for each of the three pitch joints plus the scapula's length and slant angle.
// Fitness after the run: the four standing terms of cost/standing.h. The scapula genes change
// the limb's geometry, so each run builds its own model (a few hundred microseconds).
#include <string>
#include <vector>

#include "gaitforge/model/single_forelimb.h"
#include "gaitforge/phase/descriptor.h"
#include "gaitforge/phase/gene_slots.h"
#include "gaitforge/phase/phase.h"
#include "gaitforge/phase/standing_pulses.h"

namespace gaitforge {

class SingleForelimbStandPhase : public Phase {
 public:
  static const std::vector<std::string>& geneNames();  // pulses, scapula_length, slant_angle

  SingleForelimbStandPhase(const ForelimbSpec& spec, double duration, IntegratorSettings settings,
                           const std::vector<std::string>& gene_order);

  PhaseOutcome run(const std::vector<double>& genes, Recorder* recorder) override;
  double failureFitness() const override { return 0.0; }
  // The model of the last run (the default geometry before the first).
  const Mechanism& mechanism() const override { return *model_.mechanism; }
  const Mechanism& prepare(const std::vector<double>& genes) override;

 private:
  ForelimbSpec spec_;
  double duration_;
  IntegratorSettings settings_;
  GeneSlots slots_;
  SingleForelimb model_;
};

// Model "single_forelimb", cost stand_up; no options.
PhaseDescriptor singleForelimbStandDescriptor();

}  // namespace gaitforge
