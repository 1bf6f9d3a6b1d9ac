#include "gaitforge/report/time_series_export.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "gaitforge/core/atomic_file.h"
#include "gaitforge/core/error.h"
#include "gaitforge/core/text_file.h"
#include "gaitforge/report/best_run.h"
#include "gaitforge/report/csv_table.h"
#include "gaitforge/report/result_folders.h"

namespace gaitforge {

namespace fs = std::filesystem;

namespace {

constexpr double kDegreesPerRadian = 180.0 / M_PI;

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    out.push_back(line);
  }
  return out;
}

}  // namespace

TimeSeriesTable parseTimeSeriesCsv(const std::string& text, const std::string& where) {
  const CsvTable csv = parseCsv(text, where);
  // Recorder writes time_s; "time" is accepted too, as OpenSim names it.
  if (csv.header.empty() || (csv.header.front() != "time_s" && csv.header.front() != "time"))
    throw InputError(where, 1, 0,
                     "the first column must be 'time_s', got '" +
                         (csv.header.empty() ? std::string() : csv.header.front()) + "'");
  if (csv.rows.empty()) throw InputError(where, 2, 0, "no rows");
  TimeSeriesTable table;
  table.columns = csv.header;
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    std::vector<double> row;
    for (const std::string& cell : csv.rows[r])
      row.push_back(parseNumberCell(cell, where, static_cast<int>(r + 2)));
    table.rows.push_back(std::move(row));
  }
  return table;
}

std::string stoText(const TimeSeriesTable& table, const std::string& name) {
  GF_CHECK(!table.columns.empty(), "stoText: a table without columns");
  std::vector<std::string> columns;
  std::vector<double> scale;
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    std::string column = table.columns[c];
    double factor = 1.0;
    if (c == 0) {
      column = "time";
    } else if (endsWith(column, "_rad_s")) {
      column = column.substr(0, column.size() - 6) + "_deg_s";
      factor = kDegreesPerRadian;
    } else if (endsWith(column, "_rad")) {
      column = column.substr(0, column.size() - 4) + "_deg";
      factor = kDegreesPerRadian;
    }
    columns.push_back(column);
    scale.push_back(factor);
  }
  std::string out = name + "\nversion=1\n";
  out += fmt::format("nRows={}\nnColumns={}\ninDegrees=yes\nendheader\n", table.rows.size(),
                     columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c) out += (c ? "\t" : "") + columns[c];
  out += '\n';
  for (const auto& row : table.rows) {
    GF_CHECK(row.size() == columns.size(), "stoText: a row of " << row.size() << " cells");
    for (std::size_t c = 0; c < row.size(); ++c)
      out += (c ? "\t" : "") + fmt::format("{:.10g}", row[c] * scale[c]);
    out += '\n';
  }
  return out;
}

TimeSeriesTable parseSto(const std::string& text, const std::string& where, std::string* name) {
  const std::vector<std::string> all = lines(text);
  std::map<std::string, std::string> header;
  std::size_t i = 0;
  for (; i < all.size() && all[i] != "endheader"; ++i) {
    if (i == 0) {
      if (name) *name = all[i];
      continue;
    }
    const auto eq = all[i].find('=');
    if (eq != std::string::npos) header[all[i].substr(0, eq)] = all[i].substr(eq + 1);
  }
  if (i == all.size()) throw InputError(where, 0, 0, "no 'endheader' line");
  for (const char* key : {"version", "nRows", "nColumns", "inDegrees"})
    if (!header.count(key)) throw InputError(where, 0, 0, std::string("header lacks ") + key);
  ++i;
  if (i == all.size()) throw InputError(where, static_cast<int>(i), 0, "no column labels");
  TimeSeriesTable table;
  table.columns = splitCells(all[i], '\t');
  const long n_columns = std::atol(header["nColumns"].c_str());
  if (static_cast<long>(table.columns.size()) != n_columns)
    throw InputError(where, static_cast<int>(i + 1), 0,
                     fmt::format("{} column labels, nColumns says {}", table.columns.size(),
                                 n_columns));
  for (++i; i < all.size(); ++i) {
    if (all[i].empty()) continue;
    const int line = static_cast<int>(i + 1);
    const std::vector<std::string> cells = splitCells(all[i], '\t');
    if (static_cast<long>(cells.size()) != n_columns)
      throw InputError(where, line, 0, fmt::format("{} cells, nColumns says {}", cells.size(), n_columns));
    std::vector<double> row;
    for (const std::string& cell : cells) row.push_back(parseNumberCell(cell, where, line));
    table.rows.push_back(std::move(row));
  }
  const long n_rows = std::atol(header["nRows"].c_str());
  if (static_cast<long>(table.rows.size()) != n_rows)
    throw InputError(where, 0, 0, fmt::format("{} rows, nRows says {}", table.rows.size(), n_rows));
  return table;
}

std::vector<std::string> bestRunFolders(const std::string& results_dir) {
  const fs::path root(results_dir);
  if (!fs::is_directory(root)) throw InputError(results_dir + ": not a folder");
  struct Best {
    double fitness;
    fs::path folder;
  };
  std::map<std::string, Best> best_by_phase;
  auto consider = [&](const fs::path& folder) {
    if (!fs::exists(folder / "timeseries.csv") || !fs::exists(folder / "best.json")) return;
    // Results are written whole (core/atomic_file.h): a best.json that does not read is
    // damaged, and said so, naming it, rather than skipped.
    const BestRun best = readBestRun((folder / "best.json").string());
    if (std::isnan(best.fitness)) return;
    const std::string& phase = best.phase;
    const double fitness = best.fitness;
    auto it = best_by_phase.find(phase);
    // Ties go to the first in path order (seed-1 before seed-2), so the choice is repeatable.
    if (it == best_by_phase.end() || fitness > it->second.fitness ||
        (fitness == it->second.fitness && folder < it->second.folder))
      best_by_phase[phase] = {fitness, folder};
  };
  consider(root);
  for (const fs::path& folder : resultFolders(root)) consider(folder);
  if (best_by_phase.empty())
    throw InputError(results_dir + ": no run folder (best.json with timeseries.csv) in it");
  std::vector<std::string> folders;
  for (const auto& [phase, best] : best_by_phase) folders.push_back(best.folder.string());
  return folders;
}

std::vector<std::string> exportBestTimeSeries(const std::string& results_dir,
                                              const std::string& format) {
  if (format != "csv" && format != "sto")
    throw InputError("unknown export format '" + format + "'; valid formats: csv, sto");
  // Every input is read and checked before anything is written: a damaged file is named (and
  // its line) and no export folder appears.
  struct Export {
    std::string label, csv;
    TimeSeriesTable table;
  };
  std::vector<Export> exports;
  for (const std::string& folder : bestRunFolders(results_dir)) {
    const fs::path run(folder);
    const BestRun best = readBestRun((run / "best.json").string());
    const fs::path csv_path = run / "timeseries.csv";
    Export e;
    e.label = fmt::format("{}_{}_seed-{}", best.phase, best.optimizer, best.seed);
    e.csv = readTextFile(csv_path.string());
    e.table = parseTimeSeriesCsv(e.csv, csv_path.string());
    exports.push_back(std::move(e));
  }
  std::vector<std::string> written;
  for (const Export& e : exports) {
    const std::string& label = e.label;
    const std::string& csv = e.csv;
    const fs::path out_dir = fs::path(results_dir) / "export";
    fs::create_directories(out_dir);
    // Optimizer names such as nlopt:LN_SBPLX carry a colon: keep file names portable.
    std::string file = label;
    for (char& ch : file)
      if (ch == ':' || ch == '/') ch = '-';
    const fs::path out = out_dir / (file + "." + format);
    writeFileAtomically(out.string(),
                        format == "sto" ? stoText(e.table, "gaitforge " + label) : csv);
    written.push_back(out.string());
  }
  return written;
}

}  // namespace gaitforge
