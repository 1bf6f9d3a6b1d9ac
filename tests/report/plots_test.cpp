// The figures of a results folder: every PNG that plotResults names is a readable image whose
// pixels are not all one colour, with its gnuplot script and data beside it.
#include "gaitforge/report/plots.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <vector>

#include "gaitforge/core/error.h"

namespace gaitforge {
namespace {

namespace fs = std::filesystem;

// Decodes a PNG (libpng's simplified API) and counts its distinct colours (capped).
struct Decoded {
  bool ok = false;
  unsigned width = 0, height = 0;
  std::size_t colours = 0;
};

Decoded decode(const fs::path& path) {
  Decoded d;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return d;
  image.format = PNG_FORMAT_RGBA;
  std::vector<png_byte> pixels(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) return d;
  d.ok = true;
  d.width = image.width;
  d.height = image.height;
  std::set<std::uint32_t> seen;
  for (std::size_t i = 0; i + 3 < pixels.size() && seen.size() < 100; i += 4)
    seen.insert(pixels[i] | pixels[i + 1] << 8 | pixels[i + 2] << 16 | pixels[i + 3] << 24);
  d.colours = seen.size();
  return d;
}

class PlotFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gaitforge-plots-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A run folder as `gaitforge run` writes it: three generations and a 1 s series of two
  // joints and two feet.
  void addRun(const fs::path& run, int seed, double offset) {
    fs::create_directories(run);
    std::ofstream(run / "best.json") << "{\"phase\": \"walking\", \"optimizer\": \"ga\", \"seed\": "
                                     << seed << ", \"fitness\": " << 0.9 + offset << "}";
    std::ofstream(run / "study.toml") << "[study]\nname = \"test_study\"\n";
    std::ofstream history(run / "history.csv");
    history << "generation,evaluations,failed,best,mean,median,worst,best_so_far,wall_s\n";
    for (int g = 0; g < 3; ++g)
      history << g << ',' << 100 * (g + 1) << ",0," << 0.5 + 0.2 * g + offset << ','
              << 0.3 + 0.1 * g << ",0.3,0," << 0.5 + 0.2 * g + offset << ',' << g << '\n';
    std::ofstream series(run / "timeseries.csv");
    series << "time_s";
    for (const char* j : {"left_elbow_pitch", "right_elbow_pitch"})
      series << ',' << j << "_angle_rad," << j << "_speed_rad_s," << j << "_torque_Nm," << j
             << "_power_W";
    series << ",left_foot_contact,right_foot_contact";
    for (const char* end : {"_from", "_to"})
      for (const char* axis : {"_x_m", "_y_m", "_z_m"}) series << ",left_forearm" << end << axis;
    series << ",left_foot_x_m,left_foot_y_m,left_foot_z_m,com_x_m,com_z_m\n";
    for (int i = 0; i <= 100; ++i) {
      const double t = i / 100.0, w = 2 * M_PI;
      series << t;
      for (double phase : {0.0, M_PI})
        series << ',' << std::sin(w * t + phase) << ',' << w * std::cos(w * t + phase) << ','
               << 0.5 * std::sin(w * t) << ',' << 0.5 * std::sin(w * t) * w * std::cos(w * t + phase);
      series << ',' << (std::sin(w * t) > 0) << ',' << (std::sin(w * t) <= 0);
      // A forearm swinging about its elbow at (0.1 t, 0.2), the foot at its lower end.
      const double fx = 0.1 * t + 0.1 * std::sin(w * t), fy = 0.2 - 0.1 * std::cos(w * t);
      series << ',' << 0.1 * t << ",0.2,0," << fx << ',' << fy << ",0," << fx << ',' << fy
             << ",0," << 0.1 * t << ',' << 0.01 * std::sin(w * t) << '\n';
    }
  }
  fs::path dir_;
};

TEST_F(PlotFolder, EveryFigureOfARunIsANonBlankImage) {
  const fs::path run = dir_ / "walking" / "ga" / "seed-1";
  addRun(run, 1, 0.0);
  const std::vector<std::string> written = plotResults(dir_.string());
  std::set<std::string> names;
  for (const auto& path : written) names.insert(fs::path(path).filename().string());
  EXPECT_EQ(names, (std::set<std::string>{"fitness.png", "joints.png", "angles.png", "gait.png",
                                          "motion.png", "path.png"}));
  EXPECT_TRUE(fs::exists(run / "motion_sequence.csv"));
  for (const auto& path : written) {
    const Decoded image = decode(path);
    ASSERT_TRUE(image.ok) << path;
    EXPECT_GE(image.width, 800u) << path;
    EXPECT_GT(image.colours, 2u) << path << ": blank or one colour";
    fs::path script = path;
    EXPECT_TRUE(fs::exists(script.replace_extension(".gp"))) << path;
  }
}

TEST_F(PlotFolder, AComparisonGetsBandsAndABoxPlot) {
  for (int seed = 1; seed <= 3; ++seed)
    addRun(dir_ / "walking" / "ga" / ("seed-" + std::to_string(seed)), seed, 0.01 * seed);
  std::ofstream(dir_ / "comparison.csv")
      << "phase,optimizer,seed,final_best,evaluations,evaluations_to_target,wall_s,failed,stopped\n"
         "walking,ga,1,0.91,300,,1,0,0\nwalking,ga,2,0.92,300,,1,0,0\n"
         "walking,nlopt:LN_SBPLX,1,0.95,300,,1,0,0\nwalking,nlopt:LN_SBPLX,2,0.97,300,,1,0,0\n";
  std::ofstream(dir_ / "convergence.csv")
      << "phase,optimizer,seed,evaluations,best_so_far\n"
         "walking,ga,1,1,0.2\nwalking,ga,1,100,0.8\nwalking,ga,2,1,0.3\nwalking,ga,2,200,0.92\n"
         "walking,nlopt:LN_SBPLX,1,1,0.1\nwalking,nlopt:LN_SBPLX,1,50,0.95\n"
         "walking,nlopt:LN_SBPLX,2,1,0.4\nwalking,nlopt:LN_SBPLX,2,30,0.97\n";
  const std::vector<std::string> written = plotResults(dir_.string());
  for (const char* name : {"convergence.png", "final_fitness.png"}) {
    const fs::path png = dir_ / name;
    ASSERT_NE(std::find(written.begin(), written.end(), png.string()), written.end()) << name;
    const Decoded image = decode(png);
    ASSERT_TRUE(image.ok) << name;
    EXPECT_GT(image.colours, 2u) << name;
  }
  // The bands behind the convergence plot: at the budget, the median of ga's two runs.
  std::ifstream bands(dir_ / "convergence_bands.csv");
  std::string line, last_ga;
  while (std::getline(bands, line))
    if (line.rfind("ga,", 0) == 0) last_ga = line;
  EXPECT_NE(last_ga.find(",0.86,"), std::string::npos) << last_ga;  // median of 0.8 and 0.92
}

TEST_F(PlotFolder, NothingToPlotIsAnInputError) {
  fs::create_directories(dir_);
  EXPECT_THROW(plotResults(dir_.string()), InputError);
  EXPECT_THROW(plotResults((dir_ / "missing").string()), InputError);
}

}  // namespace
}  // namespace gaitforge
