// `gaitforge plot` and `animate` on results folders from elsewhere (issue 38): folder names
// that a shell would act on run nothing, a figure that is a link to a file elsewhere is
// replaced, not written through, and Ctrl-C or SIGTERM ends the drawing within 2 s with exit
// 130, gnuplot ended and nothing of the figure it was drawing left behind.
#include <cmath>

#include "cli_harness.h"

namespace {

using Clock = std::chrono::steady_clock;

// Folder names with quotes, spaces, separators, substitutions, a newline and non-ASCII: each a
// command to a shell that created a file PWNED* if it ran.
const std::vector<std::string> kHostileFolders = {
    "x';touch PWNED;'x",
    "a b \"c\" $(touch PWNED-dollar)",
    "`touch PWNED-bq`",
    "semi;touch PWNED-semi && touch PWNED-amp | cat",
    "new\nline;touch PWNED-nl",
    "\xC3\xBCnic\xC3\xB6" "de \xE2\x98\x83 '\\''",
};

class UntrustedPlot : public CliTest {
 protected:
  // In the test folder, so that a command run by a shell in "our" folder leaves its mark
  // where marks() finds it.
  void SetUp() override {
    CliTest::SetUp();
    previous_ = fs::current_path();
    fs::current_path(dir_);
  }
  void TearDown() override {
    fs::current_path(previous_);
    CliTest::TearDown();
  }

  // A run folder as `gaitforge run` writes it: three generations, and a series of `samples`
  // at 100 Hz of one joint, one foot and one drawn shape.
  void addRun(const fs::path& run, int samples = 101) {
    fs::create_directories(run);
    writeFile(run / "best.json",
              "{\"phase\": \"walking\", \"optimizer\": \"ga\", \"seed\": 1, \"fitness\": 0.9}");
    writeFile(run / "study.toml", "[study]\nname = \"untrusted\"\n");
    writeFile(run / "history.csv",
              "generation,evaluations,failed,best,mean,median,worst,best_so_far,wall_s\n"
              "0,10,0,0.5,0.3,0.3,0,0.5,1\n1,20,0,0.7,0.4,0.4,0,0.7,2\n");
    std::ofstream series(run / "timeseries.csv");
    series << "time_s,knee_angle_rad,knee_speed_rad_s,knee_torque_Nm,knee_power_W,foot_contact,"
              "shin_from_x_m,shin_from_y_m,shin_from_z_m,shin_to_x_m,shin_to_y_m,shin_to_z_m,"
              "foot_x_m,foot_y_m,foot_z_m,com_x_m,com_z_m\n";
    for (int i = 0; i < samples; ++i) {
      const double t = i / 100.0, s = std::sin(2 * M_PI * t), c = std::cos(2 * M_PI * t);
      const double fx = 0.1 * t + 0.1 * s, fy = 0.2 - 0.1 * c;
      series << t << ',' << s << ',' << c << ',' << 0.5 * s << ',' << 0.5 * s * c << ','
             << (s > 0) << ',' << 0.1 * t << ",0.2,0," << fx << ',' << fy << ",0," << fx << ','
             << fy << ",0," << 0.1 * t << ',' << 0.01 * s << '\n';
    }
  }

  // Files named PWNED* anywhere under the test folder (the folders' names hold the word too,
  // but none starts with it).
  std::vector<std::string> marks() const {
    std::vector<std::string> found;
    for (const auto& entry : fs::recursive_directory_iterator(dir_))
      if (entry.path().filename().string().rfind("PWNED", 0) == 0)
        found.push_back(entry.path().string());
    return found;
  }

  // Our temporaries (.gaitforge-tmp.*) anywhere under the test folder.
  std::vector<std::string> temporaries() const {
    std::vector<std::string> found;
    for (const auto& entry : fs::recursive_directory_iterator(dir_))
      if (entry.path().filename().string().rfind(".gaitforge-tmp.", 0) == 0)
        found.push_back(entry.path().string());
    return found;
  }

  // Processes whose working folder is inside the test folder (a gnuplot left running).
  std::vector<std::string> processesInside() const {
    std::vector<std::string> found;
    const std::string inside = fs::canonical(dir_).string() + "/";
    for (const auto& entry : fs::directory_iterator("/proc")) {
      const std::string name = entry.path().filename().string();
      if (name.find_first_not_of("0123456789") != std::string::npos) continue;
      std::error_code error;
      const fs::path cwd = fs::read_symlink(entry.path() / "cwd", error);
      if (!error && cwd.string().rfind(inside, 0) == 0 && std::stol(name) != ::getpid())
        found.push_back(name + " in " + cwd.string());
    }
    return found;
  }

  // Waits until gnuplot is drawing (a process works in the test folder); false after
  // `timeout`.
  bool waitForDrawing(std::chrono::seconds timeout) {
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline) {
      if (!processesInside().empty()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }

  fs::path previous_;
};

TEST_F(UntrustedPlot, FolderNamesRunNothingInPlotOrAnimate) {
  // The results folder itself and every run folder in it carry a hostile name.
  const fs::path root = dir_ / kHostileFolders[0];
  std::vector<fs::path> runs;
  for (std::size_t k = 1; k < kHostileFolders.size(); ++k) {
    runs.push_back(root / kHostileFolders[k] / kHostileFolders[(k + 1) % kHostileFolders.size()]);
    addRun(runs.back());
  }
  const Output plotted = run({"plot", root.string()});
  EXPECT_EQ(plotted.status, 0) << plotted.err;
  const Output animated = run({"animate", root.string(), "--fps", "10"});
  EXPECT_EQ(animated.status, 0) << animated.err;
  EXPECT_EQ(marks(), std::vector<std::string>{}) << "a folder name ran as a command";
  for (const fs::path& folder : runs) {
    for (const char* figure : {"fitness.png", "joints.png", "angles.png", "gait.png",
                               "motion.png", "path.png", "animation.gif"}) {
      EXPECT_TRUE(fs::is_regular_file(folder / figure)) << folder / figure;
      EXPECT_GT(fs::file_size(folder / figure), 1000u) << folder / figure;
    }
  }
  EXPECT_EQ(temporaries(), std::vector<std::string>{});
}

TEST_F(UntrustedPlot, AFigureThatIsALinkIsReplacedNotWrittenThrough) {
  const fs::path run_folder = dir_ / "results";
  addRun(run_folder);
  const fs::path elsewhere = dir_ / "elsewhere.txt", elsewhere_gif = dir_ / "elsewhere.gif";
  writeFile(elsewhere, "a file of the user's, outside the results folder\n");
  writeFile(elsewhere_gif, "another\n");
  fs::create_symlink(elsewhere, run_folder / "fitness.png");
  fs::create_symlink(elsewhere_gif, run_folder / "animation.gif");
  const Output plotted = run({"plot", run_folder.string()});
  EXPECT_EQ(plotted.status, 0) << plotted.err;
  const Output animated = run({"animate", run_folder.string(), "--fps", "10"});
  EXPECT_EQ(animated.status, 0) << animated.err;
  EXPECT_TRUE(readFile(elsewhere) == "a file of the user's, outside the results folder\n")
      << "the PNG was written through the link";
  EXPECT_TRUE(readFile(elsewhere_gif) == "another\n") << "the GIF was written through the link";
  for (const char* figure : {"fitness.png", "animation.gif"}) {
    EXPECT_FALSE(fs::is_symlink(run_folder / figure)) << figure;
    EXPECT_GT(fs::file_size(run_folder / figure), 1000u) << figure;
  }
}

TEST_F(UntrustedPlot, SigtermDuringAnimateEndsGnuplotWithinTwoSeconds) {
  // 60 s of series at 50 frames per second: 3000 frames, half a minute or more of gnuplot.
  const fs::path run_folder = dir_ / "long run";
  addRun(run_folder, 6001);
  start({"animate", run_folder.string(), "--fps", "50"});
  ASSERT_TRUE(waitForDrawing(std::chrono::seconds(60))) << readFile(errPath());
  const auto sent = Clock::now();
  ::kill(child_, SIGTERM);
  const std::optional<int> status = waitForExit(std::chrono::seconds(10));
  const double seconds = std::chrono::duration<double>(Clock::now() - sent).count();
  ASSERT_TRUE(status.has_value()) << "still running 10 s after SIGTERM";
  EXPECT_EQ(*status, 130) << readFile(errPath());
  EXPECT_LT(seconds, 2.0);
  EXPECT_FALSE(fs::exists(run_folder / "animation.gif"));
  EXPECT_EQ(temporaries(), std::vector<std::string>{});
  EXPECT_EQ(processesInside(), std::vector<std::string>{});
}

TEST_F(UntrustedPlot, CtrlCDuringPlotEndsGnuplotWithinTwoSeconds) {
  // A series long enough that gnuplot takes a while over each figure.
  const fs::path run_folder = dir_ / "long run";
  addRun(run_folder, 100000);
  start({"plot", run_folder.string()});
  ASSERT_TRUE(waitForDrawing(std::chrono::seconds(60))) << readFile(errPath());
  const auto sent = Clock::now();
  ::kill(child_, SIGINT);
  const std::optional<int> status = waitForExit(std::chrono::seconds(10));
  const double seconds = std::chrono::duration<double>(Clock::now() - sent).count();
  ASSERT_TRUE(status.has_value()) << "still running 10 s after Ctrl-C";
  EXPECT_EQ(*status, 130) << readFile(errPath());
  EXPECT_LT(seconds, 2.0);
  EXPECT_EQ(temporaries(), std::vector<std::string>{});
  EXPECT_EQ(processesInside(), std::vector<std::string>{});
  // The figures printed as drawn are whole images; none other was written.
  std::istringstream printed(readFile(outPath()));
  std::set<std::string> drawn;
  for (std::string line; std::getline(printed, line);) drawn.insert(line);
  for (const char* figure : {"fitness.png", "joints.png", "angles.png", "gait.png", "motion.png",
                             "path.png"}) {
    const fs::path png = run_folder / figure;
    EXPECT_EQ(fs::exists(png), drawn.count(png.string()) == 1) << png;
  }
  EXPECT_LT(drawn.size(), 6u) << "the signal came after the drawing: the test proves nothing";
}

TEST_F(UntrustedPlot, WithoutGnuplotThePlotSaysWhatToInstall) {
  addRun(dir_ / "results");
  const fs::path empty = dir_ / "empty-path";
  fs::create_directories(empty);
  const std::string path = std::getenv("PATH");
  ::setenv("PATH", empty.c_str(), 1);
  const Output plotted = run({"plot", (dir_ / "results").string()});
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(plotted.status, 1);
  EXPECT_NE(plotted.err.find("gnuplot is not installed (Debian package gnuplot-nox"),
            std::string::npos)
      << plotted.err;
  EXPECT_EQ(temporaries(), std::vector<std::string>{});
}

}  // namespace
