#include "gaitforge/run/registry.h"

#include "gaitforge/run/handover.h"

#include <functional>

#include "gaitforge/core/error.h"
#include "gaitforge/opt/cmaes.h"
#include "gaitforge/opt/ga.h"
#include "gaitforge/opt/nlopt_optimizer.h"
#include "gaitforge/opt/nsga2.h"
#include "gaitforge/phase/analytic.h"
#include "gaitforge/phase/forelimb_cart.h"
#include "gaitforge/phase/quadruped/phase.h"
#include "gaitforge/phase/single_forelimb_stand.h"
#include "gaitforge/phase/two_link_spring.h"
#include "gaitforge/phase/urdf/phase.h"
#include "gaitforge/run/phase_problem.h"
#include "gaitforge/simopt/simbody_cmaes.h"

namespace gaitforge {

namespace {

struct OptimizerDescriptor {
  study::OptimizerInfo info;
  std::function<std::unique_ptr<Optimizer>(const SettingValues&)> make;
};

// An optimizer whose settings struct S has `table` and whose class O is built from S.
template <typename O, typename S>
OptimizerDescriptor optimizer(const std::string& name, const SettingsTable<S>& table) {
  return {{name, table.schema(),
           [&table](const SettingValues& v, std::size_t n, long budget) {
             return O(table.read(v)).problemWith(n, budget);
           }},
          [&table](const SettingValues& v) { return std::make_unique<O>(table.read(v)); }};
}

const std::vector<OptimizerDescriptor>& optimizerDescriptors() {
  static const std::vector<OptimizerDescriptor> all = [] {
    std::vector<OptimizerDescriptor> d = {
        optimizer<GeneticAlgorithm>("ga", gaSettingsTable()),
        optimizer<Cmaes>("cmaes", cmaesSettingsTable()),
        optimizer<SimbodyCmaes>("simbody-cmaes", simbodyCmaesSettingsTable()),
        optimizer<Nsga2>("nsga2", nsga2SettingsTable())};
    for (const auto& algorithm : nloptAlgorithmNames()) {
      d.push_back({{"nlopt:" + algorithm, nloptSettingsTable().schema(),
                    [algorithm](const SettingValues& v, std::size_t n, long budget) {
                      return NloptOptimizer(algorithm, nloptSettingsTable().read(v))
                          .problemWith(n, budget);
                    }},
                   [algorithm](const SettingValues& v) {
                     return makeNloptOptimizer(algorithm, nloptSettingsTable().read(v));
                   }});
    }
    return d;
  }();
  return all;
}

}  // namespace

const std::vector<PhaseDescriptor>& phaseDescriptors() {
  static const std::vector<PhaseDescriptor> all = [] {
    std::vector<PhaseDescriptor> d = {twoLinkSpringDescriptor(), analyticDescriptor(),
                                      singleForelimbStandDescriptor()};
    for (auto& cart : forelimbCartDescriptors()) d.push_back(std::move(cart));
    d.push_back(quadrupedDescriptor());
    d.push_back(urdfDescriptor());
    return d;
  }();
  return all;
}

const PhaseDescriptor& phaseDescriptor(const std::string& model) {
  for (const auto& d : phaseDescriptors())
    if (d.info.name == model) return d;
  throw Error("no phase type for model '" + model + "'");
}

const study::Catalog& catalog() {
  static const study::Catalog c = [] {
    study::Catalog c;
    for (const auto& d : phaseDescriptors()) c.models.push_back(d.info);
    for (const auto& d : optimizerDescriptors()) c.optimizers.push_back(d.info);
    c.simulation = integratorSettingsTable().schema();
    c.handover_file_phases = [](const std::string& path) {
      std::vector<study::PhaseSpec> phases;
      for (const auto& step : readHandoverFile(path).steps) phases.push_back(step.spec);
      return phases;
    };
    return c;
  }();
  return c;
}

PhaseFactory phaseFactory(const study::PhaseSpec& spec,
                          const std::vector<HandoverStep>& prelude) {
  const PhaseDescriptor& d = phaseDescriptor(spec.model);
  GF_CHECK(d.phases, "model '" << spec.model << "' is not simulated");
  GF_CHECK(prelude.empty() || d.info.handover,
           "model '" << spec.model << "' cannot start from another phase's final state");
  return d.phases(spec, prelude);
}

PhaseInstance makePhaseInstance(const study::PhaseSpec& spec, int threads,
                                const std::vector<HandoverStep>& prelude) {
  PhaseInstance instance;
  const PhaseDescriptor& d = phaseDescriptor(spec.model);
  if (d.problem) {
    instance.problem = d.problem(spec, threads);
    return instance;
  }
  auto problem = std::make_unique<PhaseProblem>(spec.genes, phaseFactory(spec, prelude), threads);
  instance.simulated = problem.get();
  instance.problem = std::move(problem);
  return instance;
}

std::unique_ptr<Optimizer> makeOptimizer(const study::OptimizerSpec& spec) {
  for (const auto& d : optimizerDescriptors())
    if (d.info.name == spec.algorithm) return d.make(spec.settings);
  throw Error("unknown optimizer '" + spec.algorithm + "'");
}

}  // namespace gaitforge
