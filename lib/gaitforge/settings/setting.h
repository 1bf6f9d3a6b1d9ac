#pragma once
// One setting as a study file sees it (key, kind, range or choices, default, unit, help) and
// the values a study gives a whole settings struct. These are plain data with no types of
// their own: the study parser checks a file against them without knowing the structs they
// fill (settings_table.h binds them to a struct's members).
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gaitforge {

// The numbers a number setting accepts: an interval, each end closed or open, either end
// possibly infinite. NaN is never inside.
struct SettingRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  static SettingRange closed(double min, double max) { return {min, max, false, false}; }
  static SettingRange open(double min, double max) { return {min, max, true, true}; }
  // (min, max]
  static SettingRange aboveUpTo(double min, double max) { return {min, max, true, false}; }
  // (min, inf)
  static SettingRange above(double min) {
    return {min, std::numeric_limits<double>::infinity(), true, true};
  }

  bool contains(double x) const;
  // For messages: "between 0 and 1", "> 0 and < 1", "> 0", ">= 1 and <= 2" ...
  std::string describe() const;
};

enum class SettingKind { Number, Integer, Choice };

struct SettingInfo {
  std::string key;                    // as written in a study file, e.g. "population"
  SettingKind kind = SettingKind::Number;
  SettingRange range;                 // Number and Integer
  std::vector<std::string> choices;   // Choice: the names a study may write
  double default_number = 0.0;        // Number and Integer
  std::string default_choice;         // Choice
  std::string unit;                   // e.g. "m/s"; "" for a count or a pure number
  std::string help;                   // one line, for errors and documentation

  // "" when the value is acceptable, else why not, without the key: "must be between 0 and 1
  // m/s, got 2", "must be an integer, got 2.5", "unknown choice 'x'; valid choices: a, b".
  std::string problemWith(double value) const;
  std::string problemWith(const std::string& choice) const;
};

// A settings struct's values by key, as a study gives them (every key filled: those not
// written at their defaults), so that a results folder records what a run used.
struct SettingValues {
  std::map<std::string, double> numbers;       // Number and Integer settings
  std::map<std::string, std::string> choices;  // Choice settings

  bool empty() const { return numbers.empty() && choices.empty(); }
  bool operator==(const SettingValues& other) const {
    return numbers == other.numbers && choices == other.choices;
  }
  bool operator!=(const SettingValues& other) const { return !(*this == other); }
};

// A rule between settings that a study broke: the key to point at, and why.
struct SettingProblem {
  std::string key;
  std::string message;
};

// Everything the study parser knows of one settings struct.
struct SettingsSchema {
  std::vector<SettingInfo> settings;
  // The first rule between settings that `values` (complete, each in its range) break.
  std::function<std::optional<SettingProblem>(const SettingValues&)> rules;

  const SettingInfo* find(const std::string& key) const;
  std::vector<std::string> keys() const;
  SettingValues defaults() const;
  std::optional<SettingProblem> checkRules(const SettingValues& values) const {
    return rules ? rules(values) : std::nullopt;
  }
};

}  // namespace gaitforge
