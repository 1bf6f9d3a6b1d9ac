// A URDF robot's phases (phase/urdf/, doc/urdf.md), read from study text as a user writes
// them: a held arm's motor carries m g l, the URDF's effort and position limits end a run as
// the study says, the gait pattern places the feet of the 12-joint quadruped, and what the
// robot lacks is refused at the study's line naming the URDF.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "gaitforge/core/error.h"
#include "gaitforge/phase/urdf/phase.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/sim/recorder.h"
#include "gaitforge/study/trial_spec.h"
#include "gaitforge/study/parser.h"

namespace gaitforge {
namespace {

namespace fs = std::filesystem;

constexpr double kG = 9.81;  // every model's gravity (sim/mechanism.cpp)

// An arm of mass m, its centre of mass l out along x from a pin about y, 1 m above the ground
// on a welded base; a sphere at its tip is the foot the URDF phases need.
std::string armUrdf(double m, double l, double effort, double upper) {
  return "<robot name=\"arm\">"
         "<link name=\"base\"><inertial><mass value=\"1\"/>"
         "<inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
         "</inertial></link>"
         "<link name=\"arm\"><inertial><origin xyz=\"" + std::to_string(l) + " 0 0\"/>"
         "<mass value=\"" + std::to_string(m) + "\"/>"
         "<inertia ixx=\"0.001\" iyy=\"0.001\" izz=\"0.001\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
         "</inertial><collision><origin xyz=\"0.5 0 0\"/><geometry><sphere radius=\"0.02\"/>"
         "</geometry></collision></link>"
         "<joint name=\"shoulder\" type=\"revolute\"><parent link=\"base\"/><child link=\"arm\"/>"
         "<origin xyz=\"0 0 1\"/><axis xyz=\"0 1 0\"/>"
         "<limit lower=\"-1\" upper=\"" + std::to_string(upper) + "\" effort=\"" +
         std::to_string(effort) + "\" velocity=\"10\"/></joint></robot>";
}

// A study of one stand phase on `urdf` (written beside it), with `options` and the robot's
// extra keys.
study::StudySpec armStudy(const std::string& urdf, const std::string& options,
                          const std::string& robot_keys = "") {
  const fs::path dir = fs::temp_directory_path() / ("gaitforge-urdf-phase-" +
                                                    std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream((dir / "arm.urdf").string()) << urdf;
  const std::string text =
      "[study]\nname = \"arm\"\nseeds = [1]\n[budget]\nquick = 100\nfull = 100\n"
      "[[phase]]\nname = \"hold\"\nmodel = \"urdf\"\ncost = \"stand\"\nduration = 0.5\n"
      "[phase.robot]\nfile = \"" + (dir / "arm.urdf").string() + "\"\nfeet = [\"arm\"]\n"
      "fixed_root = true\n" + robot_keys +
      "[phase.options]\n" + options +
      "[[phase.gene]]\nname = \"shoulder_a\"\nmin = -2.0\nmax = 2.0\n"
      "[[phase.gene]]\nname = \"shoulder_t1\"\nmin = 0.05\nmax = 1.0\n"
      "[[phase.gene]]\nname = \"shoulder_t2\"\nmin = 0.05\nmax = 1.0\n"
      "[[optimizer]]\nname = \"ga\"\n";
  return study::parseStudyText(text, "arm.toml", catalog());
}

PhaseOutcome runOnce(const study::PhaseSpec& spec, const std::vector<double>& genes) {
  const std::unique_ptr<Phase> phase = phaseDescriptor("urdf").phases(spec, {})();
  return phase->run(genes, nullptr);
}

double metric(const PhaseOutcome& outcome, const std::string& name) {
  for (const auto& [key, value] : outcome.metrics)
    if (key == name) return value;
  ADD_FAILURE() << "no metric " << name;
  return 0.0;
}

TEST(UrdfPhase, AHeldArmsMotorCarriesItsWeightTimesItsLever) {
  const double m = 2.0, l = 0.3, effort = 10.0;
  const study::StudySpec study = armStudy(armUrdf(m, l, effort, 1.0), "");
  const PhaseOutcome held = runOnce(study.phases[0], {0.0, 0.2, 0.2});  // no pulse: held
  ASSERT_FALSE(held.evaluation.failed) << held.note;
  EXPECT_NEAR(metric(held, "peak_effort_fraction") * effort, m * kG * l, 1e-9 * m * kG * l);
  EXPECT_EQ(metric(held, "past_a_limit"), 0.0);
}

TEST(UrdfPhase, AMotorPastItsEffortEndsTheRunOrFailsItAsTheStudySays) {
  const double m = 2.0, l = 0.3, effort = 5.0;  // m g l = 5.88 N·m: over from the start
  const std::string urdf = armUrdf(m, l, effort, 1.0);
  const PhaseOutcome fall = runOnce(armStudy(urdf, "").phases[0], {0.0, 0.2, 0.2});
  EXPECT_FALSE(fall.evaluation.failed);
  EXPECT_EQ(metric(fall, "past_a_limit"), 1.0);
  EXPECT_NE(fall.note.find("joint 'shoulder' needed 5.886 past its effort 5"), std::string::npos)
      << fall.note;
  // Scored as a fall where it happened: halved and scaled by the time it lasted.
  EXPECT_LT(fall.evaluation.fitness, 0.5 * 0.01);

  const PhaseOutcome failed = runOnce(armStudy(urdf, "effort_limits = \"failed\"\n").phases[0],
                                      {0.0, 0.2, 0.2});
  EXPECT_TRUE(failed.evaluation.failed);

  const PhaseOutcome ignored = runOnce(armStudy(urdf, "effort_limits = \"ignored\"\n").phases[0],
                                       {0.0, 0.2, 0.2});
  EXPECT_FALSE(ignored.evaluation.failed);
  EXPECT_EQ(metric(ignored, "past_a_limit"), 0.0);
  EXPECT_NEAR(metric(ignored, "peak_effort_fraction"), m * kG * l / effort, 1e-9);
  EXPECT_GT(ignored.evaluation.fitness, fall.evaluation.fitness);
}

TEST(UrdfPhase, AJointDrivenPastItsPositionLimitIsAFallThere) {
  // A pulse of 1 rad/s (a t2 = 0.3 s: functions/smooth_pulse.h) turns the arm 0.3 rad, past
  // its upper limit of 0.2 rad.
  const study::StudySpec study = armStudy(armUrdf(1.0, 0.3, 100.0, 0.2), "");
  const PhaseOutcome up = runOnce(study.phases[0], {1.0, 0.1, 0.3});
  EXPECT_EQ(metric(up, "past_a_limit"), 1.0) << up.note;
  EXPECT_NE(up.note.find("joint 'shoulder' passed its upper limit 0.2"), std::string::npos)
      << up.note;
  // 0.5 rad/s for t2 = 0.2 s turns it 0.1 rad, within the limit.
  const PhaseOutcome within = runOnce(study.phases[0], {0.5, 0.1, 0.2});
  EXPECT_EQ(metric(within, "past_a_limit"), 0.0) << within.note;
}

std::string quadruped12() {
  return std::string(GAITFORGE_SOURCE_DIR) + "/studies/robots/quadruped12.urdf";
}

study::RobotUse quadruped12Use() {
  study::RobotUse use;
  use.file = quadruped12();
  std::ifstream in(use.file);
  use.text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  use.feet = {"FL_foot", "FR_foot", "HL_foot", "HR_foot"};
  for (const char* leg : {"FL", "FR", "HL", "HR"}) {
    use.posture[std::string(leg) + "_hip_pitch"] = 0.7;
    use.posture[std::string(leg) + "_knee"] = -1.4;
  }
  return use;
}

TEST(UrdfPhase, TheTrotPlacesTheDiagonalPairsHalfACycleApartFromWhereTheFeetStand) {
  const UrdfRobotModel model = buildUrdfRobotModel(quadruped12Use(), "trot");
  // Front right with hind left first (control/gait_pattern.h), the other pair half a cycle on.
  EXPECT_EQ(model.foot_offsets, (std::vector<double>{0.5, 0.0, 0.0, 0.5}));
  ASSERT_EQ(model.joint_foot.size(), 12u);
  const std::vector<DrivenJoint>& joints = model.body.mechanism->joints;
  for (std::size_t j = 0; j < joints.size(); ++j)
    EXPECT_EQ(model.body.mechanism->feet[static_cast<std::size_t>(model.joint_foot[j])].name.substr(0, 2),
              joints[j].name.substr(0, 2))
        << joints[j].name;
  EXPECT_NEAR(model.body.total_mass, 12.0, 1e-12);

  study::RobotUse grouped = quadruped12Use();
  grouped.groups = {{"FL_foot", "HR_foot"}, {"FR_foot", "HL_foot"}};
  EXPECT_EQ(buildUrdfRobotModel(grouped, "trot").foot_offsets,
            (std::vector<double>{0.0, 0.5, 0.5, 0.0}));
  // A pattern four feet cannot take is refused naming the ones they can.
  try {
    buildUrdfRobotModel(quadruped12Use(), "tripod");
    FAIL() << "a tripod on four feet";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("quadruped12.urdf"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("trot"), std::string::npos) << e.what();
  }
}

// A one-phase study of the 12-joint quadruped: `cost` for `duration` s, genes for `legs`'
// joints with `parts` in [min, max], the standing posture unless the robot's keys say
// otherwise, `options` and the optimizer's table.
study::StudySpec quadruped12Study(const std::string& cost, double duration,
                                  const std::vector<std::string>& legs,
                                  const std::vector<std::string>& parts, double min, double max,
                                  const std::string& robot_keys, const std::string& options,
                                  const std::string& optimizer = "name = \"ga\"\n",
                                  const std::string& more_genes = "") {
  std::string genes;
  for (const std::string& leg : legs)
    for (const char* joint : {"_hip_roll", "_hip_pitch", "_knee"})
      for (const std::string& part : parts)
        genes += "[[phase.gene]]\nname = \"" + leg + joint + part + "\"\nmin = " +
                 std::to_string(min) + "\nmax = " + std::to_string(max) + "\n";
  const std::string text =
      "[study]\nname = \"q\"\nseeds = [1]\n[budget]\nquick = 100\nfull = 100\n"
      "[[phase]]\nname = \"p\"\nmodel = \"urdf\"\ncost = \"" + cost + "\"\n"
      "duration = " + std::to_string(duration) + "\n[phase.robot]\nfile = \"" + quadruped12() +
      "\"\nfeet = [\"FL_foot\", \"FR_foot\", \"HL_foot\", \"HR_foot\"]\n" + robot_keys +
      "[phase.options]\n" + options + genes + more_genes + "[[optimizer]]\n" + optimizer;
  return study::parseStudyText(text, "q.toml", catalog());
}

const std::string kStandingPosture =
    "[phase.robot.posture]\nFL_hip_pitch = 0.7\nFR_hip_pitch = 0.7\nHL_hip_pitch = 0.7\n"
    "HR_hip_pitch = 0.7\nFL_knee = -1.4\nFR_knee = -1.4\nHL_knee = -1.4\nHR_knee = -1.4\n";
const std::vector<std::string> kAllLegs = {"FL", "FR", "HL", "HR"};

TEST(UrdfPhase, TheEnergyTermIsTheSecondObjectiveAndWeighsInTheFitnessByItsWeight) {
  const study::StudySpec study = quadruped12Study(
      "periodic_gait", 1.6, kAllLegs, {"_amplitude", "_phase"}, -3.0, 3.0, kStandingPosture,
      "frequency = 2.0\ncot_weight = 1.0\nobjectives = \"gait_and_energy\"\n",
      "name = \"nsga2\"\npopulation = 100\n");
  // Hip pitches swinging 0.08 rad with the knees after them: a shuffle that goes somewhere.
  std::vector<double> g;
  for (int leg = 0; leg < 4; ++leg)
    for (double value : {0.0, 0.0, 1.0, 0.0, 1.0, 1.5}) g.push_back(value);
  const PhaseOutcome out = runOnce(study.phases[0], g);
  ASSERT_FALSE(out.evaluation.failed) << out.note;
  ASSERT_EQ(out.evaluation.objectives.size(), 2u);
  // The energy objective is the cot term, scaled as the fitness is by a fall.
  const double lasted = metric(out, "simulated_s") < 1.6 - 1e-9 ? 0.5 * metric(out, "simulated_s") / 1.6 : 1.0;
  EXPECT_NEAR(out.evaluation.objectives[1], metric(out, "cot_term") * lasted, 1e-12);
  // The fitness is the weighted mean of the gait's terms (weights 1 + 1 + 2 + 1) and the
  // energy term (weight 1); a fall scales both objectives as it scales the fitness.
  EXPECT_NEAR(out.evaluation.fitness,
              (5 * out.evaluation.objectives[0] + out.evaluation.objectives[1]) / 6, 1e-12);
}

TEST(UrdfPhase, MirroredRightLegsRunTheLeftsGenesHalfACycleLaterAsTheirMirrorImage) {
  const study::StudySpec study =
      quadruped12Study("periodic_gait", 1.5, {"FL", "HL"}, {"_amplitude", "_phase"}, -3.0, 3.0,
                       "fixed_root = true\n", "frequency = 2.0\nsymmetry = \"mirrored\"\n");
  ASSERT_EQ(study.phases[0].genes.size(), 12u);  // the left legs' only
  const std::unique_ptr<Phase> phase = phaseDescriptor("urdf").phases(study.phases[0], {})();
  Recorder recorder(phase->mechanism());
  // Every joint swinging (the root welded: the legs move in the air, nothing falls).
  const std::vector<double> g = {1.0, 0.3, 2.0, -0.5, 1.5, 1.0, 0.8, 0.2, -1.0, 0.7, 2.5, -2.0};
  phase->run(g, &recorder);
  const std::vector<double> t = recorder.channel("time_s");
  // At 2 Hz the trot's pairs are a quarter second apart: the right leg of a row at t is its
  // left partner at t - 0.25, the roll mirrored (-1), the pitches as they are (+1).
  auto at = [&](const std::vector<double>& q, double time) {
    std::size_t k = 0;
    while (k + 1 < t.size() && t[k + 1] <= time + 1e-9) ++k;
    return q[k];
  };
  for (const auto& [joint, sign] : std::vector<std::pair<std::string, double>>{
           {"hip_roll", -1.0}, {"hip_pitch", 1.0}, {"knee", 1.0}}) {
    for (const char* row : {"F", "H"}) {
      const std::vector<double> left = recorder.channel(std::string(row) + "L_" + joint + "_angle_rad");
      const std::vector<double> right = recorder.channel(std::string(row) + "R_" + joint + "_angle_rad");
      const double q0l = left.front(), q0r = right.front();
      for (double time : {1.0, 1.1, 1.23, 1.37})  // after the ramp and the centring
        EXPECT_NEAR(at(right, time) - q0r, sign * (at(left, time - 0.25) - q0l), 2e-5)
            << row << " " << joint << " at " << time;  // within the integrator's accuracy
    }
  }
}

// The closed loop (cost closed_loop_gait, phase/urdf/robot.h): the 12-joint quadruped's hip
// roll joints (axes along the root's x) take the roll correction and it has no yaw joint, so
// its genes are the gait's and four gains; with them all 0 its clocks are time and the run is
// the open-loop gait's; with the load feedback on, the loads move the clocks off time.
TEST(UrdfPhase, TheClosedLoopAtZeroGainsIsTheOpenLoopGaitAndTheLoadsMoveItsClocks) {
  const UrdfRobotModel model = buildUrdfRobotModel(quadruped12Use(), "trot");
  const std::vector<DrivenJoint>& joints = model.body.mechanism->joints;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const bool roll = joints[j].name.find("hip_roll") != std::string::npos;
    EXPECT_EQ(model.feedback[j], roll ? CpgFeedback::Roll : CpgFeedback::None) << joints[j].name;
    if (roll) EXPECT_EQ(std::abs(model.feedback_side[j]), 1.0) << joints[j].name;
  }
  EXPECT_FALSE(model.takes(CpgFeedback::Heading));

  // A fixed step: the clocks' extra states leave the steps as they are.
  const std::string options =
      "frequency = 2.0\n[phase.simulation]\nintegrator = \"RungeKutta3\"\nfixed_step = 2e-4\n";
  std::string gains;
  for (const char* gain : {"contact_gain", "contact_phase", "coupling_gain", "roll_gain"})
    gains += std::string("[[phase.gene]]\nname = \"") + gain + "\"\nmin = -10.0\nmax = 10.0\n";
  const study::StudySpec open = quadruped12Study("periodic_gait", 1.2, kAllLegs,
                                                 {"_amplitude", "_phase"}, -3.0, 3.0,
                                                 kStandingPosture, options);
  const study::StudySpec closed = quadruped12Study("closed_loop_gait", 1.2, kAllLegs,
                                                   {"_amplitude", "_phase"}, -3.0, 3.0,
                                                   kStandingPosture, options, "name = \"ga\"\n",
                                                   gains);
  ASSERT_EQ(closed.phases[0].genes.size(), 28u);
  std::vector<double> g;
  for (int leg = 0; leg < 4; ++leg)
    for (double value : {0.5, 0.0, 1.0, 0.0, 1.0, 1.5}) g.push_back(value);
  // Recorded runs: they keep their final states.
  auto recorded = [](const study::PhaseSpec& spec, const std::vector<double>& genes) {
    const std::unique_ptr<Phase> phase = phaseDescriptor("urdf").phases(spec, {})();
    Recorder recorder(phase->mechanism());
    return phase->run(genes, &recorder);
  };
  const PhaseOutcome a = recorded(open.phases[0], g);
  std::vector<double> zero_gains = g;
  zero_gains.insert(zero_gains.end(), {0.0, 0.0, 0.0, 0.0});
  const PhaseOutcome b = recorded(closed.phases[0], zero_gains);
  ASSERT_FALSE(a.evaluation.failed) << a.note;
  ASSERT_FALSE(b.evaluation.failed) << b.note;
  EXPECT_NEAR(b.evaluation.fitness, a.evaluation.fitness, 1e-9);
  ASSERT_TRUE(a.final_state && b.final_state);
  for (int i = 0; i < a.final_state->getNQ(); ++i)
    EXPECT_NEAR(b.final_state->getQ()[i], a.final_state->getQ()[i], 1e-9) << i;

  std::vector<double> fed_back = g;
  fed_back.insert(fed_back.end(), {4.0, 0.5, 2.0, 1.0});
  const std::unique_ptr<Phase> phase = phaseDescriptor("urdf").phases(closed.phases[0], {})();
  Recorder recorder(phase->mechanism());
  const PhaseOutcome c = phase->run(fed_back, &recorder);
  ASSERT_FALSE(c.evaluation.failed) << c.note;
  ASSERT_TRUE(c.final_state);
  const LimbClocks& clocks = *static_cast<const UrdfPhase&>(*phase).model().clocks;
  double off_time = 0.0;
  for (int foot = 0; foot < 4; ++foot)
    off_time = std::max(off_time, std::abs(clocks.clock(*c.final_state, foot) -
                                           c.final_state->getTime()));
  EXPECT_GT(off_time, 0.01);
  EXPECT_NE(c.evaluation.fitness, b.evaluation.fitness);
}

TEST(UrdfPhase, TrialsPushTheStandingRobotAndAShoveItCannotTakeIsAFall) {
  const study::StudySpec study = quadruped12Study("stand", 1.0, kAllLegs, {"_a", "_t1", "_t2"},
                                                  0.0, 1.0, kStandingPosture, "");
  const std::unique_ptr<Phase> phase = phaseDescriptor("urdf").phases(study.phases[0], {})();
  std::vector<double> still(36, 0.5);
  for (std::size_t k = 0; k < still.size(); k += 3) still[k] = 0.0;  // a = 0: every joint held
  TrialSpec nudge, shove, slope;
  nudge.name = "nudge";
  nudge.duration = shove.duration = slope.duration = 2.0;
  nudge.push_time = shove.push_time = 0.5;
  nudge.push_sideways = 1.0;     // N s: 0.08 m/s on 12 kg
  shove.name = "shove";
  shove.push_sideways = 30.0;    // 2.5 m/s sideways: over it goes
  slope.name = "slope";
  slope.slope_deg = 5.0;         // within the feet's friction (tan 5 deg = 0.09 < 0.6)
  const std::vector<TrialOutcome> out = phase->runTrials(still, {nudge, shove, slope});
  ASSERT_EQ(out.size(), 3u);
  EXPECT_TRUE(out[0].survived) << out[0].note;
  EXPECT_NEAR(out[0].end_time, 2.0, 1e-9);
  EXPECT_FALSE(out[1].survived);
  EXPECT_GT(out[1].end_time, 0.5);  // standing until the shove
  EXPECT_LT(out[1].end_time, 2.0);
  EXPECT_FALSE(out[1].note.empty());
  EXPECT_TRUE(out[2].survived) << out[2].note;
  // Held on the slope, the feet stick: it does not slide down (backward, -x) by a centimetre.
  EXPECT_GT(out[2].forward_speed * out[2].end_time, -0.01);
}

TEST(UrdfPhase, APhasesTrialsEnterItsFitnessAsTheMeanOrTheWorst) {
  const std::string trials =
      "[[phase.trial]]\nname = \"nudge\"\npush_time = 0.3\npush_sideways = 1.0\n"
      "[[phase.trial]]\nname = \"shove\"\npush_time = 0.3\npush_sideways = 10.0\n";
  const std::vector<double> still = [] {
    std::vector<double> g(36, 0.5);
    for (std::size_t k = 0; k < g.size(); k += 3) g[k] = 0.0;  // every joint held
    return g;
  }();
  // [[phase.trial]] tables follow the posture table, inside the phase.
  const PhaseOutcome mean = runOnce(
      quadruped12Study("stand", 1.0, kAllLegs, {"_a", "_t1", "_t2"}, 0.0, 1.0,
                       kStandingPosture + trials, "")
          .phases[0],
      still);
  ASSERT_FALSE(mean.evaluation.failed) << mean.note;
  EXPECT_EQ(metric(mean, "trials_survived"), 1.0);  // the nudge; the shove topples it
  const double nominal = metric(mean, "unperturbed_fitness"), worst =
                                                                  metric(mean, "trials_worst_fitness");
  EXPECT_LT(worst, 0.5 * nominal);  // a fall: halved and scaled by the time it lasted
  const double nudged = 3 * mean.evaluation.fitness - nominal - worst;
  EXPECT_GT(nudged, worst);
  EXPECT_LE(nudged, nominal + 1e-3);

  const PhaseOutcome lowest = runOnce(
      quadruped12Study("stand", 1.0, kAllLegs, {"_a", "_t1", "_t2"}, 0.0, 1.0,
                       kStandingPosture + trials, "trials_fitness = \"worst\"\n")
          .phases[0],
      still);
  EXPECT_EQ(lowest.evaluation.fitness, worst);
  EXPECT_EQ(metric(lowest, "unperturbed_fitness"), nominal);
}

void expectStudyRefused(const std::string& robot_keys, const std::string& needle) {
  try {
    armStudy(armUrdf(1.0, 0.3, 10.0, 1.0), "", robot_keys);
    FAIL() << "accepted: " << robot_keys;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("arm.toml:"), std::string::npos) << e.what();
  }
}

TEST(UrdfPhase, WhatTheRobotLacksIsRefusedAtTheStudysLineNamingTheUrdf) {
  expectStudyRefused("driven = [\"elbow\"]\n", "no moving joint 'elbow' in the robot to drive");
  expectStudyRefused("[phase.robot.posture]\nwrist = 0.1\n",
                     "no moving joint 'wrist' in the robot to pose");
  expectStudyRefused("[phase.robot.posture]\nshoulder = 1.5\n", "outside its limits");
  expectStudyRefused("feet_of = 1\n", "valid keys: file, feet, driven, posture, groups");
  expectStudyRefused("groups = [[\"hand\"]]\n", "'hand' is not one of the feet");
}

TEST(UrdfPhase, AFootWithoutASphereIsRefusedAtItsUrdfLine) {
  try {
    const fs::path dir = fs::temp_directory_path();
    std::ofstream((dir / "gaitforge-no-sphere.urdf").string())
        << "<robot name=\"r\">\n<link name=\"base\">\n<inertial><mass value=\"1\"/>"
           "<inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
           "</inertial>\n</link>\n</robot>\n";
    const std::string text =
        "[study]\nname = \"r\"\nseeds = [1]\n[budget]\nquick = 100\nfull = 100\n"
        "[[phase]]\nname = \"hold\"\nmodel = \"urdf\"\ncost = \"stand\"\nduration = 0.5\n"
        "[phase.robot]\nfile = \"" + (dir / "gaitforge-no-sphere.urdf").string() +
        "\"\nfeet = [\"base\"]\n[[optimizer]]\nname = \"ga\"\n";
    study::parseStudyText(text, "r.toml", catalog());
    FAIL() << "a foot without a sphere";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("r.toml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("gaitforge-no-sphere.urdf:2"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("link 'base' is named as a foot but has no <collision> "
                                         "sphere"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gaitforge
