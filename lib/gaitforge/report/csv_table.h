#pragma once
// The CSV files gaitforge writes (history.csv, timeseries.csv, comparison.csv, ...) read back:
// a header line, then rows of the same number of cells. No quoting: our files never need it.
// Two ways to read one: whole (CsvTable, for the small tables) or row by row (CsvReader, for a
// time series of any length, holding one row). Number cells are decimal and finite
// (core/decimal_number.h); a bad one is named at file:line:column, the column being the
// cell's first character on its line.
#include <cstddef>
#include <fstream>
#include <istream>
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
  // The file's line of each row (empty lines are skipped, so not always index + 2).
  std::vector<int> lines;
  // The file's line of row `row` (index + 2 for a table built without `lines`).
  int lineOf(std::size_t row) const;
};

// Throws InputError naming `where` and the line for a missing header or a ragged row.
CsvTable parseCsv(const std::string& text, const std::string& where);
// Reads and parses a file; throws InputError when it cannot be read.
CsvTable readCsvFile(const std::string& path);
// The header and at most `count` of the file's rows, evenly spaced from the first to the last
// (row round(k (n - 1) / (count - 1)) of n, k = 0 .. count - 1; every row when n <= count),
// read in two streaming passes (count, then keep): what a figure of a few instants needs from
// a long series.
CsvTable readCsvSample(const std::string& path, std::size_t count);
// The cells of one line split at `separator` (a trailing separator makes an empty last cell).
std::vector<std::string> splitCells(const std::string& line, char separator = ',');
// One CSV cell as a number; throws InputError naming `where`, `line` and, when given, the
// cell's column (its first character's position on the line, from 1) and its column's name.
double parseNumberCell(const std::string& cell, const std::string& where, int line,
                       int column = 0, const std::string& name = "");
// The position on its line (from 1) of cell `index` of `cells` (no quoting: the lengths of the
// cells before it, each with its separator).
int cellColumn(const std::vector<std::string>& cells, std::size_t index);

// A CSV file read row by row: the reader holds the header and the current row only, so a
// table of any length reads in memory of one row. Empty lines are skipped and a line's
// trailing '\r' dropped, as parseCsv does.
class CsvReader {
 public:
  // Opens `path` and reads its header. Throws InputError naming it when it cannot be opened,
  // is not a regular file (a device or FIFO would never end) or has no header line.
  explicit CsvReader(const std::string& path);
  // Reads from `in` (which must outlive the reader), named `where` in messages.
  CsvReader(std::istream& in, std::string where);

  const std::vector<std::string>& header() const { return header_; }
  const std::string& where() const { return where_; }

  // Reads the next row; false at the end of the file. Throws InputError at the row's line for
  // a row whose cell count differs from the header's, or a line longer than 1 MiB (no table
  // of ours has one; a file without line ends is not read into memory whole).
  bool next();
  // The current row: its cells, its text (without line end) and its line in the file.
  const std::vector<std::string>& cells() const { return cells_; }
  const std::string& text() const { return text_; }
  int line() const { return line_; }
  // Cell `index` of the current row as a number; throws InputError at file:line:column.
  double number(std::size_t index) const;

 private:
  void readHeader();

  std::ifstream file_;
  std::istream* in_;
  std::string where_;
  std::vector<std::string> header_;
  std::vector<std::string> cells_;
  std::string text_;
  int line_ = 0;
};

}  // namespace gaitforge
