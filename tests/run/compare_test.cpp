// gaitforge compare: the tables, and a real comparison on an analytic study.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "gaitforge/run/compare.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/study/parser.h"

namespace gaitforge {
namespace {

namespace fs = std::filesystem;

const char* kStudy = R"(
[study]
name = "tiny"
seeds = [1, 2, 3]
target_fitness = -1e-3

[budget]
quick = 300
full = 600

[[phase]]
name = "sphere"
model = "analytic"
cost = "sphere"
dimension = 3
min = -5.0
max = 5.0

[[optimizer]]
name = "ga"
population = 20
generations = 0

[[optimizer]]
name = "cmaes"

[[optimizer]]
name = "nlopt:LN_SBPLX"
)";

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// comparison.csv without its wall-time column, which is the only thing allowed to differ.
std::string withoutWallTime(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    std::string cell;
    while (std::getline(row, cell, ',')) cells.push_back(cell);
    if (cells.size() > 6) cells.erase(cells.begin() + 6);
    for (const auto& c : cells) out += c + ",";
    out += "\n";
  }
  return out;
}

TEST(Compare, AnalyticComparisonWritesTablesAndIsTheSameForAnyJobCount) {
  const auto spec = study::parseStudyText(kStudy, "tiny.toml", catalog());
  const fs::path base = fs::temp_directory_path() / "gaitforge-compare-test";
  fs::remove_all(base);
  std::ostringstream progress;
  CompareRequest one{(base / "one").string(), "quick", 1};
  CompareRequest two{(base / "two").string(), "quick", 2};
  const auto runs_one = runComparison(spec, one, nullptr, progress);
  const auto runs_two = runComparison(spec, two, nullptr, progress);
  ASSERT_EQ(runs_one.size(), 9u);  // 3 optimizers x 3 seeds
  for (const auto& run : runs_one) {
    const BestRun& r = run.best;
    EXPECT_LE(r.evaluations, 300) << r.optimizer;
    EXPECT_FALSE(r.stopped_early);
    // On a 3-D sphere every optimizer gets well below f = 1 within 300 evaluations.
    EXPECT_GT(r.fitness, -1.0) << r.optimizer << " seed " << r.seed;
  }
  const std::string csv = readFile(base / "one" / "comparison.csv");
  EXPECT_EQ(withoutWallTime(csv), withoutWallTime(readFile(base / "two" / "comparison.csv")));
  EXPECT_NE(csv.find("sphere,cmaes,2,"), std::string::npos);
  EXPECT_EQ(readFile(base / "one" / "convergence.csv"),
            readFile(base / "two" / "convergence.csv"));
  const std::string summary = readFile(base / "one" / "summary.md");
  EXPECT_NE(summary.find("| nlopt:LN_SBPLX | 3 |"), std::string::npos) << summary;
  EXPECT_NE(summary.find("p vs ga"), std::string::npos);
  EXPECT_TRUE(fs::exists(base / "one" / "sphere" / "cmaes" / "seed-3" / "best.json"));
  fs::remove_all(base);
}

TEST(Compare, ResumeKeepsFinishedRunsOfTheSameStudyAndRunsTheRest) {
  const auto spec = study::parseStudyText(kStudy, "tiny.toml", catalog());
  const fs::path base = fs::temp_directory_path() / "gaitforge-compare-resume-test";
  fs::remove_all(base);
  std::ostringstream first_progress;
  CompareRequest request{base.string(), "quick", 2};
  runComparison(spec, request, nullptr, first_progress);
  const std::string csv = readFile(base / "comparison.csv");
  const std::string convergence = readFile(base / "convergence.csv");
  // One run's folder lost (as if the comparison had been killed before it finished).
  fs::remove(base / "sphere" / "cmaes" / "seed-2" / "best.json");

  request.resume = true;
  std::ostringstream progress;
  const auto runs = runComparison(spec, request, nullptr, progress);
  ASSERT_EQ(runs.size(), 9u);
  const std::string text = progress.str();
  std::size_t kept = 0;
  for (auto at = text.find("kept from an earlier run"); at != std::string::npos;
       at = text.find("kept from an earlier run", at + 1))
    ++kept;
  EXPECT_EQ(kept, 8u) << text;
  EXPECT_NE(text.find("[sphere/cmaes/seed-2] best"), std::string::npos) << text;
  // The same numbers as the uninterrupted comparison (wall time of the re-run one aside).
  EXPECT_EQ(withoutWallTime(readFile(base / "comparison.csv")), withoutWallTime(csv));
  EXPECT_EQ(readFile(base / "convergence.csv"), convergence);

  // A changed study text is a different comparison: nothing is kept.
  const auto changed = study::parseStudyText(std::string(kStudy) + "\n# changed\n", "tiny.toml",
                                             catalog());
  std::ostringstream again;
  runComparison(changed, request, nullptr, again);
  EXPECT_EQ(again.str().find("kept from an earlier run"), std::string::npos);
  fs::remove_all(base);
}

TEST(Compare, SummaryStatisticsFromKnownRuns) {
  const auto spec = study::parseStudyText(kStudy, "tiny.toml", catalog());
  auto run = [](const char* optimizer, std::uint64_t seed, double fitness, long failed,
                std::optional<long> to_target,
                std::vector<std::pair<long, double>> improvements = {}) {
    FinishedRun r;
    r.best.phase = "sphere";
    r.best.optimizer = optimizer;
    r.best.seed = seed;
    r.best.fitness = fitness;
    r.best.evaluations = 300;
    r.best.failed_evaluations = failed;
    r.best.evaluations_to_target = to_target;
    r.best.wall_seconds = 1.0;
    r.improvements = std::move(improvements);
    return r;
  };
  std::vector<FinishedRun> runs;
  // GA: finals -3, -2, -1, never at the target (-1e-3). CMA-ES: 0, -1e-4, -0.5 with two runs
  // at the target after 100 and 200 evaluations of 300.
  for (std::uint64_t s = 1; s <= 3; ++s) runs.push_back(run("ga", s, -double(4 - s), 0, {}));
  runs.push_back(run("cmaes", 1, 0.0, 0, 100, {{1, -5.0}, {100, 0.0}}));
  runs.push_back(run("cmaes", 2, -1e-4, 2, 200));
  runs.push_back(run("cmaes", 3, -0.5, 0, {}));
  const std::string summary = summaryMarkdown(spec, "quick", runs);
  // GA row: median -2, IQR -2.5 to -1.5 (type-7 quartiles), success 0 %, aRT infinite.
  EXPECT_NE(summary.find("| ga | 3 | -2 | -2.5 – -1.5 | -1 | -3 | 0 % | ∞ | - | - | 0 |"),
            std::string::npos)
      << summary;
  // CMA-ES: median -1e-4, quartiles -0.25005 and -5e-5, success 67 %, aRT (100 + 200 + 300)
  // / 2 = 300, the successful runs' median 150, exact Wilcoxon p of {0, -1e-4, -0.5} against
  // {-3, -2, -1}: complete separation, 2 / C(6, 3) = 0.1.
  EXPECT_NE(summary.find("| cmaes | 3 | -0.0001 | -0.25005 – -5e-05 | 0 | -0.5 | 67 % | 300 | 150 | 0.1 | 2 |"),
            std::string::npos)
      << summary;
  const std::string convergence = convergenceCsv(runs);
  EXPECT_NE(convergence.find("sphere,cmaes,1,100,0\nsphere,cmaes,1,300,0\n"), std::string::npos)
      << convergence;
  const std::string csv = comparisonCsv(runs);
  EXPECT_NE(csv.find("sphere,cmaes,3,-0.5,300,,1,0,0\n"), std::string::npos) << csv;
  EXPECT_EQ(summary.find("trots by touchdowns"), std::string::npos)
      << "runs without the trot rule get no trot column";

  // Bodies other than the quadruped's trot are judged by their pattern's rule (td_pattern).
  runs[0].best.metrics = {{"td_pattern", 1.0}};
  runs[1].best.metrics = {{"td_pattern", 0.0}};
  runs[3].best.metrics = {{"td_pattern", 0.0}};
  runs[4].best.metrics = {{"td_pattern", 1.0}};
  const std::string patterned = summaryMarkdown(spec, "quick", runs);
  EXPECT_NE(patterned.find("| mean wall s | keep their pattern by touchdowns |"),
            std::string::npos) << patterned;
  EXPECT_NE(patterned.find("| 1.0 | 1 of 3 |"), std::string::npos) << patterned;  // ga
  EXPECT_NE(patterned.find("| 1.0 | 1 of 3 |", patterned.find("cmaes")), std::string::npos)
      << patterned;

  // Runs judged by the touchdown trot rule: a column counts the trots among each optimizer's.
  runs[0].best.metrics = {{"td_trot", 1.0}};
  runs[1].best.metrics = {{"td_trot", 0.0}};
  runs[3].best.metrics = {{"td_trot", 1.0}};
  runs[4].best.metrics = {{"td_trot", 1.0}};
  const std::string judged = summaryMarkdown(spec, "quick", runs);
  EXPECT_NE(judged.find("| mean wall s | trots by touchdowns |"), std::string::npos) << judged;
  EXPECT_NE(judged.find("| 1.0 | 1 of 3 |"), std::string::npos) << judged;  // ga
  EXPECT_NE(judged.find("| 1.0 | 2 of 3 |"), std::string::npos) << judged;  // cmaes
  EXPECT_EQ(judged.find("median CoT"), std::string::npos) << "no run travelled: no CoT column";

  // Runs that travelled carry a cost of transport: a column gives each optimizer's median.
  runs[0].best.metrics.push_back({"cot_positive", 0.9});
  runs[1].best.metrics.push_back({"cot_positive", 0.3});
  runs[2].best.metrics.push_back({"cot_positive", 0.5});
  runs[3].best.metrics.push_back({"cot_positive", 2.0});
  const std::string costed = summaryMarkdown(spec, "quick", runs);
  EXPECT_NE(costed.find("| trots by touchdowns | median CoT |"), std::string::npos) << costed;
  EXPECT_NE(costed.find("| 1 of 3 | 0.5 |"), std::string::npos) << costed;  // ga: 0.3, 0.5, 0.9
  EXPECT_NE(costed.find("| 2 of 3 | 2 |"), std::string::npos) << costed;    // cmaes: one run

  // Fronts: a run without one counts hypervolume 0 (no feasible point), not left out. GA
  // {0.1, 0, 0.3}: median 0.1; CMA-ES {0.2, 0.4, 0.5}, whose rank-sum p against the GA's is
  // that of ranks {3, 5, 6} against {1, 2, 4}: 4 of the C(6, 3) = 20 splits are as extreme
  // on either side, p = 0.2 (left out, the GA's {0.1, 0.3} would give 0.4).
  runs[0].best.metrics.push_back({"front_hypervolume", 0.1});
  runs[2].best.metrics.push_back({"front_hypervolume", 0.3});
  runs[3].best.metrics.push_back({"front_hypervolume", 0.2});
  runs[4].best.metrics.push_back({"front_hypervolume", 0.4});
  runs[5].best.metrics.push_back({"front_hypervolume", 0.5});
  const std::string fronted = summaryMarkdown(spec, "quick", runs);
  EXPECT_NE(fronted.find("| 0.5 | 0.1 (0.05 – 0.2) | - |"), std::string::npos) << fronted;
  EXPECT_NE(fronted.find("| 2 | 0.4 (0.3 – 0.45) | 0.2 |"), std::string::npos) << fronted;
}

}  // namespace
}  // namespace gaitforge
