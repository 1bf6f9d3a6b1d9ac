// gaitforge evaluate's library side: one phase simulated with given genes; bad gene lists are
// refused naming what is wrong.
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

std::string errorOf(const study::StudySpec& spec, const std::string& phase,
                    const std::vector<double>& values, const std::string& start = "") {
  try {
    evaluateGenes(spec, phase, values, start);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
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
