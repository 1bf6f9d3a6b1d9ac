#include "gaitforge/run/results_folder.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <regex>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "gaitforge/core/error.h"

namespace gaitforge {

namespace fs = std::filesystem;

namespace {

constexpr const char* kLockName = ".gaitforge.lock";

std::string readAll(int fd) {
  std::string text;
  char buffer[256];
  ::lseek(fd, 0, SEEK_SET);
  for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;) text.append(buffer, n);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

}  // namespace

ResultsFolder::ResultsFolder(const std::string& path) : path_(path) {
  if (path.empty()) throw InputError("--out: the results folder must be named (got \"\")");
  std::error_code error;
  fs::create_directories(path, error);
  if (error || !fs::is_directory(path))
    throw InputError("--out " + path + ": cannot create the results folder" +
                     (error ? ": " + error.message() : ": a file of that name is in the way"));

  const std::string lock = (fs::path(path) / kLockName).string();
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0)
    throw InputError("--out " + path + ": cannot write in the results folder: " +
                     std::strerror(errno));
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const std::string holder = readAll(lock_fd_);
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw InputError("--out " + path + ": another gaitforge run is writing there (" +
                     (holder.empty() ? std::string("lock file ") + lock : holder) +
                     "); wait for it to end or choose another folder");
  }
  // The holder's name, for the message a second run gets; the probe of the folder's writability.
  const std::string me = "process " + std::to_string(::getpid());
  if (::ftruncate(lock_fd_, 0) != 0 || ::pwrite(lock_fd_, me.data(), me.size(), 0) < 0 ||
      ::fsync(lock_fd_) != 0) {
    const int err = errno;
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw InputError("--out " + path + ": cannot write in the results folder: " +
                     std::strerror(err));
  }

  // Holding the lock, no other gaitforge writes here: every temporary file is a leftover.
  static const std::regex temporary(R"(.+\.tmp\.[0-9]+)");
  for (auto it = fs::recursive_directory_iterator(path, error);
       !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
    if (it->is_regular_file(error) && std::regex_match(it->path().filename().string(), temporary))
      if (fs::remove(it->path(), error)) ++removed_;
  }
}

ResultsFolder::~ResultsFolder() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the flock; the file stays, harmlessly
}

}  // namespace gaitforge
