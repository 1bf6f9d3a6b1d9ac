#include "gaitforge/phase/quadruped/phase.h"

#include "gaitforge/model/legged_body_settings.h"
#include "gaitforge/phase/body_description.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <optional>

#include <fmt/format.h>

#include "gaitforge/phase/quadruped/replays.h"
#include "gaitforge/phase/quadruped/scores.h"
#include "gaitforge/phase/quadruped/trial_conditions.h"
#include "gaitforge/phase/quadruped/watchers.h"

namespace gaitforge {

namespace {

// Where the run ended and how: heights, attitude, heading, distance, falls, steps.
// `final_state` realized to Velocity.
std::vector<std::pair<std::string, double>> endMetrics(const Quadruped& model,
                                                       const SimTK::Vec3& torso0,
                                                       const SimTK::State& final_state,
                                                       const GroundTouchMonitor& touch,
                                                       const TiltMonitor& tilt,
                                                       const SimulationStatus& status) {
  const SimTK::Vec3 torso = model.torso.getBodyOriginLocation(final_state);
  const double T = std::max(final_state.getTime(), 1e-9);
  const auto [pitch, roll] = torsoAttitude(model.torso, final_state);
  const SimTK::UnitVec3 ahead = model.torso.getBodyRotation(final_state).x();
  return {{"standing_height_m", model.standingHeight(final_state)},
          {"front_height_m", model.frontHeight(final_state)},
          {"hind_height_m", model.hindHeight(final_state)},
          {"torso_pitch_deg", pitch},
          {"torso_roll_deg", roll},
          {"heading_deg", std::atan2(-ahead[2], ahead[0]) * kDegreesPerRadian},
          {"forward_speed_m_s", (torso[0] - torso0[0]) / T},
          {"forward_distance_m", torso[0] - torso0[0]},
          {"lateral_drift_m", torso[2] - torso0[2]},
          {"touched_ground", touch.touched() ? 1.0 : 0.0},
          {"touch_time_s", touch.touchTime()},
          {"tilted", tilt.tilted() ? 1.0 : 0.0},
          {"tilt_time_s", tilt.tiltTime()},
          {"simulated_s", status.end_time},
          {"integrator_steps", static_cast<double>(status.steps)}};
}

}  // namespace

namespace {

std::vector<std::string> pick(const std::vector<std::string>& names,
                              const std::vector<std::size_t>& at) {
  std::vector<std::string> out;
  for (std::size_t i : at) out.push_back(names[i]);
  return out;
}

}  // namespace

// Positions of `order`'s design genes (the designed body's), then of the rest.
QuadrupedPhase::GeneSplit QuadrupedPhase::splitGenes(const QuadrupedPhaseSettings& settings,
                                                     const std::vector<std::string>& order) {
  std::vector<std::size_t> task, design;
  std::vector<std::string> design_names;
  if (settings.designed_body)
    for (const auto& gene : settings.designed_body->design) design_names.push_back(gene.name);
  for (const std::string& name : design_names) {
    const auto at = std::find(order.begin(), order.end(), name);
    GF_CHECK(at != order.end(), "quadruped: no gene for the body's design gene " << name);
    design.push_back(static_cast<std::size_t>(at - order.begin()));
  }
  for (std::size_t i = 0; i < order.size(); ++i)
    if (std::find(design.begin(), design.end(), i) == design.end()) task.push_back(i);
  return {task, design};
}

QuadrupedPhase::QuadrupedPhase(QuadrupedPhaseSettings settings,
                               const std::vector<std::string>& gene_order,
                               const std::vector<QuadrupedPrelude>& prelude)
    : settings_(withFootOverrides(std::move(settings))),
      prelude_(prelude),
      rig_(settings_.model, prelude),
      split_(splitGenes(settings_, gene_order)),
      slots_(quadrupedGeneNames(settings_.task, settings_.middle_genes),
             pick(gene_order, split_.task), "quadruped") {
  if (settings_.designed_body)
    for (const auto& gene : settings_.designed_body->design)
      design_.push_back((gene.min + gene.max) / 2);  // the body as its file describes it
}

std::vector<double> QuadrupedPhase::taskGenes(const std::vector<double>& genes) {
  GF_CHECK(genes.size() == split_.task.size() + split_.design.size(),
           "quadruped: " << genes.size() << " genes for "
                         << split_.task.size() + split_.design.size());
  if (!split_.design.empty()) {
    std::vector<double> design;
    for (std::size_t i : split_.design) design.push_back(genes[i]);
    if (design != design_) {
      QuadrupedPhaseSettings settings = settings_;
      settings.model.body = bodySpecOf(withDesign(*settings_.designed_body, design));
      settings = withFootOverrides(settings);
      rig_ = QuadrupedRig(settings.model, prelude_);  // throws for a design it cannot build
      settings_.model = settings.model;
      design_ = design;
    }
  }
  std::vector<double> task;
  for (std::size_t i : split_.task) task.push_back(genes[i]);
  return slots_.canonical(task);
}

const Mechanism& QuadrupedPhase::prepare(const std::vector<double>& genes) {
  taskGenes(genes);
  return mechanism();
}


PhaseOutcome QuadrupedPhase::run(const std::vector<double>& genes, Recorder* recorder) {
  std::vector<double> p;
  try {
    p = taskGenes(genes);
  } catch (const std::exception& e) {
    return failedOutcome(failureFitness(), e.what());
  }
  PhaseOutcome outcome = runScored(p, recorder, nullptr);
  if (settings_.trials.empty() || outcome.evaluation.countsAsFailed()) return outcome;
  std::vector<PhaseOutcome> trials;
  for (const TrialSpec& trial : settings_.trials) trials.push_back(runScored(p, nullptr, &trial));
  combineWithTrials(outcome, trials, settings_.trials_worst,
                    settings_.objectives == QuadrupedPhaseSettings::Objectives::SpeedAndPower,
                    failureFitness(), {"touched_ground", "tilted"});
  return outcome;
}

PhaseOutcome QuadrupedPhase::runScored(const std::vector<double>& p, Recorder* recorder,
                                       const TrialSpec* trial) {
  PhaseOutcome outcome;
  try {
    rig_.setJointFunctions(settings_, p);
    const Quadruped& model = rig_.model();
    Mechanism& m = rig_.mechanism();
    const SimTK::State& s0 = rig_.start();
    m.system.realize(s0, SimTK::Stage::Position);
    const SimTK::Vec3 torso0 = model.torso.getBodyOriginLocation(s0);
    // A trial's conditions for this run only (its duration is the phase's).
    std::optional<TrialConditions> conditions;
    std::optional<SimTK::State> trial_start;
    if (trial) {
      Quadruped& pushed = rig_.updModel();
      conditions.emplace(*pushed.mechanism, *pushed.pushes,
                         settings_.model.limb().contact.material.friction_dynamic, *trial,
                         torso0[0], settings_.duration);
      trial_start = trialStart(*model.mechanism, s0, *trial);
    }

    GroundTouchMonitor touch(m, recorder == nullptr);
    TiltMonitor tilt(model.torso, settings_.max_tilt_deg, recorder == nullptr);
    const bool penalty = settings_.torque_limit_penalty;
    TorqueLimitMonitor torque(m, settings_.torque_limit, recorder == nullptr, !penalty);
    AttitudeRange attitude(model.torso);
    FootContactTrace feet(model);
    std::vector<SimulationObserver*> observers = {&touch, &tilt};
    if (settings_.torque_limit > 0) observers.push_back(&torque);
    WorkMeter work(m);
    const bool meters_work =
        isTrot(settings_.task) && (settings_.cot_weight > 0 || settings_.energyObjectives());
    if (meters_work) observers.push_back(&work);
    const bool trot = isTrot(settings_.task);
    const bool watches_feet =
        trot && (settings_.pattern_weight > 0 || settings_.touchdown_weight > 0 ||
                 settings_.slip_weight > 0 ||
                 settings_.objectives == QuadrupedPhaseSettings::Objectives::SpeedAndPower);
    const bool watches_attitude = recorder || (trot && settings_.heading_weight > 0);
    if (watches_feet) observers.push_back(&feet);
    if (watches_attitude) observers.push_back(&attitude);
    if (recorder) observers.push_back(recorder);
    SimTK::State final_state;
    outcome.status = rig_.simulateFrom(trial_start ? *trial_start : s0, settings_.duration,
                                       settings_.integrator, observers, &final_state);
    if (outcome.status.failed()) {
      outcome.evaluation = {failureFitness(), true};
      return outcome;
    }

    const ScoredAt at = scoredAt(touch, tilt, final_state, &torque);
    const SimTK::State& scored = *at.state;
    m.system.realize(scored, SimTK::Stage::Velocity);
    m.system.realize(final_state, SimTK::Stage::Velocity);
    const TermScore score =
        trot ? trotScore(rig_, settings_, p, scored, rig_.speedFromStart(scored), at.fell,
                         {watches_feet ? &feet : nullptr, watches_attitude ? &attitude : nullptr,
                          meters_work ? &work : nullptr})
             : standingScore(model, settings_.model.limb(), scored);
    outcome.metrics = score.terms;
    if (settings_.torque_limit > 0 && !penalty) {
      outcome.metrics.push_back({"over_torque_limit", torque.exceeded() ? 1.0 : 0.0});
      if (torque.exceeded())
        outcome.metrics.push_back({"torque_limit_time_s", torque.exceededTime()});
    }
    // The penalty mode's excess over the limit, to the scored instant (settings.h).
    double torque_factor = 1.0, torque_excess = 0.0;
    if (settings_.torque_limit > 0 && penalty) {
      const double peak = torque.peakUpTo(scored.getTime());
      torque_excess = std::max(0.0, peak / settings_.torque_limit - 1.0);
      torque_factor = 1.0 / (1.0 + 4.0 * torque_excess);
      outcome.metrics.push_back({"scored_peak_torque_Nm", peak});
      outcome.metrics.push_back({"torque_limit_excess", torque_excess});
    }
    // The figures a front's points are read by (run/front.h), from the run as scored. The
    // cost of transport is infinite for a run that went nowhere forward: JSON has no infinity,
    // so 0 stands for "not defined" there (the energy term is 0 too).
    if (meters_work) {
      outcome.metrics.push_back(
          {"scored_cot_positive", std::isfinite(score.cot) ? score.cot : 0.0});
      outcome.metrics.push_back({"scored_positive_power_W", score.power});
    }
    if (score.trot_by_touchdowns >= 0)
      outcome.metrics.push_back({"scored_td_trot", score.trot_by_touchdowns});
    const double fall_factor = at.fell ? 0.5 * scored.getTime() / settings_.duration : 1.0;
    if (at.fell) outcome.note = fallNote(at, touch, tilt, settings_.max_tilt_deg, &torque);
    outcome.evaluation = {score.fitness * fall_factor * torque_factor, false};
    const bool constrained =
        settings_.objectives == QuadrupedPhaseSettings::Objectives::SpeedAndPower;
    for (double objective : score.objectives)
      outcome.evaluation.objectives.push_back(objective * fall_factor *
                                              (constrained ? 1.0 : torque_factor));
    // Under the trot rule's constraint a fall is a violation of its own: 1, and the share of
    // the run it cut off (settings.h Objectives::SpeedAndPower).
    if (constrained) {
      outcome.evaluation.constraint_violation = score.constraint_violation + torque_excess;
      if (at.fell)
        outcome.evaluation.constraint_violation +=
            1.0 + (1.0 - scored.getTime() / settings_.duration);
      outcome.metrics.push_back(
          {"constraint_violation", outcome.evaluation.constraint_violation});
    }

    const auto physical = endMetrics(model, torso0, final_state, touch, tilt, outcome.status);
    outcome.metrics.insert(outcome.metrics.end(), physical.begin(), physical.end());
    if (recorder) {
      outcome.metrics.insert(outcome.metrics.end(),
                             {{"torso_pitch_min_deg", attitude.pitch_min},
                              {"torso_pitch_max_deg", attitude.pitch_max},
                              {"torso_roll_min_deg", attitude.roll_min},
                              {"torso_roll_max_deg", attitude.roll_max}});
      addRecordedResults(outcome, *recorder, final_state);
      if (trot) addTrotReplayMetrics(rig_, settings_, p, outcome);
    }
  } catch (const std::exception& e) {
    outcome = failedOutcome(failureFitness(), e.what());
  }
  return outcome;
}

namespace {

const std::vector<std::pair<std::string, QuadrupedTask>>& quadrupedCosts() {
  static const std::vector<std::pair<std::string, QuadrupedTask>> costs = {
      {"stand_up", QuadrupedTask::Stand},
      {"trot", QuadrupedTask::Trot},
      {"trot_closed_loop", QuadrupedTask::TrotClosedLoop}};
  return costs;
}

// Whether `spec` names the middle legs' own genes (genes.h), and what it cannot run: they go
// all five or none, on a body with a middle group.
struct MiddleGenes {
  bool named = false;
  std::optional<std::string> problem;
};
MiddleGenes middleGenesOf(const study::PhaseSpec& spec) {
  std::size_t named = 0;
  for (const std::string& name : middleGeneNames())
    for (const auto& gene : spec.genes) named += gene.name == name ? 1 : 0;
  if (named == 0) return {};
  if (named != middleGeneNames().size())
    return {true, fmt::format("phase '{}' names {} of the middle legs' {} genes: name all of {} "
                              "... {}, or none",
                              spec.name, named, middleGeneNames().size(),
                              middleGeneNames().front(), middleGeneNames().back())};
  const std::vector<std::string> groups = bodySpecOf(spec, thesisQuadrupedBody()).groups();
  if (std::find(groups.begin(), groups.end(), "middle") == groups.end())
    return {true, fmt::format("phase '{}' names the middle legs' genes, but its body has no leg "
                              "in the group \"middle\"",
                              spec.name)};
  return {true, std::nullopt};
}

// A body built from its URDF weighs what the URDF says: a foot mass set over it would not
// reach the feet.
std::optional<std::string> footOverrideProblem(const study::PhaseSpec& spec) {
  if (!spec.body || spec.body->urdf_text.empty()) return std::nullopt;
  const auto mass = spec.options.numbers.find("foot_mass");
  if (mass == spec.options.numbers.end() || mass->second == 0.0) return std::nullopt;
  return fmt::format("phase '{}': foot_mass {} cannot reach the feet of a body built from its "
                     "URDF ({}), which weighs them itself; leave foot_mass at 0",
                     spec.name, mass->second, spec.body->urdf_file);
}

QuadrupedPhaseSettings settingsOf(const study::PhaseSpec& spec) {
  QuadrupedPhaseSettings settings = quadrupedSettingsTable().read(spec.options);
  settings.task = taskOfCost(quadrupedCosts(), spec);
  settings.duration = spec.duration;
  settings.integrator = integratorOf(spec);
  settings.model.body = bodySpecOf(spec, thesisQuadrupedBody());
  if (spec.body && !spec.body->design.empty()) settings.designed_body = *spec.body;
  const auto foot_problem = footOverrideProblem(spec);
  GF_CHECK(!foot_problem, *foot_problem);
  const MiddleGenes middle = middleGenesOf(spec);
  GF_CHECK(!middle.problem, *middle.problem);
  settings.middle_genes = middle.named;
  settings.model.limb_clocks = settings.task == QuadrupedTask::TrotClosedLoop;
  settings.trials = spec.trials;
  return settings;
}

// The hand-over's steps with each designed body built as its genes chose (withDesign), and
// those genes taken out, so that each step replays on the body it ran.
std::vector<HandoverStep> withDesignsBuilt(std::vector<HandoverStep> steps) {
  for (HandoverStep& step : steps) {
    if (!step.spec.body || step.spec.body->design.empty()) continue;
    std::vector<double> design;
    for (const auto& gene : step.spec.body->design) {
      std::size_t i = 0;
      while (i < step.spec.genes.size() && step.spec.genes[i].name != gene.name) ++i;
      GF_CHECK(i < step.spec.genes.size(), "hand-over step '" << step.spec.name
                                                << "' lacks its design gene " << gene.name);
      design.push_back(step.genes[i]);
      step.spec.genes.erase(step.spec.genes.begin() + static_cast<std::ptrdiff_t>(i));
      step.genes.erase(step.genes.begin() + static_cast<std::ptrdiff_t>(i));
    }
    step.spec.body = withDesign(*step.spec.body, design);
  }
  return steps;
}

}  // namespace

PhaseDescriptor quadrupedDescriptor() {
  PhaseDescriptor d;
  d.info.name = "quadruped";
  for (const auto& [cost, task] : quadrupedCosts())
    d.info.costs.push_back(
        {cost, quadrupedGeneNames(task), isTrot(task) ? middleGeneNames() : std::vector<std::string>{}});
  // The forelimbs' standing pulses have no default but the forelimb study's result, which a
  // study file states (studies/thesis/ch6_quadruped_stand.toml); 0 holds a joint.
  d.info.options = quadrupedSettingsTable().schema();
  d.info.handover = true;
  d.info.trials = true;
  d.info.body = true;
  d.info.body_torso = bodyTorsoTable().schema(thesisQuadrupedBody());
  d.info.body_leg = legTable().schema();
  d.info.body_problem = [](const study::BodyDescription& description) {
    QuadrupedSpec spec;
    spec.body = bodySpecOf(description);
    const auto problem = bodyProblem(spec.body);
    return problem ? problem : spec.problem();  // then what the quadruped's phases need
  };
  d.info.genes_problem = [](const study::PhaseSpec& spec) -> std::optional<std::string> {
    if (const auto problem = footOverrideProblem(spec)) return problem;
    return middleGenesOf(spec).problem;
  };
  // The chain is re-simulated on the continuing phase's body (phase/quadruped/rig.h). A body
  // with design genes is built per evaluation, so only the run can tell (d.phases below).
  d.info.continues_problem = [](const study::PhaseSpec& spec,
                                const study::PhaseSpec& earlier) -> std::optional<std::string> {
    auto designed = [](const study::PhaseSpec& p) { return p.body && !p.body->design.empty(); };
    if (earlier.model != "quadruped" || designed(spec) || designed(earlier)) return std::nullopt;
    if (sameBody(bodySpecOf(spec, thesisQuadrupedBody()),
                 bodySpecOf(earlier, thesisQuadrupedBody())))
      return std::nullopt;
    return fmt::format("phase '{}' ran on another body than this phase's: a hand-over continues "
                       "on its own body",
                       earlier.name);
  };
  d.info.starts_from = {"quadruped"};
  d.phases = [starts_from = d.info.starts_from](const study::PhaseSpec& spec,
                                                const std::vector<HandoverStep>& handover) {
    const QuadrupedPhaseSettings settings = settingsOf(spec);
    const std::vector<QuadrupedPrelude> prelude = preludeSteps<QuadrupedPhaseSettings>(
        spec, withDesignsBuilt(handover), starts_from, settingsOf,
        [](const QuadrupedPhaseSettings& s) { return quadrupedGeneNames(s.task, s.middle_genes); });
    // The chain is re-simulated on this phase's body (phase/quadruped/rig.h), so it must be
    // the body the chain ran on; a phase with design genes re-simulates it on each design.
    // A study's hand-over was checked when it was read (continues_problem); this holds for
    // one given on the command line (evaluate --start, replay).
    for (std::size_t i = 0; i < prelude.size() && !settings.designed_body; ++i)
      GF_CHECK(sameBody(prelude[i].settings.model.body, settings.model.body),
               "phase '" << spec.name << "' starts from a hand-over whose step " << i + 1
                         << " ('" << handover[i].spec.name
                         << "') ran on another body: a hand-over continues on its own body");
    const std::vector<std::string> genes = geneNamesOf(spec);
    return PhaseFactory([=]() -> std::unique_ptr<Phase> {
      return std::make_unique<QuadrupedPhase>(settings, genes, prelude);
    });
  };
  return d;
}

}  // namespace gaitforge
