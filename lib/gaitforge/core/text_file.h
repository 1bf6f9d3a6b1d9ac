#pragma once
// Reading a whole file, the one way gaitforge does it (study files, hand-overs, best.json,
// CSV tables), so every unreadable file gets the same clear error.
#include <string>

namespace gaitforge {

// A file's whole content, bytes as they are. Throws InputError(path, 0, 0, "cannot read
// <what>: <reason>") when it cannot be opened or read. A directory opens on Linux and fails
// only on the read (EISDIR), which is why the read is checked too.
std::string readTextFile(const std::string& path, const std::string& what = "file");

}  // namespace gaitforge
