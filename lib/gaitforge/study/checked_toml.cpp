#include "gaitforge/study/checked_toml.h"

#include <cmath>
#include <locale>
#include <sstream>
#include <string_view>

#include "gaitforge/core/error.h"

namespace gaitforge::study {

bool isNameChar(char c) {
  // Explicit ASCII ranges: std::isalnum depends on the locale, and phase names become folders.
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-';
}

bool isBareKey(const std::string& key) {
  if (key.empty()) return false;
  for (char c : key) {
    if (!isNameChar(c)) return false;
  }
  return true;
}

bool sameFolderName(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
  for (std::size_t i = 0; i < a.size(); ++i)
    if (lower(a[i]) != lower(b[i])) return false;
  return true;
}

std::string child(const std::string& path, const std::string& key) {
  std::string written = key;
  if (!isBareKey(key)) {
    std::string inner;
    for (char c : key) {
      if (c == '"' || c == '\\') inner += '\\';
      inner += c;
    }
    written = "\"" + escapeControls(inner) + "\"";
  }
  return path.empty() ? written : path + "." + written;
}

std::string item(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

std::string typeName(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "nothing";
  }
}

// Every refusal of a study or trials file passes here: the names and keys its message quotes
// come from the file, so control characters in them are shown escaped (one line, nothing a
// terminal would act on).
void CheckedToml::fail(const toml::source_region& where, const std::string& message) const {
  throw InputError(file_, static_cast<int>(where.begin.line),
                   static_cast<int>(where.begin.column), escapeControls(message));
}
void CheckedToml::fail(const toml::node& node, const std::string& message) const {
  fail(node.source(), message);
}

SourceLocation CheckedToml::locate(const toml::node& node) const {
  return {file_, static_cast<int>(node.source().begin.line),
          static_cast<int>(node.source().begin.column)};
}

void CheckedToml::checkKeys(const toml::table& table, const std::string& path,
                            const std::string& where, const std::vector<std::string>& valid,
                            const std::string& listing) const {
  const toml::key* first = nullptr;
  for (auto&& [key, value] : table) {
    (void)value;
    bool known = false;
    for (const auto& name : valid) known = known || key.str() == name;
    if (known) continue;
    const auto& at = key.source().begin;
    if (first == nullptr || at.line < first->source().begin.line ||
        (at.line == first->source().begin.line && at.column < first->source().begin.column)) {
      first = &key;
    }
  }
  if (first != nullptr) {
    fail(first->source(), "unknown key " + child(path, std::string(first->str())) + " " +
                              where +
                              (listing.empty() ? "; valid keys: " + joinNames(valid) : listing));
  }
}

const toml::node& CheckedToml::required(const toml::table& table, const std::string& path,
                                        const std::string& key, const std::string& where,
                                        const std::string& hint) const {
  const toml::node* node = table.get(key);
  if (node == nullptr) {
    fail(table, "missing required key " + child(path, key) + " " + where + hint);
  }
  return *node;
}

std::string CheckedToml::asString(const toml::node& node, const std::string& path) const {
  if (!node.is_string()) fail(node, path + " must be a string, got " + typeName(node));
  return node.as_string()->get();
}

double CheckedToml::asNumber(const toml::node& node, const std::string& path) const {
  if (node.is_integer()) return static_cast<double>(node.as_integer()->get());
  if (!node.is_floating_point()) {
    fail(node, path + " must be a number, got " + typeName(node));
  }
  const double value = node.as_floating_point()->get();
  if (!std::isfinite(value)) {
    fail(node, path + " must be a finite number, got " + formatNumber(value));
  }
  return value;
}

std::int64_t CheckedToml::asInteger(const toml::node& node, const std::string& path) const {
  if (node.is_integer()) return node.as_integer()->get();
  if (!node.is_floating_point()) {
    fail(node, path + " must be an integer, got " + typeName(node));
  }
  const double value = node.as_floating_point()->get();
  // 2^63 is exact in a double; everything in [-2^63, 2^63) converts without overflow.
  constexpr double kLimit = 9223372036854775808.0;
  if (!std::isfinite(value) || std::floor(value) != value || value < -kLimit ||
      value >= kLimit) {
    fail(node, path + " must be an integer, got " + formatNumber(value));
  }
  return static_cast<std::int64_t>(value);
}

const toml::table& CheckedToml::asTable(const toml::node& node, const std::string& path) const {
  if (!node.is_table()) fail(node, path + " must be a table, got " + typeName(node));
  return *node.as_table();
}

const toml::array& CheckedToml::asArray(const toml::node& node, const std::string& path) const {
  if (!node.is_array()) fail(node, path + " must be an array, got " + typeName(node));
  return *node.as_array();
}

std::vector<const toml::table*> CheckedToml::asTables(const toml::node& node,
                                                      const std::string& path,
                                                      const std::string& header) const {
  if (!node.is_array()) {
    fail(node, path + " must be an array of tables (written " + header + "), got " +
                   typeName(node));
  }
  std::vector<const toml::table*> tables;
  const toml::array& array = *node.as_array();
  for (std::size_t i = 0; i < array.size(); ++i) {
    const toml::node& element = *array.get(i);
    if (!element.is_table()) {
      fail(element, item(path, i) + " must be a table, got " + typeName(element));
    }
    tables.push_back(element.as_table());
  }
  return tables;
}

toml::table parseToml(const std::string& text, const std::string& file_name) {
  try {
    return toml::parse(std::string_view(text), std::string_view(file_name));
  } catch (const toml::parse_error& error) {
    const auto& begin = error.source().begin;
    throw InputError(file_name, static_cast<int>(begin.line), static_cast<int>(begin.column),
                     std::string(error.description()));
  }
}

}  // namespace gaitforge::study
