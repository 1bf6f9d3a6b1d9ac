#pragma once
// A results folder claimed before the first evaluation, so that no run does its work and then
// finds it cannot keep it: the folder is created, locked against a second gaitforge run, and
// test-written; temporary files a killed run left (name.tmp.PID, core/atomic_file.h) are
// removed. The lock is an flock() on OUT/.gaitforge.lock, which names the holding process; the
// kernel releases it when the process ends, however it ends, so a killed run leaves no lock
// behind.
#include <string>

namespace gaitforge {

class ResultsFolder {
 public:
  // Throws InputError, naming the folder and why, when it is "" or cannot be created, locked
  // or written; nothing is run then.
  explicit ResultsFolder(const std::string& path);
  ~ResultsFolder();
  ResultsFolder(const ResultsFolder&) = delete;
  ResultsFolder& operator=(const ResultsFolder&) = delete;

  const std::string& path() const { return path_; }
  // Leftover temporary files removed when the folder was claimed.
  int removedTemporaries() const { return removed_; }

 private:
  std::string path_;
  int lock_fd_ = -1;
  int removed_ = 0;
};

}  // namespace gaitforge
