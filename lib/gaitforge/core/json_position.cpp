#include "gaitforge/core/json_position.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string_view>
#include <vector>

namespace gaitforge {

namespace {

// A cursor over a JSON text that counts lines and columns as it goes. The text is valid JSON
// (nlohmann parsed it), so the scanner checks nothing; it only never reads past the end.
class Scanner {
 public:
  struct Mark {
    std::size_t at;
    TextPosition position;
  };

  explicit Scanner(const std::string& text) : text_(text) {}

  Mark mark() const { return {at_, position_}; }
  void reset(const Mark& mark) {
    at_ = mark.at;
    position_ = mark.position;
  }
  char peek() const { return at_ < text_.size() ? text_[at_] : '\0'; }
  bool atEnd() const { return at_ >= text_.size(); }

  void advance() {
    if (atEnd()) return;
    if (text_[at_] == '\n') {
      ++position_.line;
      position_.column = 1;
    } else {
      ++position_.column;
    }
    ++at_;
  }

  void skipSpace() {
    while (!atEnd() && std::string_view(" \t\n\r").find(peek()) != std::string_view::npos)
      advance();
  }

  // After a value: past a ',' (true) or at the container's end (false).
  bool nextItem() {
    skipSpace();
    if (peek() != ',') return false;
    advance();
    skipSpace();
    return true;
  }

  // The string that starts here, its escapes decoded as nlohmann decodes them, so that a key
  // written with \u escapes compares equal to the key it names.
  std::string readString() {
    std::string out;
    advance();  // the opening quote
    while (!atEnd() && peek() != '"') {
      if (peek() != '\\') {
        out += peek();
        advance();
        continue;
      }
      advance();
      const char escaped = peek();
      advance();
      switch (escaped) {
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned code = hex4();
          // A surrogate pair is one code point.
          if (code >= 0xD800 && code <= 0xDBFF && peek() == '\\') {
            const Mark before = mark();
            advance();
            if (peek() == 'u') {
              advance();
              const unsigned low = hex4();
              if (low >= 0xDC00 && low <= 0xDFFF)
                code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
              else reset(before);
            } else {
              reset(before);
            }
          }
          appendUtf8(out, code);
          break;
        }
        default: out += escaped;  // " \ /
      }
    }
    advance();  // the closing quote
    return out;
  }

  void skipString() {
    advance();
    while (!atEnd() && peek() != '"') {
      if (peek() == '\\') advance();
      advance();
    }
    advance();
  }

  // Past the value that starts here, however deep, in constant memory.
  void skipValue() {
    if (peek() == '"') {
      skipString();
      return;
    }
    if (peek() == '{' || peek() == '[') {
      long depth = 0;
      do {
        const char c = peek();
        if (c == '"') {
          skipString();
          continue;
        }
        if (c == '{' || c == '[') ++depth;
        if (c == '}' || c == ']') --depth;
        advance();
      } while (depth > 0 && !atEnd());
      return;
    }
    while (!atEnd() && std::string_view(",]} \t\n\r").find(peek()) == std::string_view::npos)
      advance();
  }

 private:
  unsigned hex4() {
    unsigned value = 0;
    for (int i = 0; i < 4 && !atEnd(); ++i) {
      const char c = peek();
      advance();
      value *= 16;
      if (c >= '0' && c <= '9') value += static_cast<unsigned>(c - '0');
      else if (c >= 'a' && c <= 'f') value += static_cast<unsigned>(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F') value += static_cast<unsigned>(c - 'A' + 10);
    }
    return value;
  }

  static void appendUtf8(std::string& out, unsigned code) {
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xC0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xE0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  const std::string& text_;
  std::size_t at_ = 0;
  TextPosition position_;
};

// An array index as a JSON pointer writes it: decimal digits, no sign, no leading zero.
std::optional<std::size_t> indexOf(const std::string& token) {
  if (token.empty() || token.size() > 18 ||
      !std::all_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; }) ||
      (token.size() > 1 && token[0] == '0'))
    return std::nullopt;
  return std::stoull(token);
}

}  // namespace

TextPosition jsonPosition(const std::string& text, const nlohmann::json::json_pointer& pointer) {
  std::vector<std::string> tokens;
  for (nlohmann::json::json_pointer p = pointer; !p.empty(); p.pop_back())
    tokens.push_back(p.back());
  std::reverse(tokens.begin(), tokens.end());

  Scanner scan(text);
  scan.skipSpace();
  TextPosition found = scan.mark().position;
  // Down the pointer's path only; every value beside it is skipped whole.
  for (const std::string& token : tokens) {
    if (scan.peek() == '{') {
      scan.advance();
      scan.skipSpace();
      std::optional<Scanner::Mark> key, value;
      while (scan.peek() == '"') {
        const Scanner::Mark key_at = scan.mark();
        const std::string name = scan.readString();
        scan.skipSpace();
        scan.advance();  // ':'
        scan.skipSpace();
        if (name == token) {
          key = key_at;
          value = scan.mark();
        }
        scan.skipValue();
        if (!scan.nextItem()) break;
      }
      if (!key) return found;
      found = key->position;
      scan.reset(*value);
    } else if (scan.peek() == '[') {
      const std::optional<std::size_t> index = indexOf(token);
      if (!index) return found;
      scan.advance();
      scan.skipSpace();
      bool there = false;
      for (std::size_t i = 0; !scan.atEnd() && scan.peek() != ']'; ++i) {
        if (i == *index) {
          there = true;
          break;
        }
        scan.skipValue();
        if (!scan.nextItem()) break;
      }
      if (!there) return found;
      found = scan.mark().position;
    } else {
      return found;
    }
  }
  return found;
}

TextPosition positionOfByte(const std::string& text, std::size_t offset) {
  TextPosition position;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++position.line;
      position.column = 1;
    } else {
      ++position.column;
    }
  }
  return position;
}

}  // namespace gaitforge
