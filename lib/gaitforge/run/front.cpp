#include "gaitforge/run/front.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "gaitforge/core/error.h"
#include "gaitforge/core/text_format.h"
#include "gaitforge/opt/pareto_archive.h"
#include "gaitforge/report/csv_table.h"
#include "gaitforge/report/hypervolume.h"

namespace gaitforge {

std::vector<FrontRow> frontRows(PhaseProblem* problem, const std::vector<FrontPoint>& front) {
  std::vector<FrontRow> rows;
  std::vector<std::vector<double>> genes;
  for (const FrontPoint& p : front) {
    rows.push_back({p, {}});
    genes.push_back(p.genes);
  }
  if (problem) {
    std::vector<PhaseOutcome> outcomes = problem->outcomes(genes);
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i].metrics = std::move(outcomes[i].metrics);
  }
  return rows;
}

namespace {

std::optional<double> metricOf(const FrontRow& row, const std::string& name) {
  for (const auto& [key, value] : row.metrics)
    if (key == name) return value;
  return std::nullopt;
}

}  // namespace

std::string frontCsv(const std::vector<Gene>& genes, const std::vector<FrontRow>& rows) {
  if (rows.empty()) return "";
  std::vector<std::string> shared;
  for (const auto& [name, value] : rows.front().metrics)
    if (std::all_of(rows.begin(), rows.end(),
                    [&](const FrontRow& r) { return metricOf(r, name).has_value(); }))
      shared.push_back(name);
  std::string out = "evaluation,fitness";
  for (std::size_t k = 0; k < rows.front().point.objectives.size(); ++k)
    out += ",objective_" + std::to_string(k + 1);
  for (const std::string& name : shared) out += "," + name;
  for (const Gene& g : genes) out += "," + g.name;
  out += "\n";
  for (const FrontRow& row : rows) {
    out += std::to_string(row.point.evaluation) + "," + formatNumber(row.point.fitness);
    for (double o : row.point.objectives) out += "," + formatNumber(o);
    for (const std::string& name : shared) out += "," + formatNumber(*metricOf(row, name));
    for (double g : row.point.genes) out += "," + formatNumber(g);
    out += "\n";
  }
  return out;
}

std::string studyFrontCsv(const std::vector<std::pair<std::string, std::string>>& files) {
  // An empty file is a run without a front (frontCsv's ""), not a damaged one.
  std::vector<CsvTable> tables;
  std::vector<std::string> runs;
  tables.reserve(files.size());
  for (const auto& [run, path] : files) {
    if (std::filesystem::file_size(path) == 0) continue;
    tables.push_back(readCsvFile(path));
    runs.push_back(run);
    if (tables.back().header != tables.front().header)
      throw InputError(path + ": its columns differ from " + tables.front().where +
                       "'s: the runs are not of one phase");
  }
  // Every row into one archive (opt/pareto_archive.h: of equal rows the first stays), each
  // numbered by its place in `rows`.
  std::vector<std::pair<std::size_t, const std::vector<std::string>*>> rows;  // (table, cells)
  ParetoArchive archive;
  for (std::size_t t = 0; t < tables.size(); ++t) {
    if (tables[t].rows.empty()) continue;
    const std::vector<double> first = tables[t].numbers("objective_1");
    const std::vector<double> second = tables[t].numbers("objective_2");
    for (std::size_t r = 0; r < first.size(); ++r) {
      Evaluation e;
      e.objectives = {first[r], second[r]};
      rows.push_back({t, &tables[t].rows[r]});
      archive.add({}, e, static_cast<long>(rows.size() - 1));
    }
  }
  if (archive.size() == 0) return "";
  std::string csv = "run";
  for (const std::string& name : tables.front().header) csv += "," + name;
  csv += "\n";
  for (const FrontPoint& point : archive.points()) {
    const auto& [table, cells] = rows[static_cast<std::size_t>(point.evaluation)];
    csv += runs[table];
    for (const std::string& cell : *cells) csv += "," + cell;
    csv += "\n";
  }
  return csv;
}

std::optional<double> frontHypervolume(const std::vector<FrontPoint>& front,
                                       double failure_fitness) {
  if (front.empty() || !std::isfinite(failure_fitness)) return std::nullopt;
  std::vector<Objectives2> points;
  for (const FrontPoint& p : front) {
    if (p.objectives.size() != 2) return std::nullopt;
    points.push_back({p.objectives[0], p.objectives[1]});
  }
  return hypervolume2(points, {failure_fitness, failure_fitness});
}

}  // namespace gaitforge
