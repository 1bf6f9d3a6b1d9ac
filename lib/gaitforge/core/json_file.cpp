#include "gaitforge/core/json_file.h"

#include <string_view>

#include "gaitforge/core/decimal_number.h"
#include "gaitforge/core/error.h"
#include "gaitforge/core/json_position.h"
#include "gaitforge/core/text_file.h"

namespace gaitforge {

namespace {

// Every number of `text` read as a double: the first beyond a double's range is refused at its
// line and column. Outside strings a JSON number is the only token holding a digit or '-', so
// a scan that skips strings finds each one.
void refuseNumbersBeyondRange(const std::string& text, const std::string& where) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {
      for (++i; i < text.size() && text[i] != '"'; ++i)
        if (text[i] == '\\') ++i;  // an escaped character, perhaps a quote
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      std::size_t end = i;
      while (end < text.size() && std::string_view("+-.eE0123456789").find(text[end]) !=
                                      std::string_view::npos)
        ++end;
      std::string problem;
      if (!parseDecimal(std::string_view(text).substr(i, end - i), &problem)) {
        const TextPosition at = positionOfByte(text, i);
        throw InputError(where, at.line, at.column, problem);
      }
      i = end - 1;
    }
  }
}

}  // namespace

nlohmann::json parseJsonText(const std::string& text, const std::string& where) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const TextPosition at = positionOfByte(text, e.byte > 0 ? e.byte - 1 : 0);
    throw InputError(where, at.line, at.column, std::string("not valid JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {
    // The parser refuses a number beyond a double's range itself (out_of_range.406), but
    // names neither its line nor its column, and quotes it whole however long it is.
    refuseNumbersBeyondRange(text, where);
    throw InputError(where + ": not valid JSON: " + e.what());
  }
}

nlohmann::json readJsonFile(const std::string& path, const std::string& what) {
  return parseJsonText(readTextFile(path, what), path);
}

}  // namespace gaitforge
