#pragma once
// The names a study file can use and what they build: models and their costs (as Problems),
// optimizers and integrators. One place to add a model or an optimizer.
#include <functional>
#include <memory>

#include "gaitforge/opt/optimizer.h"
#include "gaitforge/phase/phase.h"
#include "gaitforge/run/handover.h"
#include "gaitforge/study/catalog.h"
#include "gaitforge/study/study.h"

namespace gaitforge {

class PhaseProblem;

// What the study-file parser validates against.
const study::Catalog& catalog();

// Builds one Phase of a simulated `spec` (call once per worker thread: each gets its own
// Simbody system). A non-empty `prelude` (models with hand-over only) makes every evaluation
// start where those earlier phases ended.
using PhaseFactory = std::function<std::unique_ptr<Phase>()>;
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
