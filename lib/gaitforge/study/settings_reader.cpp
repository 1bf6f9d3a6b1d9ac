#include "gaitforge/study/settings_reader.h"

namespace gaitforge::study {

SettingValues SettingsReader::read(const toml::table* table, const toml::node& owner,
                                   const std::string& path, const SettingsSchema& schema,
                                   std::vector<WrittenRange>* ranges) const {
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
    if (ranges != nullptr && setting.kind == SettingKind::Number && node->is_table()) {
      const toml::table& range = *node->as_table();
      checkKeys(range, key, "in a range", {"min", "max"});
      WrittenRange written{setting.key, 0.0, 0.0};
      for (auto [end, value] : {std::pair{"min", &written.min}, {"max", &written.max}}) {
        const toml::node& bound = required(range, key, end, "in a range");
        *value = asNumber(bound, child(key, end));
        const std::string problem = setting.problemWith(*value);
        if (!problem.empty()) fail(bound, described + ": " + end + " " + problem);
      }
      if (!(written.min < written.max))
        fail(*node, key + ": a range's min must be below its max, got " +
                        formatNumber(written.min) + " and " + formatNumber(written.max));
      values.numbers[setting.key] = (written.min + written.max) / 2;
      ranges->push_back(written);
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
