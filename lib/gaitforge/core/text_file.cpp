#include "gaitforge/core/text_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "gaitforge/core/error.h"

namespace gaitforge {

std::string readTextFile(const std::string& path, const std::string& what) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr)
    throw InputError(path, 0, 0, "cannot read " + what + ": " + std::strerror(errno));
  std::string text;
  char buffer[65536];
  std::size_t count = 0;
  while ((count = std::fread(buffer, 1, sizeof buffer, file)) > 0) text.append(buffer, count);
  const bool failed = std::ferror(file) != 0;
  const int read_errno = errno;
  std::fclose(file);
  if (failed)
    throw InputError(path, 0, 0, "cannot read " + what + ": " + std::strerror(read_errno));
  return text;
}

}  // namespace gaitforge
