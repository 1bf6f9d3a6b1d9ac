// Exporting the best run's time series: OpenSim .sto text that parses back to the same
// numbers (angles in degrees, as its header says), and the choice of the best run.
#include "gaitforge/report/time_series_export.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gaitforge/core/error.h"

namespace gaitforge {
namespace {

namespace fs = std::filesystem;

const char* kCsv =
    "time_s,left_elbow_pitch_angle_rad,left_elbow_pitch_speed_rad_s,left_elbow_pitch_torque_Nm,"
    "foot_height_m\n"
    "0,0.5,-1.25,0.125,0.01\n"
    "0.01,0.523598775598,3.14159265358979,-2.5e-3,0.0099\n";

TEST(StoExport, HeaderAsOpenSimStorageVersion1) {
  const std::string sto = stoText(parseTimeSeriesCsv(kCsv, "t.csv"), "gaitforge walking_ga_seed-1");
  std::istringstream in(sto);
  std::string line;
  const std::vector<std::string> expected = {
      "gaitforge walking_ga_seed-1", "version=1", "nRows=2", "nColumns=5", "inDegrees=yes",
      "endheader",
      "time\tleft_elbow_pitch_angle_deg\tleft_elbow_pitch_speed_deg_s\t"
      "left_elbow_pitch_torque_Nm\tfoot_height_m"};
  for (const std::string& want : expected) {
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line, want);
  }
}

TEST(StoExport, ParsesBackToTheSameNumbersWithAnglesInDegrees) {
  const TimeSeriesTable csv = parseTimeSeriesCsv(kCsv, "t.csv");
  std::string name;
  const TimeSeriesTable sto = parseSto(stoText(csv, "run"), "t.sto", &name);
  EXPECT_EQ(name, "run");
  ASSERT_EQ(sto.rows.size(), 2u);
  ASSERT_EQ(sto.columns.size(), 5u);
  for (std::size_t r = 0; r < 2; ++r) {
    EXPECT_DOUBLE_EQ(sto.rows[r][0], csv.rows[r][0]);                          // time
    EXPECT_NEAR(sto.rows[r][1], csv.rows[r][1] * 180 / M_PI, 1e-8);           // angle
    EXPECT_NEAR(sto.rows[r][2], csv.rows[r][2] * 180 / M_PI, 1e-8);           // speed
    EXPECT_NEAR(sto.rows[r][3], csv.rows[r][3], 1e-12);                        // torque
    EXPECT_NEAR(sto.rows[r][4], csv.rows[r][4], 1e-12);                        // metres
  }
  EXPECT_NEAR(sto.rows[1][1], 30.0, 1e-9);   // 0.5236 rad
  EXPECT_NEAR(sto.rows[1][2], 180.0, 1e-9);  // pi rad/s
}

TEST(StoExport, BadInputNamesFileAndLine) {
  try {
    parseTimeSeriesCsv("time_s,b\n1,2\n3\n", "ragged.csv");
    FAIL() << "a ragged row was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ragged.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseTimeSeriesCsv("a,b\n1,x\n", "word.csv"), InputError);
  EXPECT_THROW(parseSto("name\nversion=1\nnRows=3\nnColumns=1\ninDegrees=no\nendheader\ntime\n0\n",
                        "short.sto", nullptr),
               InputError);
}

// A series whose time goes back, or stands still, is no recording: refused at the row's line,
// column 1 (the time's cell), naming the line before.
TEST(TimeSeriesCsv, TimeThatDoesNotIncreaseIsRefusedAtItsLine) {
  for (const char* third : {"0.01", "0.02", "-5"}) {
    try {
      parseTimeSeriesCsv(std::string("time_s,x_m\n0,1\n\n0.02,1\n") + third + ",1\n", "t.csv");
      ADD_FAILURE() << "time " << third << " after 0.02 was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), 5) << e.what();
      EXPECT_EQ(e.column(), 1) << e.what();
      EXPECT_NE(e.message().find("is not after 0.02 on line 4"), std::string::npos) << e.what();
    }
  }
}

TEST(TimeSeriesCsv, NonNumbersAreRefusedAtTheirColumn) {
  for (const char* cell : {"nan", "inf", "-inf", "1e999", "0x1p3"}) {
    try {
      parseTimeSeriesCsv(std::string("time_s,x_m,y_m\n0,1,") + cell + "\n", "t.csv");
      ADD_FAILURE() << cell << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), 2) << e.what();
      EXPECT_EQ(e.column(), 5) << e.what();
    }
  }
}

class ExportFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gaitforge-export-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void addRun(const std::string& optimizer, int seed, double fitness, const std::string& csv) {
    const fs::path run = dir_ / "walking" / optimizer / ("seed-" + std::to_string(seed));
    fs::create_directories(run);
    std::ofstream(run / "best.json") << "{\"phase\": \"walking\", \"optimizer\": \"" << optimizer
                                     << "\", \"seed\": " << seed << ", \"fitness\": " << fitness
                                     << "}";
    std::ofstream(run / "timeseries.csv") << csv;
  }
  fs::path dir_;
};

TEST_F(ExportFolder, TheBestRunOfEachPhaseIsExported) {
  addRun("ga", 1, 0.8, kCsv);
  addRun("ga", 2, 0.9, "time_s,x_rad\n0,1\n");
  addRun("nlopt:LN_SBPLX", 1, 0.85, kCsv);
  const auto folders = bestRunFolders(dir_.string());
  ASSERT_EQ(folders.size(), 1u);
  EXPECT_EQ(fs::path(folders[0]).filename(), "seed-2");
  const auto written = exportBestTimeSeries(dir_.string(), "sto");
  ASSERT_EQ(written.size(), 1u);
  EXPECT_EQ(fs::path(written[0]), dir_ / "export" / "walking_ga_seed-2.sto");
  std::ifstream in(written[0]);
  std::stringstream text;
  text << in.rdbuf();
  const TimeSeriesTable sto = parseSto(text.str(), written[0], nullptr);
  ASSERT_EQ(sto.rows.size(), 1u);
  EXPECT_NEAR(sto.rows[0][1], 180 / M_PI, 1e-8);

  const auto csv = exportBestTimeSeries(dir_.string(), "csv");
  std::ifstream csv_in(csv.at(0));
  std::stringstream csv_text;
  csv_text << csv_in.rdbuf();
  EXPECT_EQ(csv_text.str(), "time_s,x_rad\n0,1\n");  // the run's file as it is
}

// Ctrl-C before the export: nothing is written, not even the folder.
TEST_F(ExportFolder, AStopRequestedWritesNothing) {
  addRun("ga", 1, 0.8, kCsv);
  const std::atomic<bool> stop{true};
  EXPECT_TRUE(exportBestTimeSeries(dir_.string(), "sto", &stop).empty());
  EXPECT_FALSE(fs::exists(dir_ / "export"));
}

TEST_F(ExportFolder, NoRunsOrUnknownFormatIsAnInputError) {
  fs::create_directories(dir_);
  EXPECT_THROW(bestRunFolders(dir_.string()), InputError);
  addRun("ga", 1, 0.8, kCsv);
  EXPECT_THROW(exportBestTimeSeries(dir_.string(), "mot"), InputError);
}

}  // namespace
}  // namespace gaitforge
