#include "gaitforge/study/body_file.h"

#include <filesystem>
#include <map>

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
      : CheckedToml(file), file_(file), settings_(file), model_(model) {}

  BodyDescription read(const toml::table& root) const {
    checkKeys(root, "", "at the top level of a body file",
              {"urdf", "torso", "limb", "group", "leg"});
    BodyDescription body;
    if (const toml::node* urdf = root.get("urdf")) readUrdf(*urdf, body);
    const toml::node* torso = root.get("torso");
    const toml::table* torso_table = torso ? &asTable(*torso, "torso") : nullptr;
    if (torso_table) checkKeys(*torso_table, "torso", "in [torso]", model_.body_torso.keys());
    std::vector<WrittenRange> ranges;
    body.torso = settings_.read(torso_table, root, "torso", model_.body_torso, &ranges);
    addDesign(body, "torso", "body_torso_", ranges, model_.body_torso);

    // [limb]: the values every leg starts from, read as a leg's; [group.NAME] the values of
    // that group's legs on top; a leg's own keys win. Each is read against the leg schema
    // with the values below it as the defaults.
    std::vector<std::string> leg_keys = model_.body_leg.keys();
    const toml::node* limb = root.get("limb");
    const toml::table* limb_table = limb ? &asTable(*limb, "limb") : nullptr;
    if (limb_table) checkKeys(*limb_table, "limb", "in [limb]", leg_keys);
    ranges.clear();
    const SettingValues limb_values =
        settings_.read(limb_table, root, "limb", model_.body_leg, &ranges);
    addDesign(body, "limb", "body_limb_", ranges, model_.body_leg);
    const SettingsSchema limb_schema = withDefaults(model_.body_leg, limb_values);

    std::map<std::string, SettingsSchema> group_schemas;
    std::map<std::string, const toml::table*> group_tables;
    const SettingInfo* group_setting = model_.body_leg.find("group");
    if (const toml::node* groups = root.get("group")) {
      const toml::table& table = asTable(*groups, "group");
      checkKeys(table, "group", "in [group]",
                group_setting ? group_setting->choices : std::vector<std::string>{});
      for (const auto& [key, node] : table) {
        const std::string name(key.str());
        const std::string at = child("group", name);
        const toml::table& group = asTable(node, at);
        checkKeys(group, at, "in [group." + name + "]", leg_keys);
        if (group.get("group") != nullptr)
          fail(*group.get("group"), child(at, "group") + ": a group's table cannot move it");
        ranges.clear();
        const SettingValues values = settings_.read(&group, group, at, limb_schema, &ranges);
        addDesign(body, name, "body_" + name + "_", ranges, model_.body_leg);
        for (const auto& [written, value] : group)
          refuseIfGene(body, "limb", std::string(written.str()), group, at);
        group_schemas.emplace(name, withDefaults(model_.body_leg, values));
        group_tables.emplace(name, &group);
      }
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
      // The leg's group first: its table's values are the leg's defaults.
      const SettingValues as_limb = settings_.read(&table, table, at, limb_schema);
      const auto grouped = as_limb.choices.find("group");  // a model may have no groups
      const std::string group = grouped == as_limb.choices.end() ? "" : grouped->second;
      const auto found = group_schemas.find(group);
      const SettingsSchema& schema = found == group_schemas.end() ? limb_schema : found->second;
      leg.settings = settings_.read(&table, table, at, schema);
      for (const auto& [key, node] : table) {
        const std::string k(key.str());
        refuseIfGene(body, "limb", k, table, at);
        refuseIfGene(body, group, k, table, at);
      }
      body.legs.push_back(std::move(leg));
    }
    if (!body.urdf_file.empty() && !body.design.empty())
      fail(*root.get("urdf"), "urdf: the body's dimensions come from its URDF, so its design "
                              "gene " + body.design.front().name + " could not change them");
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
  static SettingsSchema withDefaults(SettingsSchema schema, const SettingValues& values) {
    for (SettingInfo& info : schema.settings) {
      if (info.kind == SettingKind::Choice) info.default_choice = values.choices.at(info.key);
      else info.default_number = values.numbers.at(info.key);
    }
    return schema;
  }
  static void addDesign(BodyDescription& body, const std::string& scope, const std::string& prefix,
                        const std::vector<WrittenRange>& ranges, const SettingsSchema& schema) {
    for (const WrittenRange& r : ranges) {
      const SettingInfo* info = schema.find(r.key);
      body.design.push_back({prefix + r.key, scope, r.key, r.min, r.max, info ? info->unit : ""});
    }
  }
  // A key a wider table made a gene (the torso's, [limb]'s for every leg, a group's for its
  // legs) cannot also be written below it: the gene would not reach that leg.
  void refuseIfGene(const BodyDescription& body, const std::string& scope, const std::string& key,
                    const toml::table& table, const std::string& at) const {
    for (const DesignGene& gene : body.design)
      if (gene.scope == scope && gene.key == key)
        fail(*table.get(key), child(at, key) + ": " + key + " is the design gene " + gene.name +
                                  " of " + (scope == "limb" ? "[limb]" : "[group." + scope + "]") +
                                  "; it cannot also be set here");
  }

  // A relative path is relative to the body file's folder, as a study's are to the study's.
  void readUrdf(const toml::node& node, BodyDescription& body) const {
    const std::string written = asString(node, "urdf");
    if (written.empty()) fail(node, "urdf must not be empty");
    const std::filesystem::path resolved =
        (std::filesystem::path(file_).parent_path() / written).lexically_normal();
    body.urdf_file = resolved.string();
    try {
      body.urdf_text = readTextFile(body.urdf_file, "URDF file", kMaxUrdfBytes);
    } catch (const Error& e) {
      fail(node, std::string("urdf: ") + e.what());
    }
  }

  std::string file_;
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
