// Programs started without a shell (core/subprocess.h): arguments and the working folder reach
// the program as they are, whatever characters they hold, and a stop flag ends it promptly.
#include "gaitforge/core/subprocess.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <set>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <unistd.h>

#include "gaitforge/core/error.h"

namespace gaitforge {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Text a shell would act on: quotes, separators, substitutions, a newline, non-ASCII.
const std::vector<std::string> kHostile = {
    "x';touch PWNED;'x", "a b \"c\" $(touch PWNED-dollar)", "`touch PWNED-bq`",
    "semi;colon && amp | pipe > redirect", "new\nline", "\xC3\xBCnic\xC3\xB6" "de \xE2\x98\x83",
    "*", "-n"};

class Subprocess : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gaitforge-subprocess-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Files named PWNED* anywhere under the test folder: a command that ran.
  std::vector<std::string> marks() const {
    std::vector<std::string> found;
    for (const auto& entry : fs::recursive_directory_iterator(dir_))
      if (entry.path().filename().string().rfind("PWNED", 0) == 0)
        found.push_back(entry.path().string());
    return found;
  }
  fs::path dir_;
};

TEST_F(Subprocess, ArgumentsReachTheProgramAsTheyAre) {
  std::vector<std::string> argv = {"printf", "[%s]"};
  argv.insert(argv.end(), kHostile.begin(), kHostile.end());
  const ProgramResult result = runProgram(argv, {dir_, nullptr});
  ASSERT_TRUE(result.succeeded()) << result.output;
  std::string expected;
  for (const auto& word : kHostile) expected += "[" + word + "]";
  EXPECT_EQ(result.output, expected);
  EXPECT_TRUE(marks().empty());
}

TEST_F(Subprocess, TheWorkingFolderIsEnteredWhateverItsName) {
  for (const auto& name : kHostile) {
    const fs::path folder = dir_ / name;
    fs::create_directories(folder);
    const ProgramResult result = runProgram({"pwd"}, {folder, nullptr});
    ASSERT_TRUE(result.succeeded()) << name << ": " << result.output;
    EXPECT_EQ(result.output, fs::canonical(folder).string() + "\n") << name;
  }
  EXPECT_TRUE(marks().empty());
  EXPECT_THROW(runProgram({"pwd"}, {dir_ / "absent", nullptr}), Error);
}

TEST_F(Subprocess, StatusAndBothOutputsAreCaptured) {
  const ProgramResult failed = runProgram({"ls", (dir_ / "absent").string()});
  EXPECT_TRUE(failed.started);
  EXPECT_EQ(failed.exit_status, 2);
  EXPECT_NE(failed.output.find("absent"), std::string::npos) << "stderr not captured";
  EXPECT_FALSE(failed.succeeded());
  // stdin is /dev/null: cat ends at once instead of waiting for the test's terminal.
  const ProgramResult cat = runProgram({"cat"});
  EXPECT_TRUE(cat.succeeded());
  EXPECT_EQ(cat.output, "");
}

TEST_F(Subprocess, AMissingProgramIsAResultNotACrash) {
  const ProgramResult result = runProgram({"gaitforge-no-such-program"});
  EXPECT_FALSE(result.started);
  EXPECT_EQ(result.start_error, ENOENT);
}

TEST_F(Subprocess, OutputBeyondTheBoundIsReadButNotKept) {
  // 4 MB through the pipe: the program is not blocked on a full pipe, the result is bounded.
  const ProgramResult result = runProgram({"head", "-c", "4000000", "/dev/zero"});
  EXPECT_TRUE(result.succeeded());
  EXPECT_EQ(result.output.size(), ProgramResult::kMaxOutput);
}

TEST_F(Subprocess, OurDescriptorsDoNotReachTheProgram) {
  const int ours = ::open(dir_.c_str(), O_RDONLY);  // not close-on-exec, on purpose
  ASSERT_GE(ours, 3);
  const ProgramResult result = runProgram({"ls", "/proc/self/fd"});
  ::close(ours);
  ASSERT_TRUE(result.succeeded()) << result.output;
  std::set<std::string> fds;
  std::istringstream lines(result.output);
  for (std::string line; std::getline(lines, line);) fds.insert(line);
  // 0 to 2, and the one ls opened to list the folder.
  EXPECT_EQ(fds, (std::set<std::string>{"0", "1", "2", "3"})) << result.output;
}

TEST_F(Subprocess, TheStopFlagEndsTheProgramWithinASecond) {
  std::atomic<bool> stop{false};
  Clock::time_point raised;
  std::thread later([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    raised = Clock::now();
    stop = true;
  });
  const ProgramResult result = runProgram({"sleep", "30"}, {{}, &stop});
  later.join();
  // From the moment the flag was raised: a loaded machine may oversleep the 200 ms.
  const double seconds = std::chrono::duration<double>(Clock::now() - raised).count();
  EXPECT_TRUE(result.stopped);
  EXPECT_EQ(result.signal, SIGTERM);
  EXPECT_LT(seconds, 1.3);
  EXPECT_FALSE(result.succeeded());
}

TEST_F(Subprocess, AProgramThatIgnoresSigtermIsKilled) {
  // A program that ignores SIGTERM: sleep with SIGTERM ignored, as an ignored signal stays
  // ignored across exec (the shell here is the program under test, not a way to start one).
  // The flag is raised once the shell has set its trap (it then writes `ready`), not after a
  // guess at how long that takes on a loaded machine.
  std::atomic<bool> stop{false};
  Clock::time_point raised;
  const fs::path ready = dir_ / "ready";
  std::thread later([&] {
    for (int i = 0; i < 1000 && !fs::exists(ready); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    raised = Clock::now();
    stop = true;
  });
  const ProgramResult result =
      runProgram({"sh", "-c", "trap '' TERM; : > ready; exec sleep 30"}, {dir_, &stop});
  later.join();
  const double seconds = std::chrono::duration<double>(Clock::now() - raised).count();
  EXPECT_TRUE(result.stopped);
  EXPECT_EQ(result.signal, SIGKILL);
  EXPECT_LT(seconds, 2.0);
}

}  // namespace
}  // namespace gaitforge
