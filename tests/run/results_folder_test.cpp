// Claiming a results folder that came from elsewhere (issue 38): its lock file is never a way
// out of it, and the clean-up at a run's start removes only our own leftovers. Each test failed
// on the code before (5f9e2a7): the lock's note truncated the linked file, and every file named
// like NAME.tmp.DIGITS was deleted while our own leftovers (.gaitforge-tmp.PID.NAME) stayed.
#include "gaitforge/run/results_folder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "gaitforge/core/error.h"

namespace gaitforge {
namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeAll(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// Above any pid_max Linux allows (at most 2^22): no process has this id.
constexpr const char* kEndedProcess = "999999999";

class ResultsFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "gaitforge-results-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    fs::create_directories(out());
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  fs::path out() const { return dir_ / "out"; }

  fs::path dir_;
};

// A lock file that is a symbolic link, or another name of a file elsewhere (a hard link), is
// refused by name before anything is written, and the file it leads to keeps its text.
TEST_F(ResultsFolderTest, ALockFileThatLeadsOutIsRefusedAndItsTargetKept) {
  const fs::path lock = out() / ".gaitforge.lock";
  const fs::path target = dir_ / "elsewhere.txt";
  for (const bool hard : {false, true}) {
    SCOPED_TRACE(hard ? "hard link" : "symbolic link");
    writeAll(target, "a file of the user's\n");
    fs::remove(lock);
    if (hard) fs::create_hard_link(target, lock);
    else fs::create_symlink(target, lock);
    try {
      const ResultsFolder folder(out().string());
      FAIL() << "claimed a folder whose lock leads out";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(lock.string()), std::string::npos) << message;
      EXPECT_NE(message.find(hard ? "hard links" : "symbolic link"), std::string::npos) << message;
    }
    EXPECT_EQ(readAll(target), "a file of the user's\n");
  }
}

// Files of the user's own named like an older version's temporaries stay; so does a
// temporary of a process that still runs (a plot beside the run) and a link named like ours.
// Our leftover of a process that has ended goes.
TEST_F(ResultsFolderTest, OnlyOurOwnLeftoversOfEndedProcessesAreRemoved) {
  writeAll(out() / "notes" / "draft.tmp.2024", "chapter 3\n");
  writeAll(out() / "data.tmp.1", "1,2,3\n");
  const fs::path run = out() / "spring" / "ga" / "seed-1";
  const fs::path leftover = run / (std::string(".gaitforge-tmp.") + kEndedProcess + ".best.json");
  const fs::path running = run / (".gaitforge-tmp." + std::to_string(::getpid()) + ".fitness.png");
  const fs::path linked = run / (std::string(".gaitforge-tmp.") + kEndedProcess + ".history.csv");
  writeAll(leftover, "{\"fitn");
  writeAll(running, "half an image");
  fs::create_symlink(out() / "data.tmp.1", linked);

  const ResultsFolder folder(out().string());

  EXPECT_EQ(readAll(out() / "notes" / "draft.tmp.2024"), "chapter 3\n");
  EXPECT_EQ(readAll(out() / "data.tmp.1"), "1,2,3\n");
  EXPECT_FALSE(fs::exists(leftover));
  EXPECT_TRUE(fs::exists(running));
  EXPECT_TRUE(fs::is_symlink(linked));
  EXPECT_EQ(folder.removedTemporaries(), 1);
}

}  // namespace
}  // namespace gaitforge
