#include "gaitforge/phase/quadruped/rig.h"

#include <algorithm>
#include <cmath>

#include "gaitforge/core/error.h"
#include "gaitforge/functions/centred_start.h"
#include "gaitforge/functions/fast_return.h"
#include "gaitforge/functions/periodic_bump.h"
#include "gaitforge/functions/sine_speed.h"
#include "gaitforge/functions/speed_sum.h"
#include "gaitforge/phase/quadruped/watchers.h"

namespace gaitforge {

namespace {
constexpr double kTwoPi = 6.283185307179586;
constexpr double kElbowSkew = 0.5;  // FastReturn's default skew (functions/fast_return.h)

// The hind elbow's swing lift (settings.h hind_elbow_lift) for a limb at `phase` (rad), its
// turn signed by `sign`; in reversed time (time_sign -1) each window [s, s + w] of the
// forward lift becomes [-s - w, -s], the bump being symmetric in time.
std::unique_ptr<JointFunction> hindElbowLift(const QuadrupedPhaseSettings& settings,
                                             double phase, double sign, double time_sign) {
  const double period = 1.0 / settings.frequency_hz;
  auto within = [period](double t) {
    const double wrapped = std::fmod(t, period);
    const double up = wrapped < 0 ? wrapped + period : wrapped;
    return up < period ? up : 0.0;  // -1e-17 + period rounds to period
  };
  const double width = settings.hind_elbow_lift_width_deg / 360.0 * period;
  const double start =
      within((settings.hind_elbow_lift_phase_deg / kDegreesPerRadian - phase) / kTwoPi * period);
  return std::make_unique<PeriodicBump>(sign * settings.hind_elbow_lift, period,
                                        time_sign > 0 ? start : within(-start - width), width);
}
}  // namespace

QuadrupedRig::QuadrupedRig(const QuadrupedSpec& spec, const std::vector<QuadrupedPrelude>& prelude)
    : model_(buildQuadruped(spec)) {
  start_ = model_.mechanism->initialState();
  for (std::size_t i = 0; i < prelude.size(); ++i) {
    const QuadrupedPrelude& step = prelude[i];
    const std::size_t needed =
        quadrupedGeneNames(step.settings.task, step.settings.middle_genes).size();
    GF_CHECK(step.genes.size() == needed, "quadruped: hand-over step "
                                              << i + 1 << " has " << step.genes.size()
                                              << " genes, its task needs " << needed);
    setJointFunctions(step.settings, step.genes);
    SimTK::State end;
    const SimulationStatus status =
        simulateFromStart(step.settings.duration, step.settings.integrator, {}, &end);
    GF_CHECK(!status.failed(), "quadruped: re-simulating hand-over step "
                                   << i + 1 << " failed: " << status.failure);
    start_ = end;
    start_.setTime(0.0);
  }
  // Every run starts its limb clocks at 0, whatever the hand-over's steps left in them.
  if (model_.clocks) model_.clocks->reset(start_);
}

SimulationStatus QuadrupedRig::simulateFromStart(double duration,
                                                 const IntegratorSettings& integrator,
                                                 const std::vector<SimulationObserver*>& observers,
                                                 SimTK::State* end) {
  return simulateFrom(start_, duration, integrator, observers, end);
}

SimulationStatus QuadrupedRig::simulateFrom(const SimTK::State& start, double duration,
                                            const IntegratorSettings& integrator,
                                            const std::vector<SimulationObserver*>& observers,
                                            SimTK::State* end) {
  Mechanism& m = *model_.mechanism;
  m.setInitialState(start);
  return simulate(m, duration, integrator, observers, end);
}

WatchedRun QuadrupedRig::runWatched(const QuadrupedPhaseSettings& settings,
                                    const std::vector<double>& genes,
                                    QuadrupedPhaseSettings::Motion motion, bool stop_at_fall) {
  QuadrupedPhaseSettings moving = settings;
  moving.motion = motion;
  setJointFunctions(moving, genes);
  GroundTouchMonitor touch(*model_.mechanism, stop_at_fall);
  TiltMonitor tilt(model_.torso, settings.max_tilt_deg, stop_at_fall);
  WatchedRun run;
  run.status = simulateFromStart(settings.duration, settings.integrator, {&touch, &tilt}, &run.end);
  setJointFunctions(settings, genes);
  run.touched = touch.touched();
  run.tilted = tilt.tilted();
  if (!run.status.failed()) {
    const ScoredAt at = scoredAt(touch, tilt, run.end);
    if (at.fell) run.fall = *at.state;
  }
  return run;
}

bool QuadrupedRig::foreLeg(std::size_t leg) const {
  return model_.spec.legs[leg].posture == LegPosture::Fore;
}

double QuadrupedRig::speedFromStart(const SimTK::State& s) const {
  const SimTK::MultibodySystem& system = model_.mechanism->system;
  system.realize(start_, SimTK::Stage::Position);
  const double x0 = model_.torso.getBodyOriginLocation(start_)[0];
  system.realize(s, SimTK::Stage::Position);
  return (model_.torso.getBodyOriginLocation(s)[0] - x0) / std::max(s.getTime(), 1e-9);
}

void QuadrupedRig::setJointFunctions(const QuadrupedPhaseSettings& settings,
                                     const std::vector<double>& genes) {
  Mechanism& m = *model_.mechanism;
  for (auto& joint : m.joints)
    for (int i = 0; i < joint.motion->mobilities(); ++i) joint.motion->setFunction(i, nullptr);
  if (model_.clocks) model_.clocks->setGains({});
  if (settings.task == QuadrupedTask::Stand) {
    const LimbPulses hind = hindPulses(genes);
    // Legs in the fore posture run the settings' front pulses, those in the hind one the genes.
    for (std::size_t i = 0; i < model_.legs.size(); ++i)
      setLimbPulses(m, model_.legs[i], foreLeg(i) ? settings.front_pulses : hind);
    return;
  }

  const TrotGenes trot = trotGenes(genes, settings.middle_genes);
  const double omega = kTwoPi * settings.frequency_hz;
  using Motion = QuadrupedPhaseSettings::Motion;
  const double direction = settings.motion == Motion::Negated ? -1.0 : 1.0;
  // Reverse time, -u(-t): SineSpeed(A, w, p) becomes SineSpeed(A, w, -p) and FastReturn's
  // skew changes sign too (functions/fast_return.h).
  const double time_sign = settings.motion == Motion::TimeReversed ? -1.0 : 1.0;
  // The front-back mirror reverses the pitch joints and yaw, not roll.
  const double mirror = settings.motion == Motion::Mirrored ? -1.0 : 1.0;
  // The phase at which an angle is in the middle of its swing: a sine's pi / 2, the
  // fast-return's warped phase at pi / 2.
  using JointStart = QuadrupedPhaseSettings::JointStart;
  const bool mid_range = settings.joint_start != JointStart::Rest;
  const double sine_start = mid_range ? SimTK::Pi / 2 : 0.0;
  const double elbow_start = mid_range ? FastReturn::phaseWhere(SimTK::Pi / 2, kElbowSkew) : 0.0;
  // Centred: any angle still off the posture (a skewed elbow off its own mid-swing) moved
  // onto it over the first cycle.
  const double period = 1.0 / settings.frequency_hz;
  auto started = [&](std::unique_ptr<JointFunction> speed) {
    return settings.joint_start == JointStart::Centred ? centredOnStart(std::move(speed), period)
                                                       : std::move(speed);
  };
  // Each leg's place in the gait pattern (model/quadruped.h): in the trot, Table 6.1's support
  // half first for front right and hind left, front left and hind right half a period later.
  const std::vector<double> offsets = settings.model.patternOffsets();
  for (std::size_t i = 0; i < model_.legs.size(); ++i) {
    const Forelimb* limb = &model_.legs[i];
    // The fore-posture legs run the front genes, the hind-posture ones the hind genes, and
    // middle legs their own when the study names them; the posture sets signs and phases.
    const bool front = foreLeg(i);
    const bool own_middle = trot.middle && model_.spec.legs[i].group == "middle";
    const TrotLimbGenes& a = own_middle ? *trot.middle : front ? trot.front : trot.hind;
    const double phase = 2 * SimTK::Pi * offsets[i] +
                         (front ? 0.0 : settings.hind_phase_deg / kDegreesPerRadian);
    const double elbow_sign = front ? -1.0 : 1.0;  // support: front pitches back, hind forward
    const double elbow_lead =
        (settings.elbow_phase_deg + (front ? 0.0 : settings.hind_elbow_phase_shift_deg)) /
        kDegreesPerRadian;
    auto sine = [&](double amplitude) {
      return started(std::make_unique<SineSpeed>(direction * amplitude, omega,
                                                 time_sign * (phase + sine_start)));
    };
    limb->scapula_pitch.setFunction(m, sine(-mirror * a.scapula));
    limb->shoulder.setFunction(m, sine(mirror * a.shoulder));
    std::unique_ptr<JointFunction> elbow =
        started(std::make_unique<FastReturn>(mirror * direction * elbow_sign * a.elbow, omega,
                                             time_sign * (phase + elbow_start + elbow_lead),
                                             time_sign * kElbowSkew));
    // Added after the centring, so the lift leaves the posture the angles oscillate about.
    if (!front && settings.hind_elbow_lift != 0.0)
      elbow = std::make_unique<SpeedSum>(
          std::move(elbow), hindElbowLift(settings, phase, mirror * direction * elbow_sign,
                                          time_sign));
    limb->elbow.setFunction(m, std::move(elbow));
    limb->scapula_roll.setFunction(m, sine(a.roll));           // + : the foot swings inward
    limb->scapula_yaw.setFunction(m, sine(-mirror * a.yaw));   // - : yaw back
  }
  if (settings.task == QuadrupedTask::TrotClosedLoop) closeTheLoop(settings, trot.gains);
}

void QuadrupedRig::closeTheLoop(const QuadrupedPhaseSettings& settings,
                                const CpgGeneGains& genes) {
  GF_CHECK(model_.clocks, "quadruped: the closed-loop trot needs a model built with limb clocks");
  const LimbClocks& clocks = *model_.clocks;
  model_.clocks->setGains({kTwoPi * settings.frequency_hz, genes.contact, genes.contact_phase,
                           genes.coupling, genes.heading, genes.roll});
  Mechanism& m = *model_.mechanism;
  for (int i = 0; i < static_cast<int>(model_.legs.size()); ++i) {
    const Forelimb& limb = model_.legs[static_cast<std::size_t>(i)];
    // Right limbs sit at +z (model/quadruped.cpp); the sign makes a positive gain corrective
    // (measured: doc/models.md "Closed-loop trot").
    const double side = limb.side > 0 ? -1.0 : 1.0;
    // In the order the one Gimbal's mobilities came (roll, yaw, pitch), then shoulder, elbow.
    const std::pair<LimbAxis, CpgFeedback> axes[] = {{limb.scapula_roll, CpgFeedback::Roll},
                                                     {limb.scapula_yaw, CpgFeedback::Heading},
                                                     {limb.scapula_pitch, CpgFeedback::None},
                                                     {limb.shoulder, CpgFeedback::None},
                                                     {limb.elbow, CpgFeedback::None}};
    for (const auto& [axis, feedback] : axes) {
      if (!axis.exists()) continue;
      PrescribedSpeed& motion = axis.motion(m);
      motion.setStateSpeed(axis.mobility,
                           cpgJointSpeed(clocks, i, motion.releaseFunction(axis.mobility),
                                         feedback, side, model_.torso));
    }
  }
}

}  // namespace gaitforge
