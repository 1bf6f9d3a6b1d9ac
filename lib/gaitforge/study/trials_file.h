#pragma once
// A trials file: the robustness trials a gait is replayed under (study/trial_spec.h), one
// [[trial]] table each, with a `name` and any of the trial's keys:
//
//   [[trial]]
//   name = "push_forward_0.3"
//   push_forward = 0.3
//
// Read whole and checked before anything runs: an unknown key, a value of the wrong type or
// out of range, a missing or repeated name is an InputError at its file, line and column,
// naming the valid keys.
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "gaitforge/study/checked_toml.h"
#include "gaitforge/study/settings_reader.h"
#include "gaitforge/study/trial_spec.h"

namespace gaitforge::study {

// The [[trial]] tables at `node` (key path `path`), as a trials file or a study's
// [[phase.trial]] holds them; throws InputError at the first mistake.
class TrialTablesReader : private CheckedToml {
 public:
  explicit TrialTablesReader(const std::string& file) : CheckedToml(file), settings_(file) {}
  std::vector<TrialSpec> read(const toml::node& node, const std::string& path,
                              const std::string& header) const;

 private:
  SettingsReader settings_;
};

std::vector<TrialSpec> readTrialsFile(const std::string& path);
std::vector<TrialSpec> parseTrialsText(const std::string& text, const std::string& file_name);

}  // namespace gaitforge::study
