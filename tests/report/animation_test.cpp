// The frames `gaitforge animate` draws (report/animation.h), from a small recorded table.
#include "gaitforge/report/animation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "gaitforge/core/error.h"
#include "gaitforge/report/gnuplot.h"

namespace gaitforge {
namespace {

// 1 s at 100 Hz: a link from (t, 0.1, 0) to (t, 0.2, 0) moving forward at 1 m/s, a foot
// below it that touches down at 0.5 s.
std::string movingLinkCsv() {
  std::string text =
      "time_s,link_from_x_m,link_from_y_m,link_from_z_m,link_to_x_m,link_to_y_m,link_to_z_m,"
      "foot_contact,foot_x_m,foot_y_m,foot_z_m,com_x_m,com_y_m,com_z_m\n";
  for (int i = 0; i <= 100; ++i) {
    const double t = i / 100.0;
    text += std::to_string(t) + "," + std::to_string(t) + ",0.1,0," + std::to_string(t) +
            ",0.2,0," + (t >= 0.5 ? "1" : "0") + "," + std::to_string(t) + ",0.02,0," +
            std::to_string(t) + ",0.15,0\n";
  }
  return text;
}
CsvTable movingLink() { return parseCsv(movingLinkCsv(), "moving.csv"); }

// The message of the InputError that animationFrames throws for `table`, or "" if none.
std::string refusal(const CsvTable& table, int fps = 25) {
  try {
    animationFrames(table, fps);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The moving link's table with the time cell of data row `row` (0-based) replaced.
CsvTable withTime(int row, const std::string& time) {
  CsvTable table = movingLink();
  table.rows[row][0] = time;
  return table;
}

TEST(Animation, OneFramePerFrameTimeAtRealTime) {
  const AnimationFrames f = animationFrames(movingLink(), 25);
  ASSERT_EQ(f.times.size(), 26u);  // 0, 0.04, ..., 1.0
  for (std::size_t k = 0; k < f.times.size(); ++k) {
    EXPECT_NEAR(f.times[k], 0.04 * k, 1e-6);
    ASSERT_EQ(f.segments[k].size(), 1u);
    EXPECT_NEAR(f.segments[k][0][0], 0.04 * k, 1e-6);  // the link's x moves with time
    EXPECT_NEAR(f.com_x[k], 0.04 * k, 1e-6);
    ASSERT_EQ(f.feet[k].size(), 1u);
    EXPECT_EQ(f.feet[k][0][3], f.times[k] >= 0.5 ? 1.0 : 0.0);  // contact colours the foot
  }
  EXPECT_NEAR(f.top, 0.2, 1e-9);
}

TEST(Animation, ATableWithNothingToDrawIsRefusedNamingIt) {
  const CsvTable bare = parseCsv("time_s,com_x_m,com_z_m\n0,0,0\n1,1,0\n", "bare.csv");
  try {
    animationFrames(bare, 25);
    FAIL() << "a table without shapes or feet was animated";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bare.csv"), std::string::npos) << e.what();
  }
}

TEST(Animation, TimesThatAreNotFiniteOrDoNotIncreaseAreRefusedAtTheirLine) {
  // Row 4 is line 6 of the file (the header is line 1); time_s is column 1.
  for (const char* bad : {"nan", "inf", "-inf", "1e999"})
    EXPECT_NE(refusal(withTime(4, bad)).find("moving.csv:6:"), std::string::npos)
        << bad << ": " << refusal(withTime(4, bad));
  const std::string back = refusal(withTime(4, "0.01"));  // after 0.03
  EXPECT_NE(back.find("moving.csv:6:1:"), std::string::npos) << back;
  EXPECT_NE(back.find("times must increase"), std::string::npos) << back;
  const std::string same = refusal(withTime(4, "0.03"));
  EXPECT_NE(same.find("moving.csv:6:1:"), std::string::npos) << same;
}

TEST(Animation, TheFrameCountIsBounded) {
  // Two samples: a link standing still from 0 to `end` s.
  auto still = [](double end) {
    return parseCsv(fmt::format("time_s,link_from_x_m,link_from_y_m,link_from_z_m,link_to_x_m,"
                                "link_to_y_m,link_to_z_m,com_x_m,com_z_m\n0,0,0,0,0,1,0,0,0\n"
                                "{:.17g},0,0,0,0,1,0,0,0\n",
                                end),
                    "still.csv");
  };
  const double dt = 1.0 / 25;
  EXPECT_EQ(animationFrames(still((kMaxAnimationFrames - 1) * dt), 25).times.size(),
            kMaxAnimationFrames);
  const std::string over = refusal(still(kMaxAnimationFrames * dt));
  EXPECT_NE(over.find("still.csv: "), std::string::npos) << over;
  EXPECT_NE(over.find("at most 6000"), std::string::npos) << over;
  // A billion seconds is refused at once, before a frame is made.
  const std::string huge = refusal(still(1e9));
  EXPECT_NE(huge.find("25000000001 frames"), std::string::npos) << huge;
}

TEST(Animation, TooManyFeetOrShapesAreRefused) {
  auto table = [](int shapes, int feet) {
    std::string header = "time_s,com_x_m,com_z_m", row = "0,0,0";
    for (int k = 0; k < shapes; ++k)
      for (const char* column : {"_from_x_m", "_from_y_m", "_from_z_m", "_to_x_m", "_to_y_m", "_to_z_m"}) {
        header += ",s" + std::to_string(k) + column;
        row += ",0";
      }
    for (int k = 0; k < feet; ++k)
      for (const char* column : {"_contact", "_x_m", "_y_m", "_z_m"}) {
        header += ",f" + std::to_string(k) + column;
        row += ",0";
      }
    return parseCsv(header + "\n" + row + "\n" + "1" + row.substr(1) + "\n", "many.csv");
  };
  EXPECT_NO_THROW(animationFrames(table(kMaxSegmentsDrawn, kMaxFeetDrawn), 10));
  const std::string shapes = refusal(table(kMaxSegmentsDrawn + 1, 1), 10);
  EXPECT_NE(shapes.find("many.csv: 257 shapes"), std::string::npos) << shapes;
  const std::string feet = refusal(table(1, kMaxFeetDrawn + 1), 10);
  EXPECT_NE(feet.find("many.csv: 33 feet"), std::string::npos) << feet;
}

TEST(Animation, NamesInTheTitleStayText) {
  // Three runs whose titles come from a file or the folder's name, each holding commands that
  // would create a PWNED-* file in the run's folder if gnuplot ran them: a backquoted command,
  // quotes that end the string around system(), and a newline before gnuplot's shell escape.
  const std::string hostile =
      "n'a\"me `touch PWNED-bq` \" . system(\"touch PWNED-sys\") . \"' @x";
  const std::string json_hostile =
      "n'a\\\"me `touch PWNED-bq` \\\" . system(\\\"touch PWNED-sys\\\") . \\\"' @x"
      "\\n!touch PWNED-nl\\n";
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / ("gaitforge-animate-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const std::vector<std::filesystem::path> runs = {dir / "best", dir / "evaluated", dir / hostile};
  for (const auto& run : runs) {
    std::filesystem::create_directories(run);
    std::ofstream(run / "timeseries.csv") << movingLinkCsv();
  }
  std::ofstream(runs[0] / "best.json") << "{\"phase\": \"" << json_hostile
                                       << "\", \"optimizer\": \"" << json_hostile
                                       << "\", \"seed\": 1, \"fitness\": 0.5}";
  std::ofstream(runs[1] / "evaluation.json") << "{\"phase\": \"" << json_hostile << "\"}";
  AnimationOptions options;
  options.fps = 10;
  const std::vector<std::string> written = animateResults(dir.string(), options);
  EXPECT_EQ(written.size(), 3u);
  for (const auto& run : runs) {
    EXPECT_GT(std::filesystem::file_size(run / "animation.gif"), 1000u) << run;
    for (const auto& entry : std::filesystem::directory_iterator(run))
      EXPECT_EQ(entry.path().filename().string().find("PWNED"), std::string::npos)
          << entry.path() << ": a name ran as a command";
  }
  std::filesystem::remove_all(dir);
}

TEST(Animation, FrameRatesThatAreNotRealTimeInAGifAreRefused) {
  AnimationOptions options;
  options.fps = 30;  // 3.33 hundredths of a second per frame
  // A folder that exists, so that only the rate can be what is refused.
  try {
    animateResults(::testing::TempDir(), options);
    FAIL() << "30 frames per second was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--fps"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gaitforge
