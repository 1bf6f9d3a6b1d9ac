// The thesis quadruped written as URDF (export-urdf) and built back from it as a legged body
// (model/legged_body_urdf.h) is the same robot: its joints and springs are where they were,
// and the stored trot and its standing phase, run on it, score what they score on the body
// file within 1e-6 (issue 41's round trip). The only difference is the two light links in each
// roll-pitch-yaw scapula (model/urdf_export.h).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gaitforge/core/error.h"
#include "gaitforge/model/legged_body_urdf.h"
#include "gaitforge/model/urdf_export.h"
#include "gaitforge/phase/body_description.h"
#include "gaitforge/run/handover.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/sim/recorder.h"
#include "gaitforge/study/body_file.h"
#include "gaitforge/run/registry.h"

namespace gaitforge {
namespace {

namespace fs = std::filesystem;
using namespace SimTK;

const fs::path kSource(GAITFORGE_SOURCE_DIR);

const study::ModelInfo& quadrupedInfo() {
  for (const auto& info : catalog().models)
    if (info.name == "quadruped") return info;
  throw Error("no quadruped in the catalog");
}

// The thesis body file, and the same with its mechanism from its own URDF.
study::BodyDescription thesisBody() {
  return study::readBodyFile((kSource / "studies/bodies/thesis_quadruped.toml").string(),
                             quadrupedInfo());
}
study::BodyDescription thesisBodyFromUrdf() {
  study::BodyDescription body = thesisBody();
  body.urdf_file = "thesis_quadruped.urdf";
  body.urdf_text = urdfOf(*buildLeggedBody(bodySpecOf(body)).mechanism, "thesis_quadruped");
  return body;
}

TEST(UrdfRoundTrip, TheLegsComeBackWithTheirJointsPointsAndSprings) {
  const LeggedBody a = buildLeggedBody(bodySpecOf(thesisBody()));
  const LeggedBody b = buildLeggedBody(bodySpecOf(thesisBodyFromUrdf()));
  const Mechanism& ma = *a.mechanism;
  const Mechanism& mb = *b.mechanism;
  // 20 driven mobilities either way: a Gimbal and two pins per leg, or five pins.
  auto mobilities = [](const Mechanism& m) {
    int n = 0;
    for (const DrivenJoint& j : m.joints) n += j.motion->mobilities();
    return n;
  };
  EXPECT_EQ(mobilities(ma), 20);
  EXPECT_EQ(mobilities(mb), 20);
  EXPECT_EQ(mb.joints.size(), 20u);
  // The light links are all that is added: two per scapula.
  const State& sa = ma.initialState();
  const State& sb = mb.initialState();
  EXPECT_NEAR(mb.matter.calcSystemMass(sb) - ma.matter.calcSystemMass(sa), 8 * kLightLinkMass,
              1e-12);
  // At the start, every leg's joints and foot where the body file's are.
  ASSERT_EQ(a.legs.size(), b.legs.size());
  for (std::size_t i = 0; i < a.legs.size(); ++i) {
    const Forelimb& la = a.legs[i];
    const Forelimb& lb = b.legs[i];
    for (const auto& [pa, pb] : {std::pair{la.jointA(sa), lb.jointA(sb)},
                                 {la.jointB(sa), lb.jointB(sb)},
                                 {la.jointC(sa), lb.jointC(sb)},
                                 {la.forearmEnd(sa), lb.forearmEnd(sb)},
                                 {la.footCentre(sa), lb.footCentre(sb)}})
      EXPECT_LT((pa - pb).norm(), 1e-12) << la.name;
    EXPECT_TRUE(lb.scapula_roll.exists() && lb.scapula_yaw.exists()) << lb.name;
  }
  // Each suspension with its spring, damper and stops.
  ASSERT_EQ(mb.springs.size(), ma.springs.size());
  for (std::size_t i = 0; i < ma.springs.size(); ++i) {
    const Suspension& sa_spring = ma.springs[i];
    const Suspension& sb_spring = mb.springs[i];
    EXPECT_EQ(sb_spring.name, sa_spring.name);
    EXPECT_EQ(sb_spring.spring.getDefaultStiffness(), sa_spring.spring.getDefaultStiffness());
    EXPECT_EQ(sb_spring.rest_length, sa_spring.rest_length);
    EXPECT_EQ(sb_spring.damping, sa_spring.damping);
    EXPECT_EQ(sb_spring.stop.getDefaultLowerBound(), sa_spring.stop.getDefaultLowerBound());
    EXPECT_EQ(sb_spring.stop.getDefaultUpperBound(), sa_spring.stop.getDefaultUpperBound());
    EXPECT_EQ(sb_spring.stop.getDefaultStiffness(), sa_spring.stop.getDefaultStiffness());
  }
}

// The stored trot (tests/data/regression/ch6_trot.*: its standing phase, then the trot) on
// `body`; returns the last phase's fitness. `fixed_step` > 0 integrates both phases with
// RungeKutta3 at that fixed step instead of the study's error-controlled integrators.
double storedTrotFitness(const study::BodyDescription& body, double fixed_step = 0.0) {
  const Handover handover = readHandoverFile(
      (kSource / "tests/data/regression/ch6_trot.handover.json").string());
  std::vector<HandoverStep> steps = handover.steps;
  for (HandoverStep& step : steps) {
    step.spec.body = body;
    // The URDF weighs the feet; the stored study sets them to the body's own 0.2 kg.
    step.spec.options.numbers["foot_mass"] = 0.0;
    if (fixed_step > 0) {
      step.spec.simulation.choices["integrator"] = "RungeKutta3";
      step.spec.simulation.numbers["fixed_step"] = fixed_step;
    }
  }
  const HandoverStep last = steps.back();
  steps.pop_back();
  std::unique_ptr<Phase> phase = phaseFactory(last.spec, steps)();
  Recorder recorder(phase->prepare(last.genes));
  const PhaseOutcome outcome = phase->run(last.genes, &recorder);
  EXPECT_FALSE(outcome.evaluation.failed) << outcome.status.failure;
  return outcome.evaluation.fitness;
}

// At the study's own integration (ARKODE's RK4 under error control at 1e-2) any change to the
// model moves the step sequence and with it the score, by up to about 1e-2 (doc/urdf.md: 8e-12
// kg more torso moves it 2.3e-3, the light links 8.5e-3): there the two bodies agree only as
// two integrations of one model do. At a fixed step the score is a smooth function of the
// model, and the light links' 8e-9 kg move it by about 3e-8.
TEST(UrdfRoundTrip, TheStoredTrotScoresTheSameOnTheBodyReadBackFromItsUrdf) {
  std::ifstream in(kSource / "tests/data/regression/ch6_trot.best.json");
  const double stored = nlohmann::json::parse(in).at("fitness").get<double>();
  const study::BodyDescription file = thesisBody(), urdf = thesisBodyFromUrdf();
  const double from_file = storedTrotFitness(file);
  EXPECT_NEAR(from_file, stored, 1e-6);
  const double from_urdf = storedTrotFitness(urdf);
  EXPECT_NEAR(from_urdf, from_file, 0.05);

  constexpr double kFixedStep = 1e-4;  // s
  const double fixed_file = storedTrotFitness(file, kFixedStep);
  const double fixed_urdf = storedTrotFitness(urdf, kFixedStep);
  EXPECT_GT(fixed_file, 0.7);  // the trot still trots at this step
  EXPECT_NEAR(fixed_urdf, fixed_file, 1e-6);
  EXPECT_NE(fixed_urdf, fixed_file);  // the light links are there, and weigh
  std::cout << "stored trot, body file - its URDF: " << from_file - from_urdf
            << " at the study's integration, " << fixed_file - fixed_urdf << " at a fixed "
            << kFixedStep << " s step (" << fixed_file << ")\n";
}

TEST(UrdfRoundTrip, AUrdfThatLacksALegsJointIsRefusedNamingIt) {
  study::BodyDescription body = thesisBodyFromUrdf();
  const std::string joint = "name=\"hind_right_elbow\"";
  body.urdf_text.replace(body.urdf_text.find(joint), joint.size(), "name=\"hind_right_knee\"");
  try {
    buildLeggedBody(bodySpecOf(body));
    ADD_FAILURE() << "built";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "thesis_quadruped.urdf");
    EXPECT_NE(std::string(e.what()).find("hind_right_elbow"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gaitforge
