#include "gaitforge/phase/single_forelimb_stand.h"

#include <exception>

#include "gaitforge/core/error.h"
#include "gaitforge/cost/standing.h"
#include "gaitforge/sim/ground_touch.h"

namespace gaitforge {

namespace {
constexpr int kScapulaLength = 9, kSlantAngle = 10;  // canonical slots of the geometry genes
}

const std::vector<std::string>& SingleForelimbStandPhase::geneNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = standingPulseGeneNames();
    n.push_back("scapula_length");
    n.push_back("slant_angle");
    return n;
  }();
  return names;
}

SingleForelimbStandPhase::SingleForelimbStandPhase(const ForelimbSpec& spec, double duration,
                                                   IntegratorSettings settings,
                                                   const std::vector<std::string>& gene_order)
    : spec_(spec),
      duration_(duration),
      settings_(std::move(settings)),
      slots_(geneNames(), gene_order, "single_forelimb"),
      model_(buildSingleForelimb(spec)) {}

const Mechanism& SingleForelimbStandPhase::prepare(const std::vector<double>& genes) {
  const std::vector<double> p = slots_.canonical(genes);
  if (p[kScapulaLength] != spec_.scapula_length || p[kSlantAngle] != spec_.slant_deg) {
    ForelimbSpec spec = spec_;
    spec.scapula_length = p[kScapulaLength];
    spec.slant_deg = p[kSlantAngle];
    model_ = buildSingleForelimb(spec);  // validates: a bad gene range is an error here
    spec_ = spec;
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
    setLimbPulses(m, limb, 0, limbPulses(p.data()));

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
  d.phases = [](const study::PhaseSpec& spec, const std::vector<HandoverStep>&) {
    const IntegratorSettings integrator = integratorOf(spec);
    const std::vector<std::string> genes = geneNamesOf(spec);
    const double duration = spec.duration;
    return PhaseFactory([=]() -> std::unique_ptr<Phase> {
      return std::make_unique<SingleForelimbStandPhase>(ForelimbSpec{}, duration, integrator,
                                                        genes);
    });
  };
  return d;
}

}  // namespace gaitforge
