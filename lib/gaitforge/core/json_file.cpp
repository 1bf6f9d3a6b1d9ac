#include "gaitforge/core/json_file.h"

#include "gaitforge/core/error.h"
#include "gaitforge/core/text_file.h"

namespace gaitforge {

nlohmann::json readJsonFile(const std::string& path, const std::string& what) {
  const std::string text = readTextFile(path, what);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
}

}  // namespace gaitforge
