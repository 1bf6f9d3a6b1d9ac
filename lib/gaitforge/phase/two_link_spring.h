#pragma once
// The two-link spring case study (thesis section 2.4.3): each pitch joint follows a sine speed
// y = A sin(ωt + φ) (eq. 2.2) with its three genes; after the run, fitness is eq. 2.3 of the
// shortest spring length (cost/spring_compression.h).
#include <string>
#include <vector>

#include "gaitforge/model/two_link.h"
#include "gaitforge/phase/descriptor.h"
#include "gaitforge/phase/gene_slots.h"
#include "gaitforge/phase/phase.h"

namespace gaitforge {

class TwoLinkSpringPhase : public Phase {
 public:
  // The genes this phase maps onto the model, in the order of Table 2.3.
  static const std::vector<std::string>& geneNames();

  // `gene_order` names the genes of run()'s vectors in order; it must be a permutation of
  // geneNames().
  TwoLinkSpringPhase(const TwoLinkSpec& spec, double duration, IntegratorSettings settings,
                     const std::vector<std::string>& gene_order);

  PhaseOutcome run(const std::vector<double>& genes, Recorder* recorder) override;
  double failureFitness() const override { return 0.0; }
  const Mechanism& mechanism() const override { return *mechanism_; }

 private:
  std::unique_ptr<Mechanism> mechanism_;
  double duration_;
  IntegratorSettings settings_;
  GeneSlots slots_;
};

// Model "two_link", cost min_spring_length; no options.
PhaseDescriptor twoLinkSpringDescriptor();

}  // namespace gaitforge
