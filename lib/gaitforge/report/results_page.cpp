#include "gaitforge/report/results_page.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "gaitforge/core/atomic_file.h"
#include "gaitforge/core/error.h"
#include "gaitforge/core/text_file.h"
#include "gaitforge/report/best_run.h"
#include "gaitforge/report/csv_table.h"
#include "gaitforge/report/gnuplot.h"  // endsWith
#include "gaitforge/report/result_folders.h"
#include "gaitforge/report/results_page_assets.h"
#include "gaitforge/report/time_series_reader.h"

namespace gaitforge {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr std::size_t kMaxTextBytes = std::size_t(1) << 20;  // a study file or summary.md
constexpr std::size_t kMaxHistoryPoints = 300;

// Four significant digits: what the eye needs, a third of the text of a double.
double rounded(double x) {
  if (!std::isfinite(x) || x == 0.0) return x;
  const double scale = std::pow(10.0, 3 - std::floor(std::log10(std::abs(x))));
  return std::round(x * scale) / scale;
}

// The joint series every run's panels plot, and the contacts of its footfall diagram.
bool plotted(const std::string& column) {
  for (const char* tail : {"_angle_rad", "_speed_rad_s", "_torque_Nm", "_power_W", "_contact"})
    if (endsWith(column, tail)) return true;
  return false;
}

// A position the replay draws (a link's ends, a spring's, a foot, the centre of mass).
bool position(const std::string& column) {
  return endsWith(column, "_x_m") || endsWith(column, "_y_m") || endsWith(column, "_z_m");
}

// timeseries.csv thinned to kPlotSamplesPerSecond, the columns plotted; with `geometry` (a
// replayed run) thinned to kPageFramesPerSecond, the positions too.
json seriesOf(const fs::path& path, bool geometry) {
  TimeSeriesReader reader(path.string());
  const std::vector<std::string>& columns = reader.columns();
  std::vector<std::size_t> kept;
  for (std::size_t c = 1; c < columns.size(); ++c)
    if (plotted(columns[c]) || (geometry && position(columns[c]))) kept.push_back(c);
  std::vector<double> time;
  std::vector<std::vector<double>> values(kept.size());
  double next = -1e300;
  while (reader.next()) {
    const std::vector<double>& row = reader.values();
    if (row[0] < next) continue;
    next = row[0] + 1.0 / (geometry ? kPageFramesPerSecond : kPlotSamplesPerSecond) - 1e-9;
    time.push_back(rounded(row[0]));
    for (std::size_t k = 0; k < kept.size(); ++k) values[k].push_back(rounded(row[kept[k]]));
  }
  json out = {{"time", time}, {"columns", json::object()}};
  for (std::size_t k = 0; k < kept.size(); ++k) out["columns"][columns[kept[k]]] = values[k];
  return out;
}

// history.csv as (evaluations, best so far), at most kMaxHistoryPoints of them; none when the
// file is absent or lacks the columns (an older version's).
json historyOf(const fs::path& path) {
  json out = json::array();
  if (!fs::exists(path)) return out;
  const CsvTable table = readCsvFile(path.string());
  if (!table.has("evaluations") || !table.has("best_so_far")) return out;
  const std::vector<double> evaluations = table.numbers("evaluations");
  const std::vector<double> best = table.numbers("best_so_far");
  const std::size_t n = evaluations.size();
  const std::size_t step = std::max<std::size_t>(1, (n + kMaxHistoryPoints - 1) / kMaxHistoryPoints);
  for (std::size_t i = 0; i < n; i += step) out.push_back({evaluations[i], rounded(best[i])});
  if (n > 0 && (n - 1) % step != 0) out.push_back({evaluations[n - 1], rounded(best[n - 1])});
  return out;
}

// summary.md's tables, each with the heading above it, as their cells.
json summaryTablesOf(const std::string& markdown) {
  json tables = json::array();
  std::string heading, line;
  json current;  // the table being read, null between tables
  auto flush = [&] {
    if (!current.is_null()) tables.push_back(current);
    current = json();
  };
  std::istringstream in(markdown);
  while (std::getline(in, line)) {
    if (line.rfind("|", 0) != 0) {
      flush();
      if (line.rfind("## ", 0) == 0) heading = line.substr(3);
      continue;
    }
    std::vector<std::string> cells;
    for (const std::string& cell : splitCells(line.substr(1, line.size() - 2), '|')) {
      const auto first = cell.find_first_not_of(' ');
      const auto last = cell.find_last_not_of(' ');
      cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
    }
    if (!cells.empty() && cells[0].rfind("---", 0) == 0) continue;  // the separator row
    if (current.is_null()) current = {{"heading", heading}, {"header", cells}, {"rows", json::array()}};
    else current["rows"].push_back(cells);
  }
  flush();
  return tables;
}

struct RunFolder {
  fs::path folder;
  BestRun best;
  bool reference = false;
};

// The run of `folder`; InputError naming what it lacks.
RunFolder runFolderAt(const fs::path& folder, bool reference) {
  RunFolder run{folder, readBestRun((folder / "best.json").string()), reference};
  if (!fs::exists(folder / "timeseries.csv"))
    throw InputError((folder / "timeseries.csv").string(), 0, 0,
                     "missing: every run folder holds its best's timeseries.csv");
  return run;
}

}  // namespace

std::string resultsPageHtml(const fs::path& dir, const fs::path& reference) {
  if (!fs::is_directory(dir))
    throw InputError(dir.string(), 0, 0, "not a results folder (no such folder)");
  std::vector<fs::path> folders = {dir};
  for (const fs::path& f : resultFolders(dir)) folders.push_back(f);
  std::vector<RunFolder> runs;
  for (const fs::path& f : folders)
    if (fs::exists(f / "best.json")) runs.push_back(runFolderAt(f, false));
  if (runs.empty())
    throw InputError(dir.string(), 0, 0, "no run in it: no folder below holds a best.json");
  const std::size_t own = runs.size();
  if (!reference.empty()) runs.push_back(runFolderAt(reference, true));

  // The replay's run of each phase: its best.
  std::map<std::string, std::size_t> best_of_phase;
  for (std::size_t i = 0; i < own; ++i) {
    const auto [at, added] = best_of_phase.emplace(runs[i].best.phase, i);
    if (!added && runs[i].best.fitness > runs[at->second].best.fitness) at->second = i;
  }

  json data;
  data["title"] = runs.front().best.study;
  data["folder"] = dir.filename().string();
  const fs::path study = fs::exists(dir / "study.toml") ? dir / "study.toml"
                                                        : runs.front().folder / "study.toml";
  data["study"] = fs::exists(study) ? readTextFile(study.string(), "study file", kMaxTextBytes)
                                    : std::string();
  data["summary"] = fs::exists(dir / "summary.md")
                        ? summaryTablesOf(readTextFile((dir / "summary.md").string(),
                                                       "summary", kMaxTextBytes))
                        : json::array();
  data["runs"] = json::array();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunFolder& run = runs[i];
    const bool replayed = run.reference || best_of_phase.at(run.best.phase) == i;
    json metrics = json::object();
    for (const auto& [name, value] : run.best.metrics) metrics[name] = jsonNumber(rounded(value));
    data["runs"].push_back(
        {{"name", run.reference ? run.best.study + " seed " + std::to_string(run.best.seed) + " (" +
                                      std::to_string(run.best.evaluations) + " evaluations)"
                                : fs::relative(run.folder, dir).generic_string()},
         {"reference", run.reference},
         {"phase", run.best.phase},
         {"optimizer", run.best.optimizer},
         {"seed", run.best.seed},
         {"fitness", jsonNumber(run.best.fitness)},
         {"evaluations", run.best.evaluations},
         {"replayed", replayed},
         {"metrics", metrics},
         {"history", historyOf(run.folder / "history.csv")},
         {"series", seriesOf(run.folder / "timeseries.csv", replayed)}});
  }

  // JSON holds '<' only inside strings, where \u003c reads the same: no markup can close the
  // script element or open a comment.
  std::string data_text = data.dump();
  std::string safe;
  safe.reserve(data_text.size());
  for (const char c : data_text) {
    if (c == '<') safe += "\\u003c";
    else safe += c;
  }
  std::string three;
  try {
    three = readTextFile(kThreeJsPath, "three.js", std::size_t(8) << 20);
  } catch (const Error&) {
    throw Error(std::string("the results page embeds three.js from ") + kThreeJsPath +
                ", which is missing: install Debian's libjs-three (scripts/setup.sh does)");
  }
  if (three.find("</script") != std::string::npos)
    throw Error(std::string(kThreeJsPath) + " holds '</script': it cannot be embedded");
  std::string title;
  for (const char c : runs.front().best.study) {
    switch (c) {
      case '&': title += "&amp;"; break;
      case '<': title += "&lt;"; break;
      case '>': title += "&gt;"; break;
      case '"': title += "&quot;"; break;
      default: title += c;
    }
  }
  return "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
         "script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data:\">\n"
         "<title>gaitforge: " + title + "</title>\n<style>\n" + std::string(kResultsPageCss) +
         "</style>\n</head>\n<body>\n" + std::string(kResultsPageBody) +
         "<script type=\"application/json\" id=\"gf-data\">" + safe + "</script>\n<script>\n" +
         three + "\n</script>\n<script>\n" + std::string(kResultsPageJs) +
         "</script>\n</body>\n</html>\n";
}

std::string writeResultsPage(const fs::path& dir, const std::string& out,
                             const fs::path& reference) {
  const std::string html = resultsPageHtml(dir, reference);
  const std::string path = out.empty() ? (dir / "report.html").string() : out;
  writeFileAtomically(path, html);
  return fs::absolute(path).lexically_normal().string();
}

}  // namespace gaitforge
