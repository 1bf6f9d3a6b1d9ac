#include "gaitforge/run/results.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "gaitforge/core/atomic_file.h"
#include "gaitforge/core/error.h"

namespace gaitforge {

std::string runFolder(const std::string& out_dir, const std::string& phase,
                      const std::string& optimizer, std::uint64_t seed) {
  // An optimizer name such as "nlopt:LN_SBPLX" must stay one folder name.
  std::string safe = optimizer;
  for (char& c : safe)
    if (c == ':' || c == '/') c = '_';
  return (std::filesystem::path(out_dir) / phase / safe / ("seed-" + std::to_string(seed)))
      .string();
}

std::string historyCsv(const std::vector<GenerationRecord>& history) {
  std::ostringstream out;
  out << "generation,evaluations,failed,best,mean,median,worst,best_so_far,wall_s\n";
  out << std::setprecision(10);
  for (const auto& g : history)
    out << g.generation << ',' << g.evaluations << ',' << g.failed << ',' << g.best << ','
        << g.mean << ',' << g.median << ',' << g.worst << ',' << g.best_so_far << ','
        << g.wall_seconds << '\n';
  return out.str();
}

std::string improvementsCsv(const std::vector<std::pair<long, double>>& improvements) {
  std::ostringstream out;
  out << "evaluations,best_so_far\n" << std::setprecision(17);
  for (const auto& [evaluations, best] : improvements) out << evaluations << ',' << best << '\n';
  return out.str();
}

std::vector<std::pair<long, double>> readImprovementsCsv(const std::string& path) {
  std::ifstream in(path);
  GF_CHECK(in, "cannot read " << path);
  std::string line;
  std::getline(in, line);
  GF_CHECK(line == "evaluations,best_so_far", path << ": not an improvements table");
  std::vector<std::pair<long, double>> improvements;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto comma = line.find(',');
    GF_CHECK(comma != std::string::npos, path << ": malformed line '" << line << "'");
    improvements.emplace_back(std::stol(line.substr(0, comma)), std::stod(line.substr(comma + 1)));
  }
  return improvements;
}

nlohmann::json jsonNumber(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

namespace {
const char* outcomeName(SimulationOutcome outcome) {
  switch (outcome) {
    case SimulationOutcome::Completed: return "completed";
    case SimulationOutcome::Terminated: return "terminated early";
    case SimulationOutcome::Failed: return "failed";
  }
  return "unknown";
}
}  // namespace

nlohmann::json bestJson(const RunRecord& r) {
  nlohmann::json genes = nlohmann::json::object();
  for (std::size_t i = 0; i < r.genes.size() && i < r.result.best_genes.size(); ++i)
    genes[r.genes[i].name] = r.result.best_genes[i];
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [name, value] : r.replay.metrics) metrics[name] = jsonNumber(value);
  nlohmann::json target = nullptr, to_target = nullptr;
  if (r.target) target = *r.target;
  if (r.evaluations_to_target) to_target = *r.evaluations_to_target;
  nlohmann::json simulation = nullptr;
  if (r.simulated) {
    simulation = {{"outcome", outcomeName(r.replay.status.outcome)},
                  {"end_time_s", r.replay.status.end_time}};
    if (r.replay.status.failed()) simulation["failure"] = r.replay.status.failure;
    if (!r.replay.note.empty()) simulation["note"] = r.replay.note;
  }
  return {
      {"study", r.study},
      {"phase", r.phase},
      {"optimizer", r.optimizer},
      {"seed", r.seed},
      {"budget", r.budget},
      {"fitness", jsonNumber(r.result.best_fitness)},
      {"replay_fitness", r.simulated ? jsonNumber(r.replay.evaluation.fitness) : nlohmann::json(nullptr)},
      {"target_fitness", target},
      {"evaluations_to_target", to_target},
      {"genes", genes},
      {"evaluations", r.result.evaluations},
      {"failed_evaluations", r.result.failed_evaluations},
      {"generations", r.result.history.size()},
      {"stopped_early", r.result.stopped},
      {"wall_seconds", r.wall_seconds},
      {"metrics", metrics},
      {"simulation", simulation},
  };
}

void writeRunFolder(const std::string& folder, const RunRecord& record,
                    const std::string& timeseries_csv, const std::string& study_source) {
  namespace fs = std::filesystem;
  const fs::path dir(folder);
  writeFileAtomically((dir / "history.csv").string(), historyCsv(record.result.history));
  writeFileAtomically((dir / "improvements.csv").string(), improvementsCsv(record.improvements));
  if (record.simulated) writeFileAtomically((dir / "timeseries.csv").string(), timeseries_csv);
  writeFileAtomically((dir / "study.toml").string(), study_source);
  if (record.handover)
    writeFileAtomically((dir / "handover.json").string(),
                        handoverJson(*record.handover).dump(1) + "\n");
  // best.json last: its presence says the folder is complete.
  writeFileAtomically((dir / "best.json").string(), bestJson(record).dump(2) + "\n");
}

}  // namespace gaitforge
