#pragma once
// Time series for other tools: the best run of each phase in a results folder, as CSV (what
// the run wrote) or as an OpenSim Storage file (.sto), which OpenSim's and SCONE's tools read.
//
// .sto layout (OpenSim Storage version 1):
//   <name>
//   version=1
//   nRows=<rows>
//   nColumns=<columns, time included>
//   inDegrees=yes
//   endheader
//   time<TAB>column<TAB>...
//   <rows, tab-separated>
// Because the header says inDegrees=yes, every column in radians (name ending _rad) or radians
// per second (_rad_s) is converted to degrees (_deg, _deg_s); other columns keep their units,
// which stay in their names. The first column, time_s in our CSV, is named "time" as OpenSim
// expects.
#include <atomic>
#include <string>
#include <vector>

namespace gaitforge {

struct TimeSeriesTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  // each as long as columns
};

// Parses a timeseries.csv (header line, then numbers) whole, as report/time_series_reader.h
// reads it. Throws InputError naming `where`, the line and the column for a ragged row, a cell
// that is not a number or a time that does not increase.
TimeSeriesTable parseTimeSeriesCsv(const std::string& text, const std::string& where);

// The .sto text of `table` (columns as in our CSV) under the name line `name`.
std::string stoText(const TimeSeriesTable& table, const std::string& name);
// Reads a .sto file back (any inDegrees; values as written). Throws InputError naming `where`
// for a missing header key, a count that does not match, or a cell that is not a number.
TimeSeriesTable parseSto(const std::string& text, const std::string& where, std::string* name);

// The run folders (…/<phase>/<optimizer>/seed-<N>) under `results_dir` that hold the best
// run of their phase (highest fitness in best.json, with a timeseries.csv beside it), one per
// phase in phase-name order. `results_dir` may itself be a run folder. Throws InputError when
// there is none.
std::vector<std::string> bestRunFolders(const std::string& results_dir);

// Writes the best run of each phase of `results_dir` into results_dir/export/ as
// <phase>_<optimizer>_seed-<N>.<format> (format "csv": the run's timeseries.csv as it is, its
// lines ending in '\n'; "sto": converted), each atomically; returns the paths written. Every
// series is checked (report/time_series_reader.h) before the first file is written, then
// streamed from its file to the export: memory stays that of a few rows, whatever the length.
// When `stop` is set (Ctrl-C) it stops after the row it is at and returns the files finished
// before; the one being written is dropped whole.
std::vector<std::string> exportBestTimeSeries(const std::string& results_dir,
                                              const std::string& format,
                                              const std::atomic<bool>* stop = nullptr);

}  // namespace gaitforge
