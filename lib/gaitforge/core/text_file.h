#pragma once
// Reading a whole file, the one way gaitforge does it (study files, hand-overs, best.json,
// CSV tables), so every unreadable file gets the same clear error.
#include <cstddef>
#include <string>

namespace gaitforge {

// Larger inputs are refused: a results table of 1 GiB is far beyond any study's (a 20 s,
// 1 kHz recording of the quadruped is about 50 MB).
constexpr std::size_t kMaxInputBytes = std::size_t(1) << 30;

// A file's whole content, bytes as they are. Throws InputError(path, 0, 0, "cannot read
// <what>: <reason>") when it cannot be opened or read, is not a regular file (a device such as
// /dev/zero would be read forever, a FIFO would block) or is larger than max_bytes. A
// directory opens on Linux and fails only on the read (EISDIR), which is why the read is
// checked too.
std::string readTextFile(const std::string& path, const std::string& what = "file",
                         std::size_t max_bytes = kMaxInputBytes);

}  // namespace gaitforge
