#include "gaitforge/run/handover.h"

#include "gaitforge/core/error.h"
#include "gaitforge/core/text_file.h"

namespace gaitforge {

namespace {

nlohmann::json phaseJson(const study::PhaseSpec& p) {
  nlohmann::json genes = nlohmann::json::array();
  for (const auto& g : p.genes)
    genes.push_back({{"name", g.name}, {"min", g.min}, {"max", g.max}, {"unit", g.unit},
                     {"resolution", g.resolution}});
  return {{"name", p.name},
          {"model", p.model},
          {"cost", p.cost},
          {"duration", p.duration},
          {"simulation",
           {{"integrator", p.simulation.integrator},
            {"accuracy", p.simulation.accuracy},
            {"output_rate_hz", p.simulation.output_rate_hz}}},
          {"choices", p.choices},
          {"values", p.values},
          {"genes", genes}};
}

study::PhaseSpec phaseFromJson(const nlohmann::json& j) {
  study::PhaseSpec p;
  p.name = j.at("name").get<std::string>();
  p.model = j.at("model").get<std::string>();
  p.cost = j.at("cost").get<std::string>();
  p.duration = j.at("duration").get<double>();
  const auto& sim = j.at("simulation");
  p.simulation.integrator = sim.at("integrator").get<std::string>();
  p.simulation.accuracy = sim.at("accuracy").get<double>();
  p.simulation.output_rate_hz = sim.at("output_rate_hz").get<double>();
  p.choices = j.at("choices").get<std::map<std::string, std::string>>();
  p.values = j.at("values").get<std::map<std::string, double>>();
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

nlohmann::json handoverJson(const Handover& h) {
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& step : h.steps)
    steps.push_back({{"phase", phaseJson(step.spec)}, {"genes", step.genes}});
  return {{"format", "gaitforge-handover-1"},
          {"steps", steps},
          {"final_state", {{"time_s", h.time}, {"q", h.q}, {"u", h.u}}}};
}

Handover handoverFromJson(const nlohmann::json& j, const std::string& where) {
  try {
    GF_CHECK(j.value("format", "") == "gaitforge-handover-1",
             "not a gaitforge hand-over (format 'gaitforge-handover-1' expected)");
    Handover h;
    for (const auto& step : j.at("steps")) {
      HandoverStep s;
      s.spec = phaseFromJson(step.at("phase"));
      s.genes = step.at("genes").get<std::vector<double>>();
      GF_CHECK(s.genes.size() == s.spec.genes.size(),
               "step '" << s.spec.name << "' has " << s.genes.size() << " gene values for "
                        << s.spec.genes.size() << " genes");
      h.steps.push_back(std::move(s));
    }
    GF_CHECK(!h.steps.empty(), "a hand-over needs at least one step");
    const auto& state = j.at("final_state");
    h.time = state.at("time_s").get<double>();
    h.q = state.at("q").get<std::vector<double>>();
    h.u = state.at("u").get<std::vector<double>>();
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
  const std::string text = readTextFile(path, "hand-over file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  return handoverFromJson(j, path);
}

}  // namespace gaitforge
