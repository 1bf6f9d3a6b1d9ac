#include "gaitforge/study/body_file.h"

#include <toml++/toml.h>

#include "gaitforge/core/error.h"
#include "gaitforge/core/text_file.h"
#include "gaitforge/study/checked_toml.h"
#include "gaitforge/study/settings_reader.h"

namespace gaitforge::study {

namespace {

class BodyFileReader : private CheckedToml {
 public:
  BodyFileReader(const std::string& file, const ModelInfo& model)
      : CheckedToml(file), settings_(file), model_(model) {}

  BodyDescription read(const toml::table& root) const {
    checkKeys(root, "", "at the top level of a body file", {"torso", "limb", "leg"});
    BodyDescription body;
    const toml::node* torso = root.get("torso");
    const toml::table* torso_table = torso ? &asTable(*torso, "torso") : nullptr;
    if (torso_table) checkKeys(*torso_table, "torso", "in [torso]", model_.body_torso.keys());
    body.torso = settings_.read(torso_table, root, "torso", model_.body_torso);

    // [limb]: the values every leg starts from, read as a leg's; a leg's own keys win, so its
    // table is read against the leg schema with [limb]'s values as the defaults.
    std::vector<std::string> leg_keys = model_.body_leg.keys();
    const toml::node* limb = root.get("limb");
    const toml::table* limb_table = limb ? &asTable(*limb, "limb") : nullptr;
    if (limb_table) checkKeys(*limb_table, "limb", "in [limb]", leg_keys);
    const SettingValues limb_values = settings_.read(limb_table, root, "limb", model_.body_leg);
    SettingsSchema leg_schema = model_.body_leg;
    for (SettingInfo& info : leg_schema.settings) {
      if (info.kind == SettingKind::Choice) info.default_choice = limb_values.choices.at(info.key);
      else info.default_number = limb_values.numbers.at(info.key);
    }

    const toml::node* legs = root.get("leg");
    if (legs == nullptr) fail(root, "no [[leg]] table: a body has at least one leg");
    std::vector<std::string> keys = {"name"};
    keys.insert(keys.end(), leg_keys.begin(), leg_keys.end());
    std::vector<const toml::table*> leg_tables = asTables(*legs, "leg", "[[leg]]");
    if (leg_tables.size() > kMaxLegs)
      fail(*legs, "leg: " + std::to_string(leg_tables.size()) + " legs; a body has at most " +
                      std::to_string(kMaxLegs));
    for (std::size_t i = 0; i < leg_tables.size(); ++i) {
      const toml::table& table = *leg_tables[i];
      const std::string at = item("leg", i);
      const std::string where = "in [[leg]] " + std::to_string(i + 1);
      checkKeys(table, at, where, keys);
      const toml::node& name = required(table, at, "name", where);
      LegDescription leg;
      leg.name = asString(name, child(at, "name"));
      if (leg.name.empty() || !isBareKey(leg.name))
        fail(name, child(at, "name") + " '" + escapeControls(leg.name) +
                       "' may use only letters, digits, '_' and '-' (it names joints and "
                       "timeseries columns)");
      for (const LegDescription& other : body.legs)
        if (other.name == leg.name)
          fail(name, child(at, "name") + ": leg '" + leg.name + "' is named twice");
      leg.settings = settings_.read(&table, table, at, leg_schema);
      body.legs.push_back(std::move(leg));
    }
    if (model_.body_problem) {
      if (const auto problem = model_.body_problem(body)) {
        const auto& [leg, why] = *problem;
        for (std::size_t i = 0; i < body.legs.size(); ++i)
          if (body.legs[i].name == leg)
            fail(*leg_tables[i], item("leg", i) + " ('" + leg + "'): " + why);
        fail(root, why);
      }
    }
    return body;
  }

 private:
  SettingsReader settings_;
  const ModelInfo& model_;
};

}  // namespace

BodyDescription parseBodyText(const std::string& text, const std::string& file_name,
                              const ModelInfo& model) {
  const toml::table root = parseToml(text, file_name);
  BodyDescription body = BodyFileReader(file_name, model).read(root);
  body.file = file_name;
  return body;
}

BodyDescription readBodyFile(const std::string& path, const ModelInfo& model) {
  return parseBodyText(readTextFile(path, "body file", std::size_t(1) << 20), path, model);
}

}  // namespace gaitforge::study
