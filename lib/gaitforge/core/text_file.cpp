#include "gaitforge/core/text_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <sys/stat.h>

#include "gaitforge/core/error.h"

namespace gaitforge {

std::string readTextFile(const std::string& path, const std::string& what,
                         std::size_t max_bytes) {
  // Checked before opening: opening a FIFO blocks until someone writes to it.
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0) {
    if (S_ISDIR(info.st_mode))
      throw InputError(path, 0, 0, "cannot read " + what + ": " + std::strerror(EISDIR));
    if (!S_ISREG(info.st_mode))
      throw InputError(path, 0, 0, "cannot read " + what + ": not a regular file");
    if (static_cast<std::size_t>(info.st_size) > max_bytes)
      throw InputError(path, 0, 0,
                       "cannot read " + what + ": " + std::to_string(info.st_size) +
                           " bytes, more than the " + std::to_string(max_bytes) +
                           " accepted for it");
  }
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr)
    throw InputError(path, 0, 0, "cannot read " + what + ": " + std::strerror(errno));
  std::string text;
  char buffer[65536];
  std::size_t count = 0;
  while ((count = std::fread(buffer, 1, sizeof buffer, file)) > 0) {
    text.append(buffer, count);
    if (text.size() > max_bytes) break;  // it grew since stat()
  }
  const bool failed = std::ferror(file) != 0;
  const int read_errno = errno;
  std::fclose(file);
  if (failed)
    throw InputError(path, 0, 0, "cannot read " + what + ": " + std::strerror(read_errno));
  if (text.size() > max_bytes)
    throw InputError(path, 0, 0, "cannot read " + what + ": larger than the " +
                                     std::to_string(max_bytes) + " bytes accepted for it");
  return text;
}

}  // namespace gaitforge
