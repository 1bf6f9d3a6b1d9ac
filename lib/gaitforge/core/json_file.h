#pragma once
// A whole JSON file read and parsed (best.json, handover.json).
#include <string>

#include <nlohmann/json.hpp>

namespace gaitforge {

// Throws InputError naming `path` when it cannot be read ("cannot read <what>: ...") or is not
// valid JSON.
nlohmann::json readJsonFile(const std::string& path, const std::string& what);

}  // namespace gaitforge
