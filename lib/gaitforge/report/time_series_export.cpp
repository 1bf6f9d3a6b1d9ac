#include "gaitforge/report/time_series_export.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "gaitforge/core/decimal_number.h"
#include "gaitforge/core/atomic_file.h"
#include "gaitforge/core/error.h"
#include "gaitforge/report/best_run.h"
#include "gaitforge/report/csv_table.h"
#include "gaitforge/report/result_folders.h"
#include "gaitforge/report/time_series_reader.h"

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

// The .sto names of our columns and the factor each value is multiplied by (header comment).
struct StoColumns {
  std::vector<std::string> names;
  std::vector<double> scale;
};

StoColumns stoColumns(const std::vector<std::string>& columns) {
  StoColumns sto;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    std::string column = columns[c];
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
    sto.names.push_back(column);
    sto.scale.push_back(factor);
  }
  return sto;
}

std::string stoHeader(const StoColumns& sto, std::size_t rows, const std::string& name) {
  std::string out = name + "\nversion=1\n";
  out += fmt::format("nRows={}\nnColumns={}\ninDegrees=yes\nendheader\n", rows,
                     sto.names.size());
  for (std::size_t c = 0; c < sto.names.size(); ++c) out += (c ? "\t" : "") + sto.names[c];
  return out + '\n';
}

void appendStoRow(std::string& out, const StoColumns& sto, const std::vector<double>& row) {
  GF_CHECK(row.size() == sto.names.size(), "stoText: a row of " << row.size() << " cells");
  for (std::size_t c = 0; c < row.size(); ++c) {
    if (c) out += '\t';
    fmt::format_to(std::back_inserter(out), "{:.10g}", row[c] * sto.scale[c]);
  }
  out += '\n';
}

// A .sto header's count (nRows, nColumns): a whole number.
long stoCount(const std::string& text, const std::string& key, const std::string& where) {
  const auto value = parseDecimal(text);
  if (!value || *value < 0 || *value != std::floor(*value) || *value > 1e15)
    throw InputError(where, 0, 0, key + "=" + text + ": not a whole number");
  return static_cast<long>(*value);
}

}  // namespace

TimeSeriesTable parseTimeSeriesCsv(const std::string& text, const std::string& where) {
  std::istringstream in(text);
  TimeSeriesReader reader(in, where);
  TimeSeriesTable table;
  table.columns = reader.columns();
  while (reader.next()) table.rows.push_back(reader.values());
  if (table.rows.empty()) throw InputError(where, 2, 0, "no rows");
  return table;
}

std::string stoText(const TimeSeriesTable& table, const std::string& name) {
  GF_CHECK(!table.columns.empty(), "stoText: a table without columns");
  const StoColumns sto = stoColumns(table.columns);
  std::string out = stoHeader(sto, table.rows.size(), name);
  for (const auto& row : table.rows) appendStoRow(out, sto, row);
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
  const long n_columns = stoCount(header["nColumns"], "nColumns", where);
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
    for (std::size_t c = 0; c < cells.size(); ++c)
      row.push_back(parseNumberCell(cells[c], where, line, cellColumn(cells, c)));
    table.rows.push_back(std::move(row));
  }
  const long n_rows = stoCount(header["nRows"], "nRows", where);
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
                                              const std::string& format,
                                              const std::atomic<bool>* stop) {
  if (format != "csv" && format != "sto")
    throw InputError("unknown export format '" + format + "'; valid formats: csv, sto");
  // Ctrl-C is looked at after every row (a row is at most 1 MiB, report/csv_table.h).
  auto stopped = [&] { return stop && stop->load(std::memory_order_relaxed); };
  // Every input is read and checked before anything is written: a damaged file is named (and
  // its line and column) and no export folder appears. Only the row counts are kept (a .sto
  // header states its rows).
  struct Export {
    std::string label;
    fs::path csv;
    long rows = 0;
  };
  std::vector<Export> exports;
  for (const std::string& folder : bestRunFolders(results_dir)) {
    const fs::path run(folder);
    const BestRun best = readBestRun((run / "best.json").string());
    Export e;
    e.label = fmt::format("{}_{}_seed-{}", best.phase, best.optimizer, best.seed);
    e.csv = run / "timeseries.csv";
    TimeSeriesReader series(e.csv.string());
    while (series.next())
      if (stopped()) return {};
    if (series.rows() == 0) throw InputError(e.csv.string(), 2, 0, "no rows");
    e.rows = series.rows();
    exports.push_back(std::move(e));
  }
  if (stopped()) return {};
  std::vector<std::string> written;
  const fs::path out_dir = fs::path(results_dir) / "export";
  for (const Export& e : exports) {
    // Optimizer names such as nlopt:LN_SBPLX carry a colon: keep file names portable.
    std::string file = e.label;
    for (char& ch : file)
      if (ch == ':' || ch == '/') ch = '-';
    const fs::path out = out_dir / (file + "." + format);
    // Streamed row by row from the series (read and checked again as it goes) to a temporary
    // that becomes the export only when whole.
    TimeSeriesReader series(e.csv.string());
    AtomicFileWriter writer(out.string());
    const StoColumns sto = stoColumns(series.columns());
    std::string text;
    if (format == "sto") {
      writer.write(stoHeader(sto, static_cast<std::size_t>(e.rows), "gaitforge " + e.label));
    } else {
      for (std::size_t c = 0; c < series.columns().size(); ++c)
        text += (c ? "," : "") + series.columns()[c];
      writer.write(text + "\n");
    }
    while (series.next()) {
      if (stopped()) return written;  // the writer drops its temporary
      text.clear();
      if (format == "sto") {
        appendStoRow(text, sto, series.values());
      } else {
        text = series.text();
        text += '\n';
      }
      writer.write(text);
    }
    if (series.rows() != e.rows)
      throw InputError(e.csv.string(), 0, 0,
                       fmt::format("changed while it was exported ({} rows, then {})", e.rows,
                                   series.rows()));
    writer.commit();
    written.push_back(out.string());
    if (stopped()) break;
  }
  return written;
}

}  // namespace gaitforge
