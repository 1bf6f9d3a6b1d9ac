#pragma once
// The names a study file can use and what they build: the list of phase types (each a
// descriptor beside its phase class, phase/descriptor.h) and of optimizers (each with its
// settings table). Adding a phase type or an optimizer is one entry in registry.cpp.
#include <memory>
#include <string>
#include <vector>

#include "gaitforge/opt/optimizer.h"
#include "gaitforge/phase/descriptor.h"
#include "gaitforge/study/catalog.h"
#include "gaitforge/study/study.h"

namespace gaitforge {

class PhaseProblem;

// Every phase type, in the order a study's errors list them.
const std::vector<PhaseDescriptor>& phaseDescriptors();
// The descriptor of `model`; throws gaitforge::Error for a name none has.
const PhaseDescriptor& phaseDescriptor(const std::string& model);

// What the study-file parser validates against.
const study::Catalog& catalog();

// Builds one Phase of a simulated `spec` per call. A non-empty `prelude` (models with
// hand-over only) makes every evaluation start where those earlier phases ended.
PhaseFactory phaseFactory(const study::PhaseSpec& spec,
                          const std::vector<HandoverStep>& prelude = {});

// A study phase ready to optimize. `simulated` points into `problem` for simulated phases
// (for replays with recording) and is null for analytic ones.
struct PhaseInstance {
  std::unique_ptr<Problem> problem;
  PhaseProblem* simulated = nullptr;
};
PhaseInstance makePhaseInstance(const study::PhaseSpec& spec, int threads,
                                const std::vector<HandoverStep>& prelude = {});

std::unique_ptr<Optimizer> makeOptimizer(const study::OptimizerSpec& spec);

}  // namespace gaitforge
