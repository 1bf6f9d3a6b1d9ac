// `run` and `compare` over MPI (issue 26, doc/distributed.md): under `mpirun --oversubscribe`
// with 1, 2 and 3 ranks the results are those of one process, byte for byte (wall times
// aside); a rank killed mid-comparison ends the job naming it, and a resumed comparison redoes
// only the runs that had not finished. Skipped, saying why, where gaitforge was built without
// MPI or mpirun is missing.
#include <functional>

#include "cli_harness.h"

namespace {

using std::chrono::seconds;

const fs::path kForelimbStudy = kSource / "studies" / "thesis" / "ch3_single_forelimb.toml";
const fs::path kCompareStudy = kSource / "studies" / "compare" / "two_link.toml";

// The pid of the process of rank `rank` that mpirun (`launcher`) started, or -1.
pid_t rankPid(pid_t launcher, int rank) {
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::istringstream stat(readFile(entry.path() / "stat"));
    std::string pid, comm, state;
    long parent = 0;
    stat >> pid >> comm >> state >> parent;
    if (parent != launcher) continue;
    const std::string environ = readFile(entry.path() / "environ");
    if (environ.find("OMPI_COMM_WORLD_RANK=" + std::to_string(rank) + '\0') != std::string::npos)
      return static_cast<pid_t>(std::stol(name));
  }
  return -1;
}

// True when an executable `program` is in one of PATH's folders (as execvp would find it),
// looked for without a shell.
bool onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::istringstream folders(path != nullptr ? path : "");
  for (std::string folder; std::getline(folders, folder, ':');) {
    const fs::path candidate = fs::path(folder.empty() ? "." : folder) / program;
    std::error_code ignored;
    if (fs::is_regular_file(candidate, ignored) && ::access(candidate.c_str(), X_OK) == 0)
      return true;
  }
  return false;
}

// The two-link study at 300 evaluations in generations of 30.
std::string smallTwoLink() {
  std::string text = readFile(kStudy);
  text = replaceOnce(text, "quick = 1000", "quick = 300");
  return replaceOnce(text, "population = 100", "population = 30");
}

class DistributedTest : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    const Output version = run({"--version"});
    if (version.out.find("with MPI") == std::string::npos)
      GTEST_SKIP() << "gaitforge was built without MPI (" << version.out << ")";
    if (!onPath("mpirun"))
      GTEST_SKIP() << "mpirun is not installed (Debian: openmpi-bin)";
    // Open MPI refuses to start as root without these; CI machines often run as root.
    ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
    // A single machine: no network transport to look for.
    ::setenv("OMPI_MCA_btl", "self,vader", 1);
  }

  std::vector<std::string> mpirun(int ranks, const std::vector<std::string>& args) const {
    std::vector<std::string> words = {"mpirun", "--oversubscribe", "-np", std::to_string(ranks),
                                      GAITFORGE_BIN};
    words.insert(words.end(), args.begin(), args.end());
    return words;
  }

  // The two-link comparison at 2 seeds and 100 evaluations per run: 14 short runs.
  fs::path smallComparison() {
    std::string text = readFile(kCompareStudy);
    text = replaceOnce(text, "seeds = [1, 2, 3, 4, 5]", "seeds = [1, 2]");
    text = replaceOnce(text, "quick = 500", "quick = 100");
    return writeStudy(text);
  }

  // The first study of `study` at 1, 2 and 3 ranks gives one process's files.
  void expectSameRunForAnyRanks(const fs::path& study, const std::string& run_folder) {
    const std::vector<std::string> args = {"run", study.string(), "--seed", "1", "--budget",
                                           "quick", "--threads", "1", "--out"};
    auto with_out = [&](std::vector<std::string> a, const fs::path& out) {
      a.push_back(out.string());
      return a;
    };
    const Output alone = run(with_out(args, dir_ / "alone"));
    ASSERT_EQ(alone.status, 0) << alone.err;
    const std::string reference = withoutWallTimes(dir_ / "alone" / run_folder);
    for (const int ranks : {1, 2, 3}) {
      const fs::path out = dir_ / ("np" + std::to_string(ranks));
      const Output spread = runCommand(mpirun(ranks, with_out(args, out)));
      ASSERT_EQ(spread.status, 0) << spread.err;
      EXPECT_EQ(withoutWallTimes(out / run_folder), reference) << ranks << " ranks";
    }
  }

  // A two-link run over 2 ranks, interrupted by `interrupt` (given mpirun's pid) after 2
  // generations: the stopped run keeps its checkpoint, and a resume ends with the files of an
  // uninterrupted one-process run.
  void expectStoppedRunResumes(const std::function<void(pid_t)>& interrupt) {
    const fs::path study = writeStudy(smallTwoLink());
    std::vector<std::string> args = {"run", study.string(), "--seed", "1", "--budget", "quick",
                                     "--threads", "1", "--out"};
    std::vector<std::string> alone_args = args;
    alone_args.push_back((dir_ / "alone").string());
    const Output alone = run(alone_args);
    ASSERT_EQ(alone.status, 0) << alone.err;
    args.push_back(out().string());
    startCommand(mpirun(2, args));
    ASSERT_TRUE(waitForStderr("gen   2", seconds(60))) << readFile(errPath());
    interrupt(child_);
    ASSERT_TRUE(waitForExit(seconds(30)).has_value()) << "the job did not end after Ctrl-C";
    const fs::path folder = out() / "spring" / "ga" / "seed-1";
    ASSERT_TRUE(fs::exists(folder / "checkpoint.journal")) << readFile(errPath());
    EXPECT_EQ(json::parse(readFile(folder / "best.json"))["stopped_early"], true);

    args.push_back("--resume");
    const Output resumed = runCommand(mpirun(2, args));
    ASSERT_EQ(resumed.status, 0) << resumed.err;
    EXPECT_NE(resumed.err.find("resuming"), std::string::npos) << resumed.err;
    EXPECT_EQ(withoutWallTimes(folder),
              withoutWallTimes(dir_ / "alone" / "spring" / "ga" / "seed-1"));
  }
};

TEST_F(DistributedTest, VersionSaysMpiIsIn) {
  EXPECT_NE(run({"--version"}).out.find("with MPI"), std::string::npos);
}

TEST_F(DistributedTest, TwoLinkRunIsTheSameOnOneTwoAndThreeRanks) {
  expectSameRunForAnyRanks(writeStudy(smallTwoLink()), "spring/ga/seed-1");
}

TEST_F(DistributedTest, CtrlCOnMpirunKeepsTheStoppedRunWhichResumesToTheSameFiles) {
  expectStoppedRunResumes([](pid_t launcher) { ::kill(launcher, SIGINT); });
}

TEST_F(DistributedTest, SingleForelimbRunIsTheSameOnOneTwoAndThreeRanks) {
  expectSameRunForAnyRanks(kForelimbStudy, "standing/ga/seed-1");
}

TEST_F(DistributedTest, ComparisonOverThreeRanksGivesTheOneProcessTables) {
  const fs::path study = smallComparison();
  const Output alone = run({"compare", study.string(), "--out", (dir_ / "alone").string(),
                            "--budget", "quick", "--jobs", "1"});
  ASSERT_EQ(alone.status, 0) << alone.err;
  const Output spread =
      runCommand(mpirun(3, {"compare", study.string(), "--out", (dir_ / "np3").string(),
                            "--budget", "quick", "--jobs", "1"}));
  ASSERT_EQ(spread.status, 0) << spread.err;
  EXPECT_NE(spread.err.find("3 ranks"), std::string::npos) << spread.err;
  EXPECT_EQ(withoutWallColumn(readFile(dir_ / "np3" / "comparison.csv")),
            withoutWallColumn(readFile(dir_ / "alone" / "comparison.csv")));
  EXPECT_EQ(readFile(dir_ / "np3" / "convergence.csv"),
            readFile(dir_ / "alone" / "convergence.csv"));
  EXPECT_EQ(readCsv(dir_ / "np3" / "comparison.csv").rows.size(), 14u);
}

TEST_F(DistributedTest, AKilledRankEndsTheJobAndAResumeRedoesOnlyTheUnfinishedRuns) {
  const fs::path study = smallComparison();
  const Output reference = run({"compare", study.string(), "--out", (dir_ / "alone").string(),
                                "--budget", "quick", "--jobs", "2"});
  ASSERT_EQ(reference.status, 0) << reference.err;

  const std::vector<std::string> args = {"compare", study.string(), "--out", out().string(),
                                         "--budget", "quick", "--jobs", "1"};
  startCommand(mpirun(3, args));
  ASSERT_TRUE(waitForStderr("(4/14 runs)", seconds(120))) << readFile(errPath());
  const pid_t victim = rankPid(child_, 1);
  ASSERT_GT(victim, 0) << "rank 1's process not found";
  ::kill(victim, SIGKILL);
  const std::optional<int> status = waitForExit(seconds(60));
  ASSERT_TRUE(status.has_value());
  EXPECT_NE(*status, 0);
  const std::string killed_err = readFile(errPath());
  EXPECT_NE(killed_err.find("rank 1"), std::string::npos) << killed_err;

  // What survived: finished runs (best.json, no checkpoint, not stopped).
  int finished = 0;
  for (const auto& entry : fs::recursive_directory_iterator(out())) {
    if (entry.path().filename() != "best.json") continue;
    const fs::path run_folder = entry.path().parent_path();
    if (fs::exists(run_folder / "checkpoint.journal")) continue;
    if (json::parse(readFile(entry.path()))["stopped_early"] == true) continue;
    ++finished;
  }
  ASSERT_GE(finished, 4);
  ASSERT_LT(finished, 14) << "the kill came too late to test anything";

  const Output resumed = runCommand(mpirun(3, [&] {
    auto a = args;
    a.push_back("--resume");
    return a;
  }()));
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(count(resumed.err, "kept from an earlier run"), finished) << resumed.err;
  // Runs run again print a progress line of their own; kept runs do not.
  EXPECT_EQ(count(resumed.err, " runs)\n"), 14 - finished) << resumed.err;
  EXPECT_EQ(withoutWallColumn(readFile(out() / "comparison.csv")),
            withoutWallColumn(readFile(dir_ / "alone" / "comparison.csv")));
  EXPECT_EQ(readFile(out() / "convergence.csv"), readFile(dir_ / "alone" / "convergence.csv"));
}

TEST_F(DistributedTest, CtrlCOnAnotherRankAloneStopsTheRunAsRankZerosWould) {
  // Rank 0 never sees a signal: the cut evaluations of rank 1 must not be journaled as
  // outcomes, so the run is stopped and resumes whole.
  expectStoppedRunResumes([](pid_t launcher) {
    const pid_t other = rankPid(launcher, 1);
    ASSERT_GT(other, 0) << "rank 1's process not found";
    ::kill(other, SIGINT);
  });
}

// Paths mean the same on every rank (issue 38): a study and a results folder named relative to
// the folder the job starts in. Rank 0 wrote its tables through the relative path while its own
// simbody-cmaes run had made c-cmaes's scratch folder the process's working folder, and the
// job aborted after a few runs ("cannot write two/...: No such file or directory").
TEST_F(DistributedTest, ARelativeResultsFolderGivesTheOneProcessTables) {
  // Copied into the test folder, which the relative paths below start from.
  writeFile(dir_ / "sphere.toml", readFile(kSource / "tests" / "data" / "studies" /
                                           "ga_beside_simbody_cmaes.toml"));
  const Output alone = run({"compare", (dir_ / "sphere.toml").string(), "--out",
                            (dir_ / "alone").string(), "--budget", "quick", "--jobs", "1"});
  ASSERT_EQ(alone.status, 0) << alone.err;
  const fs::path started_in = fs::current_path();
  fs::current_path(dir_);
  const Output spread = runCommand(
      mpirun(2, {"compare", "sphere.toml", "--out", "two", "--budget", "quick", "--jobs", "2"}));
  fs::current_path(started_in);
  ASSERT_EQ(spread.status, 0) << spread.err;
  EXPECT_EQ(readCsv(dir_ / "two" / "comparison.csv").rows.size(), 8u);
  EXPECT_EQ(withoutWallColumn(readFile(dir_ / "two" / "comparison.csv")),
            withoutWallColumn(readFile(dir_ / "alone" / "comparison.csv")));
  EXPECT_EQ(readFile(dir_ / "two" / "convergence.csv"),
            readFile(dir_ / "alone" / "convergence.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "two" / "summary.md"));
}

TEST_F(DistributedTest, OtherCommandsAreRefusedOnceUnderMpirun) {
  const Output refused = runCommand(mpirun(2, {"catalog"}));
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_EQ(count(refused.err, "only run and compare spread over"), 1) << refused.err;
  EXPECT_TRUE(refused.out.empty()) << refused.out;
}

}  // namespace
