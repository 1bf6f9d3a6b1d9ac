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

namespace gaitforge::study {
namespace {

template <typename Info>
std::vector<std::string> namesOf(const std::vector<Info>& infos) {
  std::vector<std::string> names;
  for (const auto& info : infos) names.push_back(info.name);
  return names;
}

// Reads one parsed TOML document into a StudySpec. Each method reads one table and throws the
// first problem it finds, at the position of the node that has it.
class StudyReader : private CheckedToml {
 public:
  // base_dir: the folder relative paths in the study are resolved from ("" for a study given
  // as text, whose paths are taken as written).
  StudyReader(std::string file, std::filesystem::path base_dir, const Catalog& catalog)
      : CheckedToml(std::move(file)), base_dir_(std::move(base_dir)), catalog_(catalog) {}

  StudySpec read(const toml::table& root) {
    StudySpec spec;
    checkKeys(root, "", "at the top level", {"study", "budget", "phase", "optimizer"});
    readStudy(root, spec);
    readBudget(root, spec);
    readPhases(root, spec);
    readOptimizers(root, spec);
    readPhaseOptimizers(root, spec);
    return spec;
  }

 private:
  void readStudy(const toml::table& root, StudySpec& spec) const {
    const std::vector<std::string> keys = {"name", "description", "seeds", "target_fitness"};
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
      spec.phases.push_back(readPhase(*tables[i], item("phase", i), spec.phases));
    }
  }

  PhaseSpec readPhase(const toml::table& table, const std::string& path,
                      const std::vector<PhaseSpec>& earlier) const {
    const std::string where = "in [[phase]]";
    checkKeys(table, path, where,
              {"name", "model", "cost", "duration", "simulation", "gene", "options", "start_from",
               "start_file", "start_optimizer", "optimizers", "dimension", "min", "max"});
    PhaseSpec phase;
    phase.where = locate(table);

    const std::string name_path = child(path, "name");
    const toml::node& name = required(table, path, "name", where);
    phase.name = asString(name, name_path);
    if (phase.name.empty()) fail(name, name_path + " must not be empty");
    for (char c : phase.name) {
      if (!isNameChar(c)) {
        fail(name, name_path + " '" + phase.name +
                       "' may use only letters, digits, '_' and '-' (it names a folder)");
      }
    }
    for (const auto& other : earlier) {
      if (other.name == phase.name) {
        fail(name, name_path + ": phase '" + phase.name + "' is already defined at line " +
                       std::to_string(other.where.line) + "; phase names must be unique");
      }
    }

    const std::vector<std::string> models = namesOf(catalog_.models);
    const std::string model_path = child(path, "model");
    const toml::node& model_node =
        required(table, path, "model", where, "; valid models: " + joinNames(models));
    phase.model = asString(model_node, model_path);
    const ModelInfo* model = nullptr;
    for (const auto& info : catalog_.models) {
      if (info.name == phase.model) model = &info;
    }
    if (model == nullptr) {
      fail(model_node, model_path + ": unknown model '" + phase.model +
                           "'; valid models: " + joinNames(models));
    }

    const std::string cost_path = child(path, "cost");
    const std::string costs = "; valid costs for model '" + model->name +
                              "': " + joinNames(namesOf(model->costs));
    const toml::node& cost_node = required(table, path, "cost", where, costs);
    phase.cost = asString(cost_node, cost_path);
    const CostInfo* cost = nullptr;
    for (const auto& info : model->costs) {
      if (info.name == phase.cost) cost = &info;
    }
    if (cost == nullptr) fail(cost_node, cost_path + ": unknown cost '" + phase.cost + "'" + costs);

    // Simulated and analytic models take different keys; refuse the other kind's.
    const std::vector<std::string> foreign =
        model->analytic
            ? std::vector<std::string>{"duration", "simulation", "gene", "options", "start_from",
                                       "start_file"}
            : std::vector<std::string>{"dimension", "min", "max"};
    for (const auto& key : foreign) {
      if (const toml::node* node = table.get(key)) {
        fail(*node, child(path, key) + " does not apply to " +
                        (model->analytic ? "analytic" : "simulated") + " model '" +
                        model->name + "'; it takes " +
                        (model->analytic ? "dimension, min, max"
                                         : "duration, simulation, gene, options"));
      }
    }
    readOptions(table.get("options"), child(path, "options"), *model, phase);
    readHandover(table, path, *model, earlier, phase);
    if (model->analytic) {
      readAnalyticGenes(table, path, where, phase);
      return phase;
    }

    const std::string duration_path = child(path, "duration");
    const toml::node& duration = required(table, path, "duration", where, " (seconds)");
    phase.duration = asNumber(duration, duration_path);
    if (!(phase.duration > 0.0)) {
      fail(duration, duration_path + " must be > 0 (seconds), got " +
                         formatNumber(phase.duration));
    }

    if (const toml::node* simulation = table.get("simulation")) {
      phase.simulation = readSimulation(*simulation, child(path, "simulation"));
    }

    const std::string genes_path = child(path, "gene");
    if (const toml::node* genes = table.get("gene")) {
      const auto tables = asTables(*genes, genes_path, "[[phase.gene]]");
      for (std::size_t i = 0; i < tables.size(); ++i) {
        const std::string gene_path = item(genes_path, i);
        Gene gene = readGene(*tables[i], gene_path, *model, *cost);
        for (const auto& other : phase.genes) {
          if (other.name == gene.name) {
            fail(*tables[i]->get("name"),
                 child(gene_path, "name") + ": gene '" + gene.name +
                     "' is declared twice in phase '" + phase.name + "'");
          }
        }
        phase.genes.push_back(std::move(gene));
      }
    }
    // Every parameter the cost drives must come from the study: a silent default would be an
    // unrecorded choice in the results.
    std::vector<std::string> missing;
    for (const auto& gene : cost->genes) {
      bool declared = false;
      for (const auto& have : phase.genes) declared = declared || have.name == gene;
      if (!declared) missing.push_back(gene);
    }
    if (!missing.empty()) {
      fail(table, genes_path + ": phase '" + phase.name + "' lacks genes for model '" +
                      model->name + "' with cost '" + cost->name + "': " + joinNames(missing));
    }
    return phase;
  }

  // [phase.options]: every option of the model ends up in phase.choices or phase.values, those
  // not given at their defaults, so that the results record every setting the model ran with.
  void readOptions(const toml::node* node, const std::string& path, const ModelInfo& model,
                   PhaseSpec& phase) const {
    const toml::table* table = node == nullptr ? nullptr : &asTable(*node, path);
    if (table != nullptr) {
      const std::string listing =
          model.options.empty()
              ? "; model '" + model.name + "' takes no options"
              : "; valid options for model '" + model.name +
                    "': " + joinNames(namesOf(model.options));
      checkKeys(*table, path, "in [phase.options]", namesOf(model.options), listing);
    }
    for (const auto& option : model.options) {
      const toml::node* value = table == nullptr ? nullptr : table->get(option.name);
      const std::string key = child(path, option.name);
      // Range and choice errors say what the option is: its name alone may not.
      const std::string described = option.help.empty() ? key : key + " (" + option.help + ")";
      if (!option.choices.empty()) {
        if (value == nullptr) {
          phase.choices[option.name] = option.default_choice;
          continue;
        }
        const std::string choice = asString(*value, key);
        bool known = false;
        for (const auto& have : option.choices) known = known || have == choice;
        if (!known) {
          fail(*value, described + ": unknown choice '" + choice +
                           "'; valid choices: " + joinNames(option.choices));
        }
        phase.choices[option.name] = choice;
        continue;
      }
      if (value == nullptr) {
        phase.values[option.name] = option.default_value;
        continue;
      }
      const double number = asNumber(*value, key);
      if (!(number >= option.min && number <= option.max)) {
        fail(*value, described + " must be between " + formatNumber(option.min) + " and " +
                         formatNumber(option.max) + ", got " + formatNumber(number));
      }
      phase.values[option.name] = number;
    }
  }

  // start_from / start_file: the phase starts from a final state handed over by an earlier
  // phase or by a file. Both sides must be models that can hand over: another model's state
  // would not fit.
  void readHandover(const toml::table& table, const std::string& path, const ModelInfo& model,
                    const std::vector<PhaseSpec>& earlier, PhaseSpec& phase) const {
    const toml::node* from = table.get("start_from");
    const toml::node* file = table.get("start_file");
    if (from == nullptr && file == nullptr) return;
    if (from != nullptr && file != nullptr) {
      fail(*file, child(path, "start_file") + ": a phase starts either from an earlier phase " +
                      "(start_from) or from a file (start_file), not both");
    }
    const toml::node& given = from != nullptr ? *from : *file;
    const std::string key = child(path, from != nullptr ? "start_from" : "start_file");
    if (!model.handover) {
      fail(given, key + ": model '" + model.name + "' does not support hand-over; its phases " +
                      "cannot start from another phase's final state or a hand-over file");
    }

    if (from != nullptr) {
      phase.start_from = asString(*from, key);
      std::vector<std::string> names;
      const PhaseSpec* source = nullptr;
      for (const auto& other : earlier) {
        names.push_back(other.name);
        if (other.name == phase.start_from) source = &other;
      }
      if (source == nullptr) {
        fail(*from, key + ": '" + phase.start_from + "' is not an earlier phase of this study" +
                        (names.empty() ? "; there are no earlier phases"
                                       : "; earlier phases: " + joinNames(names)));
      }
      for (const auto& info : catalog_.models) {
        if (info.name == source->model && !info.handover) {
          fail(*from, key + ": phase '" + source->name + "' has model '" + info.name +
                          "', which cannot hand over its final state");
        }
      }
      return;
    }

    const std::string written = asString(*file, key);
    if (written.empty()) fail(*file, key + " must not be empty");
    // A relative path is relative to the study file, so a study runs from any folder.
    const std::filesystem::path resolved = (base_dir_ / written).lexically_normal();
    std::error_code error;
    const auto status = std::filesystem::status(resolved, error);
    if (!std::filesystem::exists(status)) {
      fail(*file, key + ": hand-over file '" + resolved.string() + "' does not exist");
    }
    if (!std::filesystem::is_regular_file(status)) {
      fail(*file, key + ": hand-over file '" + resolved.string() + "' is not a regular file");
    }
    phase.start_file = resolved.string();
  }

  // dimension (integer 1..1000), min < max: genes x0..x{n-1}, each in [min, max].
  void readAnalyticGenes(const toml::table& table, const std::string& path,
                         const std::string& where, PhaseSpec& phase) const {
    const std::string dimension_path = child(path, "dimension");
    const toml::node& dimension_node = required(table, path, "dimension", where);
    const std::int64_t dimension = asInteger(dimension_node, dimension_path);
    if (dimension < 1 || dimension > 1000) {
      fail(dimension_node, dimension_path + " must be between 1 and 1000, got " +
                               std::to_string(dimension));
    }
    const toml::node& min_node = required(table, path, "min", where);
    const toml::node& max_node = required(table, path, "max", where);
    const double min = asNumber(min_node, child(path, "min"));
    const double max = asNumber(max_node, child(path, "max"));
    if (!(min < max)) {
      fail(max_node, child(path, "max") + ": min (" + formatNumber(min) +
                         ") must be below max (" + formatNumber(max) + ")");
    }
    for (std::int64_t i = 0; i < dimension; ++i)
      phase.genes.push_back({"x" + std::to_string(i), min, max, 0.0, ""});
  }

  SimulationSettings readSimulation(const toml::node& node, const std::string& path) const {
    const toml::table& table = asTable(node, path);
    checkKeys(table, path, "in [phase.simulation]", {"integrator", "accuracy", "output_rate"});
    SimulationSettings settings;

    if (const toml::node* integrator = table.get("integrator")) {
      const std::string key = child(path, "integrator");
      settings.integrator = asString(*integrator, key);
      bool known = false;
      for (const auto& name : catalog_.integrators) known = known || name == settings.integrator;
      if (!known) {
        fail(*integrator, key + ": unknown integrator '" + settings.integrator +
                              "'; valid integrators: " + joinNames(catalog_.integrators));
      }
    }
    if (const toml::node* accuracy = table.get("accuracy")) {
      const std::string key = child(path, "accuracy");
      settings.accuracy = asNumber(*accuracy, key);
      if (!(settings.accuracy > 0.0 && settings.accuracy < 1.0)) {
        fail(*accuracy, key + " must be > 0 and < 1, got " + formatNumber(settings.accuracy));
      }
    }
    if (const toml::node* rate = table.get("output_rate")) {
      const std::string key = child(path, "output_rate");
      settings.output_rate_hz = asNumber(*rate, key);
      if (!(settings.output_rate_hz > 0.0)) {
        fail(*rate, key + " must be > 0 (Hz), got " + formatNumber(settings.output_rate_hz));
      }
    }
    return settings;
  }

  Gene readGene(const toml::table& table, const std::string& path, const ModelInfo& model,
                const CostInfo& cost) const {
    const std::string where = "in [[phase.gene]]";
    checkKeys(table, path, where, {"name", "min", "max", "unit", "resolution"});
    Gene gene;

    const std::string name_path = child(path, "name");
    const std::string genes = "; valid genes for model '" + model.name + "' with cost '" +
                              cost.name + "': " + joinNames(cost.genes);
    const toml::node& name = required(table, path, "name", where, genes);
    gene.name = asString(name, name_path);
    bool known = false;
    for (const auto& have : cost.genes) known = known || have == gene.name;
    if (!known) fail(name, name_path + ": unknown gene '" + gene.name + "'" + genes);

    gene.min = asNumber(required(table, path, "min", where), child(path, "min"));
    const toml::node& max = required(table, path, "max", where);
    gene.max = asNumber(max, child(path, "max"));
    if (!(gene.min < gene.max)) {
      fail(max, child(path, "max") + ": gene '" + gene.name + "': min (" +
                    formatNumber(gene.min) + ") must be below max (" + formatNumber(gene.max) +
                    ")");
    }

    if (const toml::node* unit = table.get("unit")) {
      gene.unit = asString(*unit, child(path, "unit"));
    }

    if (const toml::node* resolution = table.get("resolution")) {
      const std::string key = child(path, "resolution");
      gene.resolution = asNumber(*resolution, key);
      const double span = gene.max - gene.min;
      if (!(gene.resolution >= 0.0 && gene.resolution <= span)) {
        fail(*resolution, key + " must be >= 0 and <= max - min (" + formatNumber(span) +
                              "), got " + formatNumber(gene.resolution));
      }
    }
    return gene;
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
    optimizer.name = asString(name, name_path);
    const OptimizerInfo* info = nullptr;
    for (const auto& candidate : catalog_.optimizers) {
      if (candidate.name == optimizer.name) info = &candidate;
    }
    if (info == nullptr) {
      fail(name, name_path + ": unknown optimizer '" + optimizer.name + "'" + valid);
    }
    for (const auto& other : earlier) {
      if (other.name == optimizer.name) {
        fail(name, name_path + ": optimizer '" + optimizer.name + "' is already defined at line " +
                       std::to_string(other.where.line) + "; optimizer names must be unique");
      }
    }

    std::vector<std::string> keys = {"name"};
    for (const auto& setting : info->settings) keys.push_back(setting.name);
    checkKeys(table, path, "in [[optimizer]] '" + info->name + "'", keys);

    for (const auto& setting : info->settings) {
      const toml::node* value = table.get(setting.name);
      if (value == nullptr) {
        optimizer.settings[setting.name] = setting.default_value;
        continue;
      }
      const std::string key = child(path, setting.name);
      const double number = setting.integer ? static_cast<double>(asInteger(*value, key))
                                            : asNumber(*value, key);
      if (!(number >= setting.min && number <= setting.max)) {
        fail(*value, key + " must be between " + formatNumber(setting.min) + " and " +
                         formatNumber(setting.max) + ", got " + formatNumber(number));
      }
      optimizer.settings[setting.name] = number;
    }
    return optimizer;
  }

  std::filesystem::path base_dir_;
  const Catalog& catalog_;
};

StudySpec parseText(const std::string& text, const std::string& file_name,
                    const std::filesystem::path& base_dir, const Catalog& catalog) {
  toml::table root;
  try {
    root = toml::parse(std::string_view(text), std::string_view(file_name));
  } catch (const toml::parse_error& error) {
    const auto& begin = error.source().begin;
    throw InputError(file_name, static_cast<int>(begin.line), static_cast<int>(begin.column),
                     std::string(error.description()));
  }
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
  const std::string text = readTextFile(path, "study file");
  StudySpec spec = parseText(text, path, std::filesystem::path(path).parent_path(), catalog);
  spec.path = path;
  return spec;
}

}  // namespace gaitforge::study
