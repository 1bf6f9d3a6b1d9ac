// CSV tables read back strictly (issue 38): a number cell is a finite decimal, anything else is
// refused at file:line:column; a table is read row by row without holding more than a row.
#include "gaitforge/report/csv_table.h"

#include <gtest/gtest.h>

#include <sstream>
#include <streambuf>
#include <string>

#include "gaitforge/core/decimal_number.h"
#include "gaitforge/core/error.h"

namespace gaitforge {
namespace {

// Each of these read as a number through strtod: nan, infinities, overflow to infinity, hex.
const char* const kNotNumbers[] = {"nan", "inf", "-inf", "1e999", "0x1p3", "NaN", "-1e999",
                                   "infinity", " 1", "1 ", "1e", "--1", "1.2.3", ""};

TEST(CsvNumbers, NanInfinityOverflowAndHexAreRefusedAtTheirLineAndColumn) {
  for (const char* cell : kNotNumbers) {
    // Line 3, column 6: the cell after "0.25,".
    const CsvTable table =
        parseCsv(std::string("time_s,x_m\n0,1\n0.25,") + cell + "\n", "t.csv");
    try {
      table.numbers("x_m");
      ADD_FAILURE() << "'" << cell << "' was read as a number";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "t.csv");
      EXPECT_EQ(e.line(), 3) << e.what();
      EXPECT_EQ(e.column(), 6) << e.what();
      EXPECT_NE(e.message().find("x_m"), std::string::npos) << e.what();
      EXPECT_NE(e.message().find("'" + std::string(cell) + "' is "), std::string::npos)
          << e.what();
    }
  }
}

TEST(CsvNumbers, TheStreamingReaderRefusesThemAtTheSamePlace) {
  for (const char* cell : {"nan", "inf", "-inf", "1e999", "0x1p3"}) {
    std::istringstream in(std::string("time_s,x_m,y_m\n0,1,2\n\n0.5,3,") + cell + "\n");
    CsvReader reader(in, "s.csv");
    ASSERT_TRUE(reader.next());
    EXPECT_EQ(reader.number(2), 2.0);
    ASSERT_TRUE(reader.next());  // the empty line 3 is skipped
    EXPECT_EQ(reader.line(), 4);
    try {
      reader.number(2);
      ADD_FAILURE() << "'" << cell << "' was read as a number";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("s.csv:4:7: column 'y_m': '", 0), 0u) << e.what();
    }
  }
}

TEST(CsvNumbers, DecimalFormsReadExactly) {
  EXPECT_EQ(parseNumberCell("12", "t", 2), 12.0);
  EXPECT_EQ(parseNumberCell("-0.25", "t", 2), -0.25);
  EXPECT_EQ(parseNumberCell("+3", "t", 2), 3.0);
  EXPECT_EQ(parseNumberCell("5.", "t", 2), 5.0);
  EXPECT_EQ(parseNumberCell(".5", "t", 2), 0.5);
  EXPECT_EQ(parseNumberCell("1.5E-3", "t", 2), 1.5e-3);
  EXPECT_EQ(parseNumberCell("0.1", "t", 2), 0.1);
  EXPECT_EQ(parseNumberCell("1.7976931348623157e308", "t", 2), 1.7976931348623157e308);
  EXPECT_EQ(parseNumberCell("4.9e-324", "t", 2), 4.9e-324);  // the least subnormal
  EXPECT_EQ(parseNumberCell("1e-400", "t", 2), 0.0);         // below it: 0, not an error
}

TEST(CsvNumbers, AValueOfAHundredThousandDigitsIsReadOrRefusedWithoutCrashing) {
  std::string problem;
  EXPECT_FALSE(parseDecimal(std::string(100000, '7'), &problem));
  EXPECT_NE(problem.find("beyond a double's range"), std::string::npos) << problem;
  EXPECT_NE(problem.find("(100000 characters)"), std::string::npos) << problem;
  EXPECT_LT(problem.size(), 200u) << "the message should not quote the whole value";
  const auto third = parseDecimal("0." + std::string(100000, '3'));
  ASSERT_TRUE(third);
  EXPECT_DOUBLE_EQ(*third, 1.0 / 3.0);
  EXPECT_FALSE(parseDecimal(std::string(100000, '1') + "x"));
}

TEST(CsvNumbers, ControlCharactersInABadCellAreShownEscaped) {
  std::string problem;
  EXPECT_FALSE(parseDecimal("1\n\x1b[2J", &problem));
  EXPECT_EQ(problem.find('\n'), std::string::npos) << problem;
  EXPECT_NE(problem.find("'1\\x0a\\x1b[2J'"), std::string::npos) << problem;
}

TEST(CsvReaderTest, ARaggedRowIsRefusedAtItsLine) {
  std::istringstream in("a,b\n1,2\n3\n");
  CsvReader reader(in, "r.csv");
  ASSERT_TRUE(reader.next());
  try {
    reader.next();
    FAIL() << "a ragged row was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(e.message().find("1 cells where the header has 2"), std::string::npos);
  }
}

TEST(CsvReaderTest, ALineLongerThanAnyOfOursIsRefusedNotRead) {
  std::istringstream in("a\n" + std::string(3 << 20, '1') + "\n");
  CsvReader reader(in, "long.csv");
  try {
    reader.next();
    FAIL() << "a 3 MiB line was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(e.message().find("longer than"), std::string::npos) << e.what();
  }
}

// A stream of a header and `rows` rows made as they are read, counting the bytes handed out:
// a reader that took the whole table first would pull all of them.
class GeneratedTable : public std::streambuf {
 public:
  explicit GeneratedTable(long rows) : rows_(rows) {}
  std::size_t handedOut() const { return handed_out_; }

 protected:
  int_type underflow() override {
    if (next_ > rows_) return traits_type::eof();
    line_ = next_ == 0 ? "time_s,x_m,y_m\n"
                       : std::to_string(next_) + "," + std::to_string(next_ % 97) + ".25,-1e-3\n";
    ++next_;
    handed_out_ += line_.size();
    setg(line_.data(), line_.data(), line_.data() + line_.size());
    return traits_type::to_int_type(line_[0]);
  }

 private:
  long rows_, next_ = 0;
  std::size_t handed_out_ = 0;
  std::string line_;
};

TEST(CsvReaderTest, ReadsRowByRowHoldingOneRow) {
  GeneratedTable table(10'000'000);  // about 230 MB if read whole
  std::istream in(&table);
  CsvReader reader(in, "generated.csv");
  for (long row = 1; row <= 1000; ++row) {
    ASSERT_TRUE(reader.next());
    EXPECT_EQ(reader.number(0), static_cast<double>(row));
  }
  EXPECT_EQ(reader.line(), 1001);
  EXPECT_EQ(reader.cells().size(), 3u);
  // 1000 rows of about 20 bytes and a row's worth ahead: far from the table's size.
  EXPECT_LT(table.handedOut(), 1000u * 24 + 4096) << "the reader read ahead of its row";
}

TEST(CsvSample, EvenlySpacedRowsFromTheFirstToTheLast) {
  const std::string path = ::testing::TempDir() + "gaitforge-sample.csv";
  {
    std::ofstream out(path);
    out << "time_s,row\n";
    for (int r = 0; r < 100; ++r) out << r * 0.01 << ',' << r << '\n';
  }
  const CsvTable sample = readCsvSample(path, 8);
  ASSERT_EQ(sample.rows.size(), 8u);
  // round(k * 99 / 7), k = 0 .. 7
  EXPECT_EQ(sample.numbers("row"), (std::vector<double>{0, 14, 28, 42, 57, 71, 85, 99}));
  EXPECT_EQ(sample.lines.front(), 2);
  EXPECT_EQ(sample.lines.back(), 101);
  EXPECT_EQ(readCsvSample(path, 200).rows.size(), 100u);  // all, when fewer than asked
  std::remove(path.c_str());
}

}  // namespace
}  // namespace gaitforge
