#include "gaitforge/report/best_run.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include "gaitforge/core/error.h"
#include "gaitforge/core/json_file.h"

namespace gaitforge {

namespace {

double numberOrNan(const nlohmann::json& j) {
  return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}

nlohmann::json pairsJson(const std::vector<std::pair<std::string, double>>& pairs) {
  nlohmann::json object = nlohmann::json::object();
  for (const auto& [name, value] : pairs) object[name] = jsonNumber(value);
  return object;
}

std::vector<std::pair<std::string, double>> pairsFromJson(const nlohmann::json& object) {
  std::vector<std::pair<std::string, double>> pairs;
  for (const auto& [name, value] : object.items()) pairs.emplace_back(name, numberOrNan(value));
  return pairs;
}

}  // namespace

std::optional<double> BestRun::metric(const std::string& name) const {
  for (const auto& [key, value] : metrics)
    if (key == name) return value;
  return std::nullopt;
}

double BestRun::gene(const std::string& name, const std::string& file) const {
  for (const auto& [have, value] : genes)
    if (have == name && !std::isnan(value)) return value;
  throw InputError(file + ": no number for gene '" + name + "' under \"genes\"");
}

nlohmann::json jsonNumber(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json bestRunJson(const BestRun& r) {
  nlohmann::json simulation = nullptr;
  if (r.simulation) {
    simulation = {{"outcome", r.simulation->outcome}, {"end_time_s", r.simulation->end_time_s}};
    if (!r.simulation->failure.empty()) simulation["failure"] = r.simulation->failure;
    if (!r.simulation->note.empty()) simulation["note"] = r.simulation->note;
  }
  auto optional = [](const auto& value) {
    return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
  };
  return {
      {"study", r.study},
      {"phase", r.phase},
      {"optimizer", r.optimizer},
      {"seed", r.seed},
      {"budget", r.budget},
      {"fitness", jsonNumber(r.fitness)},
      {"replay_fitness", r.replay_fitness ? jsonNumber(*r.replay_fitness) : nlohmann::json()},
      {"target_fitness", optional(r.target_fitness)},
      {"evaluations_to_target", optional(r.evaluations_to_target)},
      {"genes", pairsJson(r.genes)},
      {"evaluations", r.evaluations},
      {"failed_evaluations", r.failed_evaluations},
      {"generations", r.generations},
      {"stopped_early", r.stopped_early},
      {"wall_seconds", r.wall_seconds},
      {"metrics", pairsJson(r.metrics)},
      {"simulation", simulation},
  };
}

BestRun bestRunFromJson(const nlohmann::json& j, const std::string& file) {
  try {
    BestRun r;
    r.study = j.value("study", "");
    r.phase = j.value("phase", "");
    r.optimizer = j.value("optimizer", "");
    r.seed = j.value("seed", std::uint64_t{0});
    r.budget = j.value("budget", "");
    r.fitness = j.contains("fitness") ? numberOrNan(j["fitness"])
                                      : std::numeric_limits<double>::quiet_NaN();
    if (j.contains("replay_fitness") && !j["replay_fitness"].is_null())
      r.replay_fitness = j["replay_fitness"].get<double>();
    if (j.contains("target_fitness") && !j["target_fitness"].is_null())
      r.target_fitness = j["target_fitness"].get<double>();
    if (j.contains("evaluations_to_target") && !j["evaluations_to_target"].is_null())
      r.evaluations_to_target = j["evaluations_to_target"].get<long>();
    if (j.contains("genes")) r.genes = pairsFromJson(j["genes"]);
    r.evaluations = j.value("evaluations", 0L);
    r.failed_evaluations = j.value("failed_evaluations", 0L);
    r.generations = j.value("generations", 0L);
    r.stopped_early = j.value("stopped_early", false);
    r.wall_seconds = j.value("wall_seconds", 0.0);
    if (j.contains("metrics")) r.metrics = pairsFromJson(j["metrics"]);
    if (j.contains("simulation") && j["simulation"].is_object()) {
      const nlohmann::json& s = j["simulation"];
      r.simulation = BestRun::Simulation{s.value("outcome", ""), s.value("end_time_s", 0.0),
                                         s.value("failure", ""), s.value("note", "")};
    }
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file + ": not a best.json: " + e.what());
  }
}

BestRun readBestRun(const std::string& path) {
  return bestRunFromJson(readJsonFile(path, "best.json"), path);
}

std::optional<BestRun> tryReadBestRun(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) return std::nullopt;
  try {
    return readBestRun(path);
  } catch (const Error&) {
    return std::nullopt;
  }
}

}  // namespace gaitforge
