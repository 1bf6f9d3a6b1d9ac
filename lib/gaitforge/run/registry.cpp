#include "gaitforge/run/registry.h"

#include "gaitforge/core/error.h"
#include "gaitforge/opt/analytic.h"
#include "gaitforge/opt/cmaes.h"
#include "gaitforge/opt/ga.h"
#include "gaitforge/opt/nlopt_optimizer.h"
#include "gaitforge/phase/forelimb_cart.h"
#include "gaitforge/phase/gene_slots.h"
#include "gaitforge/phase/quadruped.h"
#include "gaitforge/phase/single_forelimb_stand.h"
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

// The cart's tasks by cost name.
const std::vector<std::pair<std::string, CartTask>>& cartCosts() {
  static const std::vector<std::pair<std::string, CartTask>> costs = {
      {"stand_up", CartTask::Stand}, {"step", CartTask::Step}, {"walk", CartTask::Walk}};
  return costs;
}

study::OptionInfo choiceOption(std::string name, std::vector<std::string> choices,
                               std::string default_choice, std::string help) {
  study::OptionInfo o;
  o.name = std::move(name);
  o.choices = std::move(choices);
  o.default_choice = std::move(default_choice);
  o.help = std::move(help);
  return o;
}

study::OptionInfo numberOption(std::string name, double min, double max, double default_value,
                               std::string help) {
  study::OptionInfo o;
  o.name = std::move(name);
  o.min = min;
  o.max = max;
  o.default_value = default_value;
  o.help = std::move(help);
  return o;
}

void addForelimbModels(study::Catalog& c) {
  study::ModelInfo single;
  single.name = "single_forelimb";
  single.costs = {{"stand_up", SingleForelimbStandPhase::geneNames()}};
  c.models.push_back(single);

  const CartPhaseSettings d;
  for (const ScapulaJoint scapula : {ScapulaJoint::Pitch, ScapulaJoint::RollPitchYaw}) {
    study::ModelInfo cart;
    cart.name = scapula == ScapulaJoint::Pitch ? "forelimb_cart" : "forelimb_cart_rpy";
    for (const auto& [cost, task] : cartCosts())
      cart.costs.push_back({cost, ForelimbCartPhase::geneNames(task, scapula)});
    cart.options = {
        choiceOption("wheels", {"passive", "driven"}, "passive",
                     "the cart's wheels roll freely or are driven at wheel_speed"),
        numberOption("wheel_speed", -20, 20, d.wheel_speed,
                     "rad/s of driven wheels, + forward (section 5.4: 3.5)"),
        numberOption("standing_height", 0.05, 0.5, d.standing_height,
                     "m, target height of the scapula-body joints (section 5.2: 0.24)"),
        numberOption("frequency", 0.01, 10, d.frequency_hz,
                     "Hz of the periodic joint speeds (sections 4.3, 5.2: 0.8)"),
        numberOption("reference_speed", 0.001, 2, d.reference_speed,
                     "m/s, target forward speed of walking (section 5.2: 0.15)")};
    cart.handover = true;
    c.models.push_back(cart);
  }
}

// The task a phase's cost names, from a model's (cost, task) table.
template <typename Task>
Task taskOfCost(const std::vector<std::pair<std::string, Task>>& costs,
                const study::PhaseSpec& spec) {
  for (const auto& [cost, task] : costs)
    if (cost == spec.cost) return task;
  throw Error("model '" + spec.model + "' has no cost '" + spec.cost + "'");
}

// A number option of a phase, or `fallback` when the study does not set it.
double optionValue(const study::PhaseSpec& spec, const std::string& name, double fallback) {
  const auto it = spec.values.find(name);
  return it == spec.values.end() ? fallback : it->second;
}

std::string choiceValue(const study::PhaseSpec& spec, const std::string& name,
                        const std::string& fallback) {
  const auto it = spec.choices.find(name);
  return it == spec.choices.end() ? fallback : it->second;
}

CartPhaseSettings cartSettings(const study::PhaseSpec& spec) {
  CartPhaseSettings settings;
  settings.task = taskOfCost(cartCosts(), spec);
  settings.duration = spec.duration;
  settings.integrator = integratorSettings(spec.simulation);
  auto value = [&](const char* name, double fallback) { return optionValue(spec, name, fallback); };
  settings.wheels_driven = choiceValue(spec, "wheels", "passive") == "driven";
  settings.wheel_speed = value("wheel_speed", settings.wheel_speed);
  settings.standing_height = value("standing_height", settings.standing_height);
  settings.frequency_hz = value("frequency", settings.frequency_hz);
  settings.reference_speed = value("reference_speed", settings.reference_speed);
  return settings;
}

bool isCartModel(const std::string& model) {
  return model == "forelimb_cart" || model == "forelimb_cart_rpy";
}

const std::vector<std::pair<std::string, QuadrupedTask>>& quadrupedCosts() {
  static const std::vector<std::pair<std::string, QuadrupedTask>> costs = {
      {"stand_up", QuadrupedTask::Stand}, {"trot", QuadrupedTask::Trot}};
  return costs;
}

void addQuadrupedModel(study::Catalog& c) {
  const QuadrupedPhaseSettings d;
  study::ModelInfo quadruped;
  quadruped.name = "quadruped";
  for (const auto& [cost, task] : quadrupedCosts())
    quadruped.costs.push_back({cost, QuadrupedPhase::geneNames(task)});
  // The forelimbs' standing pulses: no default makes sense but the forelimb study's result,
  // which a study file states (studies/thesis/ch6_quadruped_stand.toml); 0 holds a joint.
  const auto& pulses = QuadrupedPhase::frontPulseNames();
  for (std::size_t i = 0; i < pulses.size(); ++i) {
    quadruped.options.push_back(
        pulses[i].back() == 'a'
            ? numberOption(pulses[i], -20, 20, d.front_pulses[i],
                           "rad/s, forelimb standing pulse amplitude (section 6.2.1)")
            : numberOption(pulses[i], 0, 10, d.front_pulses[i],
                           "s, forelimb standing pulse time (section 6.2.1)"));
  }
  quadruped.options.push_back(numberOption("standing_height", 0.05, 0.5, d.standing_height,
                                           "m, target height of the scapula-body joints"));
  quadruped.options.push_back(numberOption("frequency", 0.01, 10, d.frequency_hz,
                                           "Hz of the trot's joint speeds (section 6.2.3: 0.8)"));
  quadruped.options.push_back(numberOption("reference_speed", 0.001, 2, d.reference_speed,
                                           "m/s, target forward speed (section 6.2.3: 0.15)"));
  quadruped.options.push_back(numberOption("validation_duration", 0.1, 60,
                                           d.validation_duration,
                                           "s, the best trot's validation replay"));
  quadruped.options.push_back(numberOption("max_tilt_deg", 0, 90, d.max_tilt_deg,
                                           "torso pitch or roll counted as a fall; 0 = none"));
  quadruped.options.push_back(numberOption("elbow_phase_deg", -180, 180, d.elbow_phase_deg,
                                           "degrees the elbows' speeds lead the other joints; "
                                           "0 = Table 6.1's 0/180 sequences"));
  quadruped.options.push_back(numberOption("pattern_weight", 0, 10, d.pattern_weight,
                                           "weight of the trot contact-pattern term beside "
                                           "height and speed (1 each); 0 = the thesis's cost"));
  quadruped.options.push_back(numberOption("backward_weight", 0, 10, d.backward_weight,
                                           "weight of the trot's backward replay speed "
                                           "(against -reference_speed, or as "
                                           "backward_required_speed); 0 = not scored"));
  quadruped.options.push_back(numberOption(
      "backward_required_speed", 0, 2, d.backward_required_speed,
      "m/s; > 0: the backward term is full once the replay goes backward this fast (a "
      "requirement, not a target); 0 = scored against -reference_speed"));
  quadruped.options.push_back(choiceOption(
      "backward_reading", {"time_reversed", "mirrored"}, "time_reversed",
      "the backward replay the backward term scores: every joint's motion reversed in time, "
      "or each joint moving as its front-back mirror image (pitch and yaw reversed)"));
  quadruped.options.push_back(choiceOption(
      "joint_start", {"rest", "mid_range"}, "rest",
      "each trot speed starts at phase 0 (rest, the thesis: angles swing to one side of the "
      "standing posture) or a quarter cycle on (mid_range: angles oscillate about it)"));
  quadruped.handover = true;
  c.models.push_back(quadruped);
}

QuadrupedPhaseSettings quadrupedSettings(const study::PhaseSpec& spec) {
  QuadrupedPhaseSettings settings;
  settings.task = taskOfCost(quadrupedCosts(), spec);
  settings.duration = spec.duration;
  settings.integrator = integratorSettings(spec.simulation);
  auto value = [&](const std::string& name, double fallback) {
    return optionValue(spec, name, fallback);
  };
  const auto& pulses = QuadrupedPhase::frontPulseNames();
  for (std::size_t i = 0; i < pulses.size(); ++i)
    settings.front_pulses[i] = value(pulses[i], settings.front_pulses[i]);
  settings.standing_height = value("standing_height", settings.standing_height);
  settings.frequency_hz = value("frequency", settings.frequency_hz);
  settings.reference_speed = value("reference_speed", settings.reference_speed);
  settings.validation_duration = value("validation_duration", settings.validation_duration);
  settings.max_tilt_deg = value("max_tilt_deg", settings.max_tilt_deg);
  settings.elbow_phase_deg = value("elbow_phase_deg", settings.elbow_phase_deg);
  settings.pattern_weight = value("pattern_weight", settings.pattern_weight);
  settings.backward_weight = value("backward_weight", settings.backward_weight);
  settings.backward_required_speed =
      value("backward_required_speed", settings.backward_required_speed);
  settings.mid_range_start = choiceValue(spec, "joint_start", "rest") == "mid_range";
  settings.backward_reading =
      choiceValue(spec, "backward_reading", "time_reversed") == "mirrored"
          ? QuadrupedPhaseSettings::Motion::Mirrored
          : QuadrupedPhaseSettings::Motion::TimeReversed;
  return settings;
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
    addForelimbModels(c);
    addQuadrupedModel(c);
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

PhaseFactory phaseFactory(const study::PhaseSpec& spec,
                          const std::vector<HandoverStep>& prelude) {
  const IntegratorSettings settings = integratorSettings(spec.simulation);
  const std::vector<std::string> genes = geneNamesOf(spec);
  const double duration = spec.duration;
  GF_CHECK(prelude.empty() || isCartModel(spec.model) || spec.model == "quadruped",
           "model '" << spec.model << "' cannot start from another phase's final state");
  if (spec.model == "two_link" && spec.cost == "min_spring_length") {
    return [=]() -> std::unique_ptr<Phase> {
      return std::make_unique<TwoLinkSpringPhase>(TwoLinkSpec{}, duration, settings, genes);
    };
  }
  if (spec.model == "single_forelimb" && spec.cost == "stand_up") {
    return [=]() -> std::unique_ptr<Phase> {
      return std::make_unique<SingleForelimbStandPhase>(ForelimbSpec{}, duration, settings,
                                                        genes);
    };
  }
  if (isCartModel(spec.model)) {
    ForelimbCartSpec cart;
    cart.limb.scapula_joint =
        spec.model == "forelimb_cart" ? ScapulaJoint::Pitch : ScapulaJoint::RollPitchYaw;
    const CartPhaseSettings phase_settings = cartSettings(spec);
    std::vector<CartPrelude> steps;
    for (const auto& step : prelude) {
      GF_CHECK(isCartModel(step.spec.model),
               "phase '" << spec.name << "' cannot start from phase '" << step.spec.name
                         << "' of model '" << step.spec.model << "'");
      CartPrelude p;
      p.settings = cartSettings(step.spec);
      const GeneSlots slots(ForelimbCartPhase::geneNames(p.settings.task, cart.limb.scapula_joint),
                            geneNamesOf(step.spec), step.spec.model);
      p.genes = slots.canonical(step.genes);
      steps.push_back(std::move(p));
    }
    return [=]() -> std::unique_ptr<Phase> {
      return std::make_unique<ForelimbCartPhase>(cart, phase_settings, genes, steps);
    };
  }
  if (spec.model == "quadruped") {
    const QuadrupedPhaseSettings phase_settings = quadrupedSettings(spec);
    std::vector<QuadrupedPrelude> steps;
    for (const auto& step : prelude) {
      GF_CHECK(step.spec.model == "quadruped",
               "phase '" << spec.name << "' cannot start from phase '" << step.spec.name
                         << "' of model '" << step.spec.model << "'");
      QuadrupedPrelude p;
      p.settings = quadrupedSettings(step.spec);
      const GeneSlots slots(QuadrupedPhase::geneNames(p.settings.task), geneNamesOf(step.spec),
                            step.spec.model);
      p.genes = slots.canonical(step.genes);
      steps.push_back(std::move(p));
    }
    return [=]() -> std::unique_ptr<Phase> {
      return std::make_unique<QuadrupedPhase>(QuadrupedSpec{}, phase_settings, genes, steps);
    };
  }
  throw Error("no phase for model '" + spec.model + "' with cost '" + spec.cost + "'");
}

PhaseInstance makePhaseInstance(const study::PhaseSpec& spec, int threads,
                                const std::vector<HandoverStep>& prelude) {
  PhaseInstance instance;
  if (spec.model == "analytic") {
    instance.problem = std::make_unique<AnalyticProblem>(
        spec.cost, static_cast<int>(spec.genes.size()), spec.genes.front().min,
        spec.genes.front().max, threads);
    return instance;
  }
  auto problem =
      std::make_unique<PhaseProblem>(spec.genes, phaseFactory(spec, prelude), threads);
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
