#pragma once
// Checked access to a parsed TOML document: every value read through CheckedToml is of the
// type asked for, or an InputError is thrown at the node's file, line and column, saying what
// was expected and what was found. Knows nothing about studies: parser.cpp reads the study
// format on top of it.
#include <cstdint>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "gaitforge/core/text_format.h"
#include "gaitforge/study/study.h"

namespace gaitforge::study {

// Messages here format numbers and name lists as everywhere else (core/text_format.h).
using ::gaitforge::escapeControls;
using ::gaitforge::formatNumber;
using ::gaitforge::joinNames;
// ASCII letters, digits, '_' and '-': the characters of a TOML bare key (and of phase names,
// which become folders).
bool isNameChar(char c);
bool isBareKey(const std::string& key);
// Whether two folder names are one folder on every file system results folders travel to:
// equal but for ASCII case (macOS's and Windows's file systems ignore case by default).
bool sameFolderName(const std::string& a, const std::string& b);
// The path of a key below `path`, written as in TOML, so that a quoted key such as "a.b"
// stays one key: child("phase[0]", "gene") is "phase[0].gene". Control characters in a key
// are shown escaped (escapeControls), so that a message stays one line.
std::string child(const std::string& path, const std::string& key);
// The path of an array element: item("study.seeds", 2) is "study.seeds[2]".
std::string item(const std::string& path, std::size_t index);
// `text` parsed as TOML; a syntax error is an InputError at its file, line and column.
toml::table parseToml(const std::string& text, const std::string& file_name);

// "a table", "an integer", ...: the kind of node, for messages.
std::string typeName(const toml::node& node);

class CheckedToml {
 public:
  explicit CheckedToml(std::string file) : file_(std::move(file)) {}

 protected:
  [[noreturn]] void fail(const toml::source_region& where, const std::string& message) const;
  [[noreturn]] void fail(const toml::node& node, const std::string& message) const;
  SourceLocation locate(const toml::node& node) const;

  // A misspelt key would otherwise be silently ignored and its default used: refuse it. The
  // first unknown key in the file is reported (the table itself is ordered by name). listing
  // replaces the default "; valid keys: ..." where the keys are better named otherwise.
  void checkKeys(const toml::table& table, const std::string& path, const std::string& where,
                 const std::vector<std::string>& valid, const std::string& listing = "") const;
  const toml::node& required(const toml::table& table, const std::string& path,
                             const std::string& key, const std::string& where,
                             const std::string& hint = "") const;

  std::string asString(const toml::node& node, const std::string& path) const;
  // Integers are numbers too: "duration = 6" means 6 seconds. Non-finite numbers are refused.
  double asNumber(const toml::node& node, const std::string& path) const;
  // A float without a fraction (500.0) is accepted as the integer it names; 2.5 is refused.
  std::int64_t asInteger(const toml::node& node, const std::string& path) const;
  const toml::table& asTable(const toml::node& node, const std::string& path) const;
  const toml::array& asArray(const toml::node& node, const std::string& path) const;
  // [[header]] sections, or an array of inline tables, which TOML treats alike.
  std::vector<const toml::table*> asTables(const toml::node& node, const std::string& path,
                                           const std::string& header) const;

 private:
  std::string file_;
};

}  // namespace gaitforge::study
