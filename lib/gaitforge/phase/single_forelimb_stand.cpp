#include "gaitforge/phase/single_forelimb_stand.h"

#include <exception>

#include <fmt/format.h>

#include "gaitforge/core/error.h"
#include "gaitforge/cost/standing.h"
#include "gaitforge/model/legged_body_settings.h"
#include "gaitforge/phase/body_description.h"
#include "gaitforge/sim/ground_touch.h"

namespace gaitforge {

namespace {

// The pulses, then the designed body's genes: the phase's canonical order.
std::vector<std::string> canonicalGenes(const std::optional<study::BodyDescription>& designed) {
  std::vector<std::string> names = standingPulseGeneNames();
  if (designed)
    for (const study::DesignGene& gene : designed->design) names.push_back(gene.name);
  return names;
}

}  // namespace

const std::vector<std::string>& SingleForelimbStandPhase::geneNames() {
  return standingPulseGeneNames();
}

SingleForelimbStandPhase::SingleForelimbStandPhase(
    const ForelimbSpec& limb, double duration, IntegratorSettings settings,
    const std::vector<std::string>& gene_order, std::optional<study::BodyDescription> designed)
    : spec_(limb),
      duration_(duration),
      settings_(std::move(settings)),
      designed_(std::move(designed)),
      slots_(canonicalGenes(designed_), gene_order, "single_forelimb") {
  if (designed_) {
    // The body as its file describes it: each design value at its range's middle.
    spec_ = supportedLimbOf(*designed_);
    for (const study::DesignGene& gene : designed_->design)
      design_.push_back((gene.min + gene.max) / 2);
  }
  model_ = buildSingleForelimb(spec_);
}

const Mechanism& SingleForelimbStandPhase::prepare(const std::vector<double>& genes) {
  if (!designed_) return *model_.mechanism;
  const std::vector<double> p = slots_.canonical(genes);
  const std::vector<double> design(
      p.begin() + static_cast<std::ptrdiff_t>(standingPulseGeneNames().size()), p.end());
  if (design != design_) {
    const ForelimbSpec spec = supportedLimbOf(withDesign(*designed_, design));
    model_ = buildSingleForelimb(spec);  // validates: a design it cannot build is an error here
    spec_ = spec;
    design_ = design;
  }
  return *model_.mechanism;
}

PhaseOutcome SingleForelimbStandPhase::run(const std::vector<double>& genes, Recorder* recorder) {
  PhaseOutcome outcome;
  try {
    prepare(genes);
    const std::vector<double> p = slots_.canonical(genes);
    Mechanism& m = *model_.mechanism;
    const Forelimb& limb = model_.limb;
    setLimbPulses(m, limb, limbPulses(p.data()));

    GroundTouchMonitor touch(m, recorder == nullptr);
    std::vector<SimulationObserver*> observers = {&touch};
    if (recorder) observers.push_back(recorder);
    SimTK::State final_state;
    outcome.status = simulate(m, duration_, settings_, observers, &final_state);
    if (outcome.status.failed()) {
      outcome.evaluation = {failureFitness(), true};
      return outcome;
    }
    // A fall (a link reaching the ground) is scored where it happened, halved and scaled by
    // how long the limb lasted, so it ranks below any run that did not fall.
    const SimTK::State& scored = touch.touched() ? touch.touchState() : final_state;
    m.system.realize(scored, SimTK::Stage::Velocity);
    const StandingTerms terms =
        standingTerms(scored, {&limb}, spec_, m.matter.calcSystemMassCenterLocationInGround(scored));
    double fitness = terms.fitness();
    if (touch.touched()) {
      fitness *= 0.5 * touch.touchTime() / duration_;
      outcome.note = touchNote(touch);
    }
    outcome.evaluation = {fitness, false};

    m.system.realize(final_state, SimTK::Stage::Velocity);
    outcome.metrics = {
        {"scapula_stretch_term", terms.scapula_stretch},
        {"humerus_stretch_term", terms.humerus_stretch},
        {"stillness_term", terms.stillness},
        {"balance_term", terms.balance},
        {"joint_A_height_m", limb.jointA(final_state)[1]},
        {"rest_height_m", spec_.restHeight()},
        {"scapula_length_m", spec_.scapula_length},
        {"slant_angle_deg", spec_.slant_deg},
        {"touched_ground", touch.touched() ? 1.0 : 0.0},
        {"touch_time_s", touch.touchTime()},
        {"simulated_s", outcome.status.end_time},
        {"integrator_steps", static_cast<double>(outcome.status.steps)},
    };
    if (recorder) addRecordedResults(outcome, *recorder, final_state);
  } catch (const std::exception& e) {
    outcome = failedOutcome(failureFitness(), e.what());
  }
  return outcome;
}

PhaseDescriptor singleForelimbStandDescriptor() {
  PhaseDescriptor d;
  d.info.name = "single_forelimb";
  d.info.costs = {{"stand_up", SingleForelimbStandPhase::geneNames(), {}}};
  // A body file of one leg: the support takes the torso's place and the leg's, so only the
  // mass rule and the limb's design apply (doc/bodies.md "One limb on a support").
  d.info.body = true;
  d.info.body_torso = supportTorsoTable().schema();
  d.info.body_leg = limbDesignSchema();
  d.info.body_problem = [](const study::BodyDescription& body)
      -> std::optional<std::pair<std::string, std::string>> {
    if (body.legs.size() != 1)
      return std::pair{std::string(), fmt::format("the single forelimb's body has one leg, "
                                                  "this file has {}",
                                                  body.legs.size())};
    try {
      buildSingleForelimb(supportedLimbOf(body));
    } catch (const Error& e) {
      return std::pair{body.legs.front().name, std::string(e.what())};
    }
    return std::nullopt;
  };
  d.phases = [](const study::PhaseSpec& spec, const std::vector<HandoverStep>&) {
    const IntegratorSettings integrator = integratorOf(spec);
    const std::vector<std::string> genes = geneNamesOf(spec);
    const double duration = spec.duration;
    const ForelimbSpec limb = spec.body ? supportedLimbOf(*spec.body) : ForelimbSpec{};
    std::optional<study::BodyDescription> designed;
    if (spec.body && !spec.body->design.empty()) designed = spec.body;
    return PhaseFactory([=]() -> std::unique_ptr<Phase> {
      return std::make_unique<SingleForelimbStandPhase>(limb, duration, integrator, genes,
                                                        designed);
    });
  };
  return d;
}

}  // namespace gaitforge
