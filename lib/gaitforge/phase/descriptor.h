#pragma once
// A phase type as the registry lists it (run/registry.h): the model name a study writes, its
// costs with their genes, its options, whether it hands over, and how to build it from a
// validated PhaseSpec. Each phase class has its descriptor beside it; adding a phase type is
// writing one and listing it in run/registry.cpp.
#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "gaitforge/core/error.h"
#include "gaitforge/opt/problem.h"
#include "gaitforge/phase/gene_slots.h"
#include "gaitforge/phase/phase.h"
#include "gaitforge/study/catalog.h"
#include "gaitforge/study/study.h"

namespace gaitforge {

// A phase that ran: what it was and the genes it ran, in spec.genes order (run/handover.h
// stores chains of them).
struct HandoverStep {
  study::PhaseSpec spec;
  std::vector<double> genes;
};

// Builds one Phase (call once per worker thread: each gets its own Simbody system).
using PhaseFactory = std::function<std::unique_ptr<Phase>()>;

struct PhaseDescriptor {
  study::ModelInfo info;  // name, costs and their genes, options, analytic, handover
  // Simulated phases: the factory for `spec`, every evaluation starting where `prelude` (only
  // for info.handover) ended.
  std::function<PhaseFactory(const study::PhaseSpec& spec, const std::vector<HandoverStep>& prelude)>
      phases;
  // Analytic phases (info.analytic): the problem itself, evaluated on `threads` threads.
  std::function<std::unique_ptr<Problem>(const study::PhaseSpec& spec, int threads)> problem;
};

// The genes of a phase in study order, by name.
std::vector<std::string> geneNamesOf(const study::PhaseSpec& spec);
// The phase's [phase.simulation] as the simulator takes it.
IntegratorSettings integratorOf(const study::PhaseSpec& spec);

// The task a phase's cost names, from a model's (cost, task) list.
template <typename Task>
Task taskOfCost(const std::vector<std::pair<std::string, Task>>& costs,
                const study::PhaseSpec& spec) {
  for (const auto& [cost, task] : costs)
    if (cost == spec.cost) return task;
  throw Error("model '" + spec.model + "' has no cost '" + spec.cost + "'");
}

// One earlier phase to re-simulate before every evaluation: its settings and its genes in
// the canonical order of its task.
template <typename Settings>
struct PreludeStep {
  Settings settings;
  std::vector<double> genes;
};

// The prelude of `phase` from the hand-over's steps: each step must be of a model in
// `starts_from` (the model's ModelInfo::starts_from, which the parser checks first);
// `settingsOf` reads its settings and `canonicalGenes` names its genes in canonical order.
template <typename Settings>
std::vector<PreludeStep<Settings>> preludeSteps(
    const study::PhaseSpec& phase, const std::vector<HandoverStep>& handover,
    const std::vector<std::string>& starts_from,
    const std::function<Settings(const study::PhaseSpec&)>& settingsOf,
    const std::function<std::vector<std::string>(const Settings&)>& canonicalGenes) {
  std::vector<PreludeStep<Settings>> steps;
  for (const auto& step : handover) {
    const bool accepted = std::find(starts_from.begin(), starts_from.end(), step.spec.model) !=
                          starts_from.end();
    GF_CHECK(accepted, "phase '" << phase.name << "' cannot start from phase '"
                                 << step.spec.name << "' of model '" << step.spec.model << "'");
    PreludeStep<Settings> p{settingsOf(step.spec), {}};
    const GeneSlots slots(canonicalGenes(p.settings), geneNamesOf(step.spec), step.spec.model);
    p.genes = slots.canonical(step.genes);
    steps.push_back(std::move(p));
  }
  return steps;
}

}  // namespace gaitforge
