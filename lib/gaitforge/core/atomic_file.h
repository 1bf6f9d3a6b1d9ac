#pragma once
// Results are written whole or not at all: the text goes to a temporary file in the same
// folder, which is flushed and then renamed over the target. A run killed half-way leaves the
// previous file (or none), never half of one.
#include <string>

namespace gaitforge {

// Throws gaitforge::Error when the file cannot be written.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace gaitforge
