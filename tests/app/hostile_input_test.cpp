// Hostile but realistic use of the command line (issue 23): inputs that used to hang the
// program, ignore Ctrl-C, exhaust the machine or lose a run's work. Each test failed on the
// code before the change it checks.
#include "cli_harness.h"

namespace {

using std::chrono::seconds;
using std::chrono::steady_clock;

class HostileInputTest : public CliTest {
 protected:
  // The two-link study with one phase setting replaced (each must occur once).
  fs::path studyWith(const std::vector<std::pair<std::string, std::string>>& replacements) {
    std::string text = readFile(kStudy);
    for (const auto& [from, to] : replacements) text = replaceOnce(text, from, to);
    return writeStudy(text);
  }

  double secondsSince(steady_clock::time_point start) const {
    return std::chrono::duration<double>(steady_clock::now() - start).count();
  }
};

// --- bounded evaluations ------------------------------------------------------------------------

TEST_F(HostileInputTest, DurationsBeyondAnyGaitTrialAreRefusedAtTheirLine) {
  const std::string text = readFile(kStudy);
  for (const char* duration : {"1e6", "1e308", "1e-300", "0.001"}) {
    const std::string broken =
        replaceOnce(text, "duration = 6.0", std::string("duration = ") + duration);
    expectRefused(broken, lineOf(broken, "duration = "), {"duration", "between 0.01 and 600"});
  }
}

TEST_F(HostileInputTest, AnOutputRateThatWouldFillMemoryIsRefused) {
  const std::string broken =
      replaceOnce(readFile(kStudy), "output_rate = 100.0", "output_rate = 1e12");
  expectRefused(broken, lineOf(broken, "output_rate"), {"output_rate", "<= 10000"});
}

// Joint speeds of a million rad/s made one evaluation run for minutes; now it fails on its
// step budget, is reported as failed (exit 1) and names the budget.
TEST_F(HostileInputTest, ARunawayEvaluationFailsOnItsStepBudget) {
  const fs::path study = studyWith({{"min = -2.0\nmax = 2.0\nunit = \"rad/s\"\n\n[[phase.gene]]\n"
                                     "name = \"top_frequency\"",
                                     "min = -1e6\nmax = 1e6\nunit = \"rad/s\"\n\n[[phase.gene]]\n"
                                     "name = \"top_frequency\""}});
  const auto start = steady_clock::now();
  const Output result = run({"evaluate", study.string(), "--phase", "spring", "--genes",
                             "999999,1.6,0,0,1.6,0"});
  EXPECT_LT(secondsSince(start), 30.0);
  EXPECT_EQ(result.status, 1) << result.err;
  EXPECT_NE(result.out.find("step budget exceeded"), std::string::npos) << result.out;
}

// A simulation longer than its wall-time budget fails when the budget runs out.
TEST_F(HostileInputTest, ASlowEvaluationFailsOnItsWallTimeBudget) {
  const fs::path study = studyWith({{"duration = 6.0", "duration = 600.0"},
                                    {"output_rate = 100.0", "output_rate = 100.0\n"
                                                            "max_wall_time = 0.3"}});
  const auto start = steady_clock::now();
  const Output result = run({"evaluate", study.string(), "--phase", "spring", "--genes",
                             "1,0.8,0,1,0.8,0"});
  EXPECT_LT(secondsSince(start), 20.0);
  EXPECT_EQ(result.status, 1) << result.err;
  EXPECT_NE(result.out.find("wall-time budget exceeded"), std::string::npos) << result.out;
}

// A population larger than the budget used to fail at the run's start, after the folders
// were made, with no file or line.
TEST_F(HostileInputTest, AFirstGenerationLargerThanTheBudgetIsRefusedAtTheOptimizer) {
  const std::string text = replaceOnce(readFile(kStudy), "population = 100", "population = 2000");
  expectRefused(text, lineOf(text, "[[optimizer]]"),
                {"optimizer 'ga'", "first generation of 2000", "budget.quick = 1000"});
  std::string cmaes = readFile(kStudy) + "\n[[optimizer]]\nname = \"cmaes\"\npopulation = 5000\n";
  cmaes = replaceOnce(cmaes, "full = 5000", "full = 6000");
  // Reported at the cmaes table's [[optimizer]] line, the one above its name.
  expectRefused(cmaes, lineOf(cmaes, "name = \"cmaes\"") - 1, {"optimizer 'cmaes'", "first generation of 5000", "budget.quick"});
}

// NLopt's BOBYQA refused an initial_step inside the documented range only when it started.
TEST_F(HostileInputTest, AnNloptStartingConditionIsCheckedAtTheOptimizer) {
  const std::string text = readFile(kStudy) +
                           "\n[[optimizer]]\nname = \"nlopt:LN_BOBYQA\"\ninitial_step = 2\n";
  expectRefused(text, lineOf(text, "name = \"nlopt:LN_BOBYQA\"") - 1,
                {"optimizer 'nlopt:LN_BOBYQA'", "initial_step must be <= 1"});
}

// --- interrupts ------------------------------------------------------------------------------

// Ctrl-C in the middle of a slow generation (40 evaluations of 600 s each on 2 threads: 20
// evaluations' time) ends the evaluations in flight: the run exits 130 with its folder complete
// after about one evaluation's time (the best's recording runs to its end) instead of waiting
// for the generation. Timed against one evaluation measured here, so a loaded machine does not
// change the verdict.
TEST_F(HostileInputTest, CtrlCEndsTheEvaluationsInFlight) {
  const fs::path study = studyWith({{"duration = 6.0", "duration = 600.0"},
                                    {"population = 100", "population = 40"}});
  const auto timing = steady_clock::now();
  ASSERT_EQ(run({"evaluate", study.string(), "--phase", "spring", "--genes", "1,0.8,0,1,0.8,0"})
                .status,
            0);
  const double one_evaluation = secondsSince(timing);

  start({"run", study.string(), "--out", out().string(), "--seed", "1", "--threads", "2"});
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_EQ(::kill(child_, SIGINT), 0);
  const auto interrupted = steady_clock::now();
  const std::optional<int> status = waitForExit(seconds(600));
  ASSERT_TRUE(status.has_value()) << "gaitforge did not exit after SIGINT";
  EXPECT_EQ(*status, 130) << readFile(errPath());
  EXPECT_LT(secondsSince(interrupted), 5.0 * one_evaluation)
      << "one evaluation takes " << one_evaluation << " s";
  const fs::path folder = out() / "spring" / "ga" / "seed-1";
  ASSERT_TRUE(fs::exists(folder / "best.json")) << readFile(errPath());
  EXPECT_TRUE(fs::exists(folder / "timeseries.csv"));
  const json best = json::parse(readFile(folder / "best.json"));
  EXPECT_EQ(best["stopped_early"], true);
}

TEST_F(HostileInputTest, ASecondCtrlCExitsAtOnce) {
  const fs::path study = studyWith({{"duration = 6.0", "duration = 600.0"},
                                    {"population = 100", "population = 8"}});
  start({"run", study.string(), "--out", out().string(), "--seed", "1", "--threads", "1"});
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  ASSERT_EQ(::kill(child_, SIGINT), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_EQ(::kill(child_, SIGINT), 0);
  const auto interrupted = steady_clock::now();
  const std::optional<int> status = waitForExit(seconds(30));
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 130);
  EXPECT_LT(secondsSince(interrupted), 2.0);
}

TEST_F(HostileInputTest, ThreadsAndJobsBeyondAFewPerCoreAreRefused) {
  for (const char* option : {"--threads", "--jobs"}) {
    const bool compare = std::string(option) == "--jobs";
    const Output result = run({compare ? "compare" : "run", kStudy.string(), "--out",
                               out().string(), option, "100000"});
    EXPECT_EQ(result.status, 2) << result.err;
    EXPECT_NE(result.err.find(std::string(option) + " 100000"), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("per core"), std::string::npos) << result.err;
    EXPECT_FALSE(fs::exists(out()));
  }
}

// --- the results folder, claimed before the first evaluation ----------------------------------

TEST_F(HostileInputTest, AnUnusableResultsFolderIsRefusedBeforeAnyEvaluation) {
  writeFile(dir_ / "a_file", "x");
  for (const std::string& bad :
       {std::string(""), (dir_ / "a_file" / "out").string(), std::string("/proc/gaitforge")}) {
    const auto start = steady_clock::now();
    const Output result = run({"run", kStudy.string(), "--out", bad, "--seed", "1"});
    EXPECT_EQ(result.status, 2) << bad << ": " << result.err;
    EXPECT_NE(result.err.find("--out"), std::string::npos) << result.err;
    EXPECT_LT(secondsSince(start), 5.0) << "the run started before the folder was checked";
  }
}

TEST_F(HostileInputTest, ASecondRunIntoTheSameFolderIsRefused) {
  const fs::path study = studyWith({{"duration = 6.0", "duration = 600.0"}});
  start({"run", study.string(), "--out", out().string(), "--seed", "1", "--threads", "1"});
  const pid_t first = child_;
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  const Output second = run({"run", kStudy.string(), "--out", out().string(), "--seed", "2"});
  EXPECT_EQ(second.status, 2) << second.err;
  EXPECT_NE(second.err.find("another gaitforge run is writing there (process " +
                            std::to_string(first) + ")"),
            std::string::npos)
      << second.err;
  EXPECT_FALSE(fs::exists(out() / "spring" / "ga" / "seed-2"));
}

TEST_F(HostileInputTest, TemporaryFilesOfAKilledRunAreRemoved) {
  const fs::path folder = out() / "spring" / "ga" / "seed-1";
  fs::create_directories(folder);
  // Process 999999999 cannot exist (pid_max is at most 2^22): a killed run's leftover.
  writeFile(folder / ".gaitforge-tmp.999999999.timeseries.csv", "half a ta");
  const Output result = run({"run", kStudy.string(), "--out", out().string(), "--seed", "1",
                             "--budget", "quick", "--threads", "2"});
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_FALSE(fs::exists(folder / ".gaitforge-tmp.999999999.timeseries.csv"));
  EXPECT_TRUE(fs::exists(folder / "timeseries.csv"));
}

// --- compare --resume and stale runs -----------------------------------------------------------

// The two-link study as a small comparison: two optimizers, one seed, 40 evaluations each.
std::string smallComparison(bool with_ga = true, bool with_cmaes = true) {
  std::string text = readFile(kStudy);
  text = replaceOnce(text, "seeds = [1, 2, 3]", "seeds = [1]");
  text = replaceOnce(text, "quick = 1000", "quick = 40");
  text = replaceOnce(text, "population = 100", "population = 10");
  const auto ga = text.find("[[optimizer]]");
  if (!with_ga) text = text.substr(0, ga);
  if (with_cmaes) text += "\n[[optimizer]]\nname = \"cmaes\"\npopulation = 10\n";
  return text;
}

// comparison.csv without its wall-time column: the same runs give the same rows.
std::string withoutWallTime(const std::string& csv) {
  return std::regex_replace(csv, std::regex(",[0-9.e+-]+,([0-9]+),([01])\n"), ",$1,$2\n");
}

TEST_F(HostileInputTest, CompareResumeRedoesARunWhoseFilesWereCut) {
  const fs::path study = writeStudy(smallComparison());
  const std::vector<std::string> args = {"compare", study.string(), "--out", out().string(),
                                         "--budget", "quick", "--jobs", "1"};
  ASSERT_EQ(run(args).status, 0);
  const std::string first = readFile(out() / "comparison.csv");
  const fs::path ga = out() / "spring" / "ga" / "seed-1";
  const fs::path cmaes = out() / "spring" / "cmaes" / "seed-1";
  std::vector<std::string> resume = args;
  resume.push_back("--resume");

  // Cut mid-row (a lost node), and a header cut short.
  const std::string improvements = readFile(ga / "improvements.csv");
  writeFile(ga / "improvements.csv", improvements.substr(0, improvements.size() - 3));
  writeFile(cmaes / "history.csv", "genera");
  const Output resumed = run(resume);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(count(resumed.err, "redone: the earlier run's files are damaged"), 2) << resumed.err;
  EXPECT_NE(resumed.err.find("improvements.csv"), std::string::npos) << resumed.err;
  EXPECT_EQ(readFile(ga / "improvements.csv"), improvements);
  EXPECT_EQ(withoutWallTime(readFile(out() / "comparison.csv")), withoutWallTime(first));

  // Whole files: both kept.
  const Output kept = run(resume);
  EXPECT_EQ(count(kept.err, "kept from an earlier run"), 2) << kept.err;
}

TEST_F(HostileInputTest, ARemovedOptimizersRunsAreMovedAsideAndNeverExported) {
  const fs::path study = writeStudy(smallComparison());
  ASSERT_EQ(run({"compare", study.string(), "--out", out().string(), "--budget", "quick"}).status,
            0);
  // Remove the GA, whatever it scored, and compare again into the same folder.
  writeStudy(smallComparison(false, true));
  const Output again =
      run({"compare", study.string(), "--out", out().string(), "--budget", "quick", "--resume"});
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("not a run of this study"), std::string::npos) << again.err;
  EXPECT_FALSE(fs::exists(out() / "spring" / "ga"));
  EXPECT_TRUE(fs::exists(out() / ".stale" / "spring" / "ga" / "seed-1" / "best.json"));
  const Output exported = run({"export", out().string()});
  ASSERT_EQ(exported.status, 0) << exported.err;
  EXPECT_NE(exported.out.find("spring_cmaes_seed-1.csv"), std::string::npos) << exported.out;
  EXPECT_EQ(exported.out.find("_ga_"), std::string::npos) << exported.out;
}

// --- export, plot, replay on damaged folders --------------------------------------------------

class DamagedFolderTest : public HostileInputTest {
 protected:
  // A small finished two-link run in out(): 40 evaluations.
  fs::path smallRun() {
    const fs::path study = writeStudy(smallComparison(true, false));
    const Output result = run({"run", study.string(), "--out", out().string(), "--seed", "1",
                               "--budget", "quick"});
    EXPECT_EQ(result.status, 0) << result.err;
    return out() / "spring" / "ga" / "seed-1";
  }
};

TEST_F(DamagedFolderTest, ACutBestJsonIsNamed) {
  const fs::path folder = smallRun();
  const std::string best = readFile(folder / "best.json");
  writeFile(folder / "best.json", best.substr(0, best.size() / 2));
  for (const char* command : {"export", "plot"}) {
    const Output result = run({command, out().string()});
    EXPECT_EQ(result.status, 2) << command << ": " << result.err;
    EXPECT_NE(result.err.find((folder / "best.json").string()), std::string::npos)
        << command << ": " << result.err;
  }
  EXPECT_FALSE(fs::exists(out() / "export"));
}

TEST_F(DamagedFolderTest, ATimeSeriesWithoutTimeOrWithACorruptCellExportsNothing) {
  const fs::path folder = smallRun();
  const std::string series = readFile(folder / "timeseries.csv");
  // The time column dropped from every line: sto used to take the next column as time.
  writeFile(folder / "timeseries.csv",
            std::regex_replace(series, std::regex("^[^,\n]*,", std::regex::multiline), ""));
  for (const char* format : {"sto", "csv"}) {
    const Output result = run({"export", out().string(), "--format", format});
    EXPECT_EQ(result.status, 2) << format << ": " << result.err;
    EXPECT_NE(result.err.find("timeseries.csv:1:"), std::string::npos) << result.err;
  }
  // A cell that is not a number, on row 3 (line 4).
  std::vector<std::string> lines;
  std::istringstream in(series);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  lines[3] = "x" + lines[3].substr(1);
  std::string broken;
  for (const auto& line : lines) broken += line + "\n";
  writeFile(folder / "timeseries.csv", broken);
  const Output csv = run({"export", out().string()});
  EXPECT_EQ(csv.status, 2) << csv.err;
  EXPECT_NE(csv.err.find("timeseries.csv:4:"), std::string::npos) << csv.err;
  EXPECT_FALSE(fs::exists(out() / "export"));
  const Output plot = run({"plot", out().string()});
  EXPECT_EQ(plot.status, 2) << plot.err;
  EXPECT_NE(plot.err.find("timeseries.csv:4:"), std::string::npos) << plot.err;
  EXPECT_FALSE(fs::exists(folder / "fitness.png")) << "plot drew before it checked";
}

// Hand-overs are re-simulated chains: genes outside the ranges they record are refused.
TEST_F(DamagedFolderTest, AHandOverGeneOutsideItsRecordedRangeIsRefused) {
  const fs::path start = kSource / "studies" / "thesis" / "handover" / "ch4_intermediate.json";
  json handover = json::parse(readFile(start));
  handover["steps"][0]["genes"][0] = 1e308;
  const fs::path broken = dir_ / "handover.json";
  writeFile(broken, handover.dump());
  const fs::path study = kSource / "studies" / "thesis" / "ch5_forelimbs_walk_case1.toml";
  const Output result = run({"evaluate", study.string(), "--phase", "walking", "--genes",
                             "0.94,0.05,2.415", "--start", broken.string()});
  EXPECT_EQ(result.status, 2) << result.err;
  EXPECT_NE(result.err.find(broken.string()), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("is outside its range"), std::string::npos) << result.err;
}

// --- hand-overs checked when the study is read ----------------------------------------------

// The walking case 1 study's text with its start_file line replaced by `start_file`.
std::string walkingStudyStartingFrom(const std::string& start_file) {
  return replaceOnce(readFile(kSource / "studies" / "thesis" / "ch5_forelimbs_walk_case1.toml"),
                     "start_file = \"handover/ch4_intermediate.json\"",
                     "start_file = \"" + start_file + "\"");
}

TEST_F(HostileInputTest, AHandOverFromAnotherModelIsRefusedAtTheStartFileLine) {
  const fs::path quadruped = kSource / "studies" / "thesis" / "handover" / "ch6_standing.json";
  const std::string text = walkingStudyStartingFrom(quadruped.string());
  expectRefused(text, lineOf(text, "start_file ="), {"of model 'quadruped'"},
                {"forelimb_cart_rpy"});

  // evaluate --start: the same check, exit 2.
  const fs::path shipped = kSource / "studies" / "thesis" / "ch5_forelimbs_walk_case1.toml";
  const Output evaluated = run({"evaluate", shipped.string(), "--phase", "walking", "--genes",
                                "0.94,0.05,2.415", "--start", quadruped.string()});
  EXPECT_EQ(evaluated.status, 2) << evaluated.err;
  EXPECT_NE(evaluated.err.find("of model 'quadruped'"), std::string::npos) << evaluated.err;
}

TEST_F(HostileInputTest, AnEmptyOrCutHandOverFileIsRefusedAtTheStartFileLine) {
  const std::string whole =
      readFile(kSource / "studies" / "thesis" / "handover" / "ch4_intermediate.json");
  for (const std::string& content : {std::string(), whole.substr(0, whole.size() / 2)}) {
    const fs::path broken = dir_ / "broken.json";
    writeFile(broken, content);
    const std::string text = walkingStudyStartingFrom(broken.string());
    expectRefused(text, lineOf(text, "start_file ="), {"start_file", broken.string()});
  }
}

// --- input files and arguments -------------------------------------------------------------

TEST_F(HostileInputTest, ADeviceAsTheStudyFileIsRefusedAtOnce) {
  const auto start = steady_clock::now();
  const Output result = run({"run", "/dev/zero", "--out", out().string()});
  EXPECT_EQ(result.status, 2);
  EXPECT_NE(result.err.find("/dev/zero"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("not a regular file"), std::string::npos) << result.err;
  EXPECT_LT(secondsSince(start), 5.0);
}

TEST_F(HostileInputTest, SeedsOutsideZeroTo2To63AreRefused) {
  for (const char* seed : {"-1", "18446744073709551616", "9223372036854775808", "1.5", "0x10"}) {
    const Output result = run({"run", kStudy.string(), "--out", out().string(), "--seed", seed});
    EXPECT_EQ(result.status, 2) << seed << ": " << result.err;
    EXPECT_NE(result.err.find("2^63"), std::string::npos) << seed << ": " << result.err;
    EXPECT_FALSE(fs::exists(out()));
  }
}

TEST_F(HostileInputTest, AnUnknownSubcommandIsNamed) {
  const Output result = run({"frobnicate"});
  EXPECT_EQ(result.status, 2);
  EXPECT_NE(result.err.find("unknown subcommand 'frobnicate'"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("run, compare"), std::string::npos) << result.err;
}

TEST_F(HostileInputTest, GeneListsAreDecimalNumbersOnly) {
  for (const char* genes : {"1,0.8,0,1,0.8,", "0x1,0.8,0,1,0.8,0", "1,0.8,0,1,0.8,inf",
                            "1,,0,1,0.8,0"}) {
    const Output result =
        run({"evaluate", kStudy.string(), "--phase", "spring", "--genes", genes});
    EXPECT_EQ(result.status, 2) << genes << ": " << result.err;
    EXPECT_NE(result.err.find("not a decimal number"), std::string::npos) << result.err;
  }
}

}  // namespace
