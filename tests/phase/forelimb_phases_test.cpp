// The forelimb phases: standing terms against values worked out by hand, the hand-over of a
// final state from one phase to the next, falls, and repeatable evaluations.
#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "gaitforge/cost/standing.h"
#include "gaitforge/phase/forelimb_cart.h"
#include "gaitforge/phase/single_forelimb_stand.h"
#include "gaitforge/sim/recorder.h"
#include "energy_ledger.h"

namespace gaitforge {
namespace {

// At the rest posture (doc of tests/model/forelimb_test.cpp for the positions):
// scapula-humerus centres (0.0800689 + 0.0342020) / 2 = 0.0571355 apart, target
// 0.7 (0.0981071 + 0.1) / 2 = 0.0693375 -> term 1 - 0.0122020 / 0.0693375 = 0.8240197;
// humerus-forearm centres 0.0342020 apart, target 0.8 * 0.1 = 0.08 -> 1 - 0.045798 / 0.08 =
// 0.4275250; at rest the scapula's top is still -> 1.
TEST(StandingTerms, RestPostureScoresAsWorkedOutByHand) {
  const ForelimbSpec spec;
  SingleForelimb model = buildSingleForelimb(spec);
  const SimTK::State& s = model.mechanism->initialState();
  model.mechanism->system.realize(s, SimTK::Stage::Velocity);
  const SimTK::Vec3 com = model.mechanism->matter.calcSystemMassCenterLocationInGround(s);
  const StandingTerms terms = standingTerms(s, {&model.limb}, spec, com);
  EXPECT_NEAR(terms.scapula_stretch, 0.8240197, 1e-6);
  EXPECT_NEAR(terms.humerus_stretch, 0.4275250, 1e-6);
  EXPECT_DOUBLE_EQ(terms.stillness, 1.0);
  // Balance: the centre of mass against the foot's contact point, from the same positions.
  const double angle = std::atan2(com[0] - model.limb.footCentre(s)[0], com[1]);
  EXPECT_NEAR(terms.balance, 1.0 - std::abs(angle) / (SimTK::Pi / 4), 1e-12);
  EXPECT_NEAR(terms.fitness(),
              (terms.scapula_stretch + terms.humerus_stretch + 1.0 + terms.balance) / 4, 1e-15);
}

// Hand-picked standing pulses: shoulder back by 0.6 rad, elbow forward by 1.1 rad, scapula
// 0.2 rad nose up, each over a 1.5 s pulse.
const std::vector<double> kStandGenes = {-0.2, 0.5, 1.0, -0.6, 0.5, 1.0, 1.1, 0.5, 1.0};

TEST(SingleForelimbStandPhase, HandPickedPulsesStandTheLimbUp) {
  SingleForelimbStandPhase phase(ForelimbSpec{}, 2.0, IntegratorSettings{},
                                 SingleForelimbStandPhase::geneNames());
  const std::vector<double> genes = kStandGenes;  // on the thesis's limb
  const PhaseOutcome outcome = phase.run(genes, nullptr);
  ASSERT_FALSE(outcome.evaluation.failed) << outcome.status.failure;
  double height = 0, touched = 1;
  for (const auto& [name, value] : outcome.metrics) {
    if (name == "joint_A_height_m") height = value;
    if (name == "touched_ground") touched = value;
  }
  // From the 0.170 m rest height up to about the thesis's 0.24 m standing height.
  EXPECT_GT(height, 0.23);
  EXPECT_EQ(touched, 0.0);
  EXPECT_GT(outcome.evaluation.fitness, 0.7);
  // The same genes give the same fitness again.
  EXPECT_EQ(phase.run(genes, nullptr).evaluation.fitness, outcome.evaluation.fitness);
}

TEST(SingleForelimbStandPhase, ACollapseIsAFallScoredBelowHalf) {
  SingleForelimbStandPhase phase(ForelimbSpec{}, 2.0, IntegratorSettings{},
                                 SingleForelimbStandPhase::geneNames());
  // Shoulder and elbow folded further down, fast: the links reach the ground.
  const std::vector<double> genes = {0, 0.1, 1, -0.0, 0.1, 1, -5.0, 0.1, 1.0};
  const PhaseOutcome outcome = phase.run(genes, nullptr);
  ASSERT_FALSE(outcome.evaluation.failed) << outcome.status.failure;
  double touched = 0, when = 0;
  for (const auto& [name, value] : outcome.metrics) {
    if (name == "touched_ground") touched = value;
    if (name == "touch_time_s") when = value;
  }
  EXPECT_EQ(touched, 1.0);
  EXPECT_GT(when, 0.0);
  EXPECT_LT(when, 2.0);
  EXPECT_EQ(outcome.status.outcome, SimulationOutcome::Terminated);
  EXPECT_LE(outcome.evaluation.fitness, 0.5 * when / 2.0 + 1e-12);
}

CartPhaseSettings standSettings() {
  CartPhaseSettings s;
  s.task = CartTask::Stand;
  s.duration = 2.0;
  return s;
}

TEST(ForelimbCartPhase, HandOverStartsTheNextPhaseInTheEarlierOnesFinalState) {
  ForelimbCartPhase stand(standSettings(),
                          ForelimbCartPhase::geneNames(CartTask::Stand, ScapulaJoint::Pitch), {});
  Recorder recorder(stand.prepare(kStandGenes));
  const PhaseOutcome stood = stand.run(kStandGenes, &recorder);
  ASSERT_FALSE(stood.evaluation.failed) << stood.status.failure;
  ASSERT_TRUE(stood.final_state.has_value());

  CartPhaseSettings step;
  step.task = CartTask::Step;
  step.duration = 0.4;
  ForelimbCartPhase next(step,
                         ForelimbCartPhase::geneNames(CartTask::Step, ScapulaJoint::Pitch),
                         {{standSettings(), kStandGenes}});
  const SimTK::State& start = next.startState();
  EXPECT_EQ(start.getTime(), 0.0);
  ASSERT_EQ(start.getNQ(), stood.final_state->getNQ());
  for (int i = 0; i < start.getNQ(); ++i)
    EXPECT_DOUBLE_EQ(start.getQ()[i], stood.final_state->getQ()[i]) << "q" << i;
  for (int i = 0; i < start.getNU(); ++i)
    EXPECT_DOUBLE_EQ(start.getU()[i], stood.final_state->getU()[i]) << "u" << i;

  // The next phase's ledger starts from zero: the standing's contact dissipation stays in it.
  stand.mechanism().system.realize(*stood.final_state, SimTK::Stage::Velocity);
  EXPECT_GT(stand.mechanism().contactDissipatedEnergy(*stood.final_state), 1e-3);
  Recorder stepped(next.prepare({0.3, 0.3, 0.5}));
  ASSERT_FALSE(next.run({0.3, 0.3, 0.5}, &stepped).evaluation.failed);
  EXPECT_EQ(stepped.channel("dissipated_J").front(), 0.0);
  EXPECT_EQ(stepped.channel("work_J").front(), 0.0);
  EXPECT_GT(stepped.channel("dissipated_J").back(), 0.0);

  // On a roll-pitch-yaw model the same standing re-simulated leaves roll and yaw at zero and
  // the posture where the pitch-only model left it (the Gimbal's extra joints stay still).
  CartPhaseSettings rpy;
  rpy.model.limb.scapula_joint = ScapulaJoint::RollPitchYaw;
  ForelimbCartPhase walk(rpy,
                         ForelimbCartPhase::geneNames(CartTask::Stand, ScapulaJoint::RollPitchYaw),
                         {{standSettings(), kStandGenes}});
  const SimTK::State& s_rpy = walk.startState();
  walk.mechanism().system.realize(s_rpy, SimTK::Stage::Position);
  stand.mechanism().system.realize(*stood.final_state, SimTK::Stage::Position);
  const auto& joints = walk.mechanism().joints;
  const SimTK::MobilizedBody& left_scapula = joints[0].mobod;
  EXPECT_EQ(joints[0].axes.size(), 3u);
  EXPECT_NEAR(left_scapula.getOneQ(s_rpy, SimTK::MobilizerQIndex(0)), 0.0, 1e-12);  // roll
  EXPECT_NEAR(left_scapula.getOneQ(s_rpy, SimTK::MobilizerQIndex(1)), 0.0, 1e-12);  // yaw
  const SimTK::Vec3 foot_rpy = walk.mechanism().feet[0].body.getBodyOriginLocation(s_rpy);
  const SimTK::Vec3 foot_pitch =
      stand.mechanism().feet[0].body.getBodyOriginLocation(*stood.final_state);
  EXPECT_NEAR((foot_rpy - foot_pitch).norm(), 0.0, 1e-4);
}

TEST(ForelimbCartPhase, StandingRaisesTheFrontAndRepeats) {
  ForelimbCartPhase stand(standSettings(),
                          ForelimbCartPhase::geneNames(CartTask::Stand, ScapulaJoint::Pitch), {});
  const PhaseOutcome a = stand.run(kStandGenes, nullptr);
  const PhaseOutcome b = stand.run(kStandGenes, nullptr);
  ASSERT_FALSE(a.evaluation.failed) << a.status.failure;
  EXPECT_EQ(a.evaluation.fitness, b.evaluation.fitness);
  double height = 0;
  for (const auto& [name, value] : a.metrics)
    if (name == "joint_A_height_m") height = value;
  EXPECT_GT(height, 0.21);  // from 0.170 m at rest
  EXPECT_GT(a.evaluation.fitness, 0.6);
}

// Walking on driven wheels (section 5.4, case 2): the wheels' motors work too, and the ledger
// closes only with them: work of the joints and wheels = change in mechanical energy +
// dissipation, within 0.1 % of the work (the trapezoid rule over the integrator's steps;
// measured 0.004 %). The torso's pitch stop dissipates at the touchdowns (0.0066 J here).
TEST(ForelimbCartPhase, DrivenWheelsWorkClosesTheEnergyLedger) {
  CartPhaseSettings settings;
  settings.task = CartTask::Walk;
  settings.duration = 2.0;
  settings.wheels_driven = true;
  settings.integrator.accuracy = 1e-6;
  ForelimbCartPhase walk(settings,
                         ForelimbCartPhase::geneNames(CartTask::Walk, ScapulaJoint::Pitch), {});
  const std::vector<double> genes = {0.9, 0.3, 2.4};
  Recorder recorder(walk.prepare(genes));
  const PhaseOutcome outcome = walk.run(genes, &recorder);
  ASSERT_FALSE(outcome.evaluation.failed) << outcome.status.failure;
  const std::size_t last = recorder.rows().size() - 1;
  const double work = recorder.channel("work_J").back();
  const double change = mechanicalEnergy(recorder, last) - mechanicalEnergy(recorder, 0);
  const double dissipated = recorder.channel("dissipated_J").back();
  EXPECT_NEAR(work, change + dissipated, 1e-3 * std::abs(work));
  // The wheels' share is far above the tolerance: without it the ledger would not close.
  double wheels = 0.0;
  int wheel_count = 0;
  for (const Recorder::MobilityEnergy& e : recorder.mobilityEnergies())
    if (e.name.find("_wheel_spin") != std::string::npos) {
      wheels += e.positive_work_J + e.negative_work_J;
      ++wheel_count;
    }
  EXPECT_EQ(wheel_count, 4);
  EXPECT_GT(std::abs(wheels), 1e-2 * std::abs(work));
  EXPECT_EQ(recorder.channel("front_left_wheel_spin_speed_rad_s").back(), 3.5);

  // The cost of transport: positive work over the weight (the spec's mass) times the distance
  // the centre of mass went; the absolute one counts the negative work too.
  auto metric = [&](const std::string& name) {
    for (const auto& [key, value] : outcome.metrics)
      if (key == name) return value;
    ADD_FAILURE() << "no metric " << name;
    return 0.0;
  };
  double positive = 0.0, absolute = 0.0;
  for (const Recorder::MobilityEnergy& e : recorder.mobilityEnergies()) {
    positive += e.positive_work_J;
    absolute += e.positive_work_J - e.negative_work_J;
  }
  const double moved = recorder.channel("com_x_m").back() - recorder.channel("com_x_m").front();
  const double sideways =
      recorder.channel("com_z_m").back() - recorder.channel("com_z_m").front();
  const double distance = std::hypot(moved, sideways);
  EXPECT_GT(moved, 0.05);
  const double weight = ForelimbCartSpec{}.totalMass() * 9.81;
  EXPECT_NEAR(metric("distance_m"), distance, 1e-12);
  EXPECT_NEAR(metric("cot_positive"), positive / (weight * distance), 1e-9);
  EXPECT_NEAR(metric("cot_absolute"), absolute / (weight * distance), 1e-9);
  EXPECT_GT(metric("cot_absolute"), metric("cot_positive"));
  EXPECT_NEAR(metric("positive_work_J"), positive, 1e-12);
}

// Section 4.3: the right limb is 180 degrees out of phase with the left. For the sines on the
// scapula and shoulder that is the opposite amplitude; the fast-return elbow must be the left
// one half a period later, not its negative (which would push the body the other way).
TEST(ForelimbCartPhase, WalkingRightLimbRunsTheLeftsFunctionsHalfAPeriodLater) {
  CartPhaseSettings settings;
  settings.task = CartTask::Walk;
  settings.duration = 0.01;
  ForelimbCartPhase walk(settings,
                         ForelimbCartPhase::geneNames(CartTask::Walk, ScapulaJoint::Pitch), {});
  const double elbow_amplitude = 2.4;
  walk.run({0.9, 0.3, elbow_amplitude}, nullptr);
  auto functionOf = [&](const std::string& name) -> const JointFunction& {
    for (const DrivenJoint& joint : walk.mechanism().joints)
      if (joint.name == name) return *joint.motion->function(0);
    throw std::runtime_error("no joint " + name);
  };
  const JointFunction& left_elbow = functionOf("left_elbow");
  const JointFunction& right_elbow = functionOf("right_elbow");
  const JointFunction& left_scapula = functionOf("left_scapula");
  const JointFunction& right_scapula = functionOf("right_scapula");
  const double half_period = 0.5 / settings.frequency_hz;
  double largest_sum = 0.0;
  for (double t = half_period; t < 4.0; t += 0.01) {
    EXPECT_NEAR(right_elbow.value(t), left_elbow.value(t - half_period), 1e-9) << t;
    EXPECT_NEAR(right_scapula.value(t), -left_scapula.value(t), 1e-9) << t;
    largest_sum = std::max(largest_sum, std::abs(right_elbow.value(t) + left_elbow.value(t)));
  }
  EXPECT_GT(largest_sum, 0.3 * elbow_amplitude);  // not simply the negated left elbow
}

}  // namespace
}  // namespace gaitforge
