// The quadruped's phases: standing geometry, the trot's joint sequences (diagonal pairs,
// Table 6.1's signs, backward = every joint reversed), the hand-over from standing, and the
// replays a recorded trot adds.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "gaitforge/cost/walking.h"
#include "gaitforge/phase/quadruped/phase.h"
#include "gaitforge/sim/recorder.h"

namespace gaitforge {
namespace {

double metric(const PhaseOutcome& outcome, const std::string& name) {
  for (const auto& [key, value] : outcome.metrics)
    if (key == name) return value;
  throw std::runtime_error("no metric " + name);
}

const JointFunction& functionOf(const Phase& phase, const std::string& joint_name, int mobility) {
  for (const DrivenJoint& joint : phase.mechanism().joints)
    if (joint.name == joint_name) return *joint.motion->function(mobility);
  throw std::runtime_error("no joint " + joint_name);
}

// A model dimension set in [phase.options] reaches the built model: four feet of foot_mass
// each, the rest of the quadruped unchanged; its default, 0, leaves the body's.
TEST(QuadrupedPhaseSettings, FootMassOptionWeighsEveryFoot) {
  const SettingsSchema schema = quadrupedSettingsTable().schema();
  ASSERT_NE(schema.find("foot_mass"), nullptr);
  EXPECT_EQ(schema.find("foot_mass")->default_number, 0.0);
  SettingValues values = schema.defaults();
  values.numbers["foot_mass"] = 0.3;
  QuadrupedPhaseSettings settings = quadrupedSettingsTable().read(values);
  QuadrupedPhase heavy(settings, quadrupedGeneNames(QuadrupedTask::Stand), {});
  QuadrupedPhase light(QuadrupedPhaseSettings{}, quadrupedGeneNames(QuadrupedTask::Stand), {});
  auto mass = [](const QuadrupedPhase& p) {
    return p.mechanism().matter.calcSystemMass(p.startState());
  };
  EXPECT_NEAR(mass(light), 4.0, 1e-12);
  EXPECT_NEAR(mass(heavy) - mass(light), 4 * (0.3 - ForelimbSpec{}.foot_mass), 1e-12);
  values.numbers["foot_mass"] = -0.1;  // below the range: refused
  EXPECT_THROW(quadrupedSettingsTable().read(values), Error);
}

// The feet's pad dissipation option sets every leg's foot contact (which the mechanism is
// built from, model/legged_body.cpp); its default, -1, leaves the body's.
TEST(QuadrupedPhaseSettings, FootDissipationOptionSetsThePads) {
  const SettingsSchema schema = quadrupedSettingsTable().schema();
  ASSERT_NE(schema.find("foot_dissipation"), nullptr);
  EXPECT_EQ(schema.find("foot_dissipation")->default_number, -1.0);
  SettingValues values = schema.defaults();
  EXPECT_EQ(withFootOverrides(quadrupedSettingsTable().read(values))
                .model.limb().contact.material.dissipation,
            defaultFootContact().material.dissipation);
  values.numbers["foot_dissipation"] = 6.0;
  const QuadrupedSpec model = withFootOverrides(quadrupedSettingsTable().read(values)).model;
  for (const LegSpec& leg : model.body.legs)
    EXPECT_EQ(leg.limb.contact.material.dissipation, 6.0) << leg.name;
  values.numbers["foot_dissipation"] = -1.5;
  EXPECT_THROW(quadrupedSettingsTable().read(values), Error);
}

// The touchdown term's grading: the mean of the rule's parts unless a study asks for the worst
// part; any other name is refused.
TEST(QuadrupedPhaseSettings, TouchdownGradingOptionChoosesMeanOrWorst) {
  const SettingsSchema schema = quadrupedSettingsTable().schema();
  SettingValues values = schema.defaults();
  EXPECT_EQ(quadrupedSettingsTable().read(values).touchdown_grading, TouchdownGrading::Mean);
  values.choices["touchdown_grading"] = "worst";
  EXPECT_EQ(quadrupedSettingsTable().read(values).touchdown_grading, TouchdownGrading::Worst);
  values.choices["touchdown_grading"] = "median";
  EXPECT_THROW(quadrupedSettingsTable().read(values), Error);
}

// The forelimbs lift the front by a pulse on the elbow (1.2 rad over about 1 s) while the
// hind limbs hold still: the front rises, the hind stays at its rest height, and the torso
// pitches by the angle the two heights make over its length.
TEST(QuadrupedStandPhase, FrontPulsesRaiseTheFrontAndPitchTheTorso) {
  QuadrupedPhaseSettings settings;
  settings.front_pulses = {0, 0.5, 1.5, 0, 0.5, 1.5, 1.2, 0.3, 1.0};
  QuadrupedPhase phase(settings, quadrupedGeneNames(QuadrupedTask::Stand),
                       {});
  const PhaseOutcome outcome = phase.run({0, 0.5, 1.5, 0, 0.5, 1.5, 0, 0.5, 1.5}, nullptr);
  ASSERT_FALSE(outcome.evaluation.failed) << outcome.status.failure;
  const double rest = ForelimbSpec{}.restHeight();
  const double front = metric(outcome, "front_height_m"), hind = metric(outcome, "hind_height_m");
  EXPECT_GT(front, rest + 0.03);
  EXPECT_NEAR(hind, rest, 0.01);
  EXPECT_NEAR(metric(outcome, "torso_pitch_deg"), std::asin((front - hind) / 0.3) * 180 / SimTK::Pi,
              0.5);
  // Fitness: the mean of the five terms.
  const double sum = metric(outcome, "scapula_stretch_term") +
                     metric(outcome, "humerus_stretch_term") + metric(outcome, "stillness_term") +
                     metric(outcome, "balance_term") + metric(outcome, "level_term");
  EXPECT_NEAR(outcome.evaluation.fitness, sum / 5, 1e-12);
  EXPECT_NEAR(metric(outcome, "level_term"), std::max(0.0, 1 - (front - hind) / 0.05), 1e-9);
}

TEST(QuadrupedStandPhase, ATorsoTiltedBeyondTheLimitIsAFall) {
  // The same lift pitches the torso well past 5 degrees: with that limit the run is a fall,
  // scored where it tilted, halved and scaled by how long it lasted.
  QuadrupedPhaseSettings settings;
  settings.front_pulses = {0, 0.5, 1.5, 0, 0.5, 1.5, 1.2, 0.3, 1.0};
  settings.max_tilt_deg = 5.0;
  QuadrupedPhase phase(settings, quadrupedGeneNames(QuadrupedTask::Stand),
                       {});
  const PhaseOutcome outcome = phase.run({0, 0.5, 1.5, 0, 0.5, 1.5, 0, 0.5, 1.5}, nullptr);
  ASSERT_FALSE(outcome.evaluation.failed) << outcome.status.failure;
  EXPECT_EQ(metric(outcome, "tilted"), 1.0);
  const double t = metric(outcome, "tilt_time_s");
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, 2.0);
  EXPECT_NEAR(metric(outcome, "simulated_s"), t, 1e-12);  // the optimizer's run stops there
  EXPECT_LE(outcome.evaluation.fitness, 0.5 * t / 2.0 + 1e-12);
  EXPECT_NE(outcome.note.find("tilted beyond 5 degrees"), std::string::npos) << outcome.note;
}

const std::vector<double> kTrotGenes = {0.8, -0.4, 1.5, 0.3, 0.2, 0.7, 0.5, 1.2, 0.25, 0.15};

// A trot that lasts (the open-loop comparison's best, rounded; doc/results.md), with the
// settings it was found under and an energy term's reference of 50.
const std::vector<double> kLastingTrotGenes = {0.058, 1.914, 1.455, 0.431, 2.0,
                                               0.089, 0.163, 2.934, 1.869, 0.876};
QuadrupedPhaseSettings lastingTrotSettings(double duration) {
  QuadrupedPhaseSettings settings;
  settings.task = QuadrupedTask::Trot;
  settings.duration = duration;
  settings.joint_start = QuadrupedPhaseSettings::JointStart::MidRange;
  settings.max_tilt_deg = 20.0;
  settings.cot_reference = 50.0;
  return settings;
}

// The energy term: 1 - CoT / cot_reference, CoT the motors' positive work (metered on the
// optimizer's runs over its steps; the recorded run's positive_work_J also takes the samples)
// over the model's weight times the torso's forward distance; it joins the mean with its weight.
TEST(QuadrupedTrotPhase, TheEnergyTermScoresTheCostOfTransport) {
  QuadrupedPhaseSettings settings = lastingTrotSettings(2.0);
  settings.validation_duration = 0.5;
  settings.cot_weight = 2.0;
  const std::vector<double>& genes = kLastingTrotGenes;
  QuadrupedPhase phase(settings, quadrupedGeneNames(QuadrupedTask::Trot), {});
  const PhaseOutcome run = phase.run(genes, nullptr);
  ASSERT_FALSE(run.evaluation.failed) << run.status.failure;
  ASSERT_EQ(metric(run, "touched_ground"), 0.0) << run.note;
  Recorder recorder(phase.mechanism());
  const PhaseOutcome recorded = phase.run(genes, &recorder);
  EXPECT_EQ(recorded.evaluation.fitness, run.evaluation.fitness);
  const double distance = metric(run, "forward_speed_m_s") * settings.duration;
  ASSERT_GT(distance, 0.02);
  const double weight = settings.model.totalMass() * 9.81;
  const double cot = metric(recorded, "positive_work_J") / (weight * distance);
  const double term = metric(run, "cot_term");
  EXPECT_GT(term, 0.0);
  EXPECT_NEAR(term, 1.0 - cot / settings.cot_reference, 0.01 * cot / settings.cot_reference);
  EXPECT_NEAR(run.evaluation.fitness,
              (metric(run, "height_term") + metric(run, "speed_term") + 2.0 * term) / 4.0, 1e-12);
}

// The energy objectives for multi-objective optimizers: the gait (every term but the energy
// one, weighted as in the fitness) and the energy term; the scalar fitness is still their
// weighted mean, and the scored cost of transport is the one the energy term was made from.
TEST(QuadrupedTrotPhase, EnergyObjectivesSplitTheFitnessIntoGaitAndEnergy) {
  // Three cycles at 0.8 Hz, for the trot rule's scored_td_trot.
  QuadrupedPhaseSettings settings = lastingTrotSettings(4.0);
  settings.touchdown_weight = 1.0;
  settings.cot_weight = 0.5;
  settings.objectives = QuadrupedPhaseSettings::Objectives::GaitAndEnergy;
  const std::vector<double>& genes = kLastingTrotGenes;
  QuadrupedPhase phase(settings, quadrupedGeneNames(QuadrupedTask::Trot), {});
  const PhaseOutcome run = phase.run(genes, nullptr);
  ASSERT_FALSE(run.evaluation.failed) << run.status.failure;
  ASSERT_EQ(metric(run, "touched_ground"), 0.0) << run.note;
  const std::vector<double>& objectives = run.evaluation.objectives;
  ASSERT_EQ(objectives.size(), 2u);
  const double gait = (metric(run, "height_term") + metric(run, "speed_term") +
                       metric(run, "touchdown_term")) / 3.0;
  EXPECT_NEAR(objectives[0], gait, 1e-12);
  EXPECT_EQ(objectives[1], metric(run, "cot_term"));
  EXPECT_GT(objectives[1], 0.0);
  EXPECT_NEAR(run.evaluation.fitness, (3.0 * gait + 0.5 * objectives[1]) / 3.5, 1e-12);
  EXPECT_NEAR(objectives[1], 1.0 - metric(run, "scored_cot_positive") / 50.0, 1e-12);
  const double trot = metric(run, "scored_td_trot");
  EXPECT_TRUE(trot == 0.0 || trot == 1.0);

  // Without cot_weight the energy is an objective only: the fitness leaves it out.
  settings.cot_weight = 0.0;
  QuadrupedPhase objective_only(settings, quadrupedGeneNames(QuadrupedTask::Trot), {});
  const PhaseOutcome same = objective_only.run(genes, nullptr);
  EXPECT_EQ(same.evaluation.objectives, objectives);
  EXPECT_NEAR(same.evaluation.fitness, gait, 1e-12);

  // Standing still goes nowhere forward (less than 1 cm): the energy term is 0, not the
  // 1 that almost no work over almost no distance would give.
  const PhaseOutcome still = objective_only.run(std::vector<double>(genes.size(), 0.0), nullptr);
  ASSERT_FALSE(still.evaluation.failed) << still.status.failure;
  ASSERT_LT(std::abs(metric(still, "forward_distance_m")), 0.01);
  EXPECT_EQ(metric(still, "cot_term"), 0.0);
  EXPECT_EQ(still.evaluation.objectives[1], 0.0);

  // A fall scales both objectives as it scales the fitness.
  settings.torque_limit = 0.1;
  QuadrupedPhase stalled(settings, quadrupedGeneNames(QuadrupedTask::Trot), {});
  const PhaseOutcome fell = stalled.run(genes, nullptr);
  ASSERT_EQ(metric(fell, "over_torque_limit"), 1.0);
  const double factor = 0.5 * metric(fell, "torque_limit_time_s") / settings.duration;
  ASSERT_EQ(fell.evaluation.objectives.size(), 2u);
  EXPECT_LE(fell.evaluation.objectives[0], factor + 1e-12);
  EXPECT_LE(fell.evaluation.objectives[1], factor + 1e-12);
}

// Speed against power under the trot rule: the forward speed, 1 - the mean positive motor
// power (the recorded run's work over the run's time) / power_reference, and the rule's
// violation, 1 - its worst-graded part (the touchdown term graded so), 0 exactly for a trot by
// the rule; a fall adds 1 and the share of the run it cut off.
TEST(QuadrupedTrotPhase, SpeedAndPowerObjectivesCarryTheTrotRuleAsAConstraint) {
  QuadrupedPhaseSettings settings = lastingTrotSettings(4.0);
  settings.validation_duration = 0.5;
  settings.touchdown_weight = 1.0;
  settings.touchdown_grading = TouchdownGrading::Worst;
  settings.objectives = QuadrupedPhaseSettings::Objectives::SpeedAndPower;
  settings.power_reference = 20.0;
  const std::vector<double>& genes = kLastingTrotGenes;
  QuadrupedPhase phase(settings, quadrupedGeneNames(QuadrupedTask::Trot), {});
  const PhaseOutcome run = phase.run(genes, nullptr);
  ASSERT_FALSE(run.evaluation.failed) << run.status.failure;
  ASSERT_EQ(metric(run, "touched_ground"), 0.0) << run.note;
  const std::vector<double>& objectives = run.evaluation.objectives;
  ASSERT_EQ(objectives.size(), 2u);
  EXPECT_NEAR(objectives[0], metric(run, "forward_speed_m_s"), 1e-12);
  EXPECT_GT(objectives[0], 0.0);
  Recorder recorder(phase.mechanism());
  const PhaseOutcome recorded = phase.run(genes, &recorder);
  const double power = metric(recorded, "positive_work_J") / settings.duration;
  ASSERT_GT(power, 1.0);
  EXPECT_NEAR(objectives[1], 1.0 - power / 20.0, 0.01 * power / 20.0);
  EXPECT_NEAR(objectives[1], 1.0 - metric(run, "scored_positive_power_W") / 20.0, 1e-12);
  const double violation = run.evaluation.constraint_violation;
  EXPECT_NEAR(violation, 1.0 - metric(run, "touchdown_term"), 1e-12);
  EXPECT_EQ(violation > 0, metric(run, "scored_td_trot") == 0.0);
  EXPECT_EQ(metric(run, "constraint_violation"), violation);

  settings.torque_limit = 0.1;
  QuadrupedPhase stalled(settings, quadrupedGeneNames(QuadrupedTask::Trot), {});
  const PhaseOutcome fell = stalled.run(genes, nullptr);
  ASSERT_EQ(metric(fell, "over_torque_limit"), 1.0);
  // Stopped within the first cycle: no whole cycle to grade, the rule's part is 1.
  EXPECT_NEAR(fell.evaluation.constraint_violation,
              1.0 + 1.0 + (1.0 - metric(fell, "torque_limit_time_s") / settings.duration), 1e-12);
}

// An actuator limit on the speed-controlled joints (the monitor's timing against a closed
// form: tests/sim/prescribed_speed_test.cpp): above the run's peak torque it changes nothing;
// below the torque the stance needs, the run ends at once as a fall, with its note.
TEST(QuadrupedTrotPhase, ATorqueLimitEndsTheRunAsAFall) {
  QuadrupedPhaseSettings settings;
  settings.task = QuadrupedTask::Trot;
  settings.duration = 1.4;
  settings.validation_duration = 0.5;
  const std::vector<double> genes = {0.2, 0.2, 0.3, 0.05, 0.05, 0.2, 0.2, 0.3, 0.05, 0.05};
  QuadrupedPhase free_phase(settings, quadrupedGeneNames(QuadrupedTask::Trot), {});
  Recorder recorder(free_phase.mechanism());
  const double peak = metric(free_phase.run(genes, &recorder), "peak_torque_Nm");
  ASSERT_GT(peak, 1.0);
  const PhaseOutcome unlimited = free_phase.run(genes, nullptr);
  ASSERT_FALSE(unlimited.evaluation.failed) << unlimited.status.failure;

  settings.torque_limit = 1.01 * peak;
  QuadrupedPhase loose(settings, quadrupedGeneNames(QuadrupedTask::Trot), {});
  const PhaseOutcome within = loose.run(genes, nullptr);
  EXPECT_EQ(metric(within, "over_torque_limit"), 0.0);
  EXPECT_EQ(within.evaluation.fitness, unlimited.evaluation.fitness);

  settings.torque_limit = 0.1;  // N·m: far below what holding the stance takes
  QuadrupedPhase tight(settings, quadrupedGeneNames(QuadrupedTask::Trot), {});
  const PhaseOutcome stalled = tight.run(genes, nullptr);
  ASSERT_FALSE(stalled.evaluation.failed) << stalled.status.failure;
  EXPECT_EQ(metric(stalled, "over_torque_limit"), 1.0);
  const double t = metric(stalled, "torque_limit_time_s");
  EXPECT_LT(t, 0.05);
  EXPECT_NEAR(metric(stalled, "simulated_s"), t, 1e-12);
  EXPECT_LE(stalled.evaluation.fitness, 0.5 * t / settings.duration + 1e-12);
  EXPECT_LT(stalled.evaluation.fitness, unlimited.evaluation.fitness);
  EXPECT_NE(stalled.note.find("motor needed more than its torque limit"), std::string::npos)
      << stalled.note;
}

// The penalty mode: the run goes on past the limit, and the fitness is scaled by
// 1 / (1 + 4 (peak / limit - 1)), the peak over the scored run's steps; under speed_and_power the
// excess joins the constraint's violation instead of scaling the objectives.
TEST(QuadrupedTrotPhase, APenaltyTorqueLimitScalesTheScoreByTheExcess) {
  QuadrupedPhaseSettings settings;
  settings.task = QuadrupedTask::Trot;
  settings.duration = 1.4;
  settings.validation_duration = 0.5;
  const std::vector<double> genes = {0.2, 0.2, 0.3, 0.05, 0.05, 0.2, 0.2, 0.3, 0.05, 0.05};
  QuadrupedPhase free_phase(settings, quadrupedGeneNames(QuadrupedTask::Trot), {});
  const PhaseOutcome unlimited = free_phase.run(genes, nullptr);
  ASSERT_FALSE(unlimited.evaluation.failed) << unlimited.status.failure;
  Recorder recorder(free_phase.mechanism());
  const double recorded_peak = metric(free_phase.run(genes, &recorder), "peak_torque_Nm");

  settings.torque_limit_penalty = true;
  settings.torque_limit = 1000.0;
  const PhaseOutcome loose = QuadrupedPhase(settings, quadrupedGeneNames(QuadrupedTask::Trot), {})
                                 .run(genes, nullptr);
  EXPECT_EQ(loose.evaluation.fitness, unlimited.evaluation.fitness);
  EXPECT_EQ(metric(loose, "torque_limit_excess"), 0.0);
  const double peak = metric(loose, "scored_peak_torque_Nm");
  EXPECT_LE(peak, recorded_peak + 1e-9);  // steps only; the recorder also takes the samples
  EXPECT_GT(peak, 0.9 * recorded_peak);

  settings.torque_limit = peak / 1.2;
  const PhaseOutcome over = QuadrupedPhase(settings, quadrupedGeneNames(QuadrupedTask::Trot), {})
                                .run(genes, nullptr);
  EXPECT_NEAR(metric(over, "simulated_s"), settings.duration, 1e-9);  // not stopped
  EXPECT_THROW(metric(over, "over_torque_limit"), std::runtime_error);  // nothing stalled
  EXPECT_NEAR(metric(over, "torque_limit_excess"), 0.2, 1e-12);
  EXPECT_NEAR(over.evaluation.fitness, unlimited.evaluation.fitness / 1.8, 1e-12);

  settings.objectives = QuadrupedPhaseSettings::Objectives::SpeedAndPower;
  const PhaseOutcome constrained =
      QuadrupedPhase(settings, quadrupedGeneNames(QuadrupedTask::Trot), {}).run(genes, nullptr);
  settings.torque_limit = 1000.0;
  const PhaseOutcome free_constrained =
      QuadrupedPhase(settings, quadrupedGeneNames(QuadrupedTask::Trot), {}).run(genes, nullptr);
  EXPECT_NEAR(constrained.evaluation.constraint_violation,
              free_constrained.evaluation.constraint_violation + 0.2, 1e-12);
  EXPECT_EQ(constrained.evaluation.objectives, free_constrained.evaluation.objectives);
}




TEST(QuadrupedTrotPhase, DiagonalPairsTogetherAndTable61Signs) {
  QuadrupedPhaseSettings settings;
  settings.task = QuadrupedTask::Trot;
  settings.duration = 0.01;
  QuadrupedPhase trot(settings, quadrupedGeneNames(QuadrupedTask::Trot),
                      {});
  trot.run(kTrotGenes, nullptr);
  const double half = 0.5 / settings.frequency_hz;
  const int roll = 0, yaw = 1, pitch = 2;
  for (double t = 0.0; t < 3.0; t += 0.013) {
    // A diagonal pair runs the same functions (front and hind amplitudes differ).
    for (const char* joint : {"_scapula", "_shoulder", "_elbow"}) {
      const int mobility = std::string(joint) == "_scapula" ? pitch : 0;
      EXPECT_NEAR(functionOf(trot, std::string("front_left") + joint, mobility).value(t + half),
                  functionOf(trot, std::string("front_right") + joint, mobility).value(t), 1e-9);
      EXPECT_NEAR(functionOf(trot, std::string("hind_right") + joint, mobility).value(t + half),
                  functionOf(trot, std::string("hind_left") + joint, mobility).value(t), 1e-9);
    }
  }
  // Just after t = 0 front right and hind left are in support: scapulae pitch back, the
  // front elbow back and the hind elbow forward, roll inward (+), yaw back (-); the shoulder
  // follows its gene's sign (front -0.4, hind +0.5).
  const double t = 0.05;
  EXPECT_LT(functionOf(trot, "front_right_scapula", pitch).value(t), 0);
  EXPECT_LT(functionOf(trot, "hind_left_scapula", pitch).value(t), 0);
  EXPECT_LT(functionOf(trot, "front_right_elbow", 0).value(t), 0);
  EXPECT_GT(functionOf(trot, "hind_left_elbow", 0).value(t), 0);
  EXPECT_GT(functionOf(trot, "front_right_scapula", roll).value(t), 0);
  EXPECT_LT(functionOf(trot, "front_right_scapula", yaw).value(t), 0);
  EXPECT_LT(functionOf(trot, "front_right_shoulder", 0).value(t), 0);
  EXPECT_GT(functionOf(trot, "hind_left_shoulder", 0).value(t), 0);
  // The other pair is then in swing: the opposite.
  EXPECT_GT(functionOf(trot, "front_left_scapula", pitch).value(t), 0);
  EXPECT_LT(functionOf(trot, "hind_right_elbow", 0).value(t), 0);

  // Backward: every joint's motion played in reverse time, u_b(t) = -u(-t), so each angle
  // retraces its path, q_b(t) - q_b(0) = q(-t) - q(0). Negated: every speed's sign flipped.
  // Mirrored: the front-back mirror image, every speed's sign flipped but roll's.
  QuadrupedPhaseSettings reversed = settings, negated = settings, mirrored = settings;
  reversed.motion = QuadrupedPhaseSettings::Motion::TimeReversed;
  negated.motion = QuadrupedPhaseSettings::Motion::Negated;
  mirrored.motion = QuadrupedPhaseSettings::Motion::Mirrored;
  QuadrupedPhase back(reversed, quadrupedGeneNames(QuadrupedTask::Trot),
                      {});
  QuadrupedPhase flipped(negated,
                         quadrupedGeneNames(QuadrupedTask::Trot), {});
  QuadrupedPhase mirror(mirrored,
                        quadrupedGeneNames(QuadrupedTask::Trot), {});
  back.run(kTrotGenes, nullptr);
  flipped.run(kTrotGenes, nullptr);
  mirror.run(kTrotGenes, nullptr);
  for (const DrivenJoint& joint : trot.mechanism().joints)
    for (int i = 0; i < joint.motion->mobilities(); ++i)
      for (double s = 0.0; s < 2.0; s += 0.05) {
        const JointFunction& u = *joint.motion->function(i);
        EXPECT_NEAR(functionOf(back, joint.name, i).value(s), -u.value(-s), 1e-12)
            << joint.name << " " << i;
        EXPECT_NEAR(functionOf(back, joint.name, i).integral(s), u.integral(-s), 1e-12)
            << joint.name << " " << i;
        EXPECT_NEAR(functionOf(flipped, joint.name, i).value(s), -u.value(s), 1e-12)
            << joint.name << " " << i;
        const bool is_roll = joint.name.find("_scapula") != std::string::npos && i == roll;
        EXPECT_NEAR(functionOf(mirror, joint.name, i).value(s), (is_roll ? 1 : -1) * u.value(s),
                    1e-12)
            << joint.name << " " << i;
      }
}

// mid_range start: each angle starts in the middle of its swing, so over a period it reaches
// as far on either side of the standing posture. The elbow's lead shifts its function earlier
// in time by lead / omega against the same function without it; the hind shift moves the hind
// elbows' alone.
TEST(QuadrupedTrotPhase, MidRangeStartAndElbowLead) {
  QuadrupedPhaseSettings settings;
  settings.task = QuadrupedTask::Trot;
  settings.duration = 0.01;
  settings.joint_start = QuadrupedPhaseSettings::JointStart::MidRange;
  QuadrupedPhase centred(settings,
                         quadrupedGeneNames(QuadrupedTask::Trot), {});
  QuadrupedPhaseSettings led = settings;
  led.elbow_phase_deg = 90.0;
  QuadrupedPhase leading(led, quadrupedGeneNames(QuadrupedTask::Trot), {});
  led.hind_elbow_phase_shift_deg = 90.0;
  QuadrupedPhase hind_shifted(led, quadrupedGeneNames(QuadrupedTask::Trot), {});
  centred.run(kTrotGenes, nullptr);
  leading.run(kTrotGenes, nullptr);
  hind_shifted.run(kTrotGenes, nullptr);
  const double period = 1.0 / settings.frequency_hz;
  const int pitch = 2;
  for (const char* limb : {"front_left", "front_right", "hind_left", "hind_right"}) {
    for (const auto& [joint, mobility] :
         std::vector<std::pair<std::string, int>>{{"_scapula", pitch}, {"_shoulder", 0},
                                                  {"_elbow", 0}}) {
      const JointFunction& u = functionOf(centred, limb + joint, mobility);
      double lowest = 0, highest = 0;
      for (int i = 0; i <= 2000; ++i) {
        const double angle = u.integral(i * period / 2000);
        lowest = std::min(lowest, angle);
        highest = std::max(highest, angle);
      }
      EXPECT_GT(highest, 0.01) << limb << joint;
      // The skewed elbow of the second pair runs half a period after the first's, so only
      // the first pair's elbow starts mid-swing (phase/quadruped.h).
      const bool second_pair_elbow =
          joint == "_elbow" && (std::string(limb) == "front_left" || std::string(limb) == "hind_right");
      if (!second_pair_elbow) EXPECT_NEAR(highest, -lowest, 1e-6) << limb << joint;
    }
    const JointFunction& elbow = functionOf(centred, std::string(limb) + "_elbow", 0);
    const JointFunction& early = functionOf(leading, std::string(limb) + "_elbow", 0);
    for (double t = 0.0; t < 1.5; t += 0.1)
      EXPECT_NEAR(early.value(t), elbow.value(t + period / 4), 1e-12) << limb;
    // Shifted for the hind limbs only: a hind elbow a further quarter period ahead.
    const bool hind = std::string(limb).rfind("hind", 0) == 0;
    const JointFunction& shifted = functionOf(hind_shifted, std::string(limb) + "_elbow", 0);
    for (double t = 0.0; t < 1.5; t += 0.1)
      EXPECT_NEAR(shifted.value(t), early.value(t + (hind ? period / 4 : 0.0)), 1e-12) << limb;
    // The other joints do not move with it.
    EXPECT_EQ(functionOf(leading, std::string(limb) + "_shoulder", 0).value(0.3),
              functionOf(centred, std::string(limb) + "_shoulder", 0).value(0.3));
  }
}

// The hind lead (mid_range start): every hind joint's speed runs a quarter period ahead of the
// same study without it, every front joint's unchanged.
TEST(QuadrupedTrotPhase, HindLeadMovesEveryHindJointAndNoFrontOne) {
  QuadrupedPhaseSettings settings;
  settings.task = QuadrupedTask::Trot;
  settings.duration = 0.01;
  settings.joint_start = QuadrupedPhaseSettings::JointStart::MidRange;
  settings.elbow_phase_deg = -90.0;
  QuadrupedPhase in_step(settings, quadrupedGeneNames(QuadrupedTask::Trot), {});
  QuadrupedPhaseSettings led = settings;
  led.hind_phase_deg = 90.0;
  QuadrupedPhase hind_led(led, quadrupedGeneNames(QuadrupedTask::Trot), {});
  in_step.run(kTrotGenes, nullptr);
  hind_led.run(kTrotGenes, nullptr);
  const double period = 1.0 / settings.frequency_hz;
  for (const char* limb : {"front_left", "front_right", "hind_left", "hind_right"}) {
    const bool hind = std::string(limb).rfind("hind", 0) == 0;
    for (const auto& [joint, mobility] : std::vector<std::pair<std::string, int>>{
             {"_scapula", 0}, {"_scapula", 1}, {"_scapula", 2}, {"_shoulder", 0}, {"_elbow", 0}}) {
      const JointFunction& base = functionOf(in_step, limb + joint, mobility);
      const JointFunction& moved = functionOf(hind_led, limb + joint, mobility);
      for (double t = 0.0; t < 1.5; t += 0.1)
        EXPECT_NEAR(moved.value(t), base.value(t + (hind ? period / 4 : 0.0)), 1e-12)
            << limb << joint << mobility;
    }
  }
}

// The hind elbows' swing lift: each hind elbow's angle is its unlifted one plus the lift held
// through the middle of a window that opens hind_elbow_lift_phase_deg into its limb's cycle
// (hind left's at 72 degrees, 0.25 s; hind right's half a period from it, 0.875 s) and is the
// unlifted one outside it; no other joint changes. In reversed time each window runs the
// other way, -u(-t).
TEST(QuadrupedTrotPhase, HindElbowLiftTurnsOnlyTheHindElbowsWithinTheirWindow) {
  QuadrupedPhaseSettings settings;
  settings.task = QuadrupedTask::Trot;
  settings.duration = 0.01;
  settings.joint_start = QuadrupedPhaseSettings::JointStart::Centred;
  settings.elbow_phase_deg = -90.0;
  QuadrupedPhaseSettings lifted_settings = settings;
  lifted_settings.hind_elbow_lift = 0.3;
  lifted_settings.hind_elbow_lift_phase_deg = 72.0;
  lifted_settings.hind_elbow_lift_width_deg = 126.0;
  QuadrupedPhase plain(settings, quadrupedGeneNames(QuadrupedTask::Trot), {});
  QuadrupedPhase lifted(lifted_settings, quadrupedGeneNames(QuadrupedTask::Trot), {});
  plain.run(kTrotGenes, nullptr);
  lifted.run(kTrotGenes, nullptr);
  const double period = 1.0 / settings.frequency_hz, width = 126.0 / 360.0 * period;
  for (const auto& [limb, open] :
       std::vector<std::pair<std::string, double>>{{"hind_left", 0.25}, {"hind_right", 0.875}}) {
    const JointFunction& base = functionOf(plain, limb + "_elbow", 0);
    const JointFunction& up = functionOf(lifted, limb + "_elbow", 0);
    for (int cycle = 1; cycle < 3; ++cycle) {
      const double t = open + cycle * period;
      EXPECT_NEAR(up.integral(t + width / 2) - base.integral(t + width / 2), 0.3, 1e-9) << limb;
      EXPECT_NEAR(up.integral(t) - base.integral(t), 0.0, 1e-9) << limb;
      EXPECT_NEAR(up.integral(t + width) - base.integral(t + width), 0.0, 1e-9) << limb;
      EXPECT_NEAR(up.integral(t - 0.1) - base.integral(t - 0.1), 0.0, 1e-9) << limb;
    }
  }
  for (const char* limb : {"front_left", "front_right", "hind_left", "hind_right"})
    for (const auto& [joint, mobility] : std::vector<std::pair<std::string, int>>{
             {"_scapula", 0}, {"_scapula", 1}, {"_scapula", 2}, {"_shoulder", 0}, {"_elbow", 0}}) {
      if (std::string(limb).rfind("hind", 0) == 0 && joint == "_elbow") continue;
      for (double t = 0.0; t < 2.5; t += 0.1)
        EXPECT_EQ(functionOf(lifted, limb + joint, mobility).value(t),
                  functionOf(plain, limb + joint, mobility).value(t))
            << limb << joint << mobility;
    }
  // Reversed in time: the lift's speed at t is minus the forward lift's at -t (a period on).
  settings.motion = lifted_settings.motion = QuadrupedPhaseSettings::Motion::TimeReversed;
  QuadrupedPhase plain_back(settings, quadrupedGeneNames(QuadrupedTask::Trot), {});
  QuadrupedPhase lifted_back(lifted_settings, quadrupedGeneNames(QuadrupedTask::Trot), {});
  plain_back.run(kTrotGenes, nullptr);
  lifted_back.run(kTrotGenes, nullptr);
  const JointFunction& base = functionOf(plain, "hind_left_elbow", 0);
  const JointFunction& up = functionOf(lifted, "hind_left_elbow", 0);
  const JointFunction& base_back = functionOf(plain_back, "hind_left_elbow", 0);
  const JointFunction& up_back = functionOf(lifted_back, "hind_left_elbow", 0);
  int inside = 0;
  for (double t = 2 * period; t < 3 * period; t += 0.01) {
    const double lift_back = up_back.value(t) - base_back.value(t);
    EXPECT_NEAR(lift_back, -(up.value(4 * period - t) - base.value(4 * period - t)), 1e-9) << t;
    if (std::abs(lift_back) > 0.1) ++inside;
  }
  EXPECT_GT(inside, 10);
}

// centred start: from the second cycle on every angle oscillates about the standing posture,
// the second pair's skewed elbows and led elbows too, with the timing mid_range gives them.
TEST(QuadrupedTrotPhase, CentredStartPutsEveryAngleOnThePosture) {
  QuadrupedPhaseSettings settings;
  settings.task = QuadrupedTask::Trot;
  settings.duration = 0.01;
  settings.elbow_phase_deg = -90.0;
  settings.joint_start = QuadrupedPhaseSettings::JointStart::MidRange;
  QuadrupedPhase mid(settings, quadrupedGeneNames(QuadrupedTask::Trot), {});
  settings.joint_start = QuadrupedPhaseSettings::JointStart::Centred;
  QuadrupedPhase centred(settings, quadrupedGeneNames(QuadrupedTask::Trot), {});
  mid.run(kTrotGenes, nullptr);
  centred.run(kTrotGenes, nullptr);
  const double period = 1.0 / settings.frequency_hz;
  const int pitch = 2;
  int moved = 0;
  for (const char* limb : {"front_left", "front_right", "hind_left", "hind_right"})
    for (const auto& [joint, mobility] :
         std::vector<std::pair<std::string, int>>{{"_scapula", pitch}, {"_shoulder", 0},
                                                  {"_elbow", 0}}) {
      const JointFunction& u = functionOf(centred, limb + joint, mobility);
      const JointFunction& before = functionOf(mid, limb + joint, mobility);
      double lowest = 1e9, highest = -1e9, off_lowest = 1e9, off_highest = -1e9;
      for (int i = 0; i <= 4000; ++i) {
        const double t = period * (1 + i / 4000.0);
        lowest = std::min(lowest, u.integral(t));
        highest = std::max(highest, u.integral(t));
        off_lowest = std::min(off_lowest, before.integral(t));
        off_highest = std::max(off_highest, before.integral(t));
        EXPECT_EQ(u.value(t), before.value(t)) << limb << joint;  // the same timing
      }
      EXPECT_NEAR(highest, -lowest, 1e-5) << limb << joint;
      if (std::abs(off_highest + off_lowest) > 1e-3) ++moved;
    }
  // With the lead every elbow starts off its mid-swing under mid_range: all four are moved.
  EXPECT_EQ(moved, 4);
}

// The optional terms: a weighted mean of height, speed, the contact pattern over the last
// whole period and a backward replay's speed (time-reversed or mirrored).
TEST(QuadrupedTrotPhase, PatternAndBackwardTermsJoinTheMean) {
  QuadrupedPhaseSettings settings;
  settings.task = QuadrupedTask::Trot;
  settings.duration = 1.4;  // one whole 1.25 s period
  settings.joint_start = QuadrupedPhaseSettings::JointStart::MidRange;
  const std::vector<double> gentle = {0.2, 0.2, 0.3, 0.05, 0.05, 0.2, 0.2, 0.3, 0.05, 0.05};
  QuadrupedPhase plain(settings, quadrupedGeneNames(QuadrupedTask::Trot),
                       {});
  settings.pattern_weight = 2.0;
  settings.backward_weight = 0.5;
  QuadrupedPhase weighted(settings,
                          quadrupedGeneNames(QuadrupedTask::Trot), {});
  const PhaseOutcome a = plain.run(gentle, nullptr);
  const PhaseOutcome b = weighted.run(gentle, nullptr);
  ASSERT_FALSE(b.evaluation.failed) << b.status.failure;
  ASSERT_EQ(metric(b, "touched_ground"), 0.0) << b.note;
  EXPECT_NEAR(a.evaluation.fitness, (metric(a, "height_term") + metric(a, "speed_term")) / 2,
              1e-12);
  const double pattern = metric(b, "pattern_term"), backward = metric(b, "backward_term");
  EXPECT_GE(pattern, 0.0);
  EXPECT_LE(pattern, 1.0);
  EXPECT_GE(backward, 0.0);
  EXPECT_LE(backward, 1.0);
  EXPECT_NEAR(b.evaluation.fitness,
              (metric(b, "height_term") + metric(b, "speed_term") + 2.0 * pattern +
               0.5 * backward) / 4.5,
              1e-12);
  // The extra terms do not change the forward run.
  EXPECT_EQ(metric(a, "forward_speed_m_s"), metric(b, "forward_speed_m_s"));
  // The backward term scores the time-reversed run's speed, which a recorded run reports.
  QuadrupedPhaseSettings recorded_settings = settings;
  recorded_settings.validation_duration = 1.3;
  QuadrupedPhase recorded_phase(recorded_settings,
                                quadrupedGeneNames(QuadrupedTask::Trot), {});
  Recorder recorder(recorded_phase.mechanism());
  const PhaseOutcome r = recorded_phase.run(gentle, &recorder);
  const double v = metric(r, "backward_forward_speed_m_s");
  // The same simulation, when neither falls.
  EXPECT_NEAR(backward, forwardSpeedScore(-v, settings.reference_speed), 1e-9)
      << "backward speed " << v;

  // backward_reading = mirrored: the term scores the mirrored replay instead.
  recorded_settings.backward_reading = QuadrupedPhaseSettings::Motion::Mirrored;
  QuadrupedPhase mirrored_phase(recorded_settings,
                                quadrupedGeneNames(QuadrupedTask::Trot), {});
  Recorder mirrored_recorder(mirrored_phase.mechanism());
  const PhaseOutcome m = mirrored_phase.run(gentle, &mirrored_recorder);
  ASSERT_FALSE(m.evaluation.failed) << m.status.failure;
  const double v_mirrored = metric(m, "mirrored_forward_speed_m_s");
  EXPECT_GT(std::abs(v_mirrored - v), 1e-4);  // a different replay from the time-reversed one
  // These genes go a little backward mirrored (about -0.004 m/s) and not time-reversed (about
  // +0.002), so the term tells the two readings apart.
  EXPECT_GT(metric(m, "backward_term"), 0.0);
  EXPECT_NEAR(metric(m, "backward_term"), forwardSpeedScore(-v_mirrored, settings.reference_speed),
              1e-9)
      << "mirrored speed " << v_mirrored;

  // backward_required_speed: the same replay scored as a requirement, which these genes
  // exceed twice over: full, where -reference_speed as target gives about 0.03.
  recorded_settings.backward_required_speed = std::abs(v_mirrored) / 2;
  QuadrupedPhase required_phase(recorded_settings,
                                quadrupedGeneNames(QuadrupedTask::Trot), {});
  const PhaseOutcome q = required_phase.run(gentle, nullptr);
  EXPECT_NEAR(metric(q, "backward_term"),
              requiredSpeedScore(-v_mirrored, recorded_settings.backward_required_speed), 1e-9);
  EXPECT_EQ(metric(q, "backward_term"), 1.0);
}

// A validation replay shorter than one cycle has no gait to time: the recorded run still
// succeeds, with its speeds and without duty factors and lags.
TEST(QuadrupedTrotPhase, ValidationShorterThanACycleSkipsTheGaitMetrics) {
  QuadrupedPhaseSettings settings;
  settings.task = QuadrupedTask::Trot;
  settings.duration = 0.2;
  settings.validation_duration = 0.5;  // the cycle is 1.25 s
  QuadrupedPhase trot(settings, quadrupedGeneNames(QuadrupedTask::Trot),
                      {});
  Recorder recorder(trot.mechanism());
  const PhaseOutcome outcome = trot.run(kTrotGenes, &recorder);
  ASSERT_FALSE(outcome.evaluation.failed) << outcome.status.failure;
  EXPECT_TRUE(std::isfinite(metric(outcome, "validation_forward_speed_m_s")));
  EXPECT_TRUE(std::isfinite(metric(outcome, "backward_forward_speed_m_s")));
  for (const auto& [key, value] : outcome.metrics) EXPECT_NE(key, "duty_front_left");
}

TEST(QuadrupedTrotPhase, StartsWhereStandingEndedAndReportsItsReplays) {
  QuadrupedPhaseSettings stand;
  stand.front_pulses = {0, 0.5, 1.5, 0, 0.5, 1.5, 1.2, 0.3, 1.0};
  const std::vector<double> stand_genes = {0, 0.5, 1.5, 0, 0.5, 1.5, 0, 0.5, 1.5};
  QuadrupedPhase standing(stand,
                          quadrupedGeneNames(QuadrupedTask::Stand), {});
  Recorder recorder(standing.mechanism());
  const PhaseOutcome stood = standing.run(stand_genes, &recorder);
  ASSERT_TRUE(stood.final_state.has_value());

  QuadrupedPhaseSettings settings;
  settings.task = QuadrupedTask::Trot;
  settings.duration = 0.5;
  settings.validation_duration = 1.3;  // one whole 1.25 s period for the gait metrics
  QuadrupedPhase trot(settings, quadrupedGeneNames(QuadrupedTask::Trot),
                      {{stand, stand_genes}});
  const SimTK::State& start = trot.startState();
  EXPECT_EQ(start.getTime(), 0.0);
  for (int i = 0; i < start.getNQ(); ++i)
    EXPECT_NEAR(start.getQ()[i], stood.final_state->getQ()[i], 1e-12) << i;

  Recorder trot_recorder(trot.mechanism());
  const PhaseOutcome outcome = trot.run(kTrotGenes, &trot_recorder);
  ASSERT_FALSE(outcome.evaluation.failed) << outcome.status.failure;
  for (const char* key : {"validation_forward_speed_m_s", "backward_forward_speed_m_s"})
    EXPECT_TRUE(std::isfinite(metric(outcome, key))) << key;
  for (const char* foot : {"front_left", "front_right", "hind_left", "hind_right"}) {
    const double duty = metric(outcome, std::string("duty_") + foot);
    EXPECT_GE(duty, 0.0);
    EXPECT_LE(duty, 1.0);
  }
  // The height term scores each scapula-body joint against 0.24 m and averages the scores.
  ASSERT_TRUE(outcome.final_state.has_value());
  ASSERT_EQ(metric(outcome, "touched_ground"), 0.0);
  trot.mechanism().system.realize(*outcome.final_state, SimTK::Stage::Position);
  double height_term = 0.0;
  for (const Forelimb& limb : trot.model().legs)
    height_term +=
        std::max(0.0, 1 - std::abs(limb.jointA(*outcome.final_state)[1] - 0.24) / 0.24) / 4;
  EXPECT_NEAR(metric(outcome, "height_term"), height_term, 1e-12);
  // The recorded run is the optimized one, unchanged by the replays after it.
  const PhaseOutcome again = trot.run(kTrotGenes, nullptr);
  EXPECT_EQ(again.evaluation.fitness, outcome.evaluation.fitness);
}

}  // namespace
}  // namespace gaitforge
