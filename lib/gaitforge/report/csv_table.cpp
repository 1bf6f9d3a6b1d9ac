#include "gaitforge/report/csv_table.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "gaitforge/core/decimal_number.h"
#include "gaitforge/core/error.h"
#include "gaitforge/core/text_file.h"

namespace gaitforge {

namespace {

// A line longer than this is no row of ours (the quadruped's widest, about 200 channels, is a
// few kB): refused rather than read into memory whole.
constexpr std::size_t kMaxLineBytes = std::size_t(1) << 20;

// `line`'s cells into `cells`, reusing its strings (a long series splits millions of lines).
void splitInto(const std::string& line, char separator, std::vector<std::string>& cells) {
  std::size_t n = 0, begin = 0;
  while (true) {
    const std::size_t end = line.find(separator, begin);
    const std::size_t stop = end == std::string::npos ? line.size() : end;
    if (n == cells.size()) cells.emplace_back();
    cells[n++].assign(line, begin, stop - begin);
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  cells.resize(line.empty() ? 0 : n);
}

// The next line of `in` into `line` (without its '\n' or a trailing '\r'); false at the end.
bool readLine(std::istream& in, std::string& line, const std::string& where, int number) {
  line.clear();
  char chunk[4096];
  while (true) {
    in.getline(chunk, sizeof chunk);
    const auto n = static_cast<std::size_t>(in.gcount());
    if (in.bad())
      throw InputError(where, number, 0, std::string("cannot read: ") + std::strerror(errno));
    if (in.eof()) {  // the last line, without a line end (or nothing left)
      line.append(chunk, n);
      if (line.empty()) return false;
      break;
    }
    if (in.fail()) {  // the chunk filled before the line ended
      line.append(chunk, n);
      in.clear();
      if (line.size() > kMaxLineBytes)
        throw InputError(where, number, 0,
                         fmt::format("a line longer than {} bytes: not a table gaitforge wrote",
                                     kMaxLineBytes));
      continue;
    }
    line.append(chunk, n - 1);  // n counts the '\n'
    break;
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

std::string raggedRow(std::size_t cells, std::size_t header) {
  return fmt::format("{} cells where the header has {}", cells, header);
}

}  // namespace

std::vector<std::string> splitCells(const std::string& line, char separator) {
  std::vector<std::string> cells;
  splitInto(line, separator, cells);
  return cells;
}

int cellColumn(const std::vector<std::string>& cells, std::size_t index) {
  std::size_t column = 1;
  for (std::size_t i = 0; i < index && i < cells.size(); ++i) column += cells[i].size() + 1;
  return static_cast<int>(column);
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

int CsvTable::lineOf(std::size_t row) const {
  return row < lines.size() ? lines[row] : static_cast<int>(row + 2);
}

std::vector<double> CsvTable::numbers(const std::string& name) const {
  const std::size_t c = column(name);
  std::vector<double> values;
  values.reserve(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (const auto value = parseDecimal(rows[r][c])) {
      values.push_back(*value);
      continue;
    }
    parseNumberCell(rows[r][c], where, lineOf(r), cellColumn(rows[r], c), name);  // throws
  }
  return values;
}

double parseNumberCell(const std::string& cell, const std::string& where, int line, int column,
                       const std::string& name) {
  std::string problem;
  if (const auto value = parseDecimal(cell, &problem)) return *value;
  throw InputError(where, line, column,
                   (name.empty() ? std::string() : "column '" + name + "': ") + problem);
}

CsvTable parseCsv(const std::string& text, const std::string& where) {
  std::istringstream in(text);
  CsvReader reader(in, where);
  CsvTable table;
  table.where = where;
  table.header = reader.header();
  while (reader.next()) {
    table.rows.push_back(reader.cells());
    table.lines.push_back(reader.line());
  }
  return table;
}

CsvTable readCsvFile(const std::string& path) { return parseCsv(readTextFile(path), path); }

CsvTable readCsvSample(const std::string& path, std::size_t count) {
  std::size_t rows = 0;
  {
    CsvReader counting(path);
    while (counting.next()) ++rows;
  }
  CsvReader reader(path);
  CsvTable table;
  table.where = path;
  table.header = reader.header();
  // The rows wanted, in increasing order: k (n - 1) / (count - 1) rounded.
  std::vector<std::size_t> wanted;
  for (std::size_t k = 0; k < count && k < rows; ++k)
    wanted.push_back(rows <= count || count == 1
                         ? k
                         : static_cast<std::size_t>(std::lround(
                               static_cast<double>(k) * static_cast<double>(rows - 1) /
                               static_cast<double>(count - 1))));
  std::size_t row = 0, next_wanted = 0;
  while (next_wanted < wanted.size() && reader.next()) {
    if (row == wanted[next_wanted]) {
      table.rows.push_back(reader.cells());
      table.lines.push_back(reader.line());
      ++next_wanted;
    }
    ++row;
  }
  // The file changed between the passes (a run writing it would have written it whole):
  // a short second pass is a damaged table.
  if (next_wanted < wanted.size())
    throw InputError(path, reader.line(), 0, "the table ended early while being read");
  return table;
}

CsvReader::CsvReader(const std::string& path) : in_(&file_), where_(path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    throw InputError(path, 0, 0,
                     std::filesystem::exists(path, error) ? "cannot read table: not a regular file"
                                                          : "cannot read table: no such file");
  file_.open(path, std::ios::binary);
  if (!file_) throw InputError(path, 0, 0, std::string("cannot read table: ") + std::strerror(errno));
  readHeader();
}

CsvReader::CsvReader(std::istream& in, std::string where) : in_(&in), where_(std::move(where)) {
  readHeader();
}

void CsvReader::readHeader() {
  std::string line;
  if (!readLine(*in_, line, where_, 1) || line.empty())
    throw InputError(where_, 1, 0, "no header line");
  line_ = 1;
  splitInto(line, ',', header_);
}

bool CsvReader::next() {
  do {
    if (!readLine(*in_, text_, where_, line_ + 1)) {
      cells_.clear();
      return false;
    }
    ++line_;
  } while (text_.empty());
  splitInto(text_, ',', cells_);
  if (cells_.size() != header_.size())
    throw InputError(where_, line_, 0, raggedRow(cells_.size(), header_.size()));
  return true;
}

double CsvReader::number(std::size_t index) const {
  // The column is counted only for the message: counting it for every cell would cost a
  // row's width per cell.
  if (const auto value = parseDecimal(cells_.at(index))) return *value;
  return parseNumberCell(cells_[index], where_, line_, cellColumn(cells_, index),
                         header_.at(index));
}

}  // namespace gaitforge
