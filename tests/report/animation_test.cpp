// The frames `gaitforge animate` draws (report/animation.h), from a small recorded table.
#include "gaitforge/report/animation.h"

#include <gtest/gtest.h>

#include "gaitforge/core/error.h"

namespace gaitforge {
namespace {

// 1 s at 100 Hz: a link from (t, 0.1, 0) to (t, 0.2, 0) moving forward at 1 m/s, a foot
// below it that touches down at 0.5 s.
CsvTable movingLink() {
  std::string text =
      "time_s,link_from_x_m,link_from_y_m,link_from_z_m,link_to_x_m,link_to_y_m,link_to_z_m,"
      "foot_contact,foot_x_m,foot_y_m,foot_z_m,com_x_m,com_y_m,com_z_m\n";
  for (int i = 0; i <= 100; ++i) {
    const double t = i / 100.0;
    text += std::to_string(t) + "," + std::to_string(t) + ",0.1,0," + std::to_string(t) +
            ",0.2,0," + (t >= 0.5 ? "1" : "0") + "," + std::to_string(t) + ",0.02,0," +
            std::to_string(t) + ",0.15,0\n";
  }
  return parseCsv(text, "moving.csv");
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
