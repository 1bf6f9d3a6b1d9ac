// `run --resume` (issue 23): a run killed or interrupted at any generation and then resumed
// ends with the same files, byte for byte (wall times aside), as a run that was never stopped.
#include "cli_harness.h"

namespace {

using std::chrono::seconds;
using std::chrono::steady_clock;

class ResumeTest : public CliTest {
 protected:
  // The two-link study at 400 evaluations in generations of 40: a few seconds per run.
  fs::path smallStudy(const std::string& extra = "") {
    std::string text = readFile(kStudy);
    text = replaceOnce(text, "quick = 1000", "quick = 400");
    text = replaceOnce(text, "population = 100", "population = 40");
    return writeStudy(text + extra);
  }

  std::vector<std::string> runArgs(const fs::path& study, const fs::path& out) const {
    return {"run", study.string(), "--out", out.string(), "--seed", "1", "--budget", "quick",
            "--threads", "2"};
  }

  fs::path folder() const { return out() / "spring" / "ga" / "seed-1"; }

  // The checkpoint journal of a run of `study` into out() killed (SIGKILL) after 2 generations.
  std::string killedRunJournal(const fs::path& study) {
    start(runArgs(study, out()));
    EXPECT_TRUE(waitForStderr("gen   2", seconds(120))) << readFile(errPath());
    EXPECT_EQ(::kill(child_, SIGKILL), 0);
    EXPECT_TRUE(waitForExit(seconds(30)).has_value());
    return readFile(folder() / "checkpoint.journal");
  }

  std::string reference(const fs::path& study) {
    const Output done = run(runArgs(study, dir_ / "reference"));
    EXPECT_EQ(done.status, 0) << done.err;
    return withoutWallTimes(dir_ / "reference" / "spring" / "ga" / "seed-1");
  }
};

TEST_F(ResumeTest, AKilledRunResumesToTheSameFiles) {
  const fs::path study = smallStudy();
  const std::string expected = reference(study);
  start(runArgs(study, out()));
  ASSERT_TRUE(waitForStderr("gen   3", seconds(120))) << readFile(errPath());
  ASSERT_EQ(::kill(child_, SIGKILL), 0);
  ASSERT_TRUE(waitForExit(seconds(30)).has_value());
  ASSERT_TRUE(fs::exists(folder() / "checkpoint.journal"));
  EXPECT_FALSE(fs::exists(folder() / "best.json"));

  std::vector<std::string> resume = runArgs(study, out());
  resume.push_back("--resume");
  const Output resumed = run(resume);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("resuming: "), std::string::npos) << resumed.err;
  EXPECT_EQ(withoutWallTimes(folder()), expected);
  // A finished run needs no checkpoint.
  EXPECT_FALSE(fs::exists(folder() / "checkpoint.journal"));

  // Resumed once more, the finished run is kept as it is.
  const std::string before = readFile(folder() / "best.json");
  const Output kept = run(resume);
  EXPECT_EQ(kept.status, 0) << kept.err;
  EXPECT_NE(kept.err.find("kept from an earlier run"), std::string::npos) << kept.err;
  EXPECT_EQ(readFile(folder() / "best.json"), before);
}

TEST_F(ResumeTest, AnInterruptedRunKeepsItsCheckpointAndResumesToTheSameFiles) {
  const fs::path study = smallStudy();
  const std::string expected = reference(study);
  start(runArgs(study, out()));
  ASSERT_TRUE(waitForStderr("gen   4", seconds(120))) << readFile(errPath());
  ASSERT_EQ(::kill(child_, SIGINT), 0);
  const auto interrupted = steady_clock::now();
  const std::optional<int> status = waitForExit(seconds(60));
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 130);
  EXPECT_LT(std::chrono::duration<double>(steady_clock::now() - interrupted).count(), 2.0);
  EXPECT_EQ(json::parse(readFile(folder() / "best.json"))["stopped_early"], true);
  ASSERT_TRUE(fs::exists(folder() / "checkpoint.journal"));

  std::vector<std::string> resume = runArgs(study, out());
  resume.push_back("--resume");
  const Output resumed = run(resume);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(withoutWallTimes(folder()), expected);
}

TEST_F(ResumeTest, ACheckpointOfAnotherStudyTextIsRefusedBeforeAnythingRuns) {
  const fs::path study = smallStudy();
  const std::string journal = killedRunJournal(study);

  // The study changed since: its checkpoint is no longer this run's.
  smallStudy("\n# mutation rate to be tuned\n");
  std::vector<std::string> resume = runArgs(study, out());
  resume.push_back("--resume");
  const Output refused = run(resume);
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_NE(refused.err.find((folder() / "checkpoint.journal").string()), std::string::npos)
      << refused.err;
  EXPECT_NE(refused.err.find("it was written for study "), std::string::npos) << refused.err;
  EXPECT_EQ(readFile(folder() / "checkpoint.journal"), journal) << "nothing may be lost";
}

TEST_F(ResumeTest, ACheckpointOfAnotherBuildIsRefusedBeforeAnythingRuns) {
  const fs::path study = smallStudy();
  const std::string journal = killedRunJournal(study);

  // Another build: the same program with one byte more at its end, which runs as before.
  const fs::path other = dir_ / "gaitforge-other-build";
  fs::copy_file(GAITFORGE_BIN, other);
  std::ofstream(other, std::ios::binary | std::ios::app) << '\0';
  fs::permissions(other, fs::perms::owner_exec, fs::perm_options::add);
  std::vector<std::string> resume = runArgs(study, out());
  resume.push_back("--resume");
  resume.insert(resume.begin(), other.string());
  const Output refused = runCommand(resume);
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_NE(refused.err.find("another build of gaitforge"), std::string::npos) << refused.err;
  EXPECT_EQ(readFile(folder() / "checkpoint.journal"), journal) << "nothing may be lost";
}

TEST_F(ResumeTest, AKilledComparisonContinuesItsUnfinishedRunToTheSameTables) {
  // Two optimizers, one seed: the GA's run is cut by the kill, the CMA-ES run has not started.
  std::string text = readFile(smallStudy("\n[[optimizer]]\nname = \"cmaes\"\npopulation = 10\n"));
  text = replaceOnce(text, "seeds = [1, 2, 3]", "seeds = [1]");
  text = replaceOnce(text, "quick = 400", "quick = 200");
  const fs::path study = writeStudy(text);
  auto compareArgs = [&](const fs::path& out) {
    return std::vector<std::string>{"compare", study.string(), "--out", out.string(),
                                    "--budget", "quick", "--jobs", "1"};
  };
  const Output reference = run(compareArgs(dir_ / "reference"));
  ASSERT_EQ(reference.status, 0) << reference.err;

  start(compareArgs(out()));
  const fs::path journal = folder() / "checkpoint.journal";
  const auto deadline = steady_clock::now() + seconds(120);
  while (count(readFile(journal), "\nsum ") < 2 && steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_EQ(::kill(child_, SIGKILL), 0);
  ASSERT_TRUE(waitForExit(seconds(30)).has_value());
  ASSERT_GE(count(readFile(journal), "\nsum "), 2);
  ASSERT_FALSE(fs::exists(out() / "spring" / "cmaes" / "seed-1" / "best.json"));

  std::vector<std::string> resume = compareArgs(out());
  resume.push_back("--resume");
  const Output resumed = run(resume);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("[spring/ga/seed-1] resuming: "), std::string::npos) << resumed.err;
  EXPECT_EQ(withoutWallColumn(readFile(out() / "comparison.csv")),
            withoutWallColumn(readFile(dir_ / "reference" / "comparison.csv")));
  EXPECT_EQ(readFile(out() / "convergence.csv"),
            readFile(dir_ / "reference" / "convergence.csv"));
  EXPECT_EQ(withoutWallTimes(folder()),
            withoutWallTimes(dir_ / "reference" / "spring" / "ga" / "seed-1"));
}

}  // namespace
