#pragma once
// Reads one settings table of a study file ([phase.options], [phase.simulation], the settings
// of an [[optimizer]]) against its schema: every key the schema has ends up in the values,
// those not written at their defaults; a value of the wrong type, out of its range or not one
// of the choices, and a broken rule between settings, is refused at its line. Unknown keys are
// the caller's to refuse (an [[optimizer]] table also holds its name).
#include <string>

#include <toml++/toml.h>

#include "gaitforge/settings/setting.h"
#include "gaitforge/study/checked_toml.h"

namespace gaitforge::study {

class SettingsReader : private CheckedToml {
 public:
  explicit SettingsReader(std::string file) : CheckedToml(std::move(file)) {}

  // `table` may be null (the study wrote none: all defaults); `owner` is where a broken rule
  // between settings none of which was written is reported; `path` is the table's key path.
  SettingValues read(const toml::table* table, const toml::node& owner, const std::string& path,
                     const SettingsSchema& schema) const;
};

}  // namespace gaitforge::study
