#include "gaitforge/run/handover.h"

#include <cmath>

#include "gaitforge/core/error.h"
#include "gaitforge/core/json_file.h"

namespace gaitforge {

namespace {

// A settings table's values as one JSON object: numbers as numbers, choices as strings.
nlohmann::json settingValuesJson(const SettingValues& values) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [key, number] : values.numbers) j[key] = number;
  for (const auto& [key, choice] : values.choices) j[key] = choice;
  return j;
}

SettingValues settingValuesFromJson(const nlohmann::json& j) {
  SettingValues values;
  for (const auto& [key, value] : j.items()) {
    if (value.is_string()) values.choices[key] = value.get<std::string>();
    else values.numbers[key] = value.get<double>();
  }
  return values;
}

nlohmann::json phaseJson(const study::PhaseSpec& p) {
  nlohmann::json genes = nlohmann::json::array();
  for (const auto& g : p.genes)
    genes.push_back({{"name", g.name}, {"min", g.min}, {"max", g.max}, {"unit", g.unit},
                     {"resolution", g.resolution}});
  return {{"name", p.name},
          {"model", p.model},
          {"cost", p.cost},
          {"duration", p.duration},
          {"simulation", settingValuesJson(p.simulation)},
          {"choices", p.options.choices},
          {"values", p.options.numbers},
          {"genes", genes}};
}

study::PhaseSpec phaseFromJson(const nlohmann::json& j) {
  study::PhaseSpec p;
  p.name = j.at("name").get<std::string>();
  p.model = j.at("model").get<std::string>();
  p.cost = j.at("cost").get<std::string>();
  p.duration = j.at("duration").get<double>();
  p.simulation = settingValuesFromJson(j.at("simulation"));
  // Hand-overs written before the simulation settings had their study-file keys name the
  // output rate output_rate_hz.
  const auto legacy = p.simulation.numbers.find("output_rate_hz");
  if (legacy != p.simulation.numbers.end()) {
    p.simulation.numbers["output_rate"] = legacy->second;
    p.simulation.numbers.erase(legacy);
  }
  p.options.choices = j.at("choices").get<std::map<std::string, std::string>>();
  p.options.numbers = j.at("values").get<std::map<std::string, double>>();
  for (const auto& g : j.at("genes")) {
    Gene gene;
    gene.name = g.at("name").get<std::string>();
    gene.min = g.at("min").get<double>();
    gene.max = g.at("max").get<double>();
    gene.unit = g.value("unit", "");
    gene.resolution = g.value("resolution", 0.0);
    p.genes.push_back(gene);
  }
  return p;
}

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

nlohmann::json preludeJson(const std::vector<HandoverStep>& prelude) {
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& step : prelude)
    steps.push_back({{"phase", phaseJson(step.spec)}, {"genes", step.genes}});
  return steps;
}

std::vector<HandoverStep> preludeFromJson(const nlohmann::json& steps) {
  std::vector<HandoverStep> prelude;
  for (const auto& step : steps) {
    HandoverStep s;
    s.spec = phaseFromJson(step.at("phase"));
    s.genes = step.at("genes").get<std::vector<double>>();
    // The chain is re-simulated: genes outside the ranges it records were never optimized.
    const std::string problem = geneRangeProblem(s.spec.genes, s.genes);
    GF_CHECK(problem.empty(), "step '" << s.spec.name << "': " << problem);
    prelude.push_back(std::move(s));
  }
  return prelude;
}

nlohmann::json handoverJson(const Handover& h) {
  return {{"format", "gaitforge-handover-1"},
          {"steps", preludeJson(h.steps)},
          {"final_state", {{"time_s", h.time}, {"q", h.q}, {"u", h.u}}}};
}

Handover handoverFromJson(const nlohmann::json& j, const std::string& where) {
  try {
    GF_CHECK(j.value("format", "") == "gaitforge-handover-1",
             "not a gaitforge hand-over (format 'gaitforge-handover-1' expected)");
    Handover h;
    h.steps = preludeFromJson(j.at("steps"));
    GF_CHECK(!h.steps.empty(), "a hand-over needs at least one step");
    const auto& state = j.at("final_state");
    h.time = state.at("time_s").get<double>();
    h.q = state.at("q").get<std::vector<double>>();
    h.u = state.at("u").get<std::vector<double>>();
    GF_CHECK(std::isfinite(h.time) && !h.q.empty() && !h.u.empty(),
             "final_state needs a finite time_s and non-empty q and u");
    for (const double x : h.q) GF_CHECK(std::isfinite(x), "final_state.q holds " << x);
    for (const double x : h.u) GF_CHECK(std::isfinite(x), "final_state.u holds " << x);
    return h;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where + ": malformed hand-over: " + e.what());
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    throw InputError(where + ": " + e.what());
  }
}

Handover readHandoverFile(const std::string& path) {
  return handoverFromJson(readJsonFile(path, "hand-over file"), path);
}

}  // namespace gaitforge
