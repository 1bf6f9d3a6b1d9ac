// A study's front over every run of a phase (run/front.h studyFrontCsv): the rows no other
// run's row dominates, on hand-made front.csv files.
#include "gaitforge/run/front.h"

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "gaitforge/core/error.h"
#include "gaitforge/report/csv_table.h"

namespace gaitforge {
namespace {

namespace fs = std::filesystem;

class StudyFront : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gaitforge_study_front_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }
  fs::path dir_;
};

TEST_F(StudyFront, KeepsTheRowsNoRunDominatesBestFirst) {
  const std::string header = "evaluation,fitness,objective_1,objective_2,forward_speed_m_s\n";
  // a: (0.1, 0.9) and (0.2, 0.5); b: (0.2, 0.6), which dominates a's (0.2, 0.5), (0.05, 0.8),
  // which a's (0.1, 0.9) dominates, and (0.1, 0.9) again.
  const std::string a = write("a.csv", header + "10,0.5,0.1,0.9,0.1\n20,0.6,0.2,0.5,0.2\n");
  const std::string b = write("b.csv", header + "7,0.7,0.2,0.6,0.2\n8,0.4,0.05,0.8,0.05\n"
                                               "9,0.5,0.1,0.9,0.1\n");
  const std::string empty = write("c.csv", "");
  const CsvTable front = parseCsv(
      studyFrontCsv({{"ga/seed-1", a}, {"nsga2/seed-1", b}, {"ga/seed-2", empty}}), "front");
  ASSERT_EQ(front.header.front(), "run");
  ASSERT_EQ(front.rows.size(), 2u);
  // Ordered by objective 1, descending; of the equal (0.1, 0.9) rows the first file's stays.
  EXPECT_EQ(front.rows[0][0], "nsga2/seed-1");
  EXPECT_EQ(front.rows[0][1], "7");
  EXPECT_EQ(front.rows[1][0], "ga/seed-1");
  EXPECT_EQ(front.rows[1][1], "10");
  EXPECT_EQ(front.numbers("forward_speed_m_s"), (std::vector<double>{0.2, 0.1}));

  EXPECT_EQ(studyFrontCsv({{"ga/seed-2", empty}}), "");
  const std::string other = write("d.csv", "evaluation,fitness,objective_1,objective_2\n1,0,0,0\n");
  EXPECT_THROW(studyFrontCsv({{"ga/seed-1", a}, {"x", other}}), InputError);
}

}  // namespace
}  // namespace gaitforge
