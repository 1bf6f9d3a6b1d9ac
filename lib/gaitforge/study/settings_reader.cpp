#include "gaitforge/study/settings_reader.h"

namespace gaitforge::study {

SettingValues SettingsReader::read(const toml::table* table, const toml::node& owner,
                                   const std::string& path, const SettingsSchema& schema) const {
  SettingValues values = schema.defaults();
  for (const SettingInfo& setting : schema.settings) {
    const toml::node* node = table == nullptr ? nullptr : table->get(setting.key);
    if (node == nullptr) continue;
    const std::string key = child(path, setting.key);
    // Range and choice errors say what the setting is: its name alone may not.
    const std::string described = setting.help.empty() ? key : key + " (" + setting.help + ")";
    if (setting.kind == SettingKind::Choice) {
      const std::string choice = asString(*node, key);
      const std::string problem = setting.problemWith(choice);
      if (!problem.empty()) fail(*node, described + ": " + problem);
      values.choices[setting.key] = choice;
      continue;
    }
    const double number = setting.kind == SettingKind::Integer
                              ? static_cast<double>(asInteger(*node, key))
                              : asNumber(*node, key);
    const std::string problem = setting.problemWith(number);
    if (!problem.empty()) fail(*node, described + " " + problem);
    values.numbers[setting.key] = number;
  }
  if (const auto broken = schema.checkRules(values)) {
    const toml::node* at = table == nullptr ? nullptr : table->get(broken->key);
    fail(at != nullptr ? *at : (table != nullptr ? *table : owner),
         child(path, broken->key) + " " + broken->message);
  }
  return values;
}

}  // namespace gaitforge::study
