#pragma once
// Reads one settings table of a study file ([phase.options], [phase.simulation], the settings
// of an [[optimizer]]) against its schema: every key the schema has ends up in the values,
// those not written at their defaults; a value of the wrong type, out of its range or not one
// of the choices, and a broken rule between settings, is refused at its line. Unknown keys are
// the caller's to refuse (an [[optimizer]] table also holds its name).
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "gaitforge/settings/setting.h"
#include "gaitforge/study/checked_toml.h"

namespace gaitforge::study {

// A number setting written as a range, { min = a, max = b } (a body file's design genes,
// study/body_file.h): its value is the range's middle.
struct WrittenRange {
  std::string key;
  double min = 0.0, max = 0.0;
};

class SettingsReader : private CheckedToml {
 public:
  explicit SettingsReader(std::string file) : CheckedToml(std::move(file)) {}

  // `table` may be null (the study wrote none: all defaults); `owner` is where a broken rule
  // between settings none of which was written is reported; `path` is the table's key path.
  // With `ranges`, a number setting may be a range (WrittenRange), each within the setting's
  // own range and min < max, appended there; without, a range is refused as not a number.
  SettingValues read(const toml::table* table, const toml::node& owner, const std::string& path,
                     const SettingsSchema& schema,
                     std::vector<WrittenRange>* ranges = nullptr) const;
};

}  // namespace gaitforge::study
