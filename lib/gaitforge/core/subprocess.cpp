#include "gaitforge/core/subprocess.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "gaitforge/core/error.h"

extern char** environ;

namespace gaitforge {

namespace {

bool stopAsked(const std::atomic<bool>* stop) { return stop != nullptr && stop->load(); }

// A descriptor at 3 or above, close-on-exec: 0 to 2 are the child's stdin, stdout and stderr,
// and one of ours there (when the caller had closed its own) would be overwritten by them.
int aboveStandard(int fd) {
  if (fd >= 3) return fd;
  const int moved = ::fcntl(fd, F_DUPFD_CLOEXEC, 3);
  ::close(fd);
  return moved;
}

// Owns what posix_spawn needs, freed on every path out.
struct SpawnSetup {
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attributes;
  SpawnSetup() {
    posix_spawn_file_actions_init(&actions);
    posix_spawnattr_init(&attributes);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;
};

// `status` is -1 when the program could not be waited for (it was reaped elsewhere).
void record(ProgramResult& result, int status) {
  if (status == -1) return;
  if (WIFEXITED(status)) result.exit_status = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
}

// Waits for `pid` without blocking for longer than `within`; true once it has been reaped (or
// cannot be waited for: then `status` is -1).
bool reapWithin(pid_t pid, std::chrono::milliseconds within, int& status) {
  const auto deadline = std::chrono::steady_clock::now() + within;
  while (true) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) return true;
    if (done < 0 && errno != EINTR) {
      status = -1;
      return true;
    }
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

// SIGTERM, half a second to end, then SIGKILL; reaped either way.
int endProgram(pid_t pid) {
  int status = 0;
  ::kill(pid, SIGTERM);
  if (reapWithin(pid, std::chrono::milliseconds(500), status)) return status;
  ::kill(pid, SIGKILL);
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return status;
}

}  // namespace

ProgramResult runProgram(const std::vector<std::string>& argv, const ProgramOptions& options) {
  GF_CHECK(!argv.empty(), "runProgram: no program given");
  std::error_code error;
  if (!options.folder.empty() && !std::filesystem::is_directory(options.folder, error))
    throw Error("cannot start " + argv[0] + " in " + options.folder.string() + ": not a folder");

  int ends[2];
  GF_CHECK(::pipe2(ends, O_CLOEXEC) == 0, "cannot start " << argv[0] << ": no pipe for its "
                                          "output: " << std::strerror(errno));
  const int read_end = aboveStandard(ends[0]), write_end = aboveStandard(ends[1]);
  GF_CHECK(read_end >= 0 && write_end >= 0, "cannot start " << argv[0] << ": " << std::strerror(errno));

  SpawnSetup setup;
  posix_spawn_file_actions_addopen(&setup.actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&setup.actions, write_end, 1);
  posix_spawn_file_actions_adddup2(&setup.actions, write_end, 2);
  // Our other descriptors (the results folder's lock, open tables) are none of its business.
  posix_spawn_file_actions_addclosefrom_np(&setup.actions, 3);
  if (!options.folder.empty())
    posix_spawn_file_actions_addchdir_np(&setup.actions, options.folder.c_str());
  // Our Ctrl-C handler and any signal we ignore or block are ours, not the program's.
  sigset_t none, reset;
  sigemptyset(&none);
  sigemptyset(&reset);
  for (int s : {SIGINT, SIGTERM, SIGPIPE, SIGHUP}) sigaddset(&reset, s);
  posix_spawnattr_setsigmask(&setup.attributes, &none);
  posix_spawnattr_setsigdefault(&setup.attributes, &reset);
  posix_spawnattr_setflags(&setup.attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);

  std::vector<char*> words;
  for (const std::string& word : argv) words.push_back(const_cast<char*>(word.c_str()));
  words.push_back(nullptr);

  ProgramResult result;
  pid_t pid = -1;
  const int spawned =
      posix_spawnp(&pid, words[0], &setup.actions, &setup.attributes, words.data(), environ);
  ::close(write_end);
  if (spawned != 0) {
    ::close(read_end);
    result.start_error = spawned;
    return result;
  }
  result.started = true;

  // Its output is read as it comes (a full pipe would block it); the flag is looked at every
  // 100 ms at most. A program that has ended is reaped even if something it started still
  // holds the pipe open.
  char buffer[4096];
  bool output_open = true;
  int status = 0;
  while (true) {
    if (stopAsked(options.stop)) {
      result.stopped = true;
      status = endProgram(pid);
      break;
    }
    if (output_open) {
      pollfd ready{read_end, POLLIN, 0};
      const int n = ::poll(&ready, 1, 100);
      if (n > 0) {
        const ssize_t got = ::read(read_end, buffer, sizeof buffer);
        if (got > 0) {
          const std::size_t room = ProgramResult::kMaxOutput - result.output.size();
          result.output.append(buffer, std::min(room, static_cast<std::size_t>(got)));
          continue;
        }
        if (got == 0 || (errno != EINTR && errno != EAGAIN)) output_open = false;
        continue;
      }
      if (n < 0 && errno != EINTR) output_open = false;
      if (n != 0) continue;
    }
    if (reapWithin(pid, std::chrono::milliseconds(output_open ? 0 : 50), status)) break;
  }
  ::close(read_end);
  record(result, status);
  return result;
}

bool processAlive(pid_t pid) { return ::kill(pid, 0) == 0 || errno == EPERM; }

}  // namespace gaitforge
