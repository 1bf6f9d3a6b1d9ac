#pragma once
// The CSV files gaitforge writes (history.csv, timeseries.csv, comparison.csv, ...) read back:
// a header line, then rows of the same number of cells. No quoting: our files never need it.
#include <string>
#include <vector>

namespace gaitforge {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  // Index of a column; throws InputError naming `where` and the columns there are.
  std::size_t column(const std::string& name) const;
  bool has(const std::string& name) const;
  // A column's cells as numbers; throws InputError for a cell that is not one.
  std::vector<double> numbers(const std::string& name) const;

  std::string where;  // the file, for messages
};

// Throws InputError naming `where` and the line for a missing header or a ragged row.
CsvTable parseCsv(const std::string& text, const std::string& where);
// Reads and parses a file; throws InputError when it cannot be read.
CsvTable readCsvFile(const std::string& path);
// The cells of one line split at `separator` (a trailing separator makes an empty last cell).
std::vector<std::string> splitCells(const std::string& line, char separator = ',');
// One CSV cell as a number; throws InputError naming `where` and `line`.
double parseNumberCell(const std::string& cell, const std::string& where, int line);

}  // namespace gaitforge
