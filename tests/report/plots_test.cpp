// The figures of a results folder: every PNG that plotResults names is a readable image whose
// pixels are not all one colour, with its gnuplot script and data beside it.
#include "gaitforge/report/plots.h"

#include <gtest/gtest.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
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

// Names a results folder from elsewhere could hold, each a gnuplot (or shell) command that
// would create a file PWNED-<tag> in the figure's folder if it ran: a backquoted command
// (substituted inside gnuplot's double-quoted strings), system(), a macro, quotes that end a
// string, and, where the file allows one (JSON, TOML), a newline followed by gnuplot's shell
// escape `!`. No commas: they would split a CSV cell.
std::string hostileName(const std::string& tag, bool newline) {
  std::string name = "n'a\"me `touch PWNED-" + tag + "-bq` @x \" . system(\"touch PWNED-" + tag +
                     "-sys\") . \"'; ! touch PWNED-" + tag + "-bang; \xC3\xBC_{x}^2";
  if (newline) name += "\n!touch PWNED-" + tag + "-nl\nplot x\n";
  return name;
}

// `text` as a JSON string.
std::string jsonString(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') out += "\\n";
    else out += c;
  }
  return out + "\"";
}

std::vector<std::string> marksUnder(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.path().filename().string().rfind("PWNED", 0) == 0)
      found.push_back(entry.path().string());
  return found;
}

TEST_F(PlotFolder, NamesFromTheFilesStayTextInEveryFigure) {
  // A comparison of three optimizers whose names are hostile, one phase of one run whose
  // study, phase, optimizer, joints and feet are, and the phase's front over every run.
  const fs::path run = dir_ / "walking" / "ga" / "seed-1";
  addRun(run, 1, 0.0);
  std::ofstream(run / "best.json") << "{\"phase\": " << jsonString(hostileName("phase", true))
                                   << ", \"optimizer\": " << jsonString(hostileName("opt", true))
                                   << ", \"seed\": 1, \"fitness\": 0.9}";
  // study.toml's name as the label reads it: up to the next double quote.
  std::string study = hostileName("study", true);
  study.erase(std::remove(study.begin(), study.end(), '"'), study.end());
  std::ofstream(run / "study.toml") << "[study]\nname = \"" << study << "\"\n";
  // The joints and feet renamed in the series' header.
  std::string series;
  {
    std::ifstream in(run / "timeseries.csv");
    std::ostringstream text;
    text << in.rdbuf();
    series = text.str();
  }
  auto renameAll = [&](const std::string& from, const std::string& to) {
    for (auto at = series.find(from); at != std::string::npos; at = series.find(from, at + to.size()))
      series.replace(at, from.size(), to);
  };
  renameAll("left_elbow_pitch", hostileName("joint", false));
  renameAll("right_foot", hostileName("foot", false));
  std::ofstream(run / "timeseries.csv") << series;
  // The run's front, of a trot (speed, cost of transport, power), and the phase's, of two
  // objectives.
  std::ofstream front(run / "front.csv");
  front << "forward_speed_m_s,scored_cot_positive,scored_positive_power_W,scored_td_trot,"
           "touched_ground\n";
  for (int i = 0; i < 6; ++i)
    front << 0.1 * i << ',' << 1.0 / (i + 1) << ',' << 2.0 * i << ',' << i % 2 << ','
          << (i == 5) << '\n';
  front.close();
  std::ofstream(dir_ / "walking" / "front.csv")
      << "objective_1,objective_2\n0.1,0.9\n0.5,0.5\n0.9,0.1\n";
  const std::vector<std::string> optimizers = {"\"" + hostileName("conv1", false),
                                               hostileName("conv2", false), "ga"};
  std::ofstream comparison(dir_ / "comparison.csv");
  std::ofstream convergence(dir_ / "convergence.csv");
  comparison << "phase,optimizer,seed,final_best,evaluations,evaluations_to_target,wall_s,failed,"
                "stopped\n";
  convergence << "phase,optimizer,seed,evaluations,best_so_far\n";
  for (std::size_t o = 0; o < optimizers.size(); ++o)
    for (int seed = 1; seed <= 2; ++seed) {
      comparison << "walking," << optimizers[o] << ',' << seed << ',' << 0.9 + 0.01 * o + 0.001 * seed
                 << ",300,,1,0,0\n";
      convergence << "walking," << optimizers[o] << ',' << seed << ",1," << 0.1 * o << '\n'
                  << "walking," << optimizers[o] << ',' << seed << ",300," << 0.9 + 0.01 * o << '\n';
    }
  comparison.close();
  convergence.close();

  const std::vector<std::string> written = plotResults(dir_.string());
  EXPECT_EQ(marksUnder(dir_), std::vector<std::string>{}) << "a name ran as a command";
  const std::vector<fs::path> expected = {
      dir_ / "convergence.png", dir_ / "final_fitness.png", run / "fitness.png",
      run / "joints.png",       run / "angles.png",         run / "gait.png",
      run / "motion.png",       run / "path.png",           run / "front.png",
      dir_ / "walking" / "front.png"};
  EXPECT_EQ(written.size(), expected.size());
  for (const fs::path& png : expected) {
    EXPECT_NE(std::find(written.begin(), written.end(), png.string()), written.end()) << png;
    const Decoded image = decode(png);
    ASSERT_TRUE(image.ok) << png;
    EXPECT_GT(image.colours, 2u) << png << ": blank or one colour";
  }
  // Every optimizer's band drawn, the one whose name starts with a quote too: gnuplot reads
  // them by number, never the names.
  std::ifstream script(dir_ / "convergence.gp");
  std::ostringstream text;
  text << script.rdbuf();
  for (int o = 1; o <= 3; ++o)
    EXPECT_NE(text.str().find("\n" + std::to_string(o) + ",300,"), std::string::npos) << o;
}

TEST_F(PlotFolder, FiguresSizedBeyondTheirBoundsAreRefusedBeforeAnyIsDrawn) {
  // A series with 33 feet (a gait diagram 2100 pixels high), another with 65 joints.
  const fs::path feet = dir_ / "feet" / "ga" / "seed-1";
  addRun(feet, 1, 0.0);
  {
    std::ostringstream header, row;
    header << "time_s";
    for (int k = 0; k < 33; ++k) header << ",foot" << k << "_contact";
    std::ofstream series(feet / "timeseries.csv");
    series << header.str() << '\n';
    for (int i = 0; i < 3; ++i) {
      series << i * 0.1;
      for (int k = 0; k < 33; ++k) series << ',' << (i + k) % 2;
      series << '\n';
    }
  }
  try {
    plotResults((dir_ / "feet").string());
    FAIL() << "33 feet were drawn";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find((feet / "timeseries.csv").string()), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("33 feet"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("at most 32"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(feet / "fitness.png")) << "drawn before the check";

  const fs::path joints = dir_ / "joints" / "ga" / "seed-1";
  addRun(joints, 1, 0.0);
  {
    std::ofstream series(joints / "timeseries.csv");
    series << "time_s";
    for (int j = 0; j < 65; ++j)
      for (const char* suffix : {"_angle_rad", "_speed_rad_s", "_torque_Nm", "_power_W"})
        series << ",j" << j << suffix;
    series << '\n';
    for (int i = 0; i < 3; ++i) {
      series << i * 0.1;
      for (int k = 0; k < 65 * 4; ++k) series << ",0.5";
      series << '\n';
    }
  }
  try {
    plotResults((dir_ / "joints").string());
    FAIL() << "65 joints were drawn";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("65 joint mobilities"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("at most 64"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(joints / "fitness.png")) << "drawn before the check";
}

TEST_F(PlotFolder, AComparisonOfTooManyOptimizersIsRefusedBeforeAnyIsDrawn) {
  fs::create_directories(dir_);
  std::ofstream comparison(dir_ / "comparison.csv");
  std::ofstream convergence(dir_ / "convergence.csv");
  comparison << "phase,optimizer,seed,final_best,evaluations,evaluations_to_target,wall_s,failed,"
                "stopped\n";
  convergence << "phase,optimizer,seed,evaluations,best_so_far\n";
  for (int o = 0; o < 33; ++o) {
    comparison << "walking,opt" << o << ",1,0.9,300,,1,0,0\n";
    convergence << "walking,opt" << o << ",1,300,0.9\n";
  }
  comparison.close();
  convergence.close();
  try {
    plotResults(dir_.string());
    FAIL() << "33 optimizers were drawn";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("convergence.csv: 33 optimizers"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("at most 32"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "convergence_bands.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "convergence.png"));
}

TEST_F(PlotFolder, ALinkAtTheTemporaryNameIsNotFollowed) {
  // gnuplot draws into .gaitforge-tmp.<our pid>.<figure>: a link planted at that name must
  // neither be written through nor removed.
  const fs::path run = dir_ / "walking" / "ga" / "seed-1";
  addRun(run, 1, 0.0);
  const fs::path elsewhere = dir_ / "elsewhere.txt";
  std::ofstream(elsewhere) << "keep";
  const fs::path planted = run / (".gaitforge-tmp." + std::to_string(::getpid()) + ".fitness.png");
  fs::create_symlink(elsewhere, planted);
  try {
    plotResults(dir_.string());
    FAIL() << "drawn although the temporary's name was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(planted.string()), std::string::npos) << e.what();
  }
  std::ifstream in(elsewhere);
  std::string kept;
  std::getline(in, kept);
  EXPECT_EQ(kept, "keep");
  EXPECT_TRUE(fs::is_symlink(planted));
  EXPECT_FALSE(fs::exists(run / "fitness.png"));
}

TEST_F(PlotFolder, NothingToPlotIsAnInputError) {
  fs::create_directories(dir_);
  EXPECT_THROW(plotResults(dir_.string()), InputError);
  EXPECT_THROW(plotResults((dir_ / "missing").string()), InputError);
}

}  // namespace
}  // namespace gaitforge
