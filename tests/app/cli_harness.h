#pragma once
// The command-line tests' harness: the gaitforge binary run in a fresh temporary folder per
// test (removed afterwards), in the foreground or the background, with its output captured;
// study files written and broken from the thesis two-link study. Included by each
// tests/app/*_test.cpp; the anonymous namespace gives each its own copy.
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kSource = GAITFORGE_SOURCE_DIR;
const fs::path kStudy = kSource / "studies" / "thesis" / "ch2_two_link.toml";

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// `text` with its one occurrence of `from` replaced by `to`; a study file that no longer holds
// `from` exactly once means the test needs updating, which is reported as a failure.
std::string replaceOnce(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  const bool once = at != std::string::npos && text.find(from, at + 1) == std::string::npos;
  EXPECT_TRUE(once) << "the study file should hold '" << from << "' exactly once";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// 1-based line of the first occurrence of `needle` in `text`, 0 when absent.
int lineOf(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  if (at == std::string::npos) return 0;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

int count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

// True when a "valid ...: a, b, c" list in `message` names `choice`.
bool listsChoice(const std::string& message, const std::string& choice) {
  return std::regex_search(message, std::regex("valid [a-z ]+: ([A-Za-z0-9_-]+, )*" + choice +
                                               "(,|$|\\n| |\\))"));
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  std::size_t column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << "no column " << name;
    return static_cast<std::size_t>(it - header.begin());
  }
  std::vector<double> numbers(const std::string& name) const {
    const std::size_t c = column(name);
    std::vector<double> values;
    for (const auto& row : rows) values.push_back(c < row.size() ? std::stod(row[c]) : NAN);
    return values;
  }
};

Csv readCsv(const fs::path& path) {
  Csv csv;
  std::istringstream in(readFile(path));
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream cells_in(line);
    for (std::string cell; std::getline(cells_in, cell, ',');) cells.push_back(cell);
    if (first) csv.header = cells;
    else csv.rows.push_back(cells);
    first = false;
  }
  return csv;
}

// A run folder's files as a run that was never stopped, on any number of threads or MPI ranks,
// would write them, without the wall times (best.json's wall_seconds line, history.csv's wall_s
// column); a missing file fails the test.
std::string withoutWallTimes(const fs::path& folder) {
  std::string all;
  for (const char* file :
       {"best.json", "history.csv", "improvements.csv", "timeseries.csv", "study.toml"}) {
    EXPECT_TRUE(fs::exists(folder / file)) << "missing " << (folder / file);
    std::istringstream in(readFile(folder / file));
    all += std::string("== ") + file + "\n";
    for (std::string line; std::getline(in, line);) {
      if (line.find("\"wall_seconds\"") != std::string::npos) continue;
      if (std::string(file) == "history.csv") line = line.substr(0, line.rfind(','));
      all += line + "\n";
    }
  }
  return all;
}

// comparison.csv without its wall-time column (wall_s, the seventh).
std::string withoutWallColumn(const std::string& csv) {
  std::istringstream in(csv);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream cells_in(line);
    for (std::string cell; std::getline(cells_in, cell, ',');) cells.push_back(cell);
    if (cells.size() > 6) cells.erase(cells.begin() + 6);
    for (const auto& cell : cells) out += cell + ",";
    out += "\n";
  }
  return out;
}

struct Output {
  int status = -1;  // the exit status, or -1 when the program did not exit normally
  std::string out;
  std::string err;
};

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "gaitforge-cli-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }

  void TearDown() override {
    if (child_ > 0) {  // a background run left behind by a failed test
      ::kill(child_, SIGKILL);
      ::waitpid(child_, nullptr, 0);
    }
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  // Runs gaitforge with `args`, its stdout and stderr captured to files in the test folder.
  Output run(const std::vector<std::string>& args) {
    std::vector<std::string> words = {GAITFORGE_BIN};
    words.insert(words.end(), args.begin(), args.end());
    return runCommand(words);
  }

  // Runs the program words[0] (searched on PATH) with the other words as its arguments, output
  // captured as by run(): for gaitforge under a launcher such as mpirun. No shell: the words
  // reach the program as they are, whatever characters they hold.
  Output runCommand(const std::vector<std::string>& words) {
    const pid_t pid = spawn(words);
    int raw = 0;
    while (pid > 0 && ::waitpid(pid, &raw, 0) < 0 && errno == EINTR) {
    }
    Output output;
    output.status = pid > 0 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    output.out = readFile(outPath());
    output.err = readFile(errPath());
    return output;
  }

  // Starts gaitforge with `args` in the background, output captured as by run().
  void start(const std::vector<std::string>& args) {
    std::vector<std::string> words = {GAITFORGE_BIN};
    words.insert(words.end(), args.begin(), args.end());
    startCommand(words);
  }

  // Starts the program words[0] (searched on PATH) in the background, as start() does.
  void startCommand(const std::vector<std::string>& words) {
    child_ = spawn(words);
    ASSERT_GT(child_, 0);
  }

  // Forks and executes words[0] (searched on PATH) with stdout and stderr to outPath() and
  // errPath(); the pid, or -1 when fork failed. Exit status 127: it could not be executed.
  pid_t spawn(std::vector<std::string> words) {
    std::vector<char*> argv;
    for (auto& word : words) argv.push_back(word.data());
    argv.push_back(nullptr);
    const std::string out = outPath(), err = errPath();
    // Emptied here, not only in the child: a waitForStderr() right after start() must not read
    // an earlier run's output.
    writeFile(out, "");
    writeFile(err, "");
    const pid_t pid = ::fork();
    if (pid == 0) {
      const int out_fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err_fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (out_fd < 0 || err_fd < 0 || ::dup2(out_fd, 1) < 0 || ::dup2(err_fd, 2) < 0) _exit(127);
      ::execvp(argv[0], argv.data());
      _exit(127);
    }
    return pid;
  }

  // The exit status of the background run once it has ended, or nullopt after `timeout`.
  std::optional<int> waitForExit(std::chrono::seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      int raw = 0;
      const pid_t done = ::waitpid(child_, &raw, WNOHANG);
      if (done == child_) {
        child_ = -1;
        return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return std::nullopt;
  }

  // Waits until the background run's stderr holds `text`; false on timeout or if it exited.
  bool waitForStderr(const std::string& text, std::chrono::seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      if (readFile(errPath()).find(text) != std::string::npos) return true;
      if (::waitpid(child_, nullptr, WNOHANG) == child_) {
        child_ = -1;
        return false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
  }

  fs::path writeStudy(const std::string& text) {
    const fs::path path = dir_ / "study.toml";
    writeFile(path, text);
    return path;
  }

  // The study `text` must be refused with exit status 2 before anything is written, with a
  // message at file:line that names every one of `words` and lists every one of `choices`.
  void expectRefused(const std::string& text, int line, const std::vector<std::string>& words,
                     const std::vector<std::string>& choices = {}) {
    ASSERT_GT(line, 0) << "the test could not find the offending line";
    const fs::path study = writeStudy(text);
    const Output result =
        run({"run", study.string(), "--out", out().string(), "--seed", "1", "--threads", "1"});
    EXPECT_EQ(result.status, 2) << result.err;
    EXPECT_NE(result.err.find(study.string() + ":" + std::to_string(line) + ":"),
              std::string::npos)
        << "expected " << study.string() << ":" << line << " in: " << result.err;
    for (const auto& word : words) EXPECT_NE(result.err.find(word), std::string::npos)
        << "expected '" << word << "' in: " << result.err;
    for (const auto& choice : choices) EXPECT_TRUE(listsChoice(result.err, choice))
        << "expected the valid choices to list '" << choice << "' in: " << result.err;
    EXPECT_FALSE(fs::exists(out())) << "bad input must not create the results folder";
  }

  fs::path out() const { return dir_ / "out"; }
  fs::path outPath() const { return dir_ / "stdout.txt"; }
  fs::path errPath() const { return dir_ / "stderr.txt"; }

  fs::path dir_;
  pid_t child_ = -1;
};

}  // namespace
