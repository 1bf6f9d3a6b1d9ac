#pragma once
// A results folder claimed before the first evaluation, so that no run does its work and then
// finds it cannot keep it: the folder is created, opened as the root of every write below it
// (core/results_root.h: no link inside it is followed), locked against a second gaitforge run,
// and test-written; temporary files that killed runs left are removed. The lock is an flock()
// on OUT/.gaitforge.lock, which names the holding process; the kernel releases it when the
// process ends, however it ends, so a killed run leaves no lock behind.
#include <optional>
#include <string>

#include "gaitforge/core/results_root.h"

namespace gaitforge {

class ResultsFolder {
 public:
  // Throws InputError, naming the folder and why, when it is "" or cannot be created, locked
  // or written, or its lock file is a symbolic link or has other names (hard links), whose
  // target the lock's note would overwrite; nothing is run then.
  explicit ResultsFolder(const std::string& path);
  ~ResultsFolder();
  ResultsFolder(const ResultsFolder&) = delete;
  ResultsFolder& operator=(const ResultsFolder&) = delete;

  const std::string& path() const { return path_; }
  // Leftover temporary files removed when the folder was claimed.
  int removedTemporaries() const { return removed_; }

 private:
  std::string path_;
  std::optional<ResultsRoot> root_;
  int lock_fd_ = -1;
  int removed_ = 0;
};

}  // namespace gaitforge
