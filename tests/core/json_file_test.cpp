// JSON files read back strictly (issue 38): a number beyond a double's range is refused at
// file:line:column (the JSON parser refused it too, but at no line, quoting it whole).
#include "gaitforge/core/json_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "gaitforge/core/error.h"
#include "gaitforge/report/best_run.h"

namespace gaitforge {
namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "gaitforge-json-" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(JsonFile, ABestJsonFitnessOf1e999IsRefusedAtItsLineAndColumn) {
  const std::string path = writeTemp("best.json",
                                     "{\n  \"phase\": \"walking\",\n  \"optimizer\": \"ga\",\n"
                                     "  \"fitness\": 1e999,\n  \"seed\": 1\n}\n");
  try {
    const BestRun best = readBestRun(path);
    ADD_FAILURE() << "read, fitness " << best.fitness;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 4) << e.what();
    EXPECT_EQ(e.column(), 14) << e.what();
    EXPECT_NE(e.message().find("'1e999' is beyond a double's range"), std::string::npos)
        << e.what();
  }
  std::remove(path.c_str());
}

TEST(JsonFile, OverflowingNumbersAnywhereAreRefused) {
  // A metric, a negative gene, a whole number of 400 digits (too large for any integer type,
  // so the parser makes it a double: infinity), deep in an array.
  for (const std::string& number :
       {std::string("-1e400"), std::string("1") + std::string(400, '0'), std::string("2E+309")}) {
    const std::string path =
        writeTemp("evaluation.json", "{\"phase\": \"p\", \"metrics\": {\"x\": [[0.5, " + number +
                                         "]]}}");
    try {
      readJsonFile(path, "evaluation");
      ADD_FAILURE() << number.substr(0, 20) << " was read";
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), 1);
      EXPECT_EQ(e.column(), 40) << e.what();
    }
    std::remove(path.c_str());
  }
}

TEST(JsonFile, NumbersInStringsAndTinyNumbersAreData) {
  // Text that looks like an overflow inside strings (one with an escaped quote before it) is
  // not a number; 1e-400 is one, read as 0.
  const std::string path = writeTemp(
      "strings.json", "{\"note\": \"1e999\", \"quoted \\\"1e999\": \"x\\\\\", \"tiny\": 1e-400}");
  const nlohmann::json json = readJsonFile(path, "test file");
  EXPECT_EQ(json["note"], "1e999");
  EXPECT_EQ(json["tiny"].get<double>(), 0.0);
  std::remove(path.c_str());
}

TEST(JsonFile, NullStaysTheUndefinedNumberWeWrite) {
  // best.json writes a number it does not have (NaN, infinity) as null: read back as NaN.
  const std::string path =
      writeTemp("null.json", "{\"phase\": \"walking\", \"fitness\": null, \"metrics\": {\"cot\": null}}");
  const BestRun best = readBestRun(path);
  EXPECT_TRUE(std::isnan(best.fitness));
  ASSERT_EQ(best.metrics.size(), 1u);
  EXPECT_TRUE(std::isnan(best.metrics[0].second));
  std::remove(path.c_str());
}

}  // namespace
}  // namespace gaitforge
