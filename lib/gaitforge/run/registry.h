#pragma once
// The names a study file can use and what they build: models and their costs (as Phases),
// optimizers and integrators. One place to add a model or an optimizer.
#include <functional>
#include <memory>

#include "gaitforge/opt/optimizer.h"
#include "gaitforge/phase/phase.h"
#include "gaitforge/study/catalog.h"
#include "gaitforge/study/study.h"

namespace gaitforge {

// What the study-file parser validates against.
const study::Catalog& catalog();

// Builds one Phase of `spec` (call once per worker thread: each gets its own Simbody system).
using PhaseFactory = std::function<std::unique_ptr<Phase>()>;
PhaseFactory phaseFactory(const study::PhaseSpec& spec);

std::unique_ptr<Optimizer> makeOptimizer(const study::OptimizerSpec& spec);

}  // namespace gaitforge
