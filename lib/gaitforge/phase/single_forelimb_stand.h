#pragma once
// One forelimb standing up (thesis section 3.3): a smooth speed pulse (a, t1, t2; Fig. 3.6) for
// each of the three pitch joints. Fitness after the run: the four standing terms of
// cost/standing.h. The limb is the thesis's, or the one leg of the body file the phase names;
// that file's ranges are design genes (doc/bodies.md), the thesis's scapula length and slant
// among them (studies/bodies/thesis_single_forelimb.toml). A design gene changes the limb's
// geometry, so the model is rebuilt when one changes (a few hundred microseconds).
#include <optional>
#include <string>
#include <vector>

#include "gaitforge/model/single_forelimb.h"
#include "gaitforge/phase/descriptor.h"
#include "gaitforge/phase/gene_slots.h"
#include "gaitforge/phase/phase.h"
#include "gaitforge/phase/standing_pulses.h"
#include "gaitforge/study/study.h"

namespace gaitforge {

class SingleForelimbStandPhase : public Phase {
 public:
  static const std::vector<std::string>& geneNames();  // the pulses of the three pitch joints

  // `limb` runs as given, or, with `designed`, the body's one leg at its design genes, which
  // `gene_order` then holds after the pulses (the order the study reader gives them).
  SingleForelimbStandPhase(const ForelimbSpec& limb, double duration, IntegratorSettings settings,
                           const std::vector<std::string>& gene_order,
                           std::optional<study::BodyDescription> designed = std::nullopt);

  PhaseOutcome run(const std::vector<double>& genes, Recorder* recorder) override;
  double failureFitness() const override { return 0.0; }
  // The model of the last run (the body at its ranges' middles before the first).
  const Mechanism& mechanism() const override { return *model_.mechanism; }
  const Mechanism& prepare(const std::vector<double>& genes) override;

 private:
  ForelimbSpec spec_;
  double duration_;
  IntegratorSettings settings_;
  std::optional<study::BodyDescription> designed_;
  std::vector<double> design_;  // the design genes spec_ was built from
  GeneSlots slots_;
  SingleForelimb model_;
};

// Model "single_forelimb", cost stand_up; no options; a body file of one leg (doc/bodies.md).
PhaseDescriptor singleForelimbStandDescriptor();

}  // namespace gaitforge
