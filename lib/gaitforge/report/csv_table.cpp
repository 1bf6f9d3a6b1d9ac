#include "gaitforge/report/csv_table.h"

#include <cstdlib>
#include <sstream>

#include <fmt/format.h>

#include "gaitforge/core/error.h"
#include "gaitforge/core/text_file.h"

namespace gaitforge {

std::vector<std::string> splitCells(const std::string& line, char separator) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, separator)) cells.push_back(cell);
  if (!line.empty() && line.back() == separator) cells.push_back("");
  return cells;
}

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  std::string names;
  for (const auto& h : header) names += (names.empty() ? "" : ", ") + h;
  throw InputError(where + ": no column '" + name + "' (columns: " + names + ")");
}

bool CsvTable::has(const std::string& name) const {
  for (const auto& h : header)
    if (h == name) return true;
  return false;
}

std::vector<double> CsvTable::numbers(const std::string& name) const {
  const std::size_t c = column(name);
  std::vector<double> values;
  values.reserve(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r)
    values.push_back(parseNumberCell(rows[r][c], where, static_cast<int>(r + 2)));
  return values;
}

double parseNumberCell(const std::string& cell, const std::string& where, int line) {
  const char* begin = cell.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (cell.empty() || end == begin || *end != '\0')
    throw InputError(where, line, 0, "'" + cell + "' is not a number");
  return value;
}

CsvTable parseCsv(const std::string& text, const std::string& where) {
  CsvTable table;
  table.where = where;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (number == 1) {
      if (line.empty()) throw InputError(where, 1, 0, "no header line");
      table.header = splitCells(line);
      continue;
    }
    if (line.empty()) continue;
    std::vector<std::string> cells = splitCells(line);
    if (cells.size() != table.header.size())
      throw InputError(where, number, 0,
                       fmt::format("{} cells where the header has {}", cells.size(),
                                   table.header.size()));
    table.rows.push_back(std::move(cells));
  }
  if (number == 0) throw InputError(where, 1, 0, "no header line");
  return table;
}

CsvTable readCsvFile(const std::string& path) { return parseCsv(readTextFile(path), path); }

}  // namespace gaitforge
