#include "gaitforge/run/registry.h"

#include "gaitforge/core/error.h"
#include "gaitforge/opt/analytic.h"
#include "gaitforge/opt/cmaes.h"
#include "gaitforge/opt/ga.h"
#include "gaitforge/opt/nlopt_optimizer.h"
#include "gaitforge/phase/two_link_spring.h"
#include "gaitforge/run/phase_problem.h"
#include "gaitforge/sim/simulation.h"
#include "gaitforge/simopt/simbody_cmaes.h"

namespace gaitforge {

namespace {

std::vector<study::SettingInfo> gaSettingInfo() {
  const GaSettings d;
  return {
      {"population", true, 2, 100000, double(d.population),
       "individuals per generation (thesis: 100)"},
      {"generations", true, 0, 1e6, double(d.generations),
       "generations, the initial one included; 0 = as many as the budget allows"},
      {"elites", true, 0, 100000, double(d.elites),
       "best individuals kept unchanged (thesis: 5)"},
      {"crossover_rate", false, 0, 1, d.crossover_rate,
       "probability that an adjacent pair crosses (thesis: 0.85)"},
      {"swap_probability", false, 0, 1, d.swap_probability,
       "per gene of a crossing pair (thesis: 0.5)"},
      {"mutation_rate", false, 0, 1, d.mutation_rate, "per gene (thesis: 0.05)"},
      {"mutation_step", false, 1e-9, 2, d.mutation_step,
       "largest mutation in the [-1, 1] encoding, divided by generation + 1 (thesis: 0.25)"},
  };
}

std::vector<study::SettingInfo> cmaesSettingInfo() {
  const CmaesSettings d;
  return {
      {"population", true, 0, 100000, double(d.population),
       "points per generation; 0 = 4 + floor(3 ln n)"},
      {"initial_step", false, 1e-6, 2, d.initial_step,
       "initial step size sigma in the [-1, 1] encoding"},
      {"restarts", true, 0, 20, double(d.restarts),
       "IPOP restarts, each doubling the population"},
  };
}

std::vector<study::SettingInfo> simbodyCmaesSettingInfo() {
  const SimbodyCmaesSettings d;
  return {
      {"population", true, 0, 100000, double(d.population),
       "points per generation; 0 = Simbody's default 4 + floor(3 ln n)"},
      {"initial_step", false, 1e-6, 2, d.initial_step,
       "initial step size in the [-1, 1] encoding"},
  };
}

std::vector<study::SettingInfo> nloptSettingInfo() {
  const NloptSettings d;
  return {
      {"initial_step", false, 0, 2, d.initial_step,
       "initial step in the [-1, 1] encoding; 0 = NLopt's default"},
      {"report_every", true, 0, 1e6, double(d.report_every),
       "evaluations per history row; 0 = 10 x dimension"},
  };
}

const std::string kNloptPrefix = "nlopt:";

IntegratorSettings integratorSettings(const study::SimulationSettings& s) {
  IntegratorSettings settings;
  settings.integrator = s.integrator;
  settings.accuracy = s.accuracy;
  settings.output_rate_hz = s.output_rate_hz;
  return settings;
}

std::vector<std::string> geneNamesOf(const study::PhaseSpec& spec) {
  std::vector<std::string> names;
  for (const auto& gene : spec.genes) names.push_back(gene.name);
  return names;
}

}  // namespace

const study::Catalog& catalog() {
  static const study::Catalog c = [] {
    study::Catalog c;
    study::ModelInfo two_link;
    two_link.name = "two_link";
    two_link.costs = {{"min_spring_length", TwoLinkSpringPhase::geneNames()}};
    c.models.push_back(two_link);
    study::ModelInfo analytic;
    analytic.name = "analytic";
    // Analytic genes are x0..x{dimension-1}, given by the phase's dimension, not by name.
    for (const auto& function : analyticFunctionNames()) analytic.costs.push_back({function, {}});
    analytic.analytic = true;
    c.models.push_back(analytic);
    c.optimizers.push_back({"ga", gaSettingInfo()});
    c.optimizers.push_back({"cmaes", cmaesSettingInfo()});
    c.optimizers.push_back({"simbody-cmaes", simbodyCmaesSettingInfo()});
    for (const auto& algorithm : nloptAlgorithmNames())
      c.optimizers.push_back({kNloptPrefix + algorithm, nloptSettingInfo()});
    c.integrators = integratorNames();
    return c;
  }();
  return c;
}

PhaseFactory phaseFactory(const study::PhaseSpec& spec) {
  const IntegratorSettings settings = integratorSettings(spec.simulation);
  const std::vector<std::string> genes = geneNamesOf(spec);
  const double duration = spec.duration;
  if (spec.model == "two_link" && spec.cost == "min_spring_length") {
    return [=]() -> std::unique_ptr<Phase> {
      return std::make_unique<TwoLinkSpringPhase>(TwoLinkSpec{}, duration, settings, genes);
    };
  }
  throw Error("no phase for model '" + spec.model + "' with cost '" + spec.cost + "'");
}

PhaseInstance makePhaseInstance(const study::PhaseSpec& spec, int threads) {
  PhaseInstance instance;
  if (spec.model == "analytic") {
    instance.problem = std::make_unique<AnalyticProblem>(
        spec.cost, static_cast<int>(spec.genes.size()), spec.genes.front().min,
        spec.genes.front().max, threads);
    return instance;
  }
  auto problem = std::make_unique<PhaseProblem>(spec.genes, phaseFactory(spec), threads);
  instance.simulated = problem.get();
  instance.problem = std::move(problem);
  return instance;
}

std::unique_ptr<Optimizer> makeOptimizer(const study::OptimizerSpec& spec) {
  if (spec.name == "ga") return std::make_unique<GeneticAlgorithm>(gaSettingsFromMap(spec.settings));
  if (spec.name == "cmaes") return std::make_unique<Cmaes>(cmaesSettingsFromMap(spec.settings));
  if (spec.name == "simbody-cmaes")
    return std::make_unique<SimbodyCmaes>(simbodyCmaesSettingsFromMap(spec.settings));
  if (spec.name.rfind(kNloptPrefix, 0) == 0)
    return makeNloptOptimizer(spec.name.substr(kNloptPrefix.size()),
                              nloptSettingsFromMap(spec.settings));
  throw Error("unknown optimizer '" + spec.name + "'");
}

}  // namespace gaitforge
