#pragma once
// Starting another program (gnuplot) without a shell. The program and its arguments are an
// argument vector handed to the kernel as it is, and the working folder is entered by the child
// itself, so a folder name or an argument is never read as shell syntax: quotes, `;`, `$()`,
// backquotes and newlines in them are only characters of a name.
#include <atomic>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <sys/types.h>

namespace gaitforge {

struct ProgramOptions {
  std::filesystem::path folder;             // the program's working folder; empty: ours
  const std::atomic<bool>* stop = nullptr;  // once set, the program is ended (nullptr: never)
};

struct ProgramResult {
  bool started = false;   // false: it could not be started (start_error says why)
  int start_error = 0;    // errno of the failed start; ENOENT: no such program on PATH
  bool stopped = false;   // `stop` was set: the program was ended (SIGTERM, then SIGKILL)
  int exit_status = -1;   // its exit status when it exited, else -1
  int signal = 0;         // the signal that ended it, else 0
  std::string output;     // its stdout and stderr as they came, the first kMaxOutput bytes

  static constexpr std::size_t kMaxOutput = 64 * 1024;
  bool succeeded() const { return started && !stopped && exit_status == 0; }
};

// Runs `argv` (argv[0] searched on PATH when it has no '/') with stdin from /dev/null and
// stdout and stderr captured, and waits for it to end. When `stop` is set it is sent SIGTERM
// and, if still running 0.5 s later, SIGKILL: the call returns within about a second of the
// flag. None of our other file descriptors reach it. Throws Error when `options.folder` is
// not a folder or the pipe cannot be made; a program that cannot be started is a result
// (started = false), not an exception, so that its caller can say what to install.
ProgramResult runProgram(const std::vector<std::string>& argv, const ProgramOptions& options = {});

// Whether process `pid` exists (ours or another user's): what tells a leftover a killed run
// left, named by its process id, from a file or folder of a run still at work.
bool processAlive(pid_t pid);

}  // namespace gaitforge
