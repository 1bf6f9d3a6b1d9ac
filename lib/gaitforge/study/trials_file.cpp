#include "gaitforge/study/trials_file.h"

#include <toml++/toml.h>


#include "gaitforge/core/error.h"
#include "gaitforge/core/text_file.h"
#include "gaitforge/study/checked_toml.h"
#include "gaitforge/study/settings_reader.h"

namespace gaitforge::study {

std::vector<TrialSpec> TrialTablesReader::read(const toml::node& node, const std::string& path,
                                               const std::string& header) const {
  const SettingsSchema schema = trialSettingsTable().schema();
  std::vector<std::string> keys = {"name"};
  for (const auto& key : schema.keys()) keys.push_back(key);
  std::vector<TrialSpec> trials;
  const auto tables = asTables(node, path, header);
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const toml::table& table = *tables[i];
    const std::string at = item(path, i);
    const std::string where = "in " + header + " " + std::to_string(i + 1);
    checkKeys(table, at, where, keys);
    const toml::node& name = required(table, at, "name", where);
    const std::string text = asString(name, child(at, "name"));
    if (text.empty()) fail(name, child(at, "name") + ": a trial's name must not be empty");
    for (const TrialSpec& other : trials)
      if (other.name == text) fail(name, child(at, "name") + ": trial '" + text +
                                             "' is named twice");
    TrialSpec trial = trialSettingsTable().read(settings_.read(&table, table, at, schema));
    trial.name = text;
    trials.push_back(trial);
  }
  return trials;
}

namespace {

class TrialsFileReader : private CheckedToml {
 public:
  explicit TrialsFileReader(const std::string& file) : CheckedToml(file), tables_(file) {}

  std::vector<TrialSpec> read(const toml::table& root) const {
    checkKeys(root, "", "at the top level", {"trial"});
    const toml::node* node = root.get("trial");
    if (node == nullptr) fail(root, "no [[trial]] table: a trials file lists at least one");
    return tables_.read(*node, "trial", "[[trial]]");
  }

 private:
  TrialTablesReader tables_;
};

}  // namespace

std::vector<TrialSpec> parseTrialsText(const std::string& text, const std::string& file_name) {
  const toml::table root = parseToml(text, file_name);
  return TrialsFileReader(file_name).read(root);
}

std::vector<TrialSpec> readTrialsFile(const std::string& path) {
  return parseTrialsText(readTextFile(path, "trials file", std::size_t(1) << 20), path);
}

}  // namespace gaitforge::study
