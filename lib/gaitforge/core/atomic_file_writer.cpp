#include "gaitforge/core/atomic_file_writer.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <unistd.h>

#include "gaitforge/core/error.h"

namespace gaitforge {

namespace {
constexpr std::size_t kBufferBytes = std::size_t(1) << 16;
}  // namespace

AtomicFileWriter::AtomicFileWriter(std::string path) : path_(std::move(path)) {
  const std::filesystem::path target(path_);
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
  temp_ = (target.parent_path() /
           (".gaitforge-tmp." + std::to_string(::getpid()) + "." + target.filename().string()))
              .string();
  fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  GF_CHECK(fd_ >= 0, "cannot create " << temp_ << ": " << std::strerror(errno));
  buffer_.reserve(kBufferBytes);
}

AtomicFileWriter::~AtomicFileWriter() {
  if (fd_ < 0) return;
  ::close(fd_);
  ::unlink(temp_.c_str());
}

void AtomicFileWriter::write(std::string_view text) {
  buffer_.append(text);
  if (buffer_.size() >= kBufferBytes) flush();
}

void AtomicFileWriter::flush() {
  std::size_t written = 0;
  while (written < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + written, buffer_.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;  // Ctrl-C arrived mid-write: keep writing
      throw Error("cannot write " + temp_ + ": " + std::strerror(errno));
    }
    written += static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

void AtomicFileWriter::commit() {
  GF_CHECK(fd_ >= 0, "AtomicFileWriter: " << path_ << " committed twice");
  flush();
  const bool synced = ::fsync(fd_) == 0;
  const int sync_error = errno;
  ::close(fd_);
  fd_ = -1;
  if (!synced || std::rename(temp_.c_str(), path_.c_str()) != 0) {
    const int err = synced ? errno : sync_error;
    ::unlink(temp_.c_str());
    throw Error("cannot write " + path_ + ": " + std::strerror(err));
  }
}

}  // namespace gaitforge
