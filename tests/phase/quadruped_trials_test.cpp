// Robustness trials on the quadruped (QuadrupedPhase::runTrials): the ground's slope is
// gravity turned the right way (a trot goes slower uphill than on the flat, faster downhill),
// a trial's conditions do not outlast it, and a fall ends the trial where it happens.
#include <gtest/gtest.h>

#include "gaitforge/phase/quadruped/phase.h"

namespace gaitforge {
namespace {

// A trot that lasts (the open-loop comparison's best, rounded; doc/results.md).
const std::vector<double> kTrotGenes = {0.058, 1.914, 1.455, 0.431, 2.0,
                                        0.089, 0.163, 2.934, 1.869, 0.876};

QuadrupedPhase trotPhase() {
  QuadrupedPhaseSettings s;
  s.task = QuadrupedTask::Trot;
  s.duration = 2.0;
  s.max_tilt_deg = 20.0;
  s.joint_start = QuadrupedPhaseSettings::JointStart::MidRange;
  return QuadrupedPhase(s, quadrupedGeneNames(QuadrupedTask::Trot), {});
}

TrialSpec trial(const std::string& name, double duration) {
  TrialSpec t;
  t.name = name;
  t.duration = duration;
  return t;
}

TEST(QuadrupedTrials, SlopesSlowAnUphillTrotAndSpeedADownhillOne) {
  QuadrupedPhase phase = trotPhase();
  TrialSpec flat = trial("flat", 4.0), up = trial("up", 4.0), down = trial("down", 4.0);
  up.slope_deg = 5.0;
  down.slope_deg = -5.0;
  const auto out = phase.runTrials(kTrotGenes, {flat, up, down, flat});
  ASSERT_EQ(out.size(), 4u);
  for (const auto& t : out) EXPECT_TRUE(t.survived) << t.name << ": " << t.note;
  EXPECT_GT(out[0].forward_speed, 0.005);  // from the rest posture it starts slowly
  EXPECT_LT(out[1].forward_speed, out[0].forward_speed - 0.01);
  EXPECT_GT(out[2].forward_speed, out[0].forward_speed + 0.01);
  // The slope does not outlast its trial: flat again is flat.
  EXPECT_EQ(out[3].forward_speed, out[0].forward_speed);
  EXPECT_EQ(out[3].end_time, 4.0);
}

TEST(QuadrupedTrials, AFallEndsTheTrialWhereItHappens) {
  QuadrupedPhase phase = trotPhase();
  TrialSpec shove = trial("shove", 3.0);
  shove.push_time = 1.0;
  shove.push_sideways = 8.0;  // 2 m/s sideways on a 4 kg quadruped: it rolls over
  const auto out = phase.runTrials(kTrotGenes, {shove, trial("after", 3.0)});
  EXPECT_FALSE(out[0].survived);
  EXPECT_FALSE(out[0].kept_course);
  EXPECT_GT(out[0].end_time, 1.0);
  EXPECT_LT(out[0].end_time, 3.0);
  EXPECT_FALSE(out[0].note.empty());
  EXPECT_TRUE(out[1].survived) << out[1].note;  // the push is gone with its trial
}

// A phase with trials scores the unperturbed run and each trial: a trial that changes nothing
// leaves the fitness as it was; one that topples the quadruped pulls the mean down and is the
// worst.
TEST(QuadrupedTrials, APhasesTrialsEnterItsFitnessAsTheMeanOrTheWorst) {
  QuadrupedPhaseSettings s;
  s.task = QuadrupedTask::Trot;
  s.duration = 2.0;
  s.max_tilt_deg = 20.0;
  s.joint_start = QuadrupedPhaseSettings::JointStart::MidRange;
  const auto genes = quadrupedGeneNames(QuadrupedTask::Trot);
  const double plain = QuadrupedPhase(s, genes, {}).run(kTrotGenes, nullptr).evaluation.fitness;
  ASSERT_GT(plain, 0.3);

  QuadrupedPhaseSettings unchanged = s;
  unchanged.trials = {trial("nothing", 20.0)};
  const PhaseOutcome same = QuadrupedPhase(unchanged, genes, {}).run(kTrotGenes, nullptr);
  EXPECT_EQ(same.evaluation.fitness, plain);

  TrialSpec shove = trial("shove", 20.0);
  shove.push_time = 0.5;
  shove.push_sideways = 8.0;
  QuadrupedPhaseSettings mean = s, worst = s;
  mean.trials = worst.trials = {shove};
  worst.trials_worst = true;
  const PhaseOutcome m = QuadrupedPhase(mean, genes, {}).run(kTrotGenes, nullptr);
  const PhaseOutcome w = QuadrupedPhase(worst, genes, {}).run(kTrotGenes, nullptr);
  auto metric = [](const PhaseOutcome& o, const std::string& name) {
    for (const auto& [key, value] : o.metrics)
      if (key == name) return value;
    return -1.0;
  };
  const double fallen = metric(w, "trials_worst_fitness");
  EXPECT_LT(fallen, 0.5 * plain);  // a fall at about 0.6 s of 2: halved and scaled
  EXPECT_EQ(metric(w, "trials_survived"), 0.0);
  EXPECT_EQ(metric(w, "unperturbed_fitness"), plain);
  EXPECT_EQ(w.evaluation.fitness, fallen);
  EXPECT_NEAR(m.evaluation.fitness, (plain + fallen) / 2, 1e-15);
}

}  // namespace
}  // namespace gaitforge
