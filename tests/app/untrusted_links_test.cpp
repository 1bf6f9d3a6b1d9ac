// Results folders from elsewhere (issue 38): a symbolic link inside one, at the lock, at a run
// folder, at the export folder or at the folder of stale runs, carries no write out of it, and
// a run's clean-up leaves the user's own files alone. Each test failed on the code before
// (5f9e2a7): it wrote, moved or truncated through the link, or deleted the user's files.
#include "cli_harness.h"

namespace {

class UntrustedLinksTest : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    fs::create_directories(elsewhere());
    writeFile(elsewhere() / "precious.txt", "the user's own file\n");
  }

  // The two-link study cut to 40 evaluations of one seed: a run of a second or two; with the
  // cmaes optimizer beside the GA when `cmaes`, without the GA when not `ga`.
  fs::path smallStudy(bool ga = true, bool cmaes = false) {
    std::string text = readFile(kStudy);
    text = replaceOnce(text, "seeds = [1, 2, 3]", "seeds = [1]");
    text = replaceOnce(text, "quick = 1000", "quick = 40");
    text = replaceOnce(text, "population = 100", "population = 10");
    if (!ga) text = text.substr(0, text.find("[[optimizer]]"));
    if (cmaes) text += "\n[[optimizer]]\nname = \"cmaes\"\npopulation = 10\n";
    return writeStudy(text);
  }

  // What lies outside the results folder, where every link of these tests points.
  fs::path elsewhere() const { return dir_ / "elsewhere"; }
  std::vector<std::string> elsewhereNames() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(elsewhere()))
      names.push_back(fs::relative(entry.path(), elsewhere()).string());
    std::sort(names.begin(), names.end());
    return names;
  }
  void expectElsewhereUntouched() const {
    EXPECT_EQ(elsewhereNames(), std::vector<std::string>{"precious.txt"});
    EXPECT_EQ(readFile(elsewhere() / "precious.txt"), "the user's own file\n");
  }

  // `err` says `path` is a symbolic link it will not follow.
  static void expectRefusalNaming(const Output& result, const fs::path& path) {
    EXPECT_NE(result.err.find(path.string() + " is a symbolic link"), std::string::npos)
        << result.err;
  }
};

TEST_F(UntrustedLinksTest, ALockFileLinkedOutIsRefusedAndItsTargetKept) {
  fs::create_directories(out());
  fs::create_symlink(elsewhere() / "precious.txt", out() / ".gaitforge.lock");
  const Output result = run({"run", kStudy.string(), "--out", out().string(), "--seed", "1",
                             "--budget", "quick", "--threads", "1"});
  EXPECT_EQ(result.status, 2) << result.err;
  expectRefusalNaming(result, out() / ".gaitforge.lock");
  expectElsewhereUntouched();
  EXPECT_FALSE(fs::exists(out() / "spring"));
}

TEST_F(UntrustedLinksTest, ARunFolderLinkedOutIsRefusedAndNothingIsWrittenThroughIt) {
  fs::create_directories(out() / "spring" / "ga");
  fs::create_symlink(elsewhere(), out() / "spring" / "ga" / "seed-1");
  const Output result = run({"run", kStudy.string(), "--out", out().string(), "--seed", "1",
                             "--budget", "quick", "--threads", "1"});
  EXPECT_EQ(result.status, 1) << result.err;
  expectRefusalNaming(result, out() / "spring" / "ga" / "seed-1");
  expectElsewhereUntouched();
}

TEST_F(UntrustedLinksTest, AnExportFolderLinkedOutIsRefused) {
  ASSERT_EQ(run({"run", smallStudy().string(), "--out", out().string(), "--seed", "1",
                 "--threads", "1"})
                .status,
            0);
  fs::create_symlink(elsewhere(), out() / "export");
  const Output result = run({"export", out().string()});
  EXPECT_EQ(result.status, 1) << result.err;
  expectRefusalNaming(result, out() / "export");
  expectElsewhereUntouched();
}

// compare moves the runs a study no longer has into OUT/.stale/: through a link there, the
// run folder would leave the results, and what lay at its place elsewhere would be deleted.
TEST_F(UntrustedLinksTest, AStaleRunsFolderLinkedOutIsRefusedAndTheRunStays) {
  const fs::path study = smallStudy(true, true);
  ASSERT_EQ(run({"compare", study.string(), "--out", out().string(), "--jobs", "1"}).status, 0);
  fs::create_symlink(elsewhere(), out() / ".stale");
  fs::create_directories(elsewhere() / "spring" / "ga" / "seed-1");
  writeFile(elsewhere() / "spring" / "ga" / "seed-1" / "notes.txt", "mine\n");
  smallStudy(false, true);  // the GA removed from the study
  const Output result = run({"compare", study.string(), "--out", out().string(), "--jobs", "1"});
  EXPECT_EQ(result.status, 1) << result.err;
  expectRefusalNaming(result, out() / ".stale");
  EXPECT_TRUE(fs::exists(out() / "spring" / "ga" / "seed-1" / "best.json"));
  EXPECT_EQ(readFile(elsewhere() / "spring" / "ga" / "seed-1" / "notes.txt"), "mine\n");
  EXPECT_FALSE(fs::exists(elsewhere() / "spring" / "ga" / "seed-1" / "best.json"));
}

// Named like the temporaries of earlier versions (NAME.tmp.DIGITS), which a run's start used
// to delete anywhere in the folder.
TEST_F(UntrustedLinksTest, UserFilesNamedLikeTemporariesSurviveARun) {
  fs::create_directories(out() / "notes");
  writeFile(out() / "notes" / "draft.tmp.2024", "chapter 3\n");
  writeFile(out() / "data.tmp.1", "1,2,3\n");
  const Output result = run({"run", smallStudy().string(), "--out", out().string(), "--seed", "1",
                             "--threads", "1"});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(readFile(out() / "notes" / "draft.tmp.2024"), "chapter 3\n");
  EXPECT_EQ(readFile(out() / "data.tmp.1"), "1,2,3\n");
  EXPECT_TRUE(fs::exists(out() / "spring" / "ga" / "seed-1" / "best.json"));
}

}  // namespace

namespace {

// plot and animate draw into every run folder below the one named: a run folder that is a link
// to a run kept elsewhere gets no script, figure or temporary written into it.
TEST_F(UntrustedLinksTest, PlotAndAnimateWriteNothingThroughALinkedRunFolder) {
  ASSERT_EQ(run({"run", smallStudy().string(), "--out", out().string(), "--seed", "1",
                 "--threads", "1"})
                .status,
            0);
  const fs::path linked = out() / "spring" / "ga" / "seed-1";
  const fs::path kept = dir_ / "their-run";
  fs::rename(linked, kept);
  fs::create_symlink(kept, linked);
  auto names = [&] {
    std::vector<std::string> all;
    for (const auto& entry : fs::directory_iterator(kept)) all.push_back(entry.path().filename());
    std::sort(all.begin(), all.end());
    return all;
  };
  const std::vector<std::string> before = names();
  for (const char* command : {"plot", "animate"}) {
    const Output result = run({command, out().string()});
    EXPECT_NE(result.status, 0) << command << ": " << result.err;
    expectRefusalNaming(result, linked);
    EXPECT_EQ(names(), before) << command << " wrote into the linked run folder";
  }
  expectElsewhereUntouched();
}

}  // namespace
