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

#include "gaitforge/study/trial_spec.h"

namespace gaitforge::study {

std::vector<TrialSpec> readTrialsFile(const std::string& path);
std::vector<TrialSpec> parseTrialsText(const std::string& text, const std::string& file_name);

}  // namespace gaitforge::study
