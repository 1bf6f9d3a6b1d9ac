// CheckedToml and its message helpers: typed reads that refuse the wrong type at the node's
// line and column, and the texts the study parser's messages are made of.
#include "gaitforge/study/checked_toml.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gaitforge/core/error.h"

namespace gaitforge::study {
namespace {

TEST(CheckedTomlTest, NumbersAreWrittenAsShortAsTheyReadBack) {
  EXPECT_EQ(formatNumber(0.1), "0.1");
  EXPECT_EQ(formatNumber(2.0), "2");
  EXPECT_EQ(formatNumber(100000.0), "100000");
  EXPECT_EQ(formatNumber(-2.5), "-2.5");
  EXPECT_EQ(formatNumber(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(formatNumber(std::nan("")), "nan");
  EXPECT_EQ(formatNumber(-INFINITY), "-inf");
}

TEST(CheckedTomlTest, PathsQuoteKeysThatAreNotBare) {
  EXPECT_EQ(child("", "phase"), "phase");
  EXPECT_EQ(child("phase[0]", "gene"), "phase[0].gene");
  EXPECT_EQ(child("options", "a.b"), "options.\"a.b\"");
  EXPECT_EQ(child("x", "say \"hi\""), "x.\"say \\\"hi\\\"\"");
  EXPECT_EQ(item("study.seeds", 2), "study.seeds[2]");
  EXPECT_EQ(joinNames({}), "(none)");
  EXPECT_EQ(joinNames({"ga", "cmaes"}), "ga, cmaes");
}

// The protected reads, opened up for the test.
class Reader : public CheckedToml {
 public:
  using CheckedToml::CheckedToml;
  using CheckedToml::asInteger;
  using CheckedToml::asNumber;
  using CheckedToml::checkKeys;
};

TEST(CheckedTomlTest, WrongTypesAreRefusedAtTheirLineAndColumn) {
  const toml::table root = toml::parse("a = 6\nb = 2.5\nc = \"x\"\nd = 500.0\n");
  const Reader reader("f.toml");
  EXPECT_DOUBLE_EQ(reader.asNumber(*root.get("a"), "a"), 6.0);  // an integer is a number
  EXPECT_EQ(reader.asInteger(*root.get("d"), "d"), 500);          // 500.0 names an integer
  try {
    reader.asInteger(*root.get("b"), "b");
    FAIL() << "2.5 was read as an integer";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("f.toml:2:"), std::string::npos) << what;
    EXPECT_NE(what.find("b must be an integer, got 2.5"), std::string::npos) << what;
  }
  try {
    reader.asNumber(*root.get("c"), "c");
    FAIL() << "a string was read as a number";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("c must be a number, got a string"), std::string::npos)
        << e.what();
  }
  try {
    reader.checkKeys(root, "", "at the top level", {"a", "b", "d"});
    FAIL() << "unknown key c was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("f.toml:3:"), std::string::npos) << what;
    EXPECT_NE(what.find("unknown key c at the top level; valid keys: a, b, d"), std::string::npos)
        << what;
  }
}

}  // namespace
}  // namespace gaitforge::study
