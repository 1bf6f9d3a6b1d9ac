#include "gaitforge/settings/setting.h"

#include <cmath>
#include <limits>

#include "gaitforge/core/text_format.h"

namespace gaitforge {

bool SettingRange::contains(double x) const {
  if (std::isnan(x)) return false;
  const bool above_min = min_open ? x > min : x >= min;
  const bool below_max = max_open ? x < max : x <= max;
  return above_min && below_max;
}

std::string SettingRange::describe() const {
  const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
  if (has_min && has_max && !min_open && !max_open)
    return "between " + formatNumber(min) + " and " + formatNumber(max);
  const std::string low = std::string(min_open ? "> " : ">= ") + formatNumber(min);
  const std::string high = std::string(max_open ? "< " : "<= ") + formatNumber(max);
  if (has_min && has_max) return low + " and " + high;
  if (has_min) return low;
  if (has_max) return high;
  return "a finite number";
}

std::string SettingInfo::problemWith(double value) const {
  if (kind == SettingKind::Choice) return "must be one of " + joinNames(choices);
  if (kind == SettingKind::Integer && !(std::isfinite(value) && std::floor(value) == value))
    return "must be an integer, got " + formatNumber(value);
  if (range.contains(value)) return "";
  return "must be " + range.describe() + (unit.empty() ? "" : " " + unit) + ", got " +
         formatNumber(value);
}

std::string SettingInfo::problemWith(const std::string& choice) const {
  if (kind != SettingKind::Choice) return "must be a number";
  for (const auto& have : choices)
    if (have == choice) return "";
  return "unknown choice '" + escapeControls(choice) + "'; valid choices: " + joinNames(choices);
}

const SettingInfo* SettingsSchema::find(const std::string& key) const {
  for (const auto& setting : settings)
    if (setting.key == key) return &setting;
  return nullptr;
}

std::vector<std::string> SettingsSchema::keys() const {
  std::vector<std::string> keys;
  for (const auto& setting : settings) keys.push_back(setting.key);
  return keys;
}

SettingValues SettingsSchema::defaults() const {
  SettingValues values;
  for (const auto& setting : settings) {
    if (setting.kind == SettingKind::Choice) values.choices[setting.key] = setting.default_choice;
    else values.numbers[setting.key] = setting.default_number;
  }
  return values;
}

}  // namespace gaitforge
