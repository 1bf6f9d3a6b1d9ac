#include "gaitforge/run/handover.h"

#include <algorithm>
#include <cmath>

#include "gaitforge/core/error.h"
#include "gaitforge/core/json_file.h"
#include "gaitforge/core/json_position.h"
#include "gaitforge/core/text_file.h"
#include "gaitforge/core/text_format.h"
#include "gaitforge/opt/problem.h"  // geneRangeProblem
#include "gaitforge/run/registry.h"
#include "gaitforge/study/checked_toml.h"  // isNameChar
#include "gaitforge/study/body_file.h"     // kMaxLegs
#include "gaitforge/study/phase_reader.h"  // kMinDuration, kMaxDuration

namespace gaitforge {

namespace {

using nlohmann::json;

// A hand-over is a chain's phase specs and genes and one state: a few kB. A file far larger is
// not one, and is refused before it is parsed.
constexpr std::size_t kMaxHandoverBytes = std::size_t(16) << 20;

// A settings table's values as one JSON object: numbers as numbers, choices as strings.
json settingValuesJson(const SettingValues& values) {
  json j = json::object();
  for (const auto& [key, number] : values.numbers) j[key] = number;
  for (const auto& [key, choice] : values.choices) j[key] = choice;
  return j;
}

json phaseJson(const study::PhaseSpec& p) {
  json genes = json::array();
  for (const auto& g : p.genes)
    genes.push_back({{"name", g.name}, {"min", g.min}, {"max", g.max}, {"unit", g.unit},
                     {"resolution", g.resolution}});
  json phase = {{"name", p.name},
                {"model", p.model},
                {"cost", p.cost},
                {"duration", p.duration},
                {"simulation", settingValuesJson(p.simulation)},
                {"choices", p.options.choices},
                {"values", p.options.numbers},
                {"genes", genes}};
  // The body's values, not its file: a hand-over replays without the file it came from.
  if (p.body) {
    json legs = json::array();
    for (const auto& leg : p.body->legs)
      legs.push_back({{"name", leg.name}, {"settings", settingValuesJson(leg.settings)}});
    phase["body"] = {{"torso", settingValuesJson(p.body->torso)}, {"legs", legs}};
    if (!p.body->urdf_text.empty())
      phase["body"]["urdf"] = {{"file", p.body->urdf_file}, {"text", p.body->urdf_text}};
    if (!p.body->design.empty()) {
      json design = json::array();
      for (const auto& g : p.body->design)
        design.push_back({{"name", g.name}, {"scope", g.scope}, {"key", g.key}, {"min", g.min},
                          {"max", g.max}, {"unit", g.unit}});
      phase["body"]["design"] = design;
    }
  }
  // The robot's text with its use: a hand-over replays without the URDF file.
  if (p.robot) {
    json groups = json::array();
    for (const auto& group : p.robot->groups) groups.push_back(group);
    phase["robot"] = {{"file", p.robot->file},       {"text", p.robot->text},
                      {"feet", p.robot->feet},       {"driven", p.robot->driven},
                      {"posture", p.robot->posture}, {"groups", groups},
                      {"fixed_root", p.robot->fixed_root}};
  }
  return phase;
}

// Text from a file, quoted for a message: control characters escaped, so that a name holding a
// newline cannot split the message.
std::string quotedText(const std::string& text) {
  return json(text).dump(-1, ' ', false, json::error_handler_t::replace);
}

// A place in a hand-over document: the JSON pointer that finds it in the text, and its name in
// messages, written as the study parser writes key paths ("steps[1].phase.duration").
struct Place {
  json::json_pointer pointer;
  std::string name;

  Place key(const std::string& k) const { return {pointer / k, name.empty() ? k : name + "." + k}; }
  Place item(std::size_t i) const { return {pointer / i, name + "[" + std::to_string(i) + "]"}; }
};

// One setting as a hand-over writes it: its key, its value and where it is.
struct WrittenSetting {
  std::string key;
  const json* value;
  Place place;
};

// Reads a hand-over document, each recorded phase checked as the study parser checks a
// [[phase]]: the same catalog (models, costs, genes), the same settings tables with their
// ranges, choices and rules ([phase.simulation], [phase.options]) and the same duration bounds;
// the state's sizes are those of the last step's model. A refusal is an InputError at the
// value's line and column in the file (without a file, naming the value alone).
class HandoverReader {
 public:
  // `text`: the file's text, for the positions of errors; null for a document that came
  // without one (another rank's chain).
  HandoverReader(std::string file, const std::string* text)
      : file_(std::move(file)), text_(text) {}

  Handover handover(const json& j) const {
    const Place root;
    const auto format = j.is_object() ? j.find("format") : j.end();
    if (format == j.end() || *format != "gaitforge-handover-1")
      fail(format == j.end() ? root : root.key("format"),
           "not a gaitforge hand-over (format 'gaitforge-handover-1' expected)");
    checkKeys(j, root, "a hand-over", {"format", "steps", "final_state"});
    Handover h;
    h.steps = steps(member(j, root, "steps"), root.key("steps"));

    const Place state = root.key("final_state");
    const json& s = member(j, root, "final_state");
    object(s, state, "the state the last step ended in");
    checkKeys(s, state, "final_state", {"time_s", "q", "u"});
    h.time = number(member(s, state, "time_s"), state.key("time_s"));
    // The state is the last step's, on its model as its options build it (the roll-pitch-yaw
    // cart has more coordinates than the pitch-only one).
    const study::PhaseSpec& last = h.steps.back().spec;
    const std::unique_ptr<Phase> built = phaseFactory(last, {})();
    const SimTK::State& rest = built->mechanism().initialState();
    h.q = numbers(member(s, state, "q"), state.key("q"), rest.getNQ(), "generalized coordinates",
                  last);
    h.u = numbers(member(s, state, "u"), state.key("u"), rest.getNU(), "generalized speeds", last);
    return h;
  }

  std::vector<HandoverStep> steps(const json& j, const Place& at) const {
    array(j, at, "the chain of phases");
    if (j.empty()) fail(at, at.name + ": a hand-over needs at least one step");
    std::vector<HandoverStep> steps;
    for (std::size_t i = 0; i < j.size(); ++i) {
      const Place step_at = at.item(i);
      const json& step = j[i];
      object(step, step_at, "a step (its phase and genes)");
      checkKeys(step, step_at, "a step", {"phase", "genes"});
      HandoverStep s;
      s.spec = phase(member(step, step_at, "phase"), step_at.key("phase"));
      const Place genes_at = step_at.key("genes");
      const json& genes = member(step, step_at, "genes");
      array(genes, genes_at, "the step's gene values");
      if (genes.size() != s.spec.genes.size())
        fail(genes_at, genes_at.name + " has " + std::to_string(genes.size()) +
                           " values for the phase's " + std::to_string(s.spec.genes.size()) +
                           " genes");
      // The chain is re-simulated: genes outside the ranges it records were never optimized.
      for (std::size_t g = 0; g < genes.size(); ++g) {
        const double value = number(genes[g], genes_at.item(g));
        const std::string problem = geneRangeProblem({s.spec.genes[g]}, {value});
        if (!problem.empty()) fail(genes_at.item(g), genes_at.item(g).name + ": " + problem);
        s.genes.push_back(value);
      }
      steps.push_back(std::move(s));
    }
    return steps;
  }

 private:
  [[noreturn]] void fail(const Place& at, const std::string& message) const {
    if (text_ == nullptr) throw InputError("hand-over: " + message);
    const TextPosition position = jsonPosition(*text_, at.pointer);
    throw InputError(file_, position.line, position.column, message);
  }

  std::string named(const Place& at) const { return at.name.empty() ? "the file" : at.name; }

  void object(const json& j, const Place& at, const std::string& what) const {
    if (!j.is_object())
      fail(at, named(at) + " must be an object (" + what + "), got " + j.type_name());
  }
  void array(const json& j, const Place& at, const std::string& what) const {
    if (!j.is_array())
      fail(at, named(at) + " must be an array (" + what + "), got " + j.type_name());
  }

  const json& member(const json& object, const Place& at, const std::string& key) const {
    const auto it = object.find(key);
    if (it == object.end()) fail(at, named(at) + " lacks '" + key + "'");
    return *it;
  }

  // A misspelt or foreign key is refused, as in a study file.
  void checkKeys(const json& object, const Place& at, const std::string& what,
                 const std::vector<std::string>& valid) const {
    for (const auto& [key, value] : object.items())
      if (std::find(valid.begin(), valid.end(), key) == valid.end())
        fail(at.key(key), "unknown key " + quotedText(key) + " in " + what + " (" + named(at) +
                              "); valid keys: " + joinNames(valid));
  }

  std::string string(const json& j, const Place& at) const {
    if (!j.is_string()) fail(at, at.name + " must be a string, got " + j.type_name());
    return j.get<std::string>();
  }

  // nlohmann reads 1e999 as infinity: refused here with NaN's other spellings.
  double number(const json& j, const Place& at) const {
    if (!j.is_number()) fail(at, at.name + " must be a number, got " + j.type_name());
    const double x = j.get<double>();
    if (!std::isfinite(x)) fail(at, at.name + " must be a finite number, got " + j.dump());
    return x;
  }

  std::vector<double> numbers(const json& j, const Place& at, int size, const std::string& what,
                              const study::PhaseSpec& last) const {
    array(j, at, what);
    if (j.size() != static_cast<std::size_t>(size))
      fail(at, at.name + " has " + std::to_string(j.size()) + " values; the last step's model '" +
                   last.model + "' has " + std::to_string(size) + " " + what);
    std::vector<double> values;
    for (std::size_t i = 0; i < j.size(); ++i) values.push_back(number(j[i], at.item(i)));
    return values;
  }

  study::PhaseSpec phase(const json& j, const Place& at) const {
    object(j, at, "a phase as its study gave it");
    checkKeys(j, at, "a recorded phase",
              {"name", "model", "cost", "duration", "simulation", "choices", "values", "genes",
               "body", "robot"});
    const study::Catalog& known = catalog();
    study::PhaseSpec p;

    const Place name_at = at.key("name");
    p.name = string(member(j, at, "name"), name_at);
    if (p.name.empty() || !std::all_of(p.name.begin(), p.name.end(), study::isNameChar))
      fail(name_at, name_at.name + " " + quotedText(p.name) +
                        " must be a phase name: letters, digits, '_' and '-'");

    const Place model_at = at.key("model");
    p.model = string(member(j, at, "model"), model_at);
    const study::ModelInfo* model = nullptr;
    std::vector<std::string> simulated;
    for (const auto& info : known.models) {
      if (info.analytic) continue;
      simulated.push_back(info.name);
      if (info.name == p.model) model = &info;
    }
    if (model == nullptr)
      fail(model_at, model_at.name + ": unknown model " + quotedText(p.model) +
                         " for a hand-over; valid models: " + joinNames(simulated));

    const Place cost_at = at.key("cost");
    p.cost = string(member(j, at, "cost"), cost_at);
    const study::CostInfo* cost = nullptr;
    for (const auto& info : model->costs)
      if (info.name == p.cost) cost = &info;
    if (cost == nullptr)
      fail(cost_at, cost_at.name + ": unknown cost " + quotedText(p.cost) +
                        "; valid costs for model '" + model->name +
                        "': " + joinNames(study::namesOf(model->costs)));

    const Place duration_at = at.key("duration");
    p.duration = number(member(j, at, "duration"), duration_at);
    if (!(p.duration >= study::kMinDuration && p.duration <= study::kMaxDuration))
      fail(duration_at, duration_at.name + " must be between " + formatNumber(study::kMinDuration) +
                            " and " + formatNumber(study::kMaxDuration) + " (seconds), got " +
                            formatNumber(p.duration));

    const Place simulation_at = at.key("simulation");
    const json& simulation = member(j, at, "simulation");
    object(simulation, simulation_at, "[phase.simulation]");
    std::vector<WrittenSetting> written;
    for (const auto& [key, value] : simulation.items()) {
      // Hand-overs written before the simulation settings had their study-file keys name the
      // output rate output_rate_hz.
      const bool legacy = key == "output_rate_hz";
      if (legacy && simulation.contains("output_rate"))
        fail(simulation_at.key(key), simulation_at.name + " gives the output rate twice "
                                                         "(output_rate and output_rate_hz)");
      written.push_back({legacy ? "output_rate" : key, &value, simulation_at.key(key)});
    }
    p.simulation = settings(written, simulation_at, known.simulation);

    // [phase.options], recorded as its choices and its numbers.
    written.clear();
    for (const char* part : {"choices", "values"}) {
      const Place part_at = at.key(part);
      const json& values = member(j, at, part);
      object(values, part_at, "[phase.options]");
      for (const auto& [key, value] : values.items())
        written.push_back({key, &value, part_at.key(key)});
    }
    p.options = settings(written, at, model->options);

    if (j.contains("body")) p.body = body(j["body"], at.key("body"), *model);
    // A URDF robot's genes are its joints' (study/catalog.h robot_genes).
    study::CostInfo robot_cost;
    if (j.contains("robot") != static_cast<bool>(model->robot_genes))
      fail(at, at.name + (model->robot_genes ? " lacks the robot of model '"
                                             : " records a robot, which model '") +
                   model->name + (model->robot_genes ? "'" : "' takes none"));
    if (j.contains("robot")) {
      p.robot = robot(j["robot"], at.key("robot"));
      try {
        robot_cost = model->robot_genes(p);
      } catch (const InputError& e) {
        fail(at.key("robot"), at.key("robot").name + ": " + e.what());
      }
      cost = &robot_cost;
    }
    std::vector<std::string> design;
    if (p.body)
      for (const study::DesignGene& gene : p.body->design) design.push_back(gene.name);
    p.genes = genes(member(j, at, "genes"), at.key("genes"), *model, *cost, design);
    for (const std::string& name : design)
      if (std::none_of(p.genes.begin(), p.genes.end(),
                       [&](const Gene& g) { return g.name == name; }))
        fail(at.key("genes"), at.key("genes").name + " lacks the body's design gene " + name);
    if (model->genes_problem)
      if (const auto problem = model->genes_problem(p))
        fail(at.key("genes"), at.key("genes").name + ": " + *problem);
    return p;
  }

  // A recorded robot (phaseJson): the URDF's text and how the phase used it.
  study::RobotUse robot(const json& j, const Place& at) const {
    object(j, at, "a URDF robot");
    checkKeys(j, at, "a URDF robot",
              {"file", "text", "feet", "driven", "posture", "groups", "fixed_root"});
    study::RobotUse r;
    r.file = string(member(j, at, "file"), at.key("file"));
    r.text = string(member(j, at, "text"), at.key("text"));
    r.feet = strings(member(j, at, "feet"), at.key("feet"));
    r.driven = strings(member(j, at, "driven"), at.key("driven"));
    const Place posture_at = at.key("posture");
    const json& posture = member(j, at, "posture");
    object(posture, posture_at, "joint -> coordinate");
    for (const auto& [joint, q] : posture.items())
      r.posture[joint] = number(q, posture_at.key(joint));
    const Place groups_at = at.key("groups");
    const json& groups = member(j, at, "groups");
    array(groups, groups_at, "groups of feet");
    for (std::size_t i = 0; i < groups.size(); ++i)
      r.groups.push_back(strings(groups[i], groups_at.item(i)));
    const json& fixed = member(j, at, "fixed_root");
    if (!fixed.is_boolean())
      fail(at.key("fixed_root"), at.key("fixed_root").name + " must be true or false");
    r.fixed_root = fixed.get<bool>();
    return r;
  }

  std::vector<std::string> strings(const json& j, const Place& at) const {
    array(j, at, "names");
    std::vector<std::string> names;
    for (std::size_t i = 0; i < j.size(); ++i) names.push_back(string(j[i], at.item(i)));
    return names;
  }

  // A recorded body (phaseJson): its torso and legs through the model's body tables, and what
  // the model says they cannot build refused, as a body file's are (study/body_file.h).
  study::BodyDescription body(const json& j, const Place& at, const study::ModelInfo& model) const {
    if (!model.body) fail(at, at.name + ": model '" + model.name + "' takes no body");
    object(j, at, "a body");
    checkKeys(j, at, "a body", {"torso", "legs", "design", "urdf"});
    study::BodyDescription b;
    b.file = "(recorded)";
    b.torso = filledSettings(member(j, at, "torso"), at.key("torso"), model.body_torso, "[torso]");
    const Place legs_at = at.key("legs");
    const json& legs = member(j, at, "legs");
    array(legs, legs_at, "the body's legs");
    if (legs.empty() || legs.size() > study::kMaxLegs)
      fail(legs_at, legs_at.name + " must hold 1 to " + std::to_string(study::kMaxLegs) + " legs");
    for (std::size_t i = 0; i < legs.size(); ++i) {
      const Place leg_at = legs_at.item(i);
      object(legs[i], leg_at, "a leg");
      checkKeys(legs[i], leg_at, "a leg", {"name", "settings"});
      study::LegDescription leg;
      leg.name = string(member(legs[i], leg_at, "name"), leg_at.key("name"));
      if (!study::isBareKey(leg.name))
        fail(leg_at.key("name"), leg_at.key("name").name + " " + quotedText(leg.name) +
                                     " must be a leg name: letters, digits, '_' and '-'");
      for (const auto& other : b.legs)
        if (other.name == leg.name)
          fail(leg_at.key("name"), leg_at.name + ": leg " + quotedText(leg.name) + " twice");
      leg.settings = filledSettings(member(legs[i], leg_at, "settings"), leg_at.key("settings"),
                                    model.body_leg, "[[leg]]");
      b.legs.push_back(std::move(leg));
    }
    if (j.contains("design")) b.design = design(j["design"], at.key("design"), model, b);
    if (j.contains("urdf")) {
      const Place urdf_at = at.key("urdf");
      object(j["urdf"], urdf_at, "a body's URDF");
      checkKeys(j["urdf"], urdf_at, "a body's URDF", {"file", "text"});
      b.urdf_file = string(member(j["urdf"], urdf_at, "file"), urdf_at.key("file"));
      b.urdf_text = string(member(j["urdf"], urdf_at, "text"), urdf_at.key("text"));
      if (b.urdf_text.empty() || b.urdf_text.size() > study::kMaxUrdfBytes)
        fail(urdf_at.key("text"), urdf_at.key("text").name + " must hold 1 byte to 16 MiB");
    }
    if (model.body_problem)
      if (const auto problem = model.body_problem(b))
        fail(at, at.name + (problem->first.empty() ? "" : " (leg " + problem->first + ")") +
                     ": " + problem->second);
    return b;
  }

  // A body's design genes (study/study.h DesignGene), each on a number key of its scope's
  // table, within that key's range, named as a body file names it.
  std::vector<study::DesignGene> design(const json& j, const Place& at,
                                        const study::ModelInfo& model,
                                        const study::BodyDescription& body) const {
    array(j, at, "the body's design genes");
    std::vector<study::DesignGene> genes;
    for (std::size_t i = 0; i < j.size(); ++i) {
      const Place gene_at = at.item(i);
      object(j[i], gene_at, "a design gene");
      checkKeys(j[i], gene_at, "a design gene", {"name", "scope", "key", "min", "max", "unit"});
      study::DesignGene g;
      g.scope = string(member(j[i], gene_at, "scope"), gene_at.key("scope"));
      g.key = string(member(j[i], gene_at, "key"), gene_at.key("key"));
      g.name = string(member(j[i], gene_at, "name"), gene_at.key("name"));
      bool scope_known = g.scope == "torso" || g.scope == "limb";
      for (const auto& leg : body.legs)
        scope_known = scope_known || leg.settings.choices.at("group") == g.scope;
      if (!scope_known)
        fail(gene_at.key("scope"), gene_at.key("scope").name + ": no scope " + quotedText(g.scope) +
                                       " (torso, limb or a group of the body's legs)");
      const SettingsSchema& schema = g.scope == "torso" ? model.body_torso : model.body_leg;
      const SettingInfo* info = schema.find(g.key);
      if (info == nullptr || info->kind != SettingKind::Number)
        fail(gene_at.key("key"), gene_at.key("key").name + ": " + quotedText(g.key) +
                                     " is no number key of the body's " + g.scope);
      const std::string expected = "body_" + g.scope + "_" + g.key;
      if (g.name != expected)
        fail(gene_at.key("name"), gene_at.key("name").name + " must be " + expected);
      g.min = number(member(j[i], gene_at, "min"), gene_at.key("min"));
      g.max = number(member(j[i], gene_at, "max"), gene_at.key("max"));
      for (const auto& [end, value] : {std::pair{"min", g.min}, {"max", g.max}}) {
        const std::string problem = info->problemWith(value);
        if (!problem.empty()) fail(gene_at.key(end), gene_at.key(end).name + " " + problem);
      }
      if (!(g.min < g.max)) fail(gene_at.key("max"), gene_at.key("max").name + " must exceed min");
      if (j[i].contains("unit")) g.unit = string(j[i]["unit"], gene_at.key("unit"));
      for (const auto& other : genes)
        if (other.name == g.name)
          fail(gene_at.key("name"), gene_at.name + ": " + g.name + " twice");
      genes.push_back(std::move(g));
    }
    return genes;
  }

  // A settings object through `schema`, every key filled (defaults for those not written).
  SettingValues filledSettings(const json& j, const Place& at, const SettingsSchema& schema,
                               const std::string& what) const {
    object(j, at, what);
    std::vector<WrittenSetting> written;
    for (const auto& [key, value] : j.items()) written.push_back({key, &value, at.key(key)});
    const SettingValues values = settings(written, at, schema);
    SettingValues complete = schema.defaults();
    for (const auto& [key, x] : values.numbers) complete.numbers[key] = x;
    for (const auto& [key, choice] : values.choices) complete.choices[key] = choice;
    return complete;
  }

  // Settings through their table's schema (settings/setting.h) as SettingsReader reads a study
  // table: unknown keys, wrong kinds, values out of range, unknown choices and broken rules are
  // refused. The values are returned as written; the table fills in the defaults of the rest.
  SettingValues settings(const std::vector<WrittenSetting>& written, const Place& owner,
                         const SettingsSchema& schema) const {
    SettingValues values;
    for (const WrittenSetting& w : written) {
      const SettingInfo* info = schema.find(w.key);
      if (info == nullptr)
        fail(w.place, "unknown setting " + quotedText(w.key) + " (" + w.place.name +
                          "); valid keys: " + joinNames(schema.keys()));
      // Range and choice errors say what the setting is: its name alone may not.
      const std::string described =
          info->help.empty() ? w.place.name : w.place.name + " (" + info->help + ")";
      if (info->kind == SettingKind::Choice) {
        if (!w.value->is_string())
          fail(w.place, described + ": must be one of " + joinNames(info->choices) + ", got " +
                            w.value->type_name());
        const std::string choice = w.value->get<std::string>();
        const std::string problem = info->problemWith(choice);
        if (!problem.empty()) fail(w.place, described + ": " + problem);
        values.choices[w.key] = choice;
      } else {
        const double x = number(*w.value, w.place);
        const std::string problem = info->problemWith(x);
        if (!problem.empty()) fail(w.place, described + " " + problem);
        values.numbers[w.key] = x;
      }
    }
    SettingValues complete = schema.defaults();
    for (const auto& [key, x] : values.numbers) complete.numbers[key] = x;
    for (const auto& [key, choice] : values.choices) complete.choices[key] = choice;
    if (const auto broken = schema.checkRules(complete)) {
      Place at = owner.key(broken->key);
      for (const WrittenSetting& w : written)
        if (w.key == broken->key) at = w.place;
      fail(at, at.name + " " + broken->message);
    }
    return values;
  }

  // The phase's genes as [[phase.gene]] declares them: each a gene of the cost, once, with
  // min < max and a resolution within the span; every gene the cost drives is there.
  std::vector<Gene> genes(const json& j, const Place& at, const study::ModelInfo& model,
                          const study::CostInfo& cost,
                          const std::vector<std::string>& design = {}) const {
    array(j, at, "[[phase.gene]]");
    std::vector<std::string> known = cost.genes;
    known.insert(known.end(), cost.optional_genes.begin(), cost.optional_genes.end());
    known.insert(known.end(), design.begin(), design.end());
    const std::string valid = "; valid genes for model '" + model.name + "' with cost '" +
                              cost.name + "': " + joinNames(known);
    std::vector<Gene> genes;
    for (std::size_t i = 0; i < j.size(); ++i) {
      const Place gene_at = at.item(i);
      const json& g = j[i];
      object(g, gene_at, "a gene");
      checkKeys(g, gene_at, "a gene", {"name", "min", "max", "unit", "resolution"});
      Gene gene;
      gene.name = string(member(g, gene_at, "name"), gene_at.key("name"));
      if (std::find(known.begin(), known.end(), gene.name) == known.end())
        fail(gene_at.key("name"),
             gene_at.key("name").name + ": unknown gene " + quotedText(gene.name) + valid);
      for (const Gene& other : genes)
        if (other.name == gene.name)
          fail(gene_at.key("name"),
               gene_at.key("name").name + ": gene '" + gene.name + "' is recorded twice");
      gene.min = number(member(g, gene_at, "min"), gene_at.key("min"));
      gene.max = number(member(g, gene_at, "max"), gene_at.key("max"));
      if (!(gene.min < gene.max))
        fail(gene_at.key("max"), gene_at.key("max").name + ": gene '" + gene.name + "': min (" +
                                     formatNumber(gene.min) + ") must be below max (" +
                                     formatNumber(gene.max) + ")");
      if (g.contains("unit")) gene.unit = string(g["unit"], gene_at.key("unit"));
      if (g.contains("resolution")) {
        gene.resolution = number(g["resolution"], gene_at.key("resolution"));
        const double span = gene.max - gene.min;
        if (!(gene.resolution >= 0.0 && gene.resolution <= span))
          fail(gene_at.key("resolution"), gene_at.key("resolution").name +
                                              " must be >= 0 and <= max - min (" +
                                              formatNumber(span) + "), got " +
                                              formatNumber(gene.resolution));
      }
      genes.push_back(std::move(gene));
    }
    std::vector<std::string> missing;
    for (const std::string& name : cost.genes)
      if (std::none_of(genes.begin(), genes.end(), [&](const Gene& g) { return g.name == name; }))
        missing.push_back(name);
    if (!missing.empty())
      fail(at, at.name + " lacks genes for model '" + model.name + "' with cost '" + cost.name +
                   "': " + joinNames(missing));
    return genes;
  }

  std::string file_;
  const std::string* text_;
};

}  // namespace

Handover handoverAfter(const std::vector<HandoverStep>& prelude, const study::PhaseSpec& phase,
                       const std::vector<double>& genes, const SimTK::State& end) {
  Handover handover;
  handover.steps = prelude;
  handover.steps.push_back({phase, genes});
  handover.time = end.getTime();
  for (int i = 0; i < end.getNQ(); ++i) handover.q.push_back(end.getQ()[i]);
  for (int i = 0; i < end.getNU(); ++i) handover.u.push_back(end.getU()[i]);
  return handover;
}

json preludeJson(const std::vector<HandoverStep>& prelude) {
  json steps = json::array();
  for (const auto& step : prelude)
    steps.push_back({{"phase", phaseJson(step.spec)}, {"genes", step.genes}});
  return steps;
}

std::vector<HandoverStep> preludeFromJson(const json& steps) {
  if (steps.is_array() && steps.empty()) return {};  // a phase that starts at its model's rest
  return HandoverReader("", nullptr).steps(steps, Place{json::json_pointer(), "steps"});
}

json handoverJson(const Handover& h) {
  return {{"format", "gaitforge-handover-1"},
          {"steps", preludeJson(h.steps)},
          {"final_state", {{"time_s", h.time}, {"q", h.q}, {"u", h.u}}}};
}

Handover handoverFromJson(const std::string& text, const std::string& where) {
  const json j = parseJsonText(text, where);
  return HandoverReader(where, &text).handover(j);
}

Handover readHandoverFile(const std::string& path) {
  return handoverFromJson(readTextFile(path, "hand-over file", kMaxHandoverBytes), path);
}

}  // namespace gaitforge
