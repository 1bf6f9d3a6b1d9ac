#pragma once
// A settings struct's binding to study-file keys, one row per setting: key, member, range or
// choices, unit and help, with the default read from the struct itself. The one table serves
// the catalog the parser checks a study against (schema()), the filling of the struct from a
// study's values (read()) and the record of what a run used (write()), so a new setting is a
// member with its default and one row here, nothing else. A struct keeps its own defaults
// (`double accuracy = 1e-4;`), as Drake's config structs and SCONE's INIT_PROP do.
//
//   struct Tuning { double gain = 2; int passes = 3; bool fast = false; };
//   const SettingsTable<Tuning> table = SettingsTable<Tuning>("tuning")
//       .number("gain", &Tuning::gain, SettingRange::closed(0, 10), "N/m", "spring gain")
//       .integer("passes", &Tuning::passes, SettingRange::closed(1, 9), "passes over the data")
//       .choice("speed", &Tuning::fast, {{"careful", false}, {"fast", true}}, "how to run")
//       .rule("passes", [](const Tuning& t) {
//         return t.fast && t.passes > 5 ? "a fast run takes at most 5 passes" : ""; });
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "gaitforge/core/error.h"
#include "gaitforge/settings/setting.h"

namespace gaitforge {

template <typename S>
class SettingsTable {
 public:
  // `owner` names the struct in errors ("ga", "quadruped").
  explicit SettingsTable(std::string owner) : owner_(std::move(owner)) {}

  SettingsTable& number(std::string key, double S::*member, SettingRange range, std::string unit,
                        std::string help) {
    return number(
        std::move(key), [member](S& s) -> double& { return s.*member; }, range, std::move(unit),
        std::move(help));
  }
  // A number reached through `at` (an array element, a member of a member).
  SettingsTable& number(std::string key, std::function<double&(S&)> at, SettingRange range,
                        std::string unit, std::string help) {
    Row row = makeRow(std::move(key), SettingKind::Number, std::move(unit), std::move(help));
    row.info.range = range;
    const std::string k = row.info.key;
    row.read = [at, k](const SettingValues& v, S& s) { at(s) = v.numbers.at(k); };
    // `at` only reads here; it takes a non-const struct so that one accessor serves both ways.
    row.write = [at, k](const S& s, SettingValues& v) { v.numbers[k] = at(const_cast<S&>(s)); };
    rows_.push_back(std::move(row));
    return *this;
  }
  SettingsTable& integer(std::string key, int S::*member, SettingRange range, std::string help) {
    Row row = makeRow(std::move(key), SettingKind::Integer, "", std::move(help));
    row.info.range = range;
    const std::string k = row.info.key;
    row.read = [member, k](const SettingValues& v, S& s) {
      s.*member = static_cast<int>(v.numbers.at(k));
    };
    row.write = [member, k](const S& s, SettingValues& v) { v.numbers[k] = s.*member; };
    rows_.push_back(std::move(row));
    return *this;
  }
  // A choice among named values of any type (an enum, a bool), listed to users in this order.
  template <typename E>
  SettingsTable& choice(std::string key, E S::*member, std::vector<std::pair<std::string, E>> names,
                        std::string help) {
    return choice<E>(
        std::move(key), [member](S& s) -> E& { return s.*member; }, std::move(names),
        std::move(help));
  }
  // A choice reached through `at` (a member of a member).
  template <typename E>
  SettingsTable& choice(std::string key, std::function<E&(S&)> at,
                        std::vector<std::pair<std::string, E>> names, std::string help) {
    Row row = makeRow(std::move(key), SettingKind::Choice, "", std::move(help));
    for (const auto& [name, value] : names) row.info.choices.push_back(name);
    const std::string k = row.info.key, owner = owner_;
    row.read = [at, names, k](const SettingValues& v, S& s) {
      const std::string& chosen = v.choices.at(k);
      for (const auto& [name, value] : names)
        if (name == chosen) at(s) = value;
    };
    row.write = [at, names, k, owner](const S& s, SettingValues& v) {
      for (const auto& [name, value] : names)
        if (value == at(const_cast<S&>(s))) {
          v.choices[k] = name;
          return;
        }
      throw Error(owner + ": setting '" + k + "' holds a value that has no name");
    };
    rows_.push_back(std::move(row));
    return *this;
  }
  // A rule between settings: `broken` returns why the struct breaks it, or "" when it keeps
  // it; the parser points at `key`.
  SettingsTable& rule(std::string key, std::function<std::string(const S&)> broken) {
    rules_.push_back({std::move(key), std::move(broken)});
    return *this;
  }

  // The catalog's view, defaults read from `defaults`.
  SettingsSchema schema(const S& defaults = S{}) const {
    SettingsSchema schema;
    const SettingValues values = write(defaults);
    for (const Row& row : rows_) {
      SettingInfo info = row.info;
      if (info.kind == SettingKind::Choice) info.default_choice = values.choices.at(info.key);
      else info.default_number = values.numbers.at(info.key);
      schema.settings.push_back(std::move(info));
    }
    if (!rules_.empty()) {
      schema.rules = [table = *this, defaults](const SettingValues& v)
          -> std::optional<SettingProblem> { return table.brokenRule(table.read(v, defaults)); };
    }
    return schema;
  }

  // `base` with every setting `values` holds applied. A key this table lacks or a value out of
  // its range is an Error: the parser refuses those first, so here it is a bug.
  S read(const SettingValues& values, S base = S{}) const {
    for (const auto& [key, number] : values.numbers) checked(key, rowOf(key).info.problemWith(number));
    for (const auto& [key, choice] : values.choices) checked(key, rowOf(key).info.problemWith(choice));
    for (const Row& row : rows_) {
      const bool given = row.info.kind == SettingKind::Choice ? values.choices.count(row.info.key) > 0
                                                              : values.numbers.count(row.info.key) > 0;
      if (given) row.read(values, base);
    }
    return base;
  }

  SettingValues write(const S& s) const {
    SettingValues values;
    for (const Row& row : rows_) row.write(s, values);
    return values;
  }

  // Throws Error naming the first setting out of its range or rule broken: for a struct made
  // in code rather than read from a study.
  void check(const S& s) const {
    const SettingValues values = write(s);
    for (const Row& row : rows_) {
      const SettingInfo& info = row.info;
      checked(info.key, info.kind == SettingKind::Choice
                            ? info.problemWith(values.choices.at(info.key))
                            : info.problemWith(values.numbers.at(info.key)));
    }
    if (const auto problem = brokenRule(s)) checked(problem->key, problem->message);
  }

  const std::string& owner() const { return owner_; }

 private:
  struct Row {
    SettingInfo info;
    std::function<void(const SettingValues&, S&)> read;
    std::function<void(const S&, SettingValues&)> write;
  };
  struct Rule {
    std::string key;
    std::function<std::string(const S&)> broken;
  };

  Row makeRow(std::string key, SettingKind kind, std::string unit, std::string help) const {
    for (const Row& row : rows_)
      GF_CHECK(row.info.key != key, owner_ << ": setting '" << key << "' bound twice");
    Row row;
    row.info.key = std::move(key);
    row.info.kind = kind;
    row.info.unit = std::move(unit);
    row.info.help = std::move(help);
    return row;
  }
  const Row& rowOf(const std::string& key) const {
    for (const Row& row : rows_)
      if (row.info.key == key) return row;
    throw Error(owner_ + ": no setting '" + key + "'");
  }
  void checked(const std::string& key, const std::string& problem) const {
    if (!problem.empty()) throw Error(owner_ + ": " + key + " " + problem);
  }
  std::optional<SettingProblem> brokenRule(const S& s) const {
    for (const Rule& rule : rules_) {
      std::string why = rule.broken(s);
      if (!why.empty()) return SettingProblem{rule.key, std::move(why)};
    }
    return std::nullopt;
  }

  std::string owner_;
  std::vector<Row> rows_;
  std::vector<Rule> rules_;
};

}  // namespace gaitforge
