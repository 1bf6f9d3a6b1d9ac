// Two studies' runs side by side (report/contrast.h): medians, counts and the rank-sum p of
// known runs, and the runs read from results folders.
#include "gaitforge/report/contrast.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "gaitforge/core/error.h"
#include "gaitforge/report/statistics.h"

namespace gaitforge {
namespace {

namespace fs = std::filesystem;

BestRun runOf(double fitness, double cot, double rule, const std::string& phase = "trot") {
  BestRun r;
  r.study = "s";
  r.phase = phase;
  r.optimizer = "ga";
  r.fitness = fitness;
  r.metrics = {{"cot_positive", cot}, {"td_trot", rule}};
  return r;
}

TEST(Contrast, TabulatesBothSidesAndTheirRankSumP) {
  const ContrastSide design{"design",
                            {runOf(0.8, 1.0, 1), runOf(0.9, 1.2, 1), runOf(0.7, 0.8, 0)}};
  const ContrastSide fixed{"fixed", {runOf(0.5, 2.0, 0), runOf(0.6, 2.2, 1), runOf(0.4, 1.8, 0)}};
  const std::string table = contrastMarkdown(design, fixed);
  EXPECT_NE(table.find("| design | 3 | 0.8 | 0.75–0.85 | 0.9 | 1 | 2 of 3 |"), std::string::npos)
      << table;
  EXPECT_NE(table.find("| fixed | 3 | 0.5 | 0.45–0.55 | 0.6 | 2 | 1 of 3 |"), std::string::npos)
      << table;
  // Every design run beats every fixed one: the exact two-sided p of 3 against 3, 2 / 20.
  EXPECT_DOUBLE_EQ(wilcoxonRankSumPValue({0.8, 0.9, 0.7}, {0.5, 0.6, 0.4}), 0.1);
  EXPECT_NE(table.find("rank-sum p, fitness: 0.1; cost of transport: 0.1"), std::string::npos)
      << table;
  EXPECT_THROW(contrastMarkdown(design, {"none", {}}), Error);
}

TEST(Contrast, ReadsTheRunsOfOnePhaseFromAResultsFolder) {
  const fs::path root = fs::temp_directory_path() / "gaitforge_contrast_test";
  fs::remove_all(root);
  auto write = [&](const std::string& folder, const BestRun& run) {
    fs::create_directories(root / folder);
    std::ofstream(root / folder / "best.json") << bestRunJson(run).dump();
  };
  write("trot/ga/seed-1", runOf(0.8, 1.0, 1));
  write("trot/ga/seed-2", runOf(0.6, 1.0, 1));
  EXPECT_EQ(runsOfPhase(root, "").size(), 2u);
  EXPECT_EQ(runsOfPhase(root / "trot/ga/seed-1", "").size(), 1u);  // a run folder itself
  write("standing/ga/seed-1", runOf(0.9, 1.0, 1, "standing"));
  EXPECT_THROW(runsOfPhase(root, ""), InputError);  // two phases: name one
  EXPECT_EQ(runsOfPhase(root, "standing").size(), 1u);
  EXPECT_THROW(runsOfPhase(root, "walk"), InputError);
  fs::remove_all(root);
}

}  // namespace
}  // namespace gaitforge
