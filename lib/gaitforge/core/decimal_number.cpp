#include "gaitforge/core/decimal_number.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>

namespace gaitforge {

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// The length of the run of digits at `at`.
std::size_t digitsAt(std::string_view text, std::size_t at) {
  std::size_t n = 0;
  while (at + n < text.size() && isDigit(text[at + n])) ++n;
  return n;
}

// True when the whole of `text` is in the decimal grammar of parseDecimal.
bool isDecimal(std::string_view text) {
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  const std::size_t whole = digitsAt(text, i);
  i += whole;
  std::size_t fraction = 0;
  if (i < text.size() && text[i] == '.') {
    fraction = digitsAt(text, i + 1);
    i += 1 + fraction;
  }
  if (whole == 0 && fraction == 0) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    const std::size_t exponent = digitsAt(text, i);
    if (exponent == 0) return false;
    i += exponent;
  }
  return i == text.size();
}

// `text` quoted for a message: a cell or argument may be long or hold control characters.
std::string quoted(std::string_view text) {
  constexpr std::size_t kShown = 24;
  std::string out = "'";
  for (std::size_t i = 0; i < text.size() && i < kShown; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f) {
      static const char* hex = "0123456789abcdef";
      out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  out += "'";
  if (text.size() > kShown) out += "... (" + std::to_string(text.size()) + " characters)";
  return out;
}

}  // namespace

std::optional<double> parseDecimal(std::string_view text, std::string* problem) {
  if (!isDecimal(text)) {
    if (problem) *problem = quoted(text) + " is not " + kDecimalForm;
    return std::nullopt;
  }
  // from_chars reads the grammar exactly (no locale) but takes no '+'.
  const std::string_view digits = text.front() == '+' ? text.substr(1) : text;
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range) {
    // Too large or too small: strtod tells which (infinity, or 0 and the subnormals).
    value = std::strtod(std::string(digits).c_str(), nullptr);
  } else if (error != std::errc() || end != digits.data() + digits.size()) {
    if (problem) *problem = quoted(text) + " is not " + kDecimalForm;
    return std::nullopt;
  }
  if (!std::isfinite(value)) {
    if (problem) *problem = quoted(text) + " is beyond a double's range (about -1.8e308 to 1.8e308)";
    return std::nullopt;
  }
  return value;
}

}  // namespace gaitforge
