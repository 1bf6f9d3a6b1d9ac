#include "gaitforge/run/results.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "gaitforge/core/atomic_file.h"
#include "gaitforge/core/error.h"
#include "gaitforge/core/text_file.h"
#include "gaitforge/report/csv_table.h"

namespace gaitforge {

std::string runFolder(const std::string& out_dir, const std::string& phase,
                      const std::string& optimizer, std::uint64_t seed) {
  return (std::filesystem::path(out_dir) / phase / study::optimizerFolder(optimizer) /
          ("seed-" + std::to_string(seed)))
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
  const CsvTable table = parseCsv(text, path);  // every row has both cells
  if (table.header != std::vector<std::string>{"evaluations", "best_so_far"})
    throw InputError(path, 1, 0, "not an improvements table (header 'evaluations,best_so_far')");
  if (text.back() != '\n')
    throw InputError(path, 0, 0, "cut short: the last row does not end with a newline");
  std::vector<std::pair<long, double>> improvements;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const int line = static_cast<int>(r + 2);
    const double evaluations = parseNumberCell(table.rows[r][0], path, line);
    const double best = parseNumberCell(table.rows[r][1], path, line);
    if (evaluations < 1 || evaluations != std::floor(evaluations) || !std::isfinite(best) ||
        (!improvements.empty() && evaluations <= improvements.back().first))
      throw InputError(path, line, 0, "malformed row (expected increasing evaluations,best_so_far)");
    improvements.emplace_back(static_cast<long>(evaluations), best);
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
  if (!record.front.empty())
    writeFileAtomically((dir / "front.csv").string(), frontCsv(record.genes, record.front));
  if (record.handover)
    writeFileAtomically((dir / "handover.json").string(),
                        handoverJson(*record.handover).dump(1) + "\n");
  // best.json last: its presence says the folder is complete.
  writeFileAtomically((dir / "best.json").string(), bestRunJson(bestRunOf(record)).dump(2) + "\n");
}

}  // namespace gaitforge
