#pragma once
// timeseries.csv (sim/recorder.h writes it) read back row by row, as strictly as the recorder
// writes it: the first column is the time (time_s, or time as OpenSim names it), every cell a
// finite decimal number (core/decimal_number.h), the time strictly increasing from row to row.
// A series of any length reads in memory of one row (report/csv_table.h CsvReader). Export and
// plot read every series through it.
#include <istream>
#include <string>
#include <vector>

#include "gaitforge/report/csv_table.h"

namespace gaitforge {

class TimeSeriesReader {
 public:
  // Opens `path` and checks its header; throws InputError naming it (line 1 for a header whose
  // first column is not the time).
  explicit TimeSeriesReader(const std::string& path);
  // Reads from `in` (which must outlive the reader), named `where` in messages.
  TimeSeriesReader(std::istream& in, const std::string& where);

  const std::vector<std::string>& columns() const { return csv_.header(); }
  const std::string& where() const { return csv_.where(); }

  // Reads and checks the next row; false at the end. Throws InputError at file:line:column
  // for a ragged row, a cell that is not a number, or a time not after the previous row's.
  bool next();
  // The current row: its numbers (as many as the columns) and its text as in the file
  // (without the line end); and the rows read so far.
  const std::vector<double>& values() const { return values_; }
  const std::string& text() const { return csv_.text(); }
  long rows() const { return rows_; }

 private:
  void checkHeader();

  CsvReader csv_;
  std::vector<double> values_;
  long rows_ = 0;
  int previous_line_ = 0;
};

}  // namespace gaitforge
