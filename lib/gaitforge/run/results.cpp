#include "gaitforge/run/results.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "gaitforge/core/atomic_file.h"
#include "gaitforge/core/error.h"
#include "gaitforge/core/text_file.h"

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
  // Strict: a kept run is trusted only if every row reads back whole (a file cut mid-row by a
  // lost node must not pass for a finished run, compare --resume).
  const std::string text = readTextFile(path, "improvements table");
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  if (line != "evaluations,best_so_far")
    throw InputError(path, 1, 0, "not an improvements table (header 'evaluations,best_so_far')");
  if (text.empty() || text.back() != '\n')
    throw InputError(path, 0, 0, "cut short: the last row does not end with a newline");
  std::vector<std::pair<long, double>> improvements;
  for (int number = 2; std::getline(in, line); ++number) {
    const auto comma = line.find(',');
    char* end = nullptr;
    const long evaluations =
        comma == std::string::npos ? 0 : std::strtol(line.c_str(), &end, 10);
    const bool evaluations_ok = comma != std::string::npos && end == line.c_str() + comma;
    const char* best_text = evaluations_ok ? line.c_str() + comma + 1 : "";
    const double best = std::strtod(best_text, &end);
    if (!evaluations_ok || end == best_text || *end != '\0' || !std::isfinite(best) ||
        evaluations < 1 || (!improvements.empty() && evaluations <= improvements.back().first))
      throw InputError(path, number, 0, "malformed row '" + line +
                                            "' (expected increasing evaluations,best_so_far)");
    improvements.emplace_back(evaluations, best);
  }
  return improvements;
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

BestRun bestRunOf(const RunRecord& r) {
  BestRun b;
  b.study = r.study;
  b.phase = r.phase;
  b.optimizer = r.optimizer;
  b.seed = r.seed;
  b.budget = r.budget;
  b.fitness = r.result.best_fitness;
  if (r.simulated) b.replay_fitness = r.replay.evaluation.fitness;
  b.target_fitness = r.target;
  b.evaluations_to_target = r.evaluations_to_target;
  for (std::size_t i = 0; i < r.genes.size() && i < r.result.best_genes.size(); ++i)
    b.genes.emplace_back(r.genes[i].name, r.result.best_genes[i]);
  b.evaluations = r.result.evaluations;
  b.failed_evaluations = r.result.failed_evaluations;
  b.generations = static_cast<long>(r.result.history.size());
  b.stopped_early = r.result.stopped;
  b.wall_seconds = r.wall_seconds;
  b.metrics = r.replay.metrics;
  if (r.simulated) {
    b.simulation = BestRun::Simulation{outcomeName(r.replay.status.outcome),
                                       r.replay.status.end_time,
                                       r.replay.status.failed() ? r.replay.status.failure : "",
                                       r.replay.note};
  }
  return b;
}

FinishedRun finishedRunOf(const RunRecord& record) {
  return {bestRunOf(record), record.improvements};
}

FinishedRun readFinishedRun(const std::string& folder) {
  const std::filesystem::path dir(folder);
  return {readBestRun((dir / "best.json").string()),
          readImprovementsCsv((dir / "improvements.csv").string())};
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
  writeFileAtomically((dir / "best.json").string(), bestRunJson(bestRunOf(record)).dump(2) + "\n");
}

}  // namespace gaitforge
