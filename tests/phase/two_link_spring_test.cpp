// The two-link case study model and phase: energy balance, rest posture, repeatability.
#include <cmath>

#include <gtest/gtest.h>

#include "gaitforge/core/error.h"
#include "gaitforge/phase/two_link_spring.h"
#include "energy_ledger.h"

namespace gaitforge {
namespace {

IntegratorSettings tight() {
  IntegratorSettings s;
  s.accuracy = 1e-7;
  return s;
}

// Work done by the motors = change in kinetic + gravitational + spring (+ contact elastic)
// energy + what the suspension damper, contact dissipation and friction took out.
void expectEnergyBalance(const std::vector<double>& genes, double* work_out,
                         double* shortest_out) {
  TwoLinkSpringPhase phase(TwoLinkSpec{}, 6.0, tight(), TwoLinkSpringPhase::geneNames());
  Recorder recorder(phase.mechanism());
  const auto outcome = phase.run(genes, &recorder);
  ASSERT_FALSE(outcome.evaluation.failed) << outcome.status.failure;
  const std::size_t last = recorder.rows().size() - 1;
  const double work = recorder.rows()[last][recorder.column("work_J")];
  const double dissipated = recorder.rows()[last][recorder.column("dissipated_J")];
  const double change = mechanicalEnergy(recorder, last) - mechanicalEnergy(recorder, 0);
  // Tolerance: 0.1 % of the work, from the trapezoid rule over integrator steps.
  EXPECT_NEAR(work, change + dissipated, 1e-3 * std::abs(work));
  // Both sides are far from zero: the balance is not trivially 0 = 0.
  EXPECT_GT(std::abs(work), 1e-3);
  EXPECT_GT(dissipated, 1e-4);
  *work_out = work;
  *shortest_out = outcome.metrics.front().second;
}

TEST(TwoLinkSpring, ActuatorWorkBalancesEnergyWithLightContact) {
  double work = 0, shortest = 0;
  expectEnergyBalance({0.3, 1.0, 0.5, -0.3, 1.2, 0.2}, &work, &shortest);
  EXPECT_GT(shortest, 0.9);
}

TEST(TwoLinkSpring, ActuatorWorkBalancesEnergyWithHardCompression) {
  // The knee swings the lower link 23° towards vertical and back, twice: the foot is driven
  // into the ground and the spring compressed to about 40 % of its length.
  double work = 0, shortest = 0;
  expectEnergyBalance({0.0, 0.0, 0.0, 0.2, 1.0, 0.0}, &work, &shortest);
  EXPECT_LT(shortest, 0.5);
}

TEST(TwoLinkSpring, RestPostureTouchesTheGroundWithARelaxedSpring) {
  const TwoLinkSpec spec;
  // Support height by hand: 0.1 cos 40° + (0.1 + 0.05) cos(-40°) + 0.01.
  EXPECT_NEAR(spec.supportHeight(), 0.25 * std::cos(40.0 * M_PI / 180.0) + 0.01, 1e-12);
  TwoLinkSpringPhase phase(spec, 1.0, tight(), TwoLinkSpringPhase::geneNames());
  Recorder recorder(phase.mechanism());
  // No joint motion: the foot stays put and the spring barely moves: the 10 g foot sinks
  // into the ground under its weight by a fraction of a millimetre (about 0.2 mm here).
  const auto outcome = phase.run({0, 0, 0, 0, 0, 0}, &recorder);
  const auto length = recorder.channel("spring_length_m");
  EXPECT_NEAR(length.front(), spec.spring_rest_length, 1e-12);
  EXPECT_NEAR(length.back(), spec.spring_rest_length, 1e-2 * spec.spring_rest_length);
  EXPECT_NEAR(outcome.evaluation.fitness, 0.3, 1e-2);
  EXPECT_NEAR(recorder.channel("foot_height_m").back(), 0.0, 1e-3);
}

TEST(TwoLinkSpring, DrivingTheFootDownShortensTheSpringByTheGeometry) {
  // The knee opening at constant speed w pushes the foot into the ground. Kinematically the
  // spring takes up all of it (the contact is far stiffer), so the shortest length follows
  // from the posture reached: the test checks the simulated value against that estimate.
  const TwoLinkSpec spec;
  const double w = 0.3, duration = 0.5;  // the lower link turns 8.6° towards vertical
  TwoLinkSpringPhase phase(spec, duration, tight(), TwoLinkSpringPhase::geneNames());
  Recorder recorder(phase.mechanism());
  // Bottom speed = A sin(phi) with omega = 0: a constant w.
  phase.run({0, 0, 0, w / std::sin(1.5), 0.0, 1.5}, &recorder);
  const double a1 = spec.upper_angle_deg * M_PI / 180.0;
  const double a2 = a1 + spec.knee_angle_deg * M_PI / 180.0 + w * duration;  // absolute
  // Foot centre stays about one radius above the ground: the spring length is what remains
  // of the height along the lower link's direction.
  const double reach = spec.supportHeight() - spec.foot_radius - spec.upper_length * std::cos(a1);
  const double expected = reach / std::cos(a2) - spec.lower_length;
  const double simulated = recorder.channel("spring_length_m").back();
  EXPECT_LT(simulated, 0.95 * spec.spring_rest_length);  // it did compress
  // Within 3 mm: contact penetration and friction sliding of the foot are not in the estimate.
  EXPECT_NEAR(simulated, expected, 3e-3);
}

TEST(TwoLinkSpring, SameGenesGiveTheSameFitnessOnAnyInstance) {
  const std::vector<double> a = {1.2, 0.7, 0.3, -0.8, 1.1, 0.9};
  const std::vector<double> b = {-0.5, 1.5, 1.0, 0.6, 0.2, 0.4};
  TwoLinkSpringPhase one(TwoLinkSpec{}, 2.0, IntegratorSettings{}, TwoLinkSpringPhase::geneNames());
  TwoLinkSpringPhase two(TwoLinkSpec{}, 2.0, IntegratorSettings{}, TwoLinkSpringPhase::geneNames());
  const double first = one.run(a, nullptr).evaluation.fitness;
  one.run(b, nullptr);  // nothing of b's run may leak into the next one
  EXPECT_EQ(one.run(a, nullptr).evaluation.fitness, first);
  EXPECT_EQ(two.run(a, nullptr).evaluation.fitness, first);
}

TEST(TwoLinkSpring, GeneOrderFollowsTheStudyNotTheModel) {
  const std::vector<std::string> reversed(TwoLinkSpringPhase::geneNames().rbegin(),
                                          TwoLinkSpringPhase::geneNames().rend());
  TwoLinkSpringPhase model_order(TwoLinkSpec{}, 1.0, IntegratorSettings{},
                                 TwoLinkSpringPhase::geneNames());
  TwoLinkSpringPhase study_order(TwoLinkSpec{}, 1.0, IntegratorSettings{}, reversed);
  const std::vector<double> genes = {0.9, 1.2, 0.4, -1.1, 0.5, 0.8};
  const std::vector<double> flipped(genes.rbegin(), genes.rend());
  EXPECT_EQ(model_order.run(genes, nullptr).evaluation.fitness,
            study_order.run(flipped, nullptr).evaluation.fitness);
}

TEST(TwoLinkSpring, RefusesInvalidSpecsAndGeneLists) {
  TwoLinkSpec spec;
  spec.upper_length = 0;
  EXPECT_THROW(buildTwoLink(spec), Error);
  spec = TwoLinkSpec{};
  spec.spring_min_fraction = 1.5;
  EXPECT_THROW(buildTwoLink(spec), Error);
  EXPECT_THROW(TwoLinkSpringPhase(TwoLinkSpec{}, 1.0, IntegratorSettings{}, {"top_amplitude"}),
               Error);
}

}  // namespace
}  // namespace gaitforge
