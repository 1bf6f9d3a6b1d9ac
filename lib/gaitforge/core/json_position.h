#pragma once
// Where a value of a JSON text is. nlohmann's documents keep no positions, so a reader that
// refuses a value after parsing (run/handover.cpp) finds its line and column in the text
// afterwards, to point at it as the study parser points at a TOML node.
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace gaitforge {

struct TextPosition {
  int line = 1;    // 1-based
  int column = 1;  // 1-based, in bytes
};

// The position in `text`, a JSON text that nlohmann parsed, of the value at `pointer`: for an
// object's member, where its key starts; of a key written twice, the last (the one nlohmann
// keeps). Where `pointer` leads to nothing (a missing key, an index past the end), the position
// of the deepest value on its way: the object that lacks the key. Reads the text once, in
// constant memory, only when there is something to report.
TextPosition jsonPosition(const std::string& text, const nlohmann::json::json_pointer& pointer);

// The position of byte `offset` (0-based) of `text`: where nlohmann's parse_error::byte points.
TextPosition positionOfByte(const std::string& text, std::size_t offset);

}  // namespace gaitforge
