#include "gaitforge/report/result_folders.h"

#include <system_error>

namespace gaitforge {

std::vector<std::filesystem::path> resultFolders(const std::filesystem::path& root) {
  namespace fs = std::filesystem;
  std::vector<fs::path> folders;
  std::error_code error;
  for (auto it = fs::recursive_directory_iterator(root, error);
       !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
    if (!it->is_directory(error)) continue;
    if (it->path().filename().string().rfind('.', 0) == 0) it.disable_recursion_pending();
    else folders.push_back(it->path());
  }
  return folders;
}

}  // namespace gaitforge
