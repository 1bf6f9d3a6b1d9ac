// The single forelimb (thesis section 3.3) built from a body file of one leg, its design genes
// the body files' (doc/bodies.md "One limb on a support"): the genes build the limb they name,
// exactly as the same limb written in code, a design the limb cannot take is a failed
// evaluation, and what a support cannot use is refused at its line.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gaitforge/core/error.h"
#include "gaitforge/phase/single_forelimb_stand.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/study/body_file.h"

namespace gaitforge {
namespace {

const study::ModelInfo& singleForelimbInfo() {
  for (const auto& info : catalog().models)
    if (info.name == "single_forelimb") return info;
  throw Error("no single_forelimb in the catalog");
}

study::BodyDescription parse(const std::string& text) {
  return study::parseBodyText(text, "limb.toml", singleForelimbInfo());
}

const std::string kDesigned =
    "[limb]\n"
    "scapula_length = { min = 0.04, max = 0.2 }\n"
    "slant_deg = { min = 10.0, max = 80.0 }\n"
    "[[leg]]\n"
    "name = \"limb\"\n";

// Hand-picked standing pulses (tests/phase/forelimb_phases_test.cpp).
const std::vector<double> kStandGenes = {-0.2, 0.5, 1.0, -0.6, 0.5, 1.0, 1.1, 0.5, 1.0};

std::vector<std::string> designedGeneOrder() {
  std::vector<std::string> order = SingleForelimbStandPhase::geneNames();
  order.push_back("body_limb_scapula_length");
  order.push_back("body_limb_slant_deg");
  return order;
}

double metric(const PhaseOutcome& outcome, const std::string& name) {
  for (const auto& [key, value] : outcome.metrics)
    if (key == name) return value;
  ADD_FAILURE() << "no metric " << name;
  return 0.0;
}

TEST(SingleForelimbBody, ItsRangesAreDesignGenesNamedAsEveryBodys) {
  const study::BodyDescription body = parse(kDesigned);
  ASSERT_EQ(body.design.size(), 2u);
  EXPECT_EQ(body.design[0].name, "body_limb_scapula_length");
  EXPECT_EQ(body.design[1].name, "body_limb_slant_deg");
}

TEST(SingleForelimbBody, DesignGenesBuildTheLimbTheyNameBitForBit) {
  SingleForelimbStandPhase designed(ForelimbSpec{}, 2.0, IntegratorSettings{},
                                    designedGeneOrder(), parse(kDesigned));
  std::vector<double> genes = kStandGenes;
  genes.push_back(0.1);
  genes.push_back(50.0);
  const PhaseOutcome outcome = designed.run(genes, nullptr);
  ASSERT_FALSE(outcome.evaluation.failed) << outcome.status.failure;
  EXPECT_EQ(metric(outcome, "scapula_length_m"), 0.1);
  EXPECT_EQ(metric(outcome, "slant_angle_deg"), 50.0);

  ForelimbSpec limb;
  limb.scapula_length = 0.1;
  limb.slant_deg = 50.0;
  SingleForelimbStandPhase written(limb, 2.0, IntegratorSettings{},
                                   SingleForelimbStandPhase::geneNames());
  EXPECT_EQ(written.run(kStandGenes, nullptr).evaluation.fitness, outcome.evaluation.fitness);

  // The genes in another order are the same run.
  std::vector<std::string> order = designedGeneOrder();
  std::swap(order[9], order[10]);
  SingleForelimbStandPhase swapped(ForelimbSpec{}, 2.0, IntegratorSettings{}, order,
                                   parse(kDesigned));
  std::swap(genes[9], genes[10]);
  EXPECT_EQ(swapped.run(genes, nullptr).evaluation.fitness, outcome.evaluation.fitness);
}

TEST(SingleForelimbBody, ADesignTheLimbCannotTakeIsAFailedEvaluation) {
  SingleForelimbStandPhase phase(ForelimbSpec{}, 2.0, IntegratorSettings{},
                                 designedGeneOrder(), parse(kDesigned));
  std::vector<double> genes = kStandGenes;
  genes.push_back(0.05);  // shorter than the scapula's 0.06 m lateral offset
  genes.push_back(50.0);
  const PhaseOutcome outcome = phase.run(genes, nullptr);
  EXPECT_TRUE(outcome.evaluation.failed);
  EXPECT_EQ(outcome.evaluation.fitness, phase.failureFitness());
  EXPECT_NE(outcome.status.failure.find("lateral_offset"), std::string::npos)
      << outcome.status.failure;
  // The next design that builds runs as if the failed one had not been tried.
  genes[9] = 0.1;
  EXPECT_FALSE(phase.run(genes, nullptr).evaluation.failed);
}

void expectRefusedAt(const std::string& text, int line, const std::string& needle) {
  try {
    parse(text);
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "limb.toml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(SingleForelimbBody, WhatASupportCannotUseIsRefusedAtItsLine) {
  // A support places the limb: no torso size, no leg placement or posture, no groups.
  expectRefusedAt("[torso]\nlength = 0.3\n[[leg]]\nname = \"limb\"\n", 2, "mass_rule");
  expectRefusedAt("[[leg]]\nname = \"limb\"\nside = \"left\"\n", 3, "scapula_length");
  expectRefusedAt("[[leg]]\nname = \"limb\"\nposture = \"hind\"\n", 3, "posture");
  expectRefusedAt("[group.front]\nhumerus_length = 0.1\n[[leg]]\nname = \"limb\"\n", 1,
                  "group");
  // One leg, and one that builds.
  expectRefusedAt("[[leg]]\nname = \"a\"\n[[leg]]\nname = \"b\"\n", 1, "one leg");
  expectRefusedAt("[[leg]]\nname = \"limb\"\nscapula_length = 0.05\n", 1, "lateral_offset");
}

}  // namespace
}  // namespace gaitforge
