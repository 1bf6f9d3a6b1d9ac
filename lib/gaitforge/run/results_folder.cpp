#include "gaitforge/run/results_folder.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "gaitforge/core/atomic_file.h"
#include "gaitforge/core/error.h"
#include "gaitforge/core/file_descriptor.h"
#include "gaitforge/core/subprocess.h"

namespace gaitforge {

namespace fs = std::filesystem;

namespace {

constexpr const char* kLockName = ".gaitforge.lock";
// Our own tree is OUT/.stale/phase/optimizer/seed-N: a few levels. Folders deeper than this
// (a user's, or a crafted chain meant to exhaust descriptors) are not searched for leftovers.
constexpr int kMaxCleanUpDepth = 16;

std::string readAll(int fd) {
  std::string text;
  char buffer[256];
  ::lseek(fd, 0, SEEK_SET);
  for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;) text.append(buffer, n);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

// Removes the temporaries killed runs left in the folder `folder` and below it; returns how
// many. Which files are ours: the name is the record. A temporary is written only under the
// name core/atomic_file.h gives it (.gaitforge-tmp.<pid>.NAME), a name no user file has by
// accident, and it is a leftover only once the process named in it is gone; a file of that name
// whose process lives (a plot or export running beside this run, which take no lock) is
// another gaitforge's file at work and stays. A list of what we created, kept in the folder,
// would itself be a file a kill can leave half-written, and would prove no more than the
// name does. Links and folders are never ours to remove; links are not followed into.
// Leftovers of versions before this one (NAME.tmp.PID) stay: that pattern is one a user's file
// can have (data.tmp.1), and such a leftover is only a stray file, harmless beside the result.
int removeLeftoverTemporaries(const FileDescriptor& folder, int depth) {
  std::vector<std::string> names;
  try {
    names = entriesOf(folder.get());
  } catch (const Error&) {
    return 0;  // an unreadable folder holds no leftover we could remove anyway
  }
  int removed = 0;
  for (const std::string& name : names) {
    struct stat st {};
    if (::fstatat(folder.get(), name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) continue;
    if (S_ISDIR(st.st_mode)) {
      if (depth >= kMaxCleanUpDepth) continue;
      FileDescriptor below(
          ::openat(folder.get(), name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
      if (below.valid()) removed += removeLeftoverTemporaries(below, depth + 1);
    } else if (S_ISREG(st.st_mode)) {
      const std::optional<pid_t> owner = temporaryOwner(name);
      if (owner && !processAlive(*owner) && ::unlinkat(folder.get(), name.c_str(), 0) == 0)
        ++removed;
    }
  }
  return removed;
}

}  // namespace

ResultsFolder::ResultsFolder(const std::string& path) : path_(path) {
  if (path.empty()) throw InputError("--out: the results folder must be named (got \"\")");
  std::error_code error;
  fs::create_directories(path, error);
  if (error || !fs::is_directory(path))
    throw InputError("--out " + path + ": cannot create the results folder" +
                     (error ? ": " + error.message() : ": a file of that name is in the way"));
  try {
    root_.emplace(path, /*create=*/false);
  } catch (const InputError& e) {
    throw InputError("--out " + e.message());
  }

  // The lock file is opened in the opened folder, not through a link: a .gaitforge.lock that
  // points elsewhere would have its target truncated to the note below.
  const std::string lock = (fs::path(path) / kLockName).string();
  lock_fd_ = ::openat(root_->descriptor(), kLockName, O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC,
                      0644);
  if (lock_fd_ < 0) {
    const int err = errno;
    struct stat st {};
    if (::fstatat(root_->descriptor(), kLockName, &st, AT_SYMLINK_NOFOLLOW) == 0 &&
        S_ISLNK(st.st_mode))
      throw InputError("--out " + path + ": " + lock +
                       " is a symbolic link, and gaitforge follows no link inside a results "
                       "folder; remove it (gaitforge makes its own)");
    throw InputError("--out " + path + ": cannot write in the results folder: " +
                     std::strerror(err));
  }
  struct stat st {};
  if (::fstat(lock_fd_, &st) != 0 || !S_ISREG(st.st_mode) || st.st_nlink != 1) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw InputError("--out " + path + ": " + lock +
                     (S_ISREG(st.st_mode) ? " has other names (hard links), which writing the "
                                            "lock would change too"
                                          : " is not a regular file") +
                     "; remove it (gaitforge makes its own)");
  }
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

  // Holding the lock, no other gaitforge run writes here: leftovers of dead ones can go.
  const int root = ::fcntl(root_->descriptor(), F_DUPFD_CLOEXEC, 0);
  if (root >= 0) removed_ = removeLeftoverTemporaries(FileDescriptor(root), 0);
}

ResultsFolder::~ResultsFolder() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the flock; the file stays, harmlessly
}

}  // namespace gaitforge
