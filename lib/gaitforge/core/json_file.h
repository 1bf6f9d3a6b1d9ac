#pragma once
// A whole JSON file read and parsed (best.json, handover.json, evaluation.json).
#include <string>

#include <nlohmann/json.hpp>

namespace gaitforge {

// Throws InputError naming `path` when it cannot be read ("cannot read <what>: ..."), is not
// valid JSON, or holds a number beyond a double's range (1e999) — that one at
// path:line:column. JSON itself has no nan, inf or hex; null is what best.json writes for a
// number it does not have (report/best_run.h).
nlohmann::json readJsonFile(const std::string& path, const std::string& what);

// `text` parsed as JSON, refused as readJsonFile refuses a file's text, at `where`:line:column
// (the place nlohmann's parser stopped, or the number beyond a double's range).
nlohmann::json parseJsonText(const std::string& text, const std::string& where);

}  // namespace gaitforge
