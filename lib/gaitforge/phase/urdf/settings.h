#pragma once
// A URDF robot's phases (issue 41, doc/urdf.md): what a study sets for them. The robot itself is
// [phase.robot] (study/study.h RobotUse); these are [phase.options], every one with its
// default here and its row in urdfSettingsTable().
//
// Two tasks, one per cost:
// - stand: from the start posture, one smooth speed pulse (a, t1, t2; thesis Fig. 3.6) per
//   driven joint; scored on the root's height against standing_height, its attitude, its
//   stillness at the end and the feet on the ground.
// - periodic_gait: every driven joint at one speed A sin(2 pi f t + phase - 2 pi offset), the
//   offset its foot's place in the gait pattern, grown from rest over the first cycle
//   (functions/ramped_sine.h) and centred on its start angle (functions/centred_start.h); scored on the root's height and forward speed and, gated by
//   the speed term, the pattern's rule on touchdowns and the heading; with cot_weight, the
//   energy term (as the quadruped's, sim/work_meter.h), and with objectives =
//   gait_and_energy the gait and the energy term as two objectives (NSGA-II).
// - closed_loop_gait: the periodic gait's functions, each run on its foot's limb clock with
//   the load feedback, the clocks' coupling and the roll and heading corrections of
//   control/trot_cpg.h (phase/urdf/robot.h says which joints take them); scored as the gait.
// Limits (URDF <limit>): a joint past its position or velocity limit, or a driven joint's motor
// past its effort, ends the run as a fall where it happens (halved and scaled by the time it
// lasted, as a touch of the ground is), or fails the evaluation, or is ignored.
#include <string>
#include <vector>

#include "gaitforge/control/gait_pattern.h"
#include "gaitforge/settings/settings_table.h"
#include "gaitforge/sim/simulation.h"
#include "gaitforge/study/study.h"
#include "gaitforge/study/trial_spec.h"

namespace gaitforge {

struct UrdfPhaseSettings;
bool isGait(const UrdfPhaseSettings& settings);  // either periodic gait

struct UrdfPhaseSettings {
  enum class Task { Stand, Gait, GaitClosedLoop };
  enum class Limit { Fall, Failed, Ignored };
  Task task = Task::Stand;
  study::RobotUse robot;
  double duration = 2.0;           // s
  IntegratorSettings integrator;

  double standing_height = 0.0;    // m, the root's height aimed at; 0 = its height at the start
  double frequency_hz = 1.5;       // the gait's
  double reference_speed = 0.3;    // m/s, forward
  double max_tilt_deg = 30.0;      // root pitch or roll counted as a fall; 0 = none
  std::string gait_pattern = "alternating";  // control/gait_pattern.h, without groups
  double touchdown_weight = 2.0;   // the pattern's rule on touchdowns, graded (mean of parts)
  double heading_weight = 1.0;     // 1 - max |yaw| / heading_scale_deg
  double heading_scale_deg = 15.0;
  double cot_weight = 0.0;         // 1 - cost of transport / cot_reference; 0 = not scored
  double cot_reference = 5.0;
  bool energy_objectives = false;  // NSGA-II: (the gait's terms, the energy term)
  bool mirrored = false;           // the right legs on the left's genes (phase/urdf/robot.h)
  std::vector<TrialSpec> trials;   // [[phase.trial]]: the fitness is also taken over these
  bool trials_worst = false;       // their mean with the unperturbed run's, or the worst
  Limit joint_limits = Limit::Fall;   // position and velocity, every moving joint
  Limit effort_limits = Limit::Fall;  // the driven joints' motors
};

inline const SettingsTable<UrdfPhaseSettings>& urdfSettingsTable() {
  using S = UrdfPhaseSettings;
  using Range = SettingRange;
  static const SettingsTable<S> table = [] {
    SettingsTable<S> t("urdf");
    const std::vector<std::pair<std::string, S::Limit>> limits = {
        {"fall", S::Limit::Fall}, {"failed", S::Limit::Failed}, {"ignored", S::Limit::Ignored}};
    t.number("standing_height", &S::standing_height, Range::closed(0, 10), "m",
             "the root link's height above the ground aimed at; 0 = its height at the start")
        .number("frequency", &S::frequency_hz, Range::aboveUpTo(0, 10), "Hz",
                "periodic_gait: every joint's speed frequency")
        .number("reference_speed", &S::reference_speed, Range::aboveUpTo(0, 10), "m/s",
                "periodic_gait: the forward speed aimed at")
        .number("max_tilt_deg", &S::max_tilt_deg, Range::closed(0, 90), "degrees",
                "root pitch or roll counted as a fall; 0 = none")
        .choice<std::string>(
            "gait_pattern", [](S& s) -> std::string& { return s.gait_pattern; },
            patternChoices(),
            "periodic_gait: when each foot starts its support half (control/gait_pattern.h), "
            "its feet's rows and sides from where they stand; [phase.robot] groups replace it")
        .number("touchdown_weight", &S::touchdown_weight, Range::closed(0, 10), "",
                "periodic_gait: weight of the pattern's rule on touchdowns, graded as the mean "
                "of its parts, beside height and speed (1 each); 0 = not scored")
        .number("heading_weight", &S::heading_weight, Range::closed(0, 10), "",
                "periodic_gait: weight of 1 - max |root yaw| / heading_scale_deg; 0 = not scored")
        .number("heading_scale_deg", &S::heading_scale_deg, Range::aboveUpTo(0, 180), "degrees",
                "the root yaw at which the heading term reaches 0")
        .number("cot_weight", &S::cot_weight, Range::closed(0, 10), "",
                "periodic_gait: weight of the energy term, 1 - cost of transport / "
                "cot_reference (the motors' positive work over weight times forward "
                "distance); 0 = not scored")
        .number("cot_reference", &S::cot_reference, Range::aboveUpTo(0, 1000), "",
                "the cost of transport at which the energy term reaches 0")
        .choice("objectives", &S::energy_objectives,
                {{"fitness", false}, {"gait_and_energy", true}},
                "periodic_gait: what a multi-objective optimizer maximizes: the fitness alone, "
                "or the gait (the weighted mean of every term but the energy one) and the "
                "energy term")
        .choice("symmetry", &S::mirrored, {{"none", false}, {"mirrored", true}},
                "every driven joint its own genes, or each right leg's joints the mirror image "
                "of its left partner's (doc/urdf.md); the genes are then the left legs'")
        .choice("trials_fitness", &S::trials_worst, {{"mean", false}, {"worst", true}},
                "with [[phase.trial]] tables: the fitness is the mean of the unperturbed run's "
                "and the trials', or the worst of them")
        .choice("joint_limits", &S::joint_limits, limits,
                "a joint past its URDF position or velocity limit: the run ends there as a fall "
                "(halved and scaled by the time it lasted), the evaluation fails, or it is not "
                "checked (the peak effort is measured anyway)")
        .choice("effort_limits", &S::effort_limits, limits,
                "a driven joint's motor past its URDF effort: as joint_limits");
    return t;
  }();
  return table;
}

}  // namespace gaitforge
