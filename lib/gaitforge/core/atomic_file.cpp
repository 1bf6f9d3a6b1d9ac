#include "gaitforge/core/atomic_file.h"

#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <unistd.h>

#include "gaitforge/core/error.h"
#include "gaitforge/core/results_root.h"

namespace gaitforge {

namespace {

constexpr const char* kTemporaryPrefix = ".gaitforge-tmp.";

}  // namespace

std::string temporaryNameFor(const std::string& name) {
  return kTemporaryPrefix + std::to_string(::getpid()) + "." + name;
}

std::optional<pid_t> temporaryOwner(const std::string& name) {
  const std::string prefix = kTemporaryPrefix;
  if (name.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
  std::size_t at = prefix.size();
  long long pid = 0;
  for (; at < name.size() && name[at] >= '0' && name[at] <= '9'; ++at) {
    pid = 10 * pid + (name[at] - '0');
    if (pid > INT_MAX) return std::nullopt;
  }
  // Digits, a dot, and the target's name.
  if (at == prefix.size() || at + 1 >= name.size() || name[at] != '.' || pid == 0)
    return std::nullopt;
  return static_cast<pid_t>(pid);
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  const std::filesystem::path target(path);
  const std::string name = target.filename().string();
  GF_CHECK(!name.empty() && name != "." && name != "..", "cannot write " << path
                                                                         << ": not a file name");
  const std::string folder_path = target.parent_path().string();
  const FileDescriptor folder = openFolderForWriting(folder_path, path);
  const std::string temp_name = temporaryNameFor(name);
  const std::string temp = (target.parent_path() / temp_name).string();
  constexpr int kFlags = O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC;
  int fd = ::openat(folder.get(), temp_name.c_str(), kFlags, 0644);
  if (fd < 0 && errno == EEXIST) {
    // Left by an earlier process that had our id and was killed (or a link placed there): the
    // name is ours, so what it holds goes, unfollowed, and the temporary is made anew.
    ::unlinkat(folder.get(), temp_name.c_str(), 0);
    fd = ::openat(folder.get(), temp_name.c_str(), kFlags, 0644);
  }
  GF_CHECK(fd >= 0, "cannot create " << temp << ": " << std::strerror(errno));
  FileDescriptor file(fd);
  auto fail = [&](const std::string& what, int err) {
    ::unlinkat(folder.get(), temp_name.c_str(), 0);
    throw Error("cannot write " + what + ": " + std::strerror(err));
  };
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(file.get(), content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;  // Ctrl-C arrived mid-write: keep writing
      fail(temp, errno);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(file.get()) != 0) fail(path, errno);
  // renameat replaces a link at `name` (or a file of the user's there) instead of writing
  // through it; a folder there makes it fail.
  if (::renameat(folder.get(), temp_name.c_str(), folder.get(), name.c_str()) != 0)
    fail(path, errno);
}

}  // namespace gaitforge
