#include "gaitforge/study/phase_reader.h"

#include <algorithm>
#include <filesystem>

#include "gaitforge/core/error.h"
#include "gaitforge/core/text_file.h"
#include "gaitforge/study/body_file.h"

namespace gaitforge::study {

PhaseSpec PhaseReader::read(const toml::table& table, const std::string& path,
                            const std::vector<PhaseSpec>& earlier) const {
  const std::string where = "in [[phase]]";
  checkKeys(table, path, where,
            {"name", "model", "cost", "duration", "simulation", "gene", "options", "start_from",
             "start_file", "start_optimizer", "optimizers", "dimension", "min", "max", "trial",
             "body", "robot"});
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
    if (sameFolderName(other.name, phase.name)) {
      fail(name, name_path + ": phase '" + phase.name + "' would write its runs into the folder " +
                     other.name + "/ of phase '" + other.name + "' (line " +
                     std::to_string(other.where.line) +
                     "): folder names that differ only in case are one folder on macOS and "
                     "Windows; rename one of them");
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
  if (const toml::node* body = table.get("body")) {
    const std::string key = child(path, "body");
    if (!model->body)
      fail(*body, key + ": model '" + model->name +
                      "' takes no body file (the quadruped's phases do)");
    phase.body = readBodyFile(existingFile(*body, key, "body file"), *model);
  }
  if (const toml::node* robot = table.get("robot")) {
    if (!model->robot_genes)
      fail(*robot, child(path, "robot") + ": model '" + model->name +
                       "' takes no URDF robot (model 'urdf' does)");
    phase.robot = readRobot(*robot, child(path, "robot"));
  } else if (model->robot_genes) {
    fail(table, path + ": model '" + model->name + "' needs a [phase.robot] table naming its "
                "URDF file and feet (doc/urdf.md)");
  }
  readOptions(table, child(path, "options"), *model, phase);
  // On a URDF robot the cost's genes follow the robot's joints.
  CostInfo robot_cost;
  if (phase.robot) {
    try {
      robot_cost = model->robot_genes(phase);
    } catch (const InputError& e) {
      fail(*table.get("robot"), child(path, "robot") + ": " + e.what());
    }
    cost = &robot_cost;
  }
  readHandover(table, path, *model, earlier, phase);
  if (const toml::node* trials = table.get("trial")) {
    if (!model->trials)
      fail(*trials, child(path, "trial") + ": model '" + model->name +
                        "' takes no robustness trials (the quadruped does)");
    phase.trials = trials_.read(*trials, child(path, "trial"), "[[phase.trial]]");
  }
  if (model->analytic) {
    readAnalyticGenes(table, path, where, phase);
    return phase;
  }

  const std::string duration_path = child(path, "duration");
  const toml::node& duration = required(table, path, "duration", where, " (seconds)");
  phase.duration = asNumber(duration, duration_path);
  // 10 ms to 10 min of simulated time: shorter shows neither a step nor a stance; longer is
  // beyond any gait trial (the thesis's longest is 6 s, a robustness trial 20 s) and would
  // only hang the run.
  if (!(phase.duration >= kMinDuration && phase.duration <= kMaxDuration)) {
    fail(duration, duration_path + " must be between " + formatNumber(kMinDuration) + " and " +
                       formatNumber(kMaxDuration) + " (seconds), got " +
                       formatNumber(phase.duration));
  }

  const std::string simulation_path = child(path, "simulation");
  const toml::node* simulation = table.get("simulation");
  const toml::table* simulation_table =
      simulation == nullptr ? nullptr : &asTable(*simulation, simulation_path);
  if (simulation_table != nullptr)
    checkKeys(*simulation_table, simulation_path, "in [phase.simulation]",
              catalog_.simulation.keys());
  phase.simulation =
      settings_.read(simulation_table, table, simulation_path, catalog_.simulation);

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
  // The body file's design genes come after the study's own (doc/bodies.md "Design genes").
  if (phase.body)
    for (const DesignGene& design : phase.body->design)
      phase.genes.push_back({design.name, design.min, design.max, 0.0, design.unit});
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
  if (model->genes_problem)
    if (const auto problem = model->genes_problem(phase)) {
      const toml::node* genes = table.get("gene");
      fail(genes != nullptr ? *genes : static_cast<const toml::node&>(table),
           genes_path + ": " + *problem);
    }
  return phase;
}

RobotUse PhaseReader::readRobot(const toml::node& node, const std::string& path) const {
  const toml::table& table = asTable(node, path);
  const std::string where = "in [phase.robot]";
  checkKeys(table, path, where, {"file", "feet", "driven", "posture", "groups", "fixed_root"});
  RobotUse robot;
  robot.where = locate(table);
  robot.file = existingFile(required(table, path, "file", where, " (the URDF file)"),
                            child(path, "file"), "URDF file");
  try {
    robot.text = readTextFile(robot.file, "URDF file", kMaxUrdfBytes);
  } catch (const Error& e) {
    fail(*table.get("file"), child(path, "file") + ": " + e.what());
  }
  robot.feet = readNames(required(table, path, "feet", where, " (the foot links)"),
                         child(path, "feet"));
  if (robot.feet.empty()) fail(*table.get("feet"), child(path, "feet") + " must name a foot");
  if (const toml::node* driven = table.get("driven"))
    robot.driven = readNames(*driven, child(path, "driven"));
  if (const toml::node* posture = table.get("posture")) {
    const std::string key = child(path, "posture");
    for (const auto& [joint, value] : asTable(*posture, key))
      robot.posture[std::string(joint.str())] =
          asNumber(value, child(key, std::string(joint.str())));
  }
  if (const toml::node* groups = table.get("groups")) {
    const std::string key = child(path, "groups");
    const toml::array& list = asArray(*groups, key);
    std::vector<std::string> seen;
    for (std::size_t i = 0; i < list.size(); ++i) {
      robot.groups.push_back(readNames(*list.get(i), item(key, i)));
      for (const std::string& foot : robot.groups.back()) {
        if (std::find(robot.feet.begin(), robot.feet.end(), foot) == robot.feet.end())
          fail(*list.get(i), item(key, i) + ": '" + foot + "' is not one of the feet: " +
                                 joinNames(robot.feet));
        if (std::find(seen.begin(), seen.end(), foot) != seen.end())
          fail(*list.get(i), item(key, i) + ": foot '" + foot + "' is in two groups");
        seen.push_back(foot);
      }
    }
    if (seen.size() != robot.feet.size())
      fail(*groups, key + ": every foot must be in one group; " +
                        std::to_string(robot.feet.size() - seen.size()) + " are in none");
  }
  if (const toml::node* fixed = table.get("fixed_root")) {
    const auto value = fixed->value<bool>();
    if (!fixed->is_boolean() || !value)
      fail(*fixed, child(path, "fixed_root") + " must be true or false, got " +
                       typeName(*fixed));
    robot.fixed_root = *value;
  }
  return robot;
}

std::vector<std::string> PhaseReader::readNames(const toml::node& node,
                                                const std::string& path) const {
  const toml::array& list = asArray(node, path);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string name = asString(*list.get(i), item(path, i));
    if (name.empty()) fail(*list.get(i), item(path, i) + " must not be empty");
    if (std::find(names.begin(), names.end(), name) != names.end())
      fail(*list.get(i), item(path, i) + ": '" + name + "' is named twice");
    names.push_back(name);
  }
  return names;
}

// start_from / start_file: the phase starts from a final state handed over by an earlier
// phase or by a file. Both sides must be models that can hand over: another model's state
// would not fit.
void PhaseReader::readHandover(const toml::table& table, const std::string& path,
                               const ModelInfo& model, const std::vector<PhaseSpec>& earlier,
                               PhaseSpec& phase) const {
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
    checkStartsFrom(*from, key, model, source->model, "phase '" + source->name + "'");
    if (model.continues_problem)
      if (const auto problem = model.continues_problem(phase, *source))
        fail(*from, key + ": " + *problem);
    return;
  }

  phase.start_file = existingFile(*file, key, "hand-over file");
  // The file is read whole now, so that a damaged or foreign hand-over is reported here and
  // not after the run has started.
  if (!catalog_.handover_file_phases) return;
  std::vector<PhaseSpec> steps;
  try {
    steps = catalog_.handover_file_phases(phase.start_file);
  } catch (const InputError& e) {
    fail(*file, key + ": " + e.what());
  }
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::string step =
        "step " + std::to_string(i + 1) + " of hand-over file '" + phase.start_file + "'";
    checkStartsFrom(*file, key, model, steps[i].model, step);
    if (model.continues_problem)
      if (const auto problem = model.continues_problem(phase, steps[i]))
        fail(*file, key + ": " + step + ": " + *problem);
  }
}

std::string PhaseReader::existingFile(const toml::node& node, const std::string& key,
                                      const std::string& what) const {
  const std::string written = asString(node, key);
  if (written.empty()) fail(node, key + " must not be empty");
  // A relative path is relative to the study file, so a study runs from any folder.
  const std::filesystem::path resolved = (base_dir_ / written).lexically_normal();
  std::error_code error;
  const auto status = std::filesystem::status(resolved, error);
  if (!std::filesystem::exists(status))
    fail(node, key + ": " + what + " '" + resolved.string() + "' does not exist");
  if (!std::filesystem::is_regular_file(status))
    fail(node, key + ": " + what + " '" + resolved.string() + "' is not a regular file");
  return resolved.string();
}

void PhaseReader::checkStartsFrom(const toml::node& node, const std::string& key,
                                  const ModelInfo& model, const std::string& source_model,
                                  const std::string& source) const {
  const auto& accepted = model.starts_from;
  if (std::find(accepted.begin(), accepted.end(), source_model) != accepted.end()) return;
  fail(node, key + ": a phase of model '" + model.name + "' cannot start from " + source +
                 ", of model '" + source_model + "'; valid models to start from: " +
                 joinNames(accepted));
}

void PhaseReader::readAnalyticGenes(const toml::table& table, const std::string& path,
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

Gene PhaseReader::readGene(const toml::table& table, const std::string& path,
                           const ModelInfo& model, const CostInfo& cost) const {
  const std::string where = "in [[phase.gene]]";
  checkKeys(table, path, where, {"name", "min", "max", "unit", "resolution"});
  Gene gene;

  const std::string name_path = child(path, "name");
  const std::string genes = "; valid genes for model '" + model.name + "' with cost '" +
                            cost.name + "': " + joinNames(cost.genes) +
                            (cost.optional_genes.empty()
                                 ? ""
                                 : "; and, optionally, " + joinNames(cost.optional_genes));
  const toml::node& name = required(table, path, "name", where, genes);
  gene.name = asString(name, name_path);
  bool known = false;
  for (const auto& have : cost.genes) known = known || have == gene.name;
  for (const auto& have : cost.optional_genes) known = known || have == gene.name;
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

// [phase.options]: every option of the model ends up in phase.options, those not given at
// their defaults, so that the results record every setting the model ran with.
void PhaseReader::readOptions(const toml::table& phase_table, const std::string& path,
                              const ModelInfo& model, PhaseSpec& phase) const {
  const toml::node* node = phase_table.get("options");
  const toml::table* table = node == nullptr ? nullptr : &asTable(*node, path);
  if (table != nullptr) {
    const std::string listing =
        model.options.settings.empty()
            ? "; model '" + model.name + "' takes no options"
            : "; valid options for model '" + model.name +
                  "': " + joinNames(model.options.keys());
    checkKeys(*table, path, "in [phase.options]", model.options.keys(), listing);
  }
  phase.options = settings_.read(table, phase_table, path, model.options);
}

}  // namespace gaitforge::study
