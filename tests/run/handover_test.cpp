// handover.json: a phase's settings survive the round trip, and files written before the
// simulation settings took their study-file keys still read.
#include "gaitforge/run/handover.h"

#include <gtest/gtest.h>

namespace gaitforge {
namespace {

Handover oneStep() {
  Handover h;
  HandoverStep step;
  step.spec.name = "stand";
  step.spec.model = "quadruped";
  step.spec.cost = "stand_up";
  step.spec.duration = 2.5;
  step.spec.simulation.choices["integrator"] = "CVODE_BDF";
  step.spec.simulation.numbers = {{"accuracy", 1e-5}, {"output_rate", 50.0}};
  step.spec.options.choices["joint_start"] = "mid_range";
  step.spec.options.numbers["max_tilt_deg"] = 20.0;
  step.spec.genes.push_back({"hind_scapula_a", -1.0, 1.0, 0.0, "rad/s"});
  step.genes = {0.25};
  h.steps.push_back(step);
  h.time = 2.5;
  h.q = {0.1, 0.2};
  h.u = {0.0, -0.3};
  return h;
}

TEST(Handover, JsonRoundTripKeepsEverySetting) {
  const Handover back = handoverFromJson(handoverJson(oneStep()), "test");
  ASSERT_EQ(back.steps.size(), 1u);
  const study::PhaseSpec& spec = back.steps[0].spec;
  EXPECT_EQ(spec.simulation, oneStep().steps[0].spec.simulation);
  EXPECT_EQ(spec.options, oneStep().steps[0].spec.options);
  EXPECT_EQ(spec.duration, 2.5);
  EXPECT_EQ(back.steps[0].genes, std::vector<double>{0.25});
  EXPECT_EQ(back.u, (std::vector<double>{0.0, -0.3}));
}

TEST(Handover, ReadsTheOutputRateUnderItsEarlierName) {
  nlohmann::json j = handoverJson(oneStep());
  nlohmann::json& simulation = j["steps"][0]["phase"]["simulation"];
  simulation.erase("output_rate");
  simulation["output_rate_hz"] = 25.0;
  const Handover back = handoverFromJson(j, "old.json");
  const SettingValues& read = back.steps[0].spec.simulation;
  EXPECT_EQ(read.numbers.at("output_rate"), 25.0);
  EXPECT_EQ(read.numbers.count("output_rate_hz"), 0u);
}

}  // namespace
}  // namespace gaitforge
