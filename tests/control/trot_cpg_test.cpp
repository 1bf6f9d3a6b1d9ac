// The closed-loop trot's controller (control/trot_cpg.h): with every gain 0 it is the open-loop
// trot exactly; the clocks' coupling closes a gap at the rate its linearization gives; the
// heading and roll rates the joints' derivatives use are the angles' true rates; the load
// feedback moves the clocks only through a loaded foot.
#include "gaitforge/control/trot_cpg.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gaitforge/model/quadruped.h"
#include "gaitforge/phase/quadruped/phase.h"

namespace gaitforge {
namespace {

using namespace SimTK;

// A trot that lasts (the open-loop comparison's best, rounded; doc/results.md).
const std::vector<double> kTrotGenes = {0.058, 1.914, 1.455, 0.431, 2.0,
                                        0.089, 0.163, 2.934, 1.869, 0.876};

QuadrupedPhaseSettings trotSettings(QuadrupedTask task) {
  QuadrupedPhaseSettings s;
  s.task = task;
  s.duration = 1.5;
  s.max_tilt_deg = 20.0;
  s.joint_start = QuadrupedPhaseSettings::JointStart::MidRange;
  s.model.limb_clocks = task == QuadrupedTask::TrotClosedLoop;
  return s;
}

std::vector<double> closedLoopGenes(const std::vector<double>& gains) {
  std::vector<double> genes = kTrotGenes;
  genes.insert(genes.end(), gains.begin(), gains.end());
  return genes;
}

// Every gain 0: each clock is time itself, so the closed-loop trot is the open-loop one (at a
// fixed step: the four clock states would change an error-controlled integrator's steps).
TEST(TrotCpg, WithoutGainsTheClosedLoopTrotIsTheOpenLoopOne) {
  QuadrupedPhaseSettings open_settings = trotSettings(QuadrupedTask::Trot);
  QuadrupedPhaseSettings closed_settings = trotSettings(QuadrupedTask::TrotClosedLoop);
  for (QuadrupedPhaseSettings* s : {&open_settings, &closed_settings}) {
    s->integrator.fixed_step = 5e-4;
  }
  QuadrupedPhase open(open_settings, quadrupedGeneNames(QuadrupedTask::Trot), {});
  QuadrupedPhase closed(closed_settings,
                        quadrupedGeneNames(QuadrupedTask::TrotClosedLoop), {});
  const PhaseOutcome a = open.run(kTrotGenes, nullptr);
  const PhaseOutcome b = closed.run(closedLoopGenes({0, 0, 0, 0, 0}), nullptr);
  ASSERT_FALSE(a.evaluation.countsAsFailed());
  ASSERT_FALSE(b.evaluation.countsAsFailed());
  EXPECT_GT(a.evaluation.fitness, 0.3);
  EXPECT_NEAR(a.evaluation.fitness, b.evaluation.fitness, 1e-12);
  // A heading gain changes the gait (the loop is closed at all).
  const PhaseOutcome c = closed.run(closedLoopGenes({0, 0, 0, 3, 0}), nullptr);
  EXPECT_GT(std::abs(c.evaluation.fitness - a.evaluation.fitness), 1e-4);
}

struct ClockRig {
  Quadruped model = [] {
    QuadrupedSpec spec;
    spec.limb_clocks = true;
    return buildQuadruped(spec);
  }();
};

// Coupling alone, one clock d ahead of three together: linearized, x_i = coupling/3 * sum of
// omega (tau_j - tau_i), so the gap closes as d' = -(4/3) coupling d (the leader is pulled back
// by three, each of the others forward by one).
TEST(TrotCpg, CouplingClosesAGapAtItsLinearRate) {
  ClockRig rig;
  const double omega = 2 * Pi * 0.8, coupling = 1.0, gap = 0.005, t_end = 1.0;
  rig.model.clocks->setGains({omega, 0.0, 0.0, coupling, 0.0, 0.0});
  State start = rig.model.mechanism->initialState();
  rig.model.clocks->setClock(start, 0, gap);
  rig.model.mechanism->setInitialState(start);
  IntegratorSettings integrator;
  integrator.accuracy = 1e-7;
  State end;
  const SimulationStatus status = simulate(*rig.model.mechanism, t_end, integrator, {}, &end);
  ASSERT_FALSE(status.failed()) << status.failure;
  const LimbClocks& clocks = *rig.model.clocks;
  const double d = clocks.clock(end, 0) - clocks.clock(end, 1);
  // omega * gap = 0.03 rad: sin and tanh are linear to 0.02 %.
  EXPECT_NEAR(d, gap * std::exp(-4.0 / 3.0 * coupling * t_end), 1e-3 * gap);
  EXPECT_NEAR(clocks.clock(end, 1), clocks.clock(end, 3), 1e-12);  // the three stay together
  // The mean clock ran at real time: the pulls cancel to first order.
  const double mean = (clocks.clock(end, 0) + 3 * clocks.clock(end, 1)) / 4;
  EXPECT_NEAR(mean, t_end + gap / 4, 1e-6);
}

// Load feedback: a standing quadruped's loaded feet move their clocks by the rule, an unloaded
// one (lifted) not at all; the rate is bounded by tanh.
TEST(TrotCpg, LoadFeedbackMovesOnlyALoadedFootsClock) {
  ClockRig rig;
  const double omega = 2 * Pi * 0.8, gain = 4.0;
  rig.model.clocks->setGains({omega, gain, 0.0, 0.0, 0.0, 0.0});
  Mechanism& m = *rig.model.mechanism;
  State s = m.initialState();
  // Settle onto the feet first.
  State settled;
  ASSERT_FALSE(simulate(m, 0.5, IntegratorSettings{}, {}, &settled).failed());
  rig.model.clocks->reset(settled);
  m.system.realize(settled, Stage::Velocity);
  const double quarter = rig.model.mechanism->gravity.getDefaultMagnitude() *
                         QuadrupedSpec{}.totalMass() / 4;
  const std::vector<Forelimb>& limbs = rig.model.legs;
  const double offsets[] = {Pi, 0.0, 0.0, Pi};
  for (int i = 0; i < 4; ++i) {
    const auto foot = std::size_t(limbs[std::size_t(i)].foot_index);
    const double load = m.ground.normalForce(settled, foot) / quarter;
    ASSERT_GT(load, 0.3);  // standing on it
    const double expected = 1.0 + std::tanh(gain * load * std::cos(offsets[i]) / omega);
    EXPECT_NEAR(rig.model.clocks->rate(settled, i), expected, 1e-12);
  }
  // Front left and hind right (offset pi) are held back, the others pushed on.
  EXPECT_LT(rig.model.clocks->rate(settled, 0), 1.0);
  EXPECT_GT(rig.model.clocks->rate(settled, 1), 1.0);
  // Lifted clear of the ground: no load, the clocks run at real time.
  State lifted = s;
  rig.model.torso.setQToFitTranslation(lifted, Vec3(0, 1.0, 0));
  m.system.realize(lifted, Stage::Velocity);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(rig.model.clocks->rate(lifted, i), 1.0);
}

// The joints' derivatives use the heading and roll errors' rates: they must be the errors'
// true rates. A torso turned and spinning about all three axes, moved along its velocity by +-h;
// near level each error is its angle to second order.
TEST(TrotCpg, HeadingAndRollErrorRatesAreTheirDerivatives) {
  ClockRig rig;
  Mechanism& m = *rig.model.mechanism;
  const MobilizedBody& torso = rig.model.torso;
  State s = m.initialState();
  torso.setQToFitRotation(s, Rotation(BodyRotationSequence, 0.4, YAxis, 0.2, ZAxis, -0.3, XAxis));
  torso.setUToFitAngularVelocity(s, Vec3(0.7, -1.1, 0.5));
  m.system.realize(s, Stage::Velocity);
  const TorsoErrors e = torsoErrors(torso, s, true);
  EXPECT_NEAR(torsoYaw(torso, s), 0.4, 1e-12);
  EXPECT_NEAR(e.heading, std::sin(0.4) * std::cos(0.2), 1e-12);
  EXPECT_NEAR(e.roll, std::sin(-0.3) * std::cos(0.2), 1e-12);
  const double h = 1e-6;
  auto moved = [&](double dt) {
    State t = s;
    const Rotation R = torso.getBodyRotation(s);
    const Vec3 w = torso.getBodyAngularVelocity(s);
    torso.setQToFitRotation(t, Rotation(dt * w.norm(), UnitVec3(w)) * R);
    m.system.realize(t, Stage::Velocity);
    return torsoErrors(torso, t, true);
  };
  const TorsoErrors plus = moved(h), minus = moved(-h);
  EXPECT_NEAR(e.heading_rate, (plus.heading - minus.heading) / (2 * h), 1e-6);
  EXPECT_NEAR(e.roll_rate, (plus.roll - minus.roll) / (2 * h), 1e-6);
  // Upside down the errors are still finite and smooth (no atan2 jump to feed back).
  State flipped = s;
  torso.setQToFitRotation(flipped, Rotation(Pi, XAxis));
  m.system.realize(flipped, Stage::Velocity);
  EXPECT_NEAR(torsoErrors(torso, flipped, true).roll, 0.0, 1e-12);
}

}  // namespace
}  // namespace gaitforge
