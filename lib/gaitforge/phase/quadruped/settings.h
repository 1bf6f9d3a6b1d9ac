#pragma once
// What a quadruped phase runs with: its task, duration and integrator (from the phase's own
// keys), the model, and the options a study sets in [phase.options], each bound to its key in
// quadrupedSettingsTable() below. A new option is a member here and a row there.
#include <optional>
#include <string>
#include <vector>

#include "gaitforge/control/gait_pattern.h"
#include "gaitforge/model/quadruped.h"
#include "gaitforge/phase/gait_targets.h"
#include "gaitforge/phase/quadruped/genes.h"
#include "gaitforge/report/touchdown_gait.h"
#include "gaitforge/settings/settings_table.h"
#include "gaitforge/sim/integrator_settings.h"
#include "gaitforge/study/study.h"
#include "gaitforge/study/trial_spec.h"

namespace gaitforge {

struct QuadrupedPhaseSettings {
  QuadrupedTask task = QuadrupedTask::Stand;
  double duration = 2.0;                 // s
  IntegratorSettings integrator;
  QuadrupedSpec model;
  // A body file with design genes (doc/bodies.md): the body each evaluation's design genes
  // make (QuadrupedPhase rebuilds the model); `model` holds the one it describes.
  std::optional<study::BodyDescription> designed_body;
  // The study names the middle legs' own trot amplitudes (genes.h middleGeneNames).
  bool middle_genes = false;
  // Every foot's mass and pad dissipation in place of the body's (phases written before
  // bodies were files set them here); 0 and -1 leave the body's (withFootOverrides).
  double foot_mass = 0.0;                // kg
  double foot_dissipation = -1.0;        // s/m
  // The forelimbs' standing pulses (section 6.2.1). The default holds them still; a study
  // states the forelimb study's solution (studies/thesis/ch6_quadruped_stand.toml).
  LimbPulses front_pulses;
  double standing_height = 0.24;         // m
  double frequency_hz = 0.8;
  double reference_speed = 0.15;         // m/s
  double validation_duration = 6.0;      // s, the trot's validation replay
  // Torso pitch or roll beyond this is a fall, scored as a touch (0 = no limit).
  double max_tilt_deg = 0.0;
  // N·m: a joint motor that needs more stalls, a fall (watchers.h TorqueLimitMonitor; 0 = none).
  double torque_limit = 0.0;
  // How the limit is enforced: false, the run stops where a motor first needs more (a fall);
  // true, a penalty: the run goes on, and with e = (the largest |torque| to the scored instant
  // / the limit - 1) where above 0, the fitness (and the gait-and-energy objectives) are
  // scaled by 1 / (1 + 4 e), never 0 so that a search can climb from far over the limit, and
  // e is added to a speed-and-power
  // run's constraint violation. A search can then climb towards the limit; a gait respects it
  // when e = 0 (metric torque_limit_excess). doc/models.md "Actuator limits".
  bool torque_limit_penalty = false;
  // The elbow's speed function runs this far ahead of its limb's other joints (0 = the
  // thesis's 0 / 180 degree sequences; doc/models.md explains why a trot needs about 90).
  double elbow_phase_deg = 0.0;
  // Added to elbow_phase_deg for the hind elbows only: the hind limb stands crouched with its
  // elbow bending the other way (doc/models.md), so its foot's loop may want the other lead.
  double hind_elbow_phase_shift_deg = 0.0;
  // Every hind joint's function runs this far ahead of its diagonal front partner's (0 = the
  // thesis's diagonal pairs in step): the dragged hind feet lift off about a quarter and land
  // about 0.14 of a cycle after their partners (doc/results.md "The rule's worst part").
  double hind_phase_deg = 0.0;
  // The hind elbows' swing lift: each hind elbow turned out by this much (rad, positive the
  // way its support half turns it, Table 6.1's forward) and back once a cycle, within a window
  // of its limb's cycle that opens at hind_elbow_lift_phase_deg (from the limb's phase 0, the
  // start of its support half) and lasts hind_elbow_lift_width_deg; the rest of the cycle
  // untouched (functions/periodic_bump.h). 0 = none. The defaults are the front feet's swing
  // in the worst-graded 20 s trot, lift-off at 0.2 of the cycle, touchdown at 0.55, where the
  // hind feet were dragged instead of lifted (doc/results.md "The rule's worst part").
  double hind_elbow_lift = 0.0;
  double hind_elbow_lift_phase_deg = 72.0;
  double hind_elbow_lift_width_deg = 126.0;
  // Where each trot angle starts in its swing (doc/models.md "Where each angle starts"):
  // Rest (the thesis): each speed starts its cycle at phase 0, so every angle swings to one
  // side of the standing posture and back; MidRange: each starts a quarter cycle later, in
  // the middle of its swing, so the angles oscillate about the standing posture, except a
  // skewed elbow that does not start at its own mid-swing (the second pair's, a led one);
  // Centred: MidRange, and each such elbow moved onto the posture by a pulse over its first
  // cycle (functions/centred_start.h).
  enum class JointStart { Rest, MidRange, Centred };
  JointStart joint_start = JointStart::Rest;
  // Weight of the trot's contact-pattern term (report/gait_metrics.h trotPatternScore, over
  // the run's last whole period) beside height and speed, each of weight 1; 0 = the thesis's
  // two terms only.
  double pattern_weight = 0.0;
  // Weight of the touchdown trot term (report/touchdown_gait.h touchdownTrotScore, over the
  // run's whole cycles after the first); 0 = not scored.
  double touchdown_weight = 0.0;
  // How the touchdown term grades the rule's parts: their mean, or the worst-kept one
  // (report/touchdown_gait.h; doc/models.md "The rule's worst part").
  TouchdownGrading touchdown_grading = TouchdownGrading::Mean;
  // Weight of the heading term: 1 - max |torso yaw| / heading_scale_deg over the run (0 at or
  // beyond it), which holds both the heading and the yaw oscillation; 0 = not scored.
  double heading_weight = 0.0;
  double heading_scale_deg = 20.0;
  // Weight of the stance-slip term (report/touchdown_gait.h stanceSlipScore over the run's
  // whole cycles after the first, the stride the torso's mean speed times the period): feet
  // that stay where they land rather than skate; 0 = not scored.
  double slip_weight = 0.0;
  // false: the pattern, touchdown, heading and slip terms add to the mean as they are; true:
  // each is first multiplied by the speed term, so a gait earns them only as far as it goes
  // forward (else standing still in a neat pattern can outscore walking, measured:
  // doc/models.md).
  bool gait_terms_gated = false;
  // Weight of the energy term: 1 - CoT / cot_reference (0 at or beyond it, and for a run that
  // goes less than kLeastTransportDistance forward), CoT the motors' positive work over weight
  // times the torso's forward distance (sim/work_meter.h; doc/models.md "Energy"); 0 = not
  // scored.
  double cot_weight = 0.0;
  double cot_reference = 5.0;
  // What each evaluation also gives multi-objective optimizers (opt/nsga2.h) and every run's
  // front (opt/pareto_archive.h), beside the scalar fitness, which stays the weighted mean
  // (with the energy term only when cot_weight > 0):
  //   Fitness: nothing more;
  //   GaitAndEnergy: the gait (the fitness of every term but the energy one) and the energy
  //     term; a fall scales both as it scales the fitness;
  //   SpeedAndPower: the forward speed (m/s, 0 when not forward) and the power term,
  //     1 - mean positive motor power / power_reference (0 at or beyond it), under one
  //     constraint, the trot rule on touchdowns: its violation is 1 - the rule graded by its
  //     worst part (report/touchdown_gait.h), plus 1 and the share of the run lost for a fall,
  //     so every upright trot by the rule dominates every other run (doc/models.md "Energy").
  enum class Objectives { Fitness, GaitAndEnergy, SpeedAndPower };
  Objectives objectives = Objectives::Fitness;
  double power_reference = 20.0;  // W
  bool energyObjectives() const { return objectives != Objectives::Fitness; }
  // The phase's robustness trials (its [[phase.trial]] tables; not an option) and how their
  // fitnesses combine with the unperturbed run's: the mean (false) or the worst (true).
  std::vector<TrialSpec> trials;
  bool trials_worst = false;
  // Weight of a backward term: the speed of the backward replay in backward_reading (below)
  // scored against -reference_speed as the forward speed is, a fall scaled as a fall; 0 = not
  // scored (each evaluation then simulates once, not twice).
  double backward_weight = 0.0;
  // > 0: the backward term is a requirement instead (cost/walking.h requiredSpeedScore): 1 once
  // the replay goes backward this fast (m/s), so beyond it the search weighs only the forward
  // trot; 0 = scored against -reference_speed.
  double backward_required_speed = 0.0;
  // How the joints move (section 6.3's "reversing the direction of the joint motion", read
  // three ways; doc/models.md):
  // - TimeReversed: every joint's motion played in reverse time, u_b(t) = -u(-t), so each
  //   joint retraces its path the other way;
  // - Negated: every speed's sign flipped, u_b(t) = -u(t);
  // - Mirrored: each joint moves as its front-back mirror image would: the pitch joints
  //   (scapula pitch, shoulder, elbow) and yaw reversed, roll kept (a reflection through the
  //   transverse plane reverses rotations about the lateral and vertical axes, not about
  //   the fore-aft one).
  enum class Motion { Forward, TimeReversed, Negated, Mirrored };
  Motion motion = Motion::Forward;
  Motion backward_reading = Motion::TimeReversed;  // the backward term's replay
};

// A four-legged body in the trot (the alternating pattern on four legs): the thesis's gait,
// scored by the trot's own rule and pattern measure; any other body or pattern by its
// pattern's (report/touchdown_gait.h patternProblems, report/gait_metrics.h patternScore).
inline bool isQuadrupedTrot(const QuadrupedPhaseSettings& settings) {
  return settings.model.body.legs.size() == 4 &&
         (settings.model.pattern == "alternating" || settings.model.pattern == "trot");
}

// `settings` with its model's feet given foot_mass and foot_dissipation where those are set.
inline QuadrupedPhaseSettings withFootOverrides(QuadrupedPhaseSettings settings) {
  for (LegSpec& leg : settings.model.body.legs) {
    if (settings.foot_mass > 0) leg.limb.foot_mass = settings.foot_mass;
    if (settings.foot_dissipation >= 0)
      leg.limb.contact.material.dissipation = settings.foot_dissipation;
  }
  return settings;
}

inline const SettingsTable<QuadrupedPhaseSettings>& quadrupedSettingsTable() {
  using S = QuadrupedPhaseSettings;
  using Range = SettingRange;
  static const SettingsTable<S> table = [] {
    SettingsTable<S> t("quadruped");
    const auto& pulses = frontPulseNames();
    for (std::size_t i = 0; i < pulses.size(); ++i) {
      auto at = [i](S& s) -> double& { return pulseGene(s.front_pulses, i); };
      if (i % 3 == 0)
        t.number(pulses[i], at, Range::closed(-20, 20), "rad/s",
                 "forelimb standing pulse amplitude (section 6.2.1)");
      else
        t.number(pulses[i], at, Range::closed(0, 10), "s",
                 "forelimb standing pulse time (section 6.2.1)");
    }
    addGaitTargetRows(t, &S::standing_height, &S::frequency_hz, &S::reference_speed);
    t.number("validation_duration", &S::validation_duration, Range::closed(0.1, 60), "s",
                "the best trot's validation replay")
        .number("max_tilt_deg", &S::max_tilt_deg, Range::closed(0, 90), "degrees",
                "torso pitch or roll counted as a fall; 0 = none")
        .number("torque_limit", &S::torque_limit, Range::closed(0, 1000), "N·m",
                "largest |torque| of every joint motor: a run that needs more ends there as a "
                "fall; 0 = none")
        .choice("torque_limit_mode", &S::torque_limit_penalty,
                {{"stop", false}, {"penalty", true}},
                "a run over the torque limit stops there as a fall, or goes on with its score "
                "scaled by 1 / (1 + 4 e), e how far its largest torque went over (in limits)")
        .number("elbow_phase_deg", &S::elbow_phase_deg, Range::closed(-180, 180), "degrees",
                "how far the elbows' speeds lead the other joints; 0 = Table 6.1's 0/180 "
                "sequences")
        .number("hind_elbow_phase_shift_deg", &S::hind_elbow_phase_shift_deg,
                Range::closed(-180, 180), "degrees",
                "added to elbow_phase_deg for the hind elbows; 0 = the same lead front and hind")
        .number("hind_phase_deg", &S::hind_phase_deg, Range::closed(-180, 180), "degrees",
                "how far every hind joint's speed leads its diagonal front partner's; 0 = the "
                "pairs in step")
        .number("hind_elbow_lift", &S::hind_elbow_lift, Range::closed(-1.5, 1.5), "rad",
                "how far each hind elbow is turned out and back once a cycle, within the window "
                "below, on top of its trot speed; 0 = none")
        .number("hind_elbow_lift_phase_deg", &S::hind_elbow_lift_phase_deg,
                Range::closed(0, 360), "degrees",
                "where in the hind limb's cycle the lift's window opens (0 = the start of its "
                "support half)")
        .number("hind_elbow_lift_width_deg", &S::hind_elbow_lift_width_deg,
                Range::aboveUpTo(0, 360), "degrees", "how long the lift's window lasts")
        .number("pattern_weight", &S::pattern_weight, Range::closed(0, 10), "",
                "weight of the trot contact-pattern term beside height and speed (1 each); "
                "0 = the thesis's cost")
        .number("touchdown_weight", &S::touchdown_weight, Range::closed(0, 10), "",
                "weight of the trot rule on touchdowns, graded (report/touchdown_gait.h), "
                "beside height and speed (1 each); 0 = not scored")
        .choice("touchdown_grading", &S::touchdown_grading,
                {{"mean", TouchdownGrading::Mean}, {"worst", TouchdownGrading::Worst}},
                "the touchdown term as the mean of the trot rule's parts, or as its worst-kept "
                "part (every foot, lag and the duty spread must hold)")
        .number("heading_weight", &S::heading_weight, Range::closed(0, 10), "",
                "weight of the heading term, 1 - max |torso yaw| / heading_scale_deg; 0 = not "
                "scored")
        .number("heading_scale_deg", &S::heading_scale_deg, Range::aboveUpTo(0, 180),
                "degrees", "the torso yaw at which the heading term reaches 0")
        .number("slip_weight", &S::slip_weight, Range::closed(0, 10), "",
                "weight of the stance-slip term, 1 - each foot's slip per stance / the stride "
                "length, averaged over the feet; 0 = not scored")
        .choice("gait_terms", &S::gait_terms_gated, {{"added", false}, {"gated_by_speed", true}},
                "the pattern, touchdown, heading and slip terms as they are, or each multiplied "
                "by the speed term (earned only by going forward)")
        .number("cot_weight", &S::cot_weight, Range::closed(0, 10), "",
                "weight of the energy term, 1 - cost of transport / cot_reference (positive "
                "work over weight times forward distance); 0 = not scored")
        .number("cot_reference", &S::cot_reference, Range::aboveUpTo(0, 1000), "",
                "the cost of transport at which the energy term reaches 0")
        .choice("objectives", &S::objectives,
                {{"fitness", S::Objectives::Fitness},
                 {"gait_and_energy", S::Objectives::GaitAndEnergy},
                 {"speed_and_power", S::Objectives::SpeedAndPower}},
                "what a multi-objective optimizer maximizes: the fitness alone; the gait "
                "(every term but the energy one) and the energy term (1 - cost of transport / "
                "cot_reference); or the forward speed and the power term (1 - mean positive "
                "power / power_reference) of trots by the touchdown rule (a constraint)")
        .number("power_reference", &S::power_reference, Range::aboveUpTo(0, 10000), "W",
                "with objectives = speed_and_power: the mean positive motor power at which the "
                "power term reaches 0")
        .choice("trials_fitness", &S::trials_worst, {{"mean", false}, {"worst", true}},
                "with [[phase.trial]] tables: the fitness is the mean of the unperturbed run's "
                "and the trials', or the worst of them")
        .number("backward_weight", &S::backward_weight, Range::closed(0, 10), "",
                "weight of the trot's backward replay speed (against -reference_speed, or as "
                "backward_required_speed); 0 = not scored")
        .number("backward_required_speed", &S::backward_required_speed, Range::closed(0, 2),
                "m/s",
                "> 0: the backward term is full once the replay goes backward this fast (a "
                "requirement, not a target); 0 = scored against -reference_speed")
        .choice("backward_reading", &S::backward_reading,
                {{"time_reversed", S::Motion::TimeReversed}, {"mirrored", S::Motion::Mirrored}},
                "the backward replay the backward term scores: every joint's motion reversed "
                "in time, or each joint moving as its front-back mirror image (pitch and yaw "
                "reversed)")
        .choice("joint_start", &S::joint_start,
                {{"rest", S::JointStart::Rest},
                 {"mid_range", S::JointStart::MidRange},
                 {"centred", S::JointStart::Centred}},
                "each trot speed starts at phase 0 (rest, the thesis: angles swing to one side "
                "of the standing posture), a quarter cycle on (mid_range: angles oscillate "
                "about it, a skewed elbow off its own mid-swing aside), or so and every angle "
                "moved onto the posture in the first cycle (centred)")
        .choice<std::string>(
            "gait_pattern", [](S& s) -> std::string& { return s.model.pattern; },
            patternChoices(),
            "when each leg starts its support half (control/gait_pattern.h): alternating (the "
            "trot, tripod or tetrapod by the body's legs), or a pattern its legs take")
        .number("foot_mass", &S::foot_mass, Range::closed(0, 1), "kg",
                "every sphere foot's mass, in place of the body's; 0 = the body's (the thesis "
                "gives none; doc/models.md)")
        .number("foot_dissipation", &S::foot_dissipation, Range::closed(-1, 50), "s/m",
                "every foot pad's Hunt-Crossley dissipation, in place of the body's; -1 = the "
                "body's (the thesis quadruped's 2 s/m: restitution about 0.4 at 0.5 m/s; "
                "doc/models.md)");
    return t;
  }();
  return table;
}

}  // namespace gaitforge
