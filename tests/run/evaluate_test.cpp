// gaitforge evaluate's library side: one phase simulated with given genes. The thesis's own
// walking genes (Table 5.2) must walk our forelimbs forward from the stored chapter 4
// hand-over, and bad gene lists are refused naming what is wrong.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "gaitforge/core/error.h"
#include "gaitforge/run/evaluate.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/study/parser.h"

namespace gaitforge {
namespace {

namespace fs = std::filesystem;
const fs::path kStudies = fs::path(GAITFORGE_SOURCE_DIR) / "studies" / "thesis";

double metric(const PhaseOutcome& outcome, const std::string& name) {
  for (const auto& [key, value] : outcome.metrics)
    if (key == name) return value;
  ADD_FAILURE() << "no metric " << name;
  return NAN;
}

std::string errorOf(const study::StudySpec& spec, const std::string& phase,
                    const std::vector<double>& values, const std::string& start = "") {
  try {
    evaluateGenes(spec, phase, values, start);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Table 5.2, case 1 (pitch-only scapula, passive cart): the thesis measured 0.087, 0.105 and
// 0.092 m/s. Over 6 s from the stored hand-over each must move forward at >= 0.08 m/s (the
// forelimb issue's figure). On the friction-spring feet of issue 21 the first and third keep
// the cart off the ground and veer about 22 degrees; the second drops the cart at 0.52 s
// (doc/results.md, "The thesis's own genes on the new contact").
TEST(EvaluateGenes, ThesisCase1GenesWalkForward) {
  const auto spec =
      study::parseStudyFile((kStudies / "ch5_forelimbs_walk_case1.toml").string(), catalog());
  struct ThesisGenes {
    std::vector<double> genes;
    bool cart_stays_up;
  };
  for (const ThesisGenes& thesis : {ThesisGenes{{0.94, 0.05, 2.415}, true},
                                    ThesisGenes{{1.31, 0.24, 2.34}, false},
                                    ThesisGenes{{1.05, 0.46, 1.88}, true}}) {
    const GeneEvaluation e = evaluateGenes(spec, "walking", thesis.genes, "");
    ASSERT_FALSE(e.outcome.evaluation.failed) << e.outcome.status.failure;
    EXPECT_EQ(metric(e.outcome, "touched_ground"), thesis.cart_stays_up ? 0.0 : 1.0)
        << thesis.genes[0] << ": " << e.outcome.note;
    EXPECT_GE(metric(e.outcome, "forward_speed_m_s"), 0.08) << thesis.genes[0];
    EXPECT_LT(std::abs(metric(e.outcome, "cart_heading_deg")), 30.0) << thesis.genes[0];
    EXPECT_FALSE(e.timeseries_csv.empty());
    ASSERT_TRUE(e.handover.has_value());
    EXPECT_EQ(e.handover->steps.size(), 3u);  // standing, intermediate, this walk
  }
}

TEST(EvaluateGenes, BadGeneListsAreRefusedSayingWhy) {
  const auto walk =
      study::parseStudyFile((kStudies / "ch5_forelimbs_walk_case1.toml").string(), catalog());
  const std::string unknown = errorOf(walk, "walk", {1, 1, 1});
  EXPECT_NE(unknown.find("valid phases: walking"), std::string::npos) << unknown;
  const std::string count = errorOf(walk, "walking", {1, 1});
  EXPECT_NE(count.find("has 3 genes (scapula_amplitude, shoulder_amplitude, elbow_amplitude)"),
            std::string::npos)
      << count;
  const std::string range = errorOf(walk, "walking", {1, -1, 1});
  EXPECT_NE(range.find("shoulder_amplitude = -1 is outside its range [0, 2]"), std::string::npos)
      << range;
  const auto stand =
      study::parseStudyFile((kStudies / "ch4_forelimbs_stand.toml").string(), catalog());
  const std::string chained = errorOf(stand, "intermediate", {-1, -1, -1});
  EXPECT_NE(chained.find("--start"), std::string::npos) << chained;
  EXPECT_THROW(parseGeneList("1,x,3"), InputError);
  EXPECT_THROW(parseGeneList("1,,3"), InputError);
  EXPECT_EQ(parseGeneList("1.5, -2,3e-1"), (std::vector<double>{1.5, -2, 0.3}));
}

}  // namespace
}  // namespace gaitforge
