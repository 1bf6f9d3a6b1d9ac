#include "gaitforge/study/parser.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gaitforge/core/error.h"
#include "gaitforge/core/text_file.h"
#include "gaitforge/study/checked_toml.h"
#include "gaitforge/study/phase_reader.h"
#include "gaitforge/study/settings_reader.h"

namespace gaitforge::study {
namespace {

// Reads one parsed TOML document into a StudySpec. Each method reads one table and throws the
// first problem it finds, at the position of the node that has it.
class StudyReader : private CheckedToml {
 public:
  // base_dir: the folder relative paths in the study are resolved from ("" for a study given
  // as text, whose paths are taken as written).
  StudyReader(std::string file, std::filesystem::path base_dir, const Catalog& catalog)
      : CheckedToml(file),
        phases_(file, std::move(base_dir), catalog),
        settings_(file),
        catalog_(catalog) {}

  StudySpec read(const toml::table& root) {
    StudySpec spec;
    checkKeys(root, "", "at the top level", {"study", "budget", "phase", "optimizer"});
    readStudy(root, spec);
    readBudget(root, spec);
    readPhases(root, spec);
    readOptimizers(root, spec);
    readPhaseOptimizers(root, spec);
    readReference(root, spec);
    checkFirstGenerationsFit(spec);
    return spec;
  }

 private:
  void readStudy(const toml::table& root, StudySpec& spec) const {
    const std::vector<std::string> keys = {"name", "description", "seeds", "target_fitness",
                                           "reference"};
    const toml::node* node = root.get("study");
    if (node == nullptr) {
      fail(root, "missing required table [study] (keys: " + joinNames(keys) + ")");
    }
    const toml::table& table = asTable(*node, "study");
    const std::string where = "in [study]";
    checkKeys(table, "study", where, keys);

    const toml::node& name = required(table, "study", "name", where);
    spec.name = asString(name, "study.name");
    if (spec.name.empty()) fail(name, "study.name must not be empty");

    if (const toml::node* description = table.get("description")) {
      spec.description = asString(*description, "study.description");
    }

    const toml::node& seeds_node = required(table, "study", "seeds", where);
    const toml::array& seeds = asArray(seeds_node, "study.seeds");
    if (seeds.empty()) fail(seeds_node, "study.seeds must hold at least one seed");
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      const toml::node& element = *seeds.get(i);
      const std::string path = item("study.seeds", i);
      const std::int64_t seed = asInteger(element, path);
      if (seed < 0) fail(element, path + " must be >= 0, got " + std::to_string(seed));
      // Two runs with one seed are the same run: a repeated seed is a typo.
      for (std::size_t j = 0; j < spec.seeds.size(); ++j) {
        if (spec.seeds[j] == static_cast<std::uint64_t>(seed)) {
          fail(element, path + ": seed " + std::to_string(seed) + " is already given as " +
                            item("study.seeds", j) + "; seeds must be distinct");
        }
      }
      spec.seeds.push_back(static_cast<std::uint64_t>(seed));
    }

    if (const toml::node* target = table.get("target_fitness")) {
      spec.target_fitness = asNumber(*target, "study.target_fitness");
    }
  }

  void readBudget(const toml::table& root, StudySpec& spec) const {
    const std::vector<std::string> keys = {"quick", "full"};
    const toml::node* node = root.get("budget");
    if (node == nullptr) {
      fail(root, "missing required table [budget] (keys: " + joinNames(keys) + ")");
    }
    const toml::table& table = asTable(*node, "budget");
    const std::string where = "in [budget]";
    checkKeys(table, "budget", where, keys);
    for (const auto& key : keys) {
      const std::string path = child("budget", key);
      const toml::node& value = required(table, "budget", key, where, " (evaluations per run)");
      const std::int64_t evaluations = asInteger(value, path);
      if (evaluations < 1) {
        fail(value, path + " must be >= 1, got " + std::to_string(evaluations));
      }
      spec.budgets[key] = static_cast<long>(evaluations);
    }
  }

  void readPhases(const toml::table& root, StudySpec& spec) const {
    const toml::node* node = root.get("phase");
    if (node == nullptr) {
      fail(root, "missing required key phase: a study needs at least one [[phase]] table");
    }
    const auto tables = asTables(*node, "phase", "[[phase]]");
    if (tables.empty()) fail(*node, "phase must hold at least one [[phase]] table");
    for (std::size_t i = 0; i < tables.size(); ++i) {
      spec.phases.push_back(phases_.read(*tables[i], item("phase", i), spec.phases));
    }
  }

  // Per phase, after the optimizers are known: `optimizers` (which of the study's optimizers
  // run it; default all) and `start_optimizer` (with start_from: whose run of the earlier
  // phase it starts from; default each optimizer its own). Every run that needs a hand-over
  // must find one: refused here, not after hours of running.
  void readPhaseOptimizers(const toml::table& root, StudySpec& spec) const {
    const auto tables = asTables(*root.get("phase"), "phase", "[[phase]]");
    std::vector<std::string> all;
    for (const auto& o : spec.optimizers) all.push_back(o.name);
    const std::string valid = "; valid optimizers (this study's): " + joinNames(all);
    auto isStudyOptimizer = [&](const std::string& name) {
      return std::find(all.begin(), all.end(), name) != all.end();
    };
    for (std::size_t i = 0; i < tables.size(); ++i) {
      const toml::table& table = *tables[i];
      PhaseSpec& phase = spec.phases[i];
      const std::string path = item("phase", i);
      if (const toml::node* node = table.get("optimizers")) {
        const std::string key = child(path, "optimizers");
        const toml::array& names = asArray(*node, key);
        if (names.empty()) fail(*node, key + " must name at least one optimizer" + valid);
        for (std::size_t j = 0; j < names.size(); ++j) {
          const std::string name = asString(*names.get(j), item(key, j));
          if (!isStudyOptimizer(name))
            fail(*names.get(j), item(key, j) + ": '" + name + "' is not an optimizer of this study" +
                                    valid);
          if (std::find(phase.optimizers.begin(), phase.optimizers.end(), name) !=
              phase.optimizers.end())
            fail(*names.get(j), item(key, j) + ": '" + name + "' is listed twice");
          phase.optimizers.push_back(name);
        }
      }
      const toml::node* start = table.get("start_optimizer");
      if (start != nullptr) {
        const std::string key = child(path, "start_optimizer");
        phase.start_optimizer = asString(*start, key);
        if (phase.start_from.empty())
          fail(*start, key + " applies only to a phase with start_from (it names whose run of "
                             "that phase to start from)");
        if (!isStudyOptimizer(phase.start_optimizer))
          fail(*start, key + ": '" + phase.start_optimizer + "' is not an optimizer of this study" +
                           valid);
      }
      if (phase.start_from.empty()) continue;
      const PhaseSpec* source = nullptr;
      for (const auto& other : spec.phases)
        if (other.name == phase.start_from) source = &other;
      for (const auto& o : spec.optimizers) {
        if (!runsPhase(phase, o.name)) continue;
        const std::string& needed = phase.start_optimizer.empty() ? o.name : phase.start_optimizer;
        if (!runsPhase(*source, needed)) {
          const toml::node& at = start != nullptr ? *start : *table.get("start_from");
          fail(at, child(path, start != nullptr ? "start_optimizer" : "start_from") + ": phase '" +
                       phase.name + "' would start " + o.name + "'s runs from " + needed +
                       "'s runs of phase '" + source->name + "', but " + needed +
                       " does not run it; set start_optimizer to one that does");
        }
      }
    }
  }

  void readOptimizers(const toml::table& root, StudySpec& spec) const {
    const std::string valid = "; valid optimizers: " + joinNames(namesOf(catalog_.optimizers));
    const toml::node* node = root.get("optimizer");
    if (node == nullptr) {
      fail(root, "missing required key optimizer: a study needs at least one [[optimizer]] "
                 "table" + valid);
    }
    const auto tables = asTables(*node, "optimizer", "[[optimizer]]");
    if (tables.empty()) fail(*node, "optimizer must hold at least one [[optimizer]] table");
    for (std::size_t i = 0; i < tables.size(); ++i) {
      spec.optimizers.push_back(readOptimizer(*tables[i], item("optimizer", i), spec.optimizers));
    }
  }

  OptimizerSpec readOptimizer(const toml::table& table, const std::string& path,
                              const std::vector<OptimizerSpec>& earlier) const {
    const std::string where = "in [[optimizer]]";
    const std::string valid = "; valid optimizers: " + joinNames(namesOf(catalog_.optimizers));
    OptimizerSpec optimizer;
    optimizer.where = locate(table);

    // The name comes first: it decides which other keys the table may have.
    const std::string name_path = child(path, "name");
    const toml::node& name = required(table, path, "name", where, valid);
    optimizer.algorithm = asString(name, name_path);
    const OptimizerInfo* info = nullptr;
    for (const auto& candidate : catalog_.optimizers) {
      if (candidate.name == optimizer.algorithm) info = &candidate;
    }
    if (info == nullptr) {
      fail(name, name_path + ": unknown optimizer '" + optimizer.algorithm + "'" + valid);
    }
    // A label names one configuration of an algorithm, so that a study can compare several
    // (cmaes with and without restarts, say); it names a folder.
    optimizer.name = optimizer.algorithm;
    const toml::node* label = table.get("label");
    if (label != nullptr) {
      const std::string label_path = child(path, "label");
      optimizer.name = asString(*label, label_path);
      if (optimizer.name.empty()) fail(*label, label_path + " must not be empty");
      for (char c : optimizer.name)
        if (!isNameChar(c))
          fail(*label, label_path + " '" + optimizer.name +
                           "' may use only letters, digits, '_' and '-' (it names a folder)");
    }
    const toml::node& named = label != nullptr ? *label : name;
    for (const auto& other : earlier) {
      if (other.name == optimizer.name) {
        fail(named, child(path, label != nullptr ? "label" : "name") + ": optimizer '" +
                        optimizer.name + "' is already defined at line " +
                        std::to_string(other.where.line) +
                        "; optimizer names must be unique (give each a label)");
      }
      // Two entries whose folders would be one would write each other's runs, and a
      // comparison would count two rows from one best.json.
      const std::string folder = optimizerFolder(optimizer.name);
      const std::string other_folder = optimizerFolder(other.name);
      if (sameFolderName(other_folder, folder)) {
        const std::string why = other_folder == folder
                                    ? "':' and '/' become '_' in a folder name"
                                    : "folder names that differ only in case are one folder on "
                                      "macOS and Windows";
        fail(named, child(path, label != nullptr ? "label" : "name") + ": optimizer '" +
                        optimizer.name + "' would write its runs into the folder " +
                        other_folder + "/ of optimizer '" + other.name + "' (line " +
                        std::to_string(other.where.line) + "): " + why +
                        "; give one of them another label");
      }
    }

    std::vector<std::string> keys = info->settings.keys();
    keys.insert(keys.begin(), {"name", "label"});
    checkKeys(table, path, "in [[optimizer]] '" + info->name + "'", keys);
    optimizer.settings = settings_.read(&table, table, path, info->settings);
    return optimizer;
  }

  // Every optimizer must be able to run every phase it is given within every budget of the
  // study (its first generation fits; NLopt's starting conditions hold), or the run would stop
  // at its start.
  void checkFirstGenerationsFit(const StudySpec& spec) const {
    for (const auto& optimizer : spec.optimizers) {
      const OptimizerInfo* info = nullptr;
      for (const auto& candidate : catalog_.optimizers)
        if (candidate.name == optimizer.algorithm) info = &candidate;
      if (info == nullptr || !info->problem_with) continue;
      for (const auto& phase : spec.phases) {
        if (!runsPhase(phase, optimizer.name) || phase.genes.empty()) continue;
        for (const auto& [budget, evaluations] : spec.budgets) {
          const std::string problem =
              info->problem_with(optimizer.settings, phase.genes.size(), evaluations);
          if (problem.empty()) continue;
          throw InputError(optimizer.where.file, optimizer.where.line, optimizer.where.column,
                           "optimizer '" + optimizer.name + "' on phase '" + phase.name +
                               "' with budget." + budget + " = " + std::to_string(evaluations) +
                               ": " + problem);
        }
      }
    }
  }

  // [study] reference: the optimizer a comparison tests the others against; by default the
  // first one listed.
  void readReference(const toml::table& root, StudySpec& spec) const {
    spec.reference = spec.optimizers.front().name;
    const toml::node* node = root.get("study")->as_table()->get("reference");
    if (node == nullptr) return;
    spec.reference = asString(*node, "study.reference");
    for (const auto& o : spec.optimizers)
      if (o.name == spec.reference) return;
    fail(*node, "study.reference: '" + spec.reference + "' is not an optimizer of this study" +
                    "; valid optimizers (this study's): " + joinNames(namesOf(spec.optimizers)));
  }

  PhaseReader phases_;
  SettingsReader settings_;
  const Catalog& catalog_;
};

StudySpec parseText(const std::string& text, const std::string& file_name,
                    const std::filesystem::path& base_dir, const Catalog& catalog) {
  const toml::table root = parseToml(text, file_name);
  StudySpec spec = StudyReader(file_name, base_dir, catalog).read(root);
  spec.source = text;
  return spec;
}

}  // namespace

StudySpec parseStudyText(const std::string& text, const std::string& file_name,
                         const Catalog& catalog) {
  return parseText(text, file_name, {}, catalog);
}

StudySpec parseStudyFile(const std::string& path, const Catalog& catalog) {
  // A study file is a few kilobytes; 1 MiB leaves room for hundreds of genes and seeds.
  const std::string text = readTextFile(path, "study file", std::size_t(1) << 20);
  StudySpec spec = parseText(text, path, std::filesystem::path(path).parent_path(), catalog);
  spec.path = path;
  return spec;
}

}  // namespace gaitforge::study
