#include "gaitforge/phase/quadruped.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <optional>

#include <fmt/format.h>

#include "gaitforge/core/error.h"
#include "gaitforge/cost/standing.h"
#include "gaitforge/cost/target_score.h"
#include "gaitforge/cost/walking.h"
#include "gaitforge/functions/fast_return.h"
#include "gaitforge/functions/sine_speed.h"
#include "gaitforge/functions/smooth_pulse.h"
#include "gaitforge/phase/single_forelimb_stand.h"  // standingPulseGeneNames
#include "gaitforge/report/gait_metrics.h"
#include "gaitforge/sim/ground_touch.h"

namespace gaitforge {

namespace {
constexpr double kTwoPi = 6.283185307179586;
constexpr double kDegreesPerRadian = 57.29577951308232;  // 180 / pi
// Gimbal mobilities of the scapula-body joint (model/forelimb.h): roll, yaw, pitch.
constexpr int kRoll = 0, kYaw = 1, kPitch = 2;
constexpr double kElbowSkew = 0.5;  // FastReturn's default skew (functions/fast_return.h)

// Torso pitch (+ nose up) and roll (+ right side down), degrees. Stage::Position.
std::pair<double, double> torsoAttitude(const SimTK::MobilizedBody& torso, const SimTK::State& s) {
  const SimTK::Rotation& R = torso.getBodyRotation(s);
  return {std::asin(std::clamp(R.x()[1], -1.0, 1.0)) * kDegreesPerRadian,
          std::asin(std::clamp(-R.z()[1], -1.0, 1.0)) * kDegreesPerRadian};
}

// The torso's pitch and roll extremes over every step of a run.
class AttitudeRange : public SimulationObserver {
 public:
  explicit AttitudeRange(const SimTK::MobilizedBody& torso) : torso_(torso) {}
  void onStep(const SimTK::State& s) override {
    const auto [pitch, roll] = torsoAttitude(torso_, s);
    pitch_min = std::min(pitch_min, pitch);
    pitch_max = std::max(pitch_max, pitch);
    roll_min = std::min(roll_min, roll);
    roll_max = std::max(roll_max, roll);
  }
  double pitch_min = 1e9, pitch_max = -1e9, roll_min = 1e9, roll_max = -1e9;

 private:
  SimTK::MobilizedBody torso_;
};
// The first instant the torso's pitch or roll exceeds a limit (0 = no limit): a fall for a
// trot, though no body touched the ground yet.
class TiltMonitor : public SimulationObserver {
 public:
  TiltMonitor(const SimTK::MobilizedBody& torso, double max_tilt_deg, bool stop_on_tilt)
      : torso_(torso), max_tilt_deg_(max_tilt_deg), stop_(stop_on_tilt) {}
  void onStep(const SimTK::State& s) override {
    if (tilted() || max_tilt_deg_ <= 0) return;
    const auto [pitch, roll] = torsoAttitude(torso_, s);
    if (std::abs(pitch) > max_tilt_deg_ || std::abs(roll) > max_tilt_deg_) state_ = s;
  }
  bool shouldTerminate(const SimTK::State&) override { return stop_ && tilted(); }
  bool tilted() const { return state_.has_value(); }
  const SimTK::State& tiltState() const { return *state_; }
  double tiltTime() const { return tilted() ? state_->getTime() : 0.0; }

 private:
  SimTK::MobilizedBody torso_;
  double max_tilt_deg_;
  bool stop_;
  std::optional<SimTK::State> state_;
};

// A fall is the earlier of a touch and a tilt; a run is scored there, or at its end.
struct ScoredAt {
  bool fell;
  bool tilt_first;
  const SimTK::State* state;
};
ScoredAt scoredAt(const GroundTouchMonitor& touch, const TiltMonitor& tilt,
                  const SimTK::State& end) {
  const bool fell = touch.touched() || tilt.tilted();
  const bool tilt_first =
      tilt.tilted() && (!touch.touched() || tilt.tiltTime() < touch.touchTime());
  return {fell, tilt_first,
          !fell ? &end : (tilt_first ? &tilt.tiltState() : &touch.touchState())};
}

// Each foot's contact after every step (Foot::touchesGround, as the Recorder's
// <foot>_contact): the trot's pattern term needs it on the optimizer's runs, which
// have no recorder.
class FootContactTrace : public SimulationObserver {
 public:
  explicit FootContactTrace(const Mechanism& m) {
    const char* names[4] = {"front_left_foot", "front_right_foot", "hind_left_foot",
                            "hind_right_foot"};
    for (int k = 0; k < 4; ++k) {
      const auto it = std::find_if(m.feet.begin(), m.feet.end(),
                                   [&](const Foot& f) { return f.name == names[k]; });
      GF_CHECK(it != m.feet.end(), "quadruped: no foot named " << names[k]);
      feet_[k] = &*it;
    }
  }
  void onStep(const SimTK::State& s) override {
    if (!times.empty() && s.getTime() <= times.back()) return;  // t = 0 comes twice
    times.push_back(s.getTime());
    std::vector<double>* series[4] = {&contacts.front_left, &contacts.front_right,
                                      &contacts.hind_left, &contacts.hind_right};
    for (int k = 0; k < 4; ++k) series[k]->push_back(feet_[k]->touchesGround(s) ? 1.0 : 0.0);
  }
  // Drops the samples after time t.
  void truncateAfter(double t) {
    const auto n = static_cast<std::size_t>(
        std::upper_bound(times.begin(), times.end(), t) - times.begin());
    for (std::vector<double>* v : {&times, &contacts.front_left, &contacts.front_right,
                                   &contacts.hind_left, &contacts.hind_right})
      v->resize(n);
  }
  std::vector<double> times;
  QuadrupedContacts contacts;

 private:
  const Foot* feet_[4] = {};
};
}  // namespace

namespace {
// The standing pulse genes of one limb (standingPulseGeneNames), each name prefixed.
std::vector<std::string> prefixedPulseNames(const std::string& prefix) {
  std::vector<std::string> names;
  for (const auto& name : standingPulseGeneNames()) names.push_back(prefix + name);
  return names;
}
}  // namespace

const std::vector<std::string>& QuadrupedPhase::frontPulseNames() {
  static const std::vector<std::string> names = prefixedPulseNames("front_");
  return names;
}

const std::vector<std::string>& QuadrupedPhase::geneNames(QuadrupedTask task) {
  static const std::vector<std::string> stand = prefixedPulseNames("hind_");
  static const std::vector<std::string> trot = {
      "front_scapula_amplitude", "front_shoulder_amplitude", "front_elbow_amplitude",
      "front_roll_amplitude",    "front_yaw_amplitude",      "hind_scapula_amplitude",
      "hind_shoulder_amplitude", "hind_elbow_amplitude",     "hind_roll_amplitude",
      "hind_yaw_amplitude"};
  return task == QuadrupedTask::Stand ? stand : trot;
}

QuadrupedPhase::QuadrupedPhase(const QuadrupedSpec& spec, QuadrupedPhaseSettings settings,
                               const std::vector<std::string>& gene_order,
                               const std::vector<QuadrupedPrelude>& prelude)
    : spec_(spec),
      settings_(std::move(settings)),
      model_(buildQuadruped(spec)),
      slots_(geneNames(settings_.task), gene_order, "quadruped") {
  start_ = model_.mechanism->initialState();
  for (std::size_t i = 0; i < prelude.size(); ++i) {
    const QuadrupedPrelude& step = prelude[i];
    GF_CHECK(step.genes.size() == geneNames(step.settings.task).size(),
             "quadruped: hand-over step " << i + 1 << " has " << step.genes.size()
                                          << " genes, its task needs "
                                          << geneNames(step.settings.task).size());
    setJointFunctions(step.settings, step.genes);
    SimTK::State end;
    const SimulationStatus status =
        simulateFromStart(step.settings.duration, step.settings.integrator, {}, &end);
    GF_CHECK(!status.failed(), "quadruped: re-simulating hand-over step "
                                   << i + 1 << " failed: " << status.failure);
    start_ = end;
    start_.setTime(0.0);
  }
}

SimulationStatus QuadrupedPhase::simulateFromStart(
    double duration, const IntegratorSettings& integrator,
    const std::vector<SimulationObserver*>& observers, SimTK::State* end) {
  Mechanism& m = *model_.mechanism;
  m.setInitialState(start_);
  return simulate(m, duration, integrator, observers, end);
}

void QuadrupedPhase::setJointFunctions(const QuadrupedPhaseSettings& settings,
                                       const std::vector<double>& p) {
  Mechanism& m = *model_.mechanism;
  for (auto& joint : m.joints)
    for (int i = 0; i < joint.motion->mobilities(); ++i) joint.motion->setFunction(i, nullptr);
  const double omega = kTwoPi * settings.frequency_hz;
  using Motion = QuadrupedPhaseSettings::Motion;
  const double direction = settings.motion == Motion::Negated ? -1.0 : 1.0;
  // Reverse time, -u(-t): SineSpeed(A, w, p) becomes SineSpeed(A, w, -p) and FastReturn's
  // skew changes sign too (functions/fast_return.h).
  const double time_sign = settings.motion == Motion::TimeReversed ? -1.0 : 1.0;
  // The front-back mirror reverses the pitch joints and yaw, not roll.
  const double mirror = settings.motion == Motion::Mirrored ? -1.0 : 1.0;
  const double elbow_lead = settings.elbow_phase_deg / kDegreesPerRadian;
  for (const Forelimb* limb : model_.limbs()) {
    const bool front = limb == &model_.front_left || limb == &model_.front_right;
    PrescribedSpeed* scapula = m.joints[limb->scapula_joint].motion;
    PrescribedSpeed* shoulder = m.joints[limb->shoulder_joint].motion;
    PrescribedSpeed* elbow = m.joints[limb->elbow_joint].motion;
    if (settings.task == QuadrupedTask::Stand) {
      const double* q = front ? settings.front_pulses.data() : p.data();
      scapula->setFunction(kPitch, std::make_unique<SmoothPulse>(q[0], q[1], q[2]));
      shoulder->setFunction(0, std::make_unique<SmoothPulse>(q[3], q[4], q[5]));
      elbow->setFunction(0, std::make_unique<SmoothPulse>(q[6], q[7], q[8]));
      continue;
    }
    // Trot: Table 6.1's support half first for front right and hind left; front left and
    // hind right half a period later. The genes are magnitudes (the shoulder's signed).
    const double* a = p.data() + (front ? 0 : 5);
    const bool first_pair = limb == &model_.front_right || limb == &model_.hind_left;
    const double phase = first_pair ? 0.0 : SimTK::Pi;
    const double elbow_sign = front ? -1.0 : 1.0;  // support: front pitches back, hind forward
    // The phase at which an angle is in the middle of its swing: a sine's pi / 2, the
    // fast-return's warped phase at pi / 2.
    const double sine_start = settings.mid_range_start ? SimTK::Pi / 2 : 0.0;
    const double elbow_start =
        settings.mid_range_start ? FastReturn::phaseWhere(SimTK::Pi / 2, kElbowSkew) : 0.0;
    auto sine = [&](double amplitude) {
      return std::make_unique<SineSpeed>(direction * amplitude, omega,
                                         time_sign * (phase + sine_start));
    };
    scapula->setFunction(kPitch, sine(-mirror * a[0]));
    shoulder->setFunction(0, sine(mirror * a[1]));
    elbow->setFunction(0, std::make_unique<FastReturn>(
                              mirror * direction * elbow_sign * a[2], omega,
                              time_sign * (phase + elbow_start + elbow_lead),
                              time_sign * kElbowSkew));
    scapula->setFunction(kRoll, sine(a[3]));   // + : the foot swings inward
    scapula->setFunction(kYaw, sine(-mirror * a[4]));  // - : yaw back
  }
}

PhaseOutcome QuadrupedPhase::run(const std::vector<double>& genes, Recorder* recorder) {
  PhaseOutcome outcome;
  try {
    const std::vector<double> p = slots_.canonical(genes);
    setJointFunctions(settings_, p);
    Mechanism& m = *model_.mechanism;
    const SimTK::State& s0 = start_;
    m.system.realize(s0, SimTK::Stage::Position);
    const SimTK::Vec3 torso0 = model_.torso.getBodyOriginLocation(s0);

    GroundTouchMonitor touch(m, recorder == nullptr);
    TiltMonitor tilt(model_.torso, settings_.max_tilt_deg, recorder == nullptr);
    AttitudeRange attitude(model_.torso);
    FootContactTrace feet(m);
    std::vector<SimulationObserver*> observers = {&touch, &tilt};
    const bool scores_pattern =
        settings_.task == QuadrupedTask::Trot && settings_.pattern_weight > 0;
    if (scores_pattern) observers.push_back(&feet);
    if (recorder) {
      observers.push_back(&attitude);
      observers.push_back(recorder);
    }
    SimTK::State final_state;
    outcome.status =
        simulateFromStart(settings_.duration, settings_.integrator, observers, &final_state);
    if (outcome.status.failed()) {
      outcome.evaluation = {failureFitness(), true};
      return outcome;
    }

    const ScoredAt at = scoredAt(touch, tilt, final_state);
    const bool fell = at.fell, tilt_first = at.tilt_first;
    const SimTK::State& scored = *at.state;
    m.system.realize(scored, SimTK::Stage::Velocity);
    m.system.realize(final_state, SimTK::Stage::Velocity);
    const double speed = speedFromStart(scored);

    double fitness = 0.0;
    if (settings_.task == QuadrupedTask::Stand) {
      const auto limbs = model_.limbs();
      const StandingTerms terms = standingTerms(
          scored, std::vector<const Forelimb*>(limbs.begin(), limbs.end()), spec_.limb,
          model_.massCenter(scored));
      const double level = targetScore(model_.frontHeight(scored) - model_.hindHeight(scored),
                                       0.0, kLevelHeightScale);
      fitness = (4 * terms.fitness() + level) / 5;
      outcome.metrics = {{"scapula_stretch_term", terms.scapula_stretch},
                         {"humerus_stretch_term", terms.humerus_stretch},
                         {"stillness_term", terms.stillness},
                         {"balance_term", terms.balance},
                         {"level_term", level}};
    } else {
      // Each scapula-body joint's height scored on its own, then averaged: the mean height
      // would let a torso pitched 40 degrees nose down (front low, hind high) score as level
      // (the GA found exactly that, doc/results.md).
      double height_term = 0.0;
      for (const Forelimb* limb : model_.limbs())
        height_term += standingHeightScore(limb->jointA(scored)[1], settings_.standing_height) / 4;
      const double speed_term = forwardSpeedScore(speed, settings_.reference_speed);
      outcome.metrics = {{"height_term", height_term}, {"speed_term", speed_term}};
      // Optional terms beside the thesis's two (QuadrupedPhaseSettings), a weighted mean.
      double sum = height_term + speed_term, weights = 2.0;
      if (scores_pattern) {
        // Over the last whole period before the scored instant; none fits in a run that
        // fell within its first period, which scores 0.
        const double period = 1.0 / settings_.frequency_hz;
        feet.truncateAfter(scored.getTime());  // a recorded run went on past a fall
        const double pattern =
            scored.getTime() > period + 1e-6
                ? trotPatternScore(feet.times, feet.contacts, period,
                                   scored.getTime() - period - 1e-9)
                : 0.0;
        outcome.metrics.push_back({"pattern_term", pattern});
        sum += settings_.pattern_weight * pattern;
        weights += settings_.pattern_weight;
      }
      if (settings_.backward_weight > 0) {
        // The same genes reversed in time should walk backward; a run that fell forward
        // already scores as a fall and skips it.
        const double backward = fell ? 0.0 : backwardTerm(p);
        outcome.metrics.push_back({"backward_term", backward});
        sum += settings_.backward_weight * backward;
        weights += settings_.backward_weight;
      }
      fitness = sum / weights;
    }
    if (fell) {
      fitness *= 0.5 * scored.getTime() / settings_.duration;
      outcome.note = tilt_first ? fmt::format("the torso tilted beyond {:g} degrees at {:.3f} s",
                                              settings_.max_tilt_deg, tilt.tiltTime())
                                : touchNote(touch);
    }
    outcome.evaluation = {fitness, false};

    const SimTK::Vec3 torso = model_.torso.getBodyOriginLocation(final_state);
    const double T = std::max(final_state.getTime(), 1e-9);
    const auto [pitch, roll] = torsoAttitude(model_.torso, final_state);
    const SimTK::UnitVec3 ahead = model_.torso.getBodyRotation(final_state).x();
    const std::vector<std::pair<std::string, double>> physical = {
        {"standing_height_m", model_.standingHeight(final_state)},
        {"front_height_m", model_.frontHeight(final_state)},
        {"hind_height_m", model_.hindHeight(final_state)},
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
        {"simulated_s", outcome.status.end_time},
        {"integrator_steps", static_cast<double>(outcome.status.steps)}};
    outcome.metrics.insert(outcome.metrics.end(), physical.begin(), physical.end());
    if (recorder) {
      outcome.metrics.insert(outcome.metrics.end(),
                             {{"torso_pitch_min_deg", attitude.pitch_min},
                              {"torso_pitch_max_deg", attitude.pitch_max},
                              {"torso_roll_min_deg", attitude.roll_min},
                              {"torso_roll_max_deg", attitude.roll_max}});
      addRecordedResults(outcome, *recorder, final_state);
      if (settings_.task == QuadrupedTask::Trot) addReplayMetrics(p, outcome);
    }
  } catch (const std::exception& e) {
    outcome = failedOutcome(failureFitness(), e.what());
  }
  return outcome;
}

double QuadrupedPhase::backwardTerm(const std::vector<double>& p) {
  QuadrupedPhaseSettings backward = settings_;
  backward.motion = settings_.backward_reading;
  setJointFunctions(backward, p);
  Mechanism& m = *model_.mechanism;
  GroundTouchMonitor touch(m, true);
  TiltMonitor tilt(model_.torso, settings_.max_tilt_deg, true);
  SimTK::State end;
  const SimulationStatus status =
      simulateFromStart(settings_.duration, settings_.integrator, {&touch, &tilt}, &end);
  setJointFunctions(settings_, p);
  if (status.failed()) return 0.0;
  const ScoredAt at = scoredAt(touch, tilt, end);
  const double backward_speed = -speedFromStart(*at.state);
  const double term =
      settings_.backward_required_speed > 0
          ? requiredSpeedScore(backward_speed, settings_.backward_required_speed)
          : forwardSpeedScore(backward_speed, settings_.reference_speed);
  return at.fell ? term * 0.5 * at.state->getTime() / settings_.duration : term;
}

double QuadrupedPhase::speedFromStart(const SimTK::State& s) const {
  const SimTK::MultibodySystem& system = model_.mechanism->system;
  system.realize(start_, SimTK::Stage::Position);
  const double x0 = model_.torso.getBodyOriginLocation(start_)[0];
  system.realize(s, SimTK::Stage::Position);
  return (model_.torso.getBodyOriginLocation(s)[0] - x0) / std::max(s.getTime(), 1e-9);
}

void QuadrupedPhase::addReplayMetrics(const std::vector<double>& p, PhaseOutcome& outcome) {
  Mechanism& m = *model_.mechanism;

  // Validation: the same functions for validation_duration, recorded for the feet's contacts.
  Recorder validation(m);
  GroundTouchMonitor touch(m, false);
  TiltMonitor tilt(model_.torso, settings_.max_tilt_deg, false);
  SimTK::State end;
  SimulationStatus status = simulateFromStart(
      settings_.validation_duration, settings_.integrator, {&touch, &tilt, &validation}, &end);
  if (status.failed()) {
    outcome.note += (outcome.note.empty() ? "" : "; ") + std::string("validation replay failed: ") +
                    status.failure;
  } else {
    m.system.realize(end, SimTK::Stage::Position);
    const double lateral = model_.torso.getBodyOriginLocation(end)[2];
    outcome.metrics.push_back({"validation_forward_speed_m_s", speedFromStart(end)});
    outcome.metrics.push_back(
        {"validation_lateral_drift_m", lateral - model_.torso.getBodyOriginLocation(start_)[2]});
    outcome.metrics.push_back({"validation_touched_ground", touch.touched() ? 1.0 : 0.0});
    outcome.metrics.push_back({"validation_tilted", tilt.tilted() ? 1.0 : 0.0});
  }
  // The gait needs at least one whole cycle of the validation run.
  if (!status.failed() && settings_.validation_duration * settings_.frequency_hz >= 1.0) {
    QuadrupedContacts contacts;
    contacts.front_left = validation.channel("front_left_foot_contact");
    contacts.front_right = validation.channel("front_right_foot_contact");
    contacts.hind_left = validation.channel("hind_left_foot_contact");
    contacts.hind_right = validation.channel("hind_right_foot_contact");
    const QuadrupedGaitMetrics gait = quadrupedGaitMetrics(
        validation.channel("time_s"), contacts, 1.0 / settings_.frequency_hz);
    outcome.metrics.insert(outcome.metrics.end(),
                           {{"duty_front_left", gait.duty_front_left},
                            {"duty_front_right", gait.duty_front_right},
                            {"duty_hind_left", gait.duty_hind_left},
                            {"duty_hind_right", gait.duty_hind_right},
                            {"lag_front_left_hind_right", gait.fl_hr.lag},
                            {"lag_front_right_hind_left", gait.fr_hl.lag},
                            {"lag_front_left_right", gait.front.lag},
                            {"lag_hind_left_right", gait.hind.lag},
                            {"lag_diagonal_pairs", gait.diagonals.lag}});
  }

  // Backward, as long as the optimized run, in each reading (QuadrupedPhaseSettings::Motion).
  using Motion = QuadrupedPhaseSettings::Motion;
  for (const auto& [motion, name] :
       std::vector<std::pair<Motion, std::string>>{{Motion::TimeReversed, "backward"},
                                                   {Motion::Negated, "negated"},
                                                   {Motion::Mirrored, "mirrored"}}) {
    QuadrupedPhaseSettings backward = settings_;
    backward.motion = motion;
    setJointFunctions(backward, p);
    // Watched, not stopped: the speed is over the whole run, and a backward speed earned while
    // lying on the ground or tipped over is flagged beside it.
    GroundTouchMonitor backward_touch(m, false);
    TiltMonitor backward_tilt(model_.torso, settings_.max_tilt_deg, false);
    status = simulateFromStart(settings_.duration, settings_.integrator,
                               {&backward_touch, &backward_tilt}, &end);
    if (status.failed()) {
      outcome.note += (outcome.note.empty() ? "" : "; ") + name + " replay failed: " +
                      status.failure;
    } else {
      outcome.metrics.insert(outcome.metrics.end(),
                             {{name + "_forward_speed_m_s", speedFromStart(end)},
                              {name + "_touched_ground", backward_touch.touched() ? 1.0 : 0.0},
                              {name + "_tilted", backward_tilt.tilted() ? 1.0 : 0.0}});
    }
  }
  setJointFunctions(settings_, p);
}

}  // namespace gaitforge
