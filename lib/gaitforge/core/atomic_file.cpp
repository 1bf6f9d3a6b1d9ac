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

namespace {
constexpr std::size_t kBufferBytes = std::size_t(1) << 16;
}  // namespace

AtomicFileWriter::AtomicFileWriter(std::string path) : path_(std::move(path)) {
  const std::filesystem::path target(path_);
  name_ = target.filename().string();
  GF_CHECK(!name_.empty() && name_ != "." && name_ != "..",
           "cannot write " << path_ << ": not a file name");
  folder_ = openFolderForWriting(target.parent_path().string(), path_);
  temp_name_ = temporaryNameFor(name_);
  constexpr int kFlags = O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC;
  int fd = ::openat(folder_.get(), temp_name_.c_str(), kFlags, 0644);
  if (fd < 0 && errno == EEXIST) {
    // Left by an earlier process that had our id and was killed (or a link placed there): the
    // name is ours, so what it holds goes, unfollowed, and the temporary is made anew.
    ::unlinkat(folder_.get(), temp_name_.c_str(), 0);
    fd = ::openat(folder_.get(), temp_name_.c_str(), kFlags, 0644);
  }
  GF_CHECK(fd >= 0, "cannot create " << (target.parent_path() / temp_name_).string() << ": "
                                     << std::strerror(errno));
  file_ = FileDescriptor(fd);
}

AtomicFileWriter::~AtomicFileWriter() {
  if (!committed_ && folder_.valid()) ::unlinkat(folder_.get(), temp_name_.c_str(), 0);
}

void AtomicFileWriter::fail(const std::string& what, int err) {
  file_ = FileDescriptor();
  ::unlinkat(folder_.get(), temp_name_.c_str(), 0);
  committed_ = true;  // nothing left to remove
  throw Error("cannot write " + what + ": " + std::strerror(err));
}

void AtomicFileWriter::write(std::string_view text) {
  GF_CHECK(!committed_, "AtomicFileWriter: " << path_ << " written after its commit");
  buffer_.append(text);
  if (buffer_.size() >= kBufferBytes) flush();
}

void AtomicFileWriter::flush() {
  std::size_t written = 0;
  while (written < buffer_.size()) {
    const ssize_t n = ::write(file_.get(), buffer_.data() + written, buffer_.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;  // Ctrl-C arrived mid-write: keep writing
      fail(path_, errno);
    }
    written += static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

void AtomicFileWriter::commit() {
  GF_CHECK(!committed_, "AtomicFileWriter: " << path_ << " committed twice");
  flush();
  if (::fsync(file_.get()) != 0) fail(path_, errno);
  file_ = FileDescriptor();
  // renameat replaces a link at the name (or a file of the user's there) instead of writing
  // through it; a folder there makes it fail.
  if (::renameat(folder_.get(), temp_name_.c_str(), folder_.get(), name_.c_str()) != 0)
    fail(path_, errno);
  committed_ = true;
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  AtomicFileWriter writer(path);
  writer.write(content);
  writer.commit();
}

}  // namespace gaitforge
