#include "gaitforge/phase/forelimb_cart.h"

#include <cmath>
#include <exception>

#include "gaitforge/core/error.h"
#include "gaitforge/cost/standing.h"
#include "gaitforge/cost/walking.h"
#include "gaitforge/functions/fast_return.h"
#include "gaitforge/functions/sine_speed.h"
#include "gaitforge/phase/standing_pulses.h"
#include "gaitforge/sim/ground_touch.h"

namespace gaitforge {

namespace {
constexpr double kTwoPi = 6.283185307179586;

}  // namespace

const std::vector<std::string>& ForelimbCartPhase::geneNames(CartTask task, ScapulaJoint scapula) {
  static const std::vector<std::string> amplitudes = {"scapula_amplitude", "shoulder_amplitude",
                                                      "elbow_amplitude"};
  static const std::vector<std::string> walk_rpy = {
      "scapula_amplitude",    "shoulder_amplitude",  "elbow_amplitude",
      "left_roll_amplitude",  "right_roll_amplitude", "left_yaw_amplitude",
      "right_yaw_amplitude"};
  switch (task) {
    case CartTask::Stand: return standingPulseGeneNames();
    case CartTask::Step: return amplitudes;
    case CartTask::Walk: return scapula == ScapulaJoint::Pitch ? amplitudes : walk_rpy;
  }
  return amplitudes;
}

ForelimbCartPhase::ForelimbCartPhase(CartPhaseSettings settings,
                                     const std::vector<std::string>& gene_order,
                                     const std::vector<CartPrelude>& prelude)
    : settings_(std::move(settings)),
      model_(buildForelimbCart(settings_.model)),
      slots_(geneNames(settings_.task, settings_.model.limb.scapula_joint), gene_order,
             "forelimb_cart") {
  const ForelimbCartSpec& spec = settings_.model;
  start_ = model_.mechanism->initialState();
  Mechanism& m = *model_.mechanism;
  for (std::size_t i = 0; i < prelude.size(); ++i) {
    const CartPrelude& step = prelude[i];
    GF_CHECK(step.genes.size() == geneNames(step.settings.task, spec.limb.scapula_joint).size(),
             "forelimb_cart: hand-over step " << i + 1 << " has " << step.genes.size()
                                              << " genes, its task needs "
                                              << geneNames(step.settings.task,
                                                           spec.limb.scapula_joint).size());
    setJointFunctions(step.settings.task, step.genes);
    m.setInitialState(prepareStart(step.settings));
    SimTK::State end;
    const SimulationStatus status =
        simulate(m, step.settings.duration, step.settings.integrator, {}, &end);
    GF_CHECK(!status.failed(), "forelimb_cart: re-simulating hand-over step "
                                   << i + 1 << " failed: " << status.failure);
    start_ = end;
    start_.setTime(0.0);
  }
}

SimTK::State ForelimbCartPhase::prepareStart(const CartPhaseSettings& settings) const {
  SimTK::State s = start_;
  if (settings.wheels_driven) model_.setWheelsDriven(s, settings.wheel_speed);
  else model_.setWheelsPassive(s);
  return s;
}

void ForelimbCartPhase::setJointFunctions(CartTask task, const std::vector<double>& p) {
  Mechanism& m = *model_.mechanism;
  for (auto& joint : m.joints)
    for (int i = 0; i < joint.motion->mobilities(); ++i) joint.motion->setFunction(i, nullptr);
  const double omega = kTwoPi * settings_.frequency_hz;
  for (const Forelimb* limb : {&model_.left, &model_.right}) {
    PrescribedSpeed* scapula = &limb->scapula_pitch.motion(m);
    const int pitch = limb->scapula_pitch.mobility;
    PrescribedSpeed* shoulder = &limb->shoulder.motion(m);
    PrescribedSpeed* elbow = &limb->elbow.motion(m);
    const double sign = limb->side < 0 ? 1.0 : -1.0;  // left +, right - (sections 4.3, 5.2)
    const bool left = limb->side < 0;
    switch (task) {
      case CartTask::Stand:  // both limbs alike (section 4.2)
        setLimbPulses(m, *limb, limbPulses(p.data()));
        break;
      case CartTask::Step:
        scapula->setFunction(pitch, std::make_unique<SineSpeed>(sign * p[0], omega, 0.0));
        shoulder->setFunction(0, std::make_unique<SineSpeed>(sign * p[1], omega, 0.0));
        elbow->setFunction(0, std::make_unique<SineSpeed>(sign * p[2], omega, 0.0));
        break;
      case CartTask::Walk: {
        // "180 degrees out of phase" (section 4.3): the right limb runs the left's functions
        // half a period later. For the sines that is exactly the opposite amplitude; for the
        // fast-return elbow it is not: a negated elbow would make its fast half in the other
        // direction, so one elbow would push the body forward while the other pushed it back.
        // Delayed, both elbows swing fast the same way, evenly spaced half a cycle apart. (The
        // right elbow's speed then starts at A sin(pi + 2k), not 0: a speed step at t = 0, as
        // every joint already has when walking takes over from the intermediate phase.)
        const double delay = left ? 0.0 : SimTK::Pi;
        scapula->setFunction(pitch, std::make_unique<SineSpeed>(p[0], omega, delay));
        shoulder->setFunction(0, std::make_unique<SineSpeed>(p[1], omega, delay));
        elbow->setFunction(0, std::make_unique<FastReturn>(p[2], omega, delay));
        if (settings_.model.limb.scapula_joint == ScapulaJoint::RollPitchYaw) {
          scapula->setFunction(0, std::make_unique<SineSpeed>(left ? p[3] : p[4], omega, 0.0));
          scapula->setFunction(1, std::make_unique<SineSpeed>(left ? p[5] : p[6], omega, 0.0));
        }
        break;
      }
    }
  }
}

SimTK::Vec3 ForelimbCartPhase::frontMassCenter(const SimTK::State& s) const {
  double mass = 0.0;
  SimTK::Vec3 moment(0);
  auto add = [&](const SimTK::MobilizedBody& body) {
    const SimTK::MassProperties& mp = body.getBodyMassProperties(s);
    mass += mp.getMass();
    moment += mp.getMass() * body.findStationLocationInGround(s, mp.getMassCenter());
  };
  add(model_.girdle);
  for (const Forelimb* limb : {&model_.left, &model_.right}) {
    add(limb->scapula);
    add(limb->humerus);
    add(limb->forearm);
    add(limb->foot);
  }
  return moment / mass;
}

PhaseOutcome ForelimbCartPhase::run(const std::vector<double>& genes, Recorder* recorder) {
  PhaseOutcome outcome;
  try {
    const std::vector<double> p = slots_.canonical(genes);
    setJointFunctions(settings_.task, p);
    Mechanism& m = *model_.mechanism;
    m.setInitialState(prepareStart(settings_));
    const SimTK::State& s0 = m.initialState();
    const SimTK::Vec3 mid0 = model_.shoulderMidpoint(s0);

    GroundTouchMonitor touch(m, recorder == nullptr);
    std::vector<SimulationObserver*> observers = {&touch};
    if (recorder) observers.push_back(recorder);
    SimTK::State final_state;
    outcome.status = simulate(m, settings_.duration, settings_.integrator, observers, &final_state);
    if (outcome.status.failed()) {
      outcome.evaluation = {failureFitness(), true};
      return outcome;
    }

    const SimTK::State& scored = touch.touched() ? touch.touchState() : final_state;
    m.system.realize(scored, SimTK::Stage::Velocity);
    m.system.realize(final_state, SimTK::Stage::Velocity);
    const double scored_time = std::max(scored.getTime(), 1e-9);
    auto heightOf = [&](const SimTK::State& s) {
      return (model_.left.jointA(s)[1] + model_.right.jointA(s)[1]) / 2;
    };
    auto footLift = [&](const SimTK::State& s) {  // the higher foot's lowest point
      return std::max(model_.left.footCentre(s)[1], model_.right.footCentre(s)[1]) -
             settings_.model.limb.foot_radius;
    };
    const double h = settings_.standing_height;
    const double speed = (model_.shoulderMidpoint(scored)[0] - mid0[0]) / scored_time;

    double fitness = 0.0;
    switch (settings_.task) {
      case CartTask::Stand: {
        const StandingTerms terms = standingTerms(scored, {&model_.left, &model_.right},
                                                  settings_.model.limb, frontMassCenter(scored));
        fitness = terms.fitness();
        outcome.metrics = {{"scapula_stretch_term", terms.scapula_stretch},
                           {"humerus_stretch_term", terms.humerus_stretch},
                           {"stillness_term", terms.stillness},
                           {"balance_term", terms.balance}};
        break;
      }
      case CartTask::Step: {
        const double height_term = standingHeightScore(heightOf(scored), h);
        const double lift_term = liftedFootScore(footLift(scored), h);
        fitness = (height_term + lift_term) / 2;
        outcome.metrics = {{"height_term", height_term}, {"lifted_foot_term", lift_term}};
        break;
      }
      case CartTask::Walk: {
        const double height_term = standingHeightScore(heightOf(scored), h);
        const double speed_term = forwardSpeedScore(speed, settings_.reference_speed);
        fitness = (height_term + speed_term) / 2;
        outcome.metrics = {{"height_term", height_term}, {"speed_term", speed_term}};
        break;
      }
    }
    if (touch.touched()) {
      fitness *= 0.5 * touch.touchTime() / settings_.duration;
      outcome.note = touchNote(touch);
    }
    outcome.evaluation = {fitness, false};

    const SimTK::Vec3 mid = model_.shoulderMidpoint(final_state);
    const double T = std::max(final_state.getTime(), 1e-9);
    // Heading: the cart's forward axis turned about the vertical, + to the left.
    const SimTK::UnitVec3 ahead = model_.cart.getBodyRotation(final_state).x();
    const std::vector<std::pair<std::string, double>> physical = {
        {"joint_A_height_m", heightOf(final_state)},
         {"lifted_foot_height_m", footLift(final_state)},
         {"forward_speed_m_s", (mid[0] - mid0[0]) / T},
         {"forward_distance_m", mid[0] - mid0[0]},
         {"lateral_drift_m", mid[2] - mid0[2]},
         {"cart_heading_deg", std::atan2(-ahead[2], ahead[0]) * 180.0 / SimTK::Pi},
         {"touched_ground", touch.touched() ? 1.0 : 0.0},
         {"touch_time_s", touch.touchTime()},
         {"simulated_s", outcome.status.end_time},
         {"integrator_steps", static_cast<double>(outcome.status.steps)}};
    outcome.metrics.insert(outcome.metrics.end(), physical.begin(), physical.end());
    if (recorder) addRecordedResults(outcome, *recorder, final_state);
  } catch (const std::exception& e) {
    outcome = failedOutcome(failureFitness(), e.what());
  }
  return outcome;
}

namespace {

const std::vector<std::pair<std::string, CartTask>>& cartCosts() {
  static const std::vector<std::pair<std::string, CartTask>> costs = {
      {"stand_up", CartTask::Stand}, {"step", CartTask::Step}, {"walk", CartTask::Walk}};
  return costs;
}

// Either cart model starts from either's final state: the hand-over chain is re-simulated on
// the later phase's model, whose extra scapula joints (roll, yaw) simply stay still.
const std::vector<std::string>& cartModels() {
  static const std::vector<std::string> models = {"forelimb_cart", "forelimb_cart_rpy"};
  return models;
}

CartPhaseSettings settingsOf(const study::PhaseSpec& spec) {
  CartPhaseSettings settings = cartSettingsTable().read(spec.options);
  settings.task = taskOfCost(cartCosts(), spec);
  settings.duration = spec.duration;
  settings.integrator = integratorOf(spec);
  settings.model.limb.scapula_joint =
      spec.model == "forelimb_cart" ? ScapulaJoint::Pitch : ScapulaJoint::RollPitchYaw;
  return settings;
}

}  // namespace

std::vector<PhaseDescriptor> forelimbCartDescriptors() {
  std::vector<PhaseDescriptor> descriptors;
  for (const ScapulaJoint scapula : {ScapulaJoint::Pitch, ScapulaJoint::RollPitchYaw}) {
    PhaseDescriptor d;
    d.info.name = scapula == ScapulaJoint::Pitch ? "forelimb_cart" : "forelimb_cart_rpy";
    for (const auto& [cost, task] : cartCosts())
      d.info.costs.push_back({cost, ForelimbCartPhase::geneNames(task, scapula), {}});
    d.info.options = cartSettingsTable().schema();
    d.info.handover = true;
    d.info.starts_from = cartModels();
    d.phases = [](const study::PhaseSpec& spec, const std::vector<HandoverStep>& handover) {
      const CartPhaseSettings settings = settingsOf(spec);
      // Each earlier step is re-simulated on this phase's model, so its genes are named by
      // this model's scapula joint.
      const ScapulaJoint scapula = settings.model.limb.scapula_joint;
      const std::vector<CartPrelude> prelude = preludeSteps<CartPhaseSettings>(
          spec, handover, cartModels(), settingsOf, [scapula](const CartPhaseSettings& s) {
            return ForelimbCartPhase::geneNames(s.task, scapula);
          });
      const std::vector<std::string> genes = geneNamesOf(spec);
      return PhaseFactory([=]() -> std::unique_ptr<Phase> {
        return std::make_unique<ForelimbCartPhase>(settings, genes, prelude);
      });
    };
    descriptors.push_back(std::move(d));
  }
  return descriptors;
}

}  // namespace gaitforge
