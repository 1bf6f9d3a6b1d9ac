// The commands that replay what a file says (issue 38): `evaluate` and `replay` answer Ctrl-C
// and SIGTERM as `run` does, within 2 s with exit 130 and nothing written, however long the
// phase, the trials or the hand-over chain they were given; a hand-over file is read as
// strictly as a study file, each recorded setting refused at its file and line with exit 2
// before anything is simulated or any folder made; a relative results folder means the same
// folder throughout a comparison. Each test failed on the code before.
#include <functional>

#include "cli_harness.h"

namespace {

using std::chrono::seconds;
using std::chrono::steady_clock;

const fs::path kThesis = kSource / "studies" / "thesis";
const fs::path kWalkStudy = kThesis / "ch5_forelimbs_walk_case1.toml";
const std::string kWalkGenes = "0.94,0.05,2.415";
const fs::path kChapter4Handover = kThesis / "handover" / "ch4_intermediate.json";

class UntrustedCommandsTest : public CliTest {
 protected:
  double secondsSince(steady_clock::time_point start) const {
    return std::chrono::duration<double>(steady_clock::now() - start).count();
  }

  // The background command, given time to be deep in its work, is sent `signal`: it must exit
  // 130 within 2 s, having printed no result.
  void expectStoppedBy(int signal, std::chrono::milliseconds after) {
    std::this_thread::sleep_for(after);
    ASSERT_EQ(::kill(child_, signal), 0);
    const auto sent = steady_clock::now();
    const std::optional<int> status = waitForExit(seconds(120));
    const double took = secondsSince(sent);
    ASSERT_TRUE(status.has_value()) << "still running 2 minutes after the signal";
    EXPECT_EQ(*status, 130) << readFile(errPath());
    EXPECT_LT(took, 2.0) << "the signal was answered after " << took << " s";
    EXPECT_EQ(readFile(outPath()), "") << "an evaluation cut short printed a result";
  }

  // No result file in the --out folder (its lock may be there: it was claimed first).
  void expectNothingWritten(const fs::path& folder) {
    for (const char* file : {"evaluation.json", "timeseries.csv", "handover.json", "trials.csv"})
      EXPECT_FALSE(fs::exists(folder / file)) << file << " was written";
  }

  // The chapter 4 hand-over with its standing step repeated: `steps` steps of `duration` s
  // each before the intermediate one.
  fs::path longChain(int steps, double duration) {
    json chain = json::parse(readFile(kChapter4Handover));
    json standing = chain["steps"][0];
    standing["phase"]["duration"] = duration;
    json all = json::array();
    for (int i = 0; i < steps; ++i) all.push_back(standing);
    all.push_back(chain["steps"][1]);
    chain["steps"] = all;
    const fs::path path = dir_ / "chain.json";
    writeFile(path, chain.dump(1));
    return path;
  }
};

// --- Ctrl-C and SIGTERM -------------------------------------------------------------------------

// Ten minutes of simulated hopping, about 15 s of work: `evaluate` ran it to the end and exited
// 0 with every file written, whatever signal came.
TEST_F(UntrustedCommandsTest, SigtermEndsEvaluateOnALongPhaseWithinTwoSeconds) {
  const fs::path study =
      writeStudy(replaceOnce(readFile(kStudy), "duration = 6.0", "duration = 600.0"));
  start({"evaluate", study.string(), "--phase", "spring", "--genes", "1,0.8,0,1,0.8,0", "--out",
         out().string()});
  expectStoppedBy(SIGTERM, std::chrono::milliseconds(1500));
  expectNothingWritten(out());
}

// Three trials of ten minutes each on the quadruped: answered only after every trial had run.
TEST_F(UntrustedCommandsTest, SigtermEndsEvaluateTrialsWithinTwoSeconds) {
  const fs::path trials = dir_ / "trials.toml";
  std::string text;
  for (const char* name : {"flat", "again", "once more"})
    text += std::string("[[trial]]\nname = \"") + name + "\"\nduration = 600.0\n\n";
  writeFile(trials, text);
  const fs::path study =
      kSource / "studies" / "closed_loop" / "ch6_quadruped_trot_closed_loop.toml";
  start({"evaluate", study.string(), "--phase", "trot", "--genes",
         "0.058,1.914,1.455,0.431,2.0,0.089,0.163,2.934,1.869,0.876,0,0,0,2,2", "--trials",
         trials.string(), "--out", out().string()});
  expectStoppedBy(SIGTERM, std::chrono::milliseconds(1500));
  expectNothingWritten(out());
}

// Ten standing steps of ten minutes each re-simulated before the walk: Ctrl-C was answered
// when the chain's wall-time budget ran out, a minute per step.
TEST_F(UntrustedCommandsTest, CtrlCEndsEvaluateWhileItReplaysALongHandOverChain) {
  const fs::path chain = longChain(10, 600.0);
  start({"evaluate", kWalkStudy.string(), "--phase", "walking", "--genes", kWalkGenes, "--start",
         chain.string(), "--out", out().string()});
  expectStoppedBy(SIGINT, std::chrono::milliseconds(1500));
  expectNothingWritten(out());
}

// The same chain as the phase's own start_file in a study: SIGTERM while it is replayed.
TEST_F(UntrustedCommandsTest, SigtermEndsEvaluateWhileItReplaysTheStudysLongStartFile) {
  const fs::path chain = longChain(10, 600.0);
  const fs::path study = writeStudy(
      replaceOnce(readFile(kWalkStudy), "start_file = \"handover/ch4_intermediate.json\"",
                  "start_file = \"" + chain.string() + "\""));
  start({"evaluate", study.string(), "--phase", "walking", "--genes", kWalkGenes});
  expectStoppedBy(SIGTERM, std::chrono::milliseconds(1500));
}

// `run` and `compare` re-simulate the same chain before their first evaluation: Ctrl-C waited
// for the chain there too.
TEST_F(UntrustedCommandsTest, SigtermEndsRunAndCompareWhileTheyReplayTheStudysLongStartFile) {
  const fs::path chain = longChain(10, 600.0);
  const fs::path study = writeStudy(
      replaceOnce(readFile(kWalkStudy), "start_file = \"handover/ch4_intermediate.json\"",
                  "start_file = \"" + chain.string() + "\""));
  start({"run", study.string(), "--out", (dir_ / "run").string(), "--seed", "1", "--threads",
         "1", "--budget", "quick"});
  expectStoppedBy(SIGTERM, std::chrono::milliseconds(1500));
  start({"compare", study.string(), "--out", (dir_ / "compare").string(), "--jobs", "1",
         "--budget", "quick"});
  expectStoppedBy(SIGTERM, std::chrono::milliseconds(1500));
}

// A replay at a thousandth of real time: Simbody's real-time mode waited a whole frame (10 s)
// in each report, and SIGTERM killed the program outright.
TEST_F(UntrustedCommandsTest, SigtermEndsAVerySlowReplayWithinTwoSeconds) {
  const fs::path xvfb = "/usr/bin/Xvfb";
  ASSERT_TRUE(fs::exists(xvfb))
      << "Xvfb (Debian package xvfb) is needed; scripts/setup.sh installs it";
  const fs::path run = dir_ / "results" / "spring" / "ga" / "seed-1";
  fs::create_directories(run);
  writeFile(run / "study.toml", readFile(kStudy));
  writeFile(run / "best.json",
            R"({"phase": "spring", "optimizer": "ga", "seed": 1, "fitness": 0.5, "genes": {
                "top_amplitude": 1.2, "top_frequency": 0.8, "top_phase": 0.3,
                "bottom_amplitude": -0.9, "bottom_frequency": 0.8, "bottom_phase": 1.1}})");
  writeFile(run / "timeseries.csv", "time_s\n0\n");

  const fs::path fb = dir_ / "fb";
  fs::create_directories(fb);
  const std::string display = ":" + std::to_string(500 + ::getpid() % 400);
  const pid_t server = ::fork();
  ASSERT_GE(server, 0);
  if (server == 0) {
    const int null_fd = ::open("/dev/null", O_WRONLY);
    ::dup2(null_fd, 1);
    ::dup2(null_fd, 2);
    ::execl(xvfb.c_str(), "Xvfb", display.c_str(), "-screen", "0", "640x480x24", "-fbdir",
            fb.c_str(), "-nolisten", "tcp", static_cast<char*>(nullptr));
    _exit(127);
  }
  for (int i = 0; i < 50 && !fs::exists(fb / "Xvfb_screen0"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));

  const char* saved = std::getenv("DISPLAY");
  const std::string old_display = saved ? saved : "";
  ::setenv("DISPLAY", display.c_str(), 1);
  start({"replay", (dir_ / "results").string(), "--speed", "0.001"});
  if (old_display.empty()) ::unsetenv("DISPLAY");
  else ::setenv("DISPLAY", old_display.c_str(), 1);
  const bool replaying = waitForStderr("replaying", seconds(60));
  if (replaying) expectStoppedBy(SIGTERM, std::chrono::milliseconds(1000));
  ::kill(server, SIGTERM);
  ::waitpid(server, nullptr, 0);
  ASSERT_TRUE(replaying) << readFile(errPath());
}

// --- hand-over files read as strictly as study files -------------------------------------------

// A hostile hand-over: the chapter 4 file with one recorded value changed, the text marking the
// line it must be refused at (its first occurrence in the file as written), and a word the
// message must hold.
struct HostileHandover {
  std::string what;
  std::function<void(json&)> change;
  std::string marker;
  std::string word;
};

std::vector<HostileHandover> hostileHandovers() {
  auto phase = [](json& j) -> json& { return j["steps"][1]["phase"]; };
  return {
      // Hung `evaluate --start` (killed after 45 s).
      {"a duration of 1e6 s", [=](json& j) { phase(j)["duration"] = 1e6; },
       "\"duration\": 1000000.0", "between 0.01 and 600"},
      // These three exited 1 late, at the re-simulation, without a line.
      {"integrator Bogus", [=](json& j) { phase(j)["simulation"]["integrator"] = "Bogus"; },
       "\"Bogus\"", "unknown choice 'Bogus'"},
      {"accuracy 5", [=](json& j) { phase(j)["simulation"]["accuracy"] = 5; },
       "\"accuracy\": 5", "> 0 and < 1, got 5"},
      {"an output rate of 1e9", [=](json& j) { phase(j)["simulation"]["output_rate"] = 1e9; },
       "\"output_rate\": 1000000000.0", "<= 10000 Hz"},
      // Accepted.
      {"a state one coordinate short", [](json& j) { j["final_state"]["q"].erase(0); },
       "\"q\"", "has 20 generalized coordinates"},
  };
}

TEST_F(UntrustedCommandsTest, HostileHandOverFilesAreRefusedAtTheirLineBeforeAnySimulation) {
  for (const HostileHandover& hostile : hostileHandovers()) {
    SCOPED_TRACE(hostile.what);
    json handover = json::parse(readFile(kChapter4Handover));
    hostile.change(handover);
    const std::string text = handover.dump(1);
    const fs::path file = dir_ / "handover.json";
    writeFile(file, text);
    const int line = lineOf(text, hostile.marker);
    ASSERT_GT(line, 0) << "the test could not find " << hostile.marker;
    const fs::path folder = dir_ / "evaluated";
    const auto began = steady_clock::now();
    start({"evaluate", kWalkStudy.string(), "--phase", "walking", "--genes", kWalkGenes,
           "--start", file.string(), "--out", folder.string()});
    const std::optional<int> status = waitForExit(seconds(20));
    if (!status) ::kill(child_, SIGKILL);
    ASSERT_TRUE(status.has_value()) << "still running after 20 s";
    const std::string err = readFile(errPath());
    EXPECT_EQ(*status, 2) << err;
    EXPECT_LT(secondsSince(began), 5.0);
    EXPECT_NE(err.find(file.string() + ":" + std::to_string(line) + ":"), std::string::npos)
        << "expected " << file.string() << ":" << line << " in: " << err;
    EXPECT_NE(err.find(hostile.word), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(folder)) << "the results folder was made before the refusal";
  }
}

// Named by a study's start_file, the same file is refused when the study is read, at the
// start_file line, the message naming the hand-over's own line.
TEST_F(UntrustedCommandsTest, AHostileStartFileIsRefusedWhenTheStudyIsRead) {
  json handover = json::parse(readFile(kChapter4Handover));
  handover["steps"][0]["phase"]["simulation"]["integrator"] = "Bogus";
  const std::string text = handover.dump(1);
  const fs::path file = dir_ / "bogus.json";
  writeFile(file, text);
  const std::string study =
      replaceOnce(readFile(kWalkStudy), "start_file = \"handover/ch4_intermediate.json\"",
                  "start_file = \"" + file.string() + "\"");
  expectRefused(study, lineOf(study, "start_file ="),
                {file.string() + ":" + std::to_string(lineOf(text, "\"Bogus\"")) + ":",
                 "steps[0].phase.simulation.integrator", "unknown choice 'Bogus'"},
                {"RungeKuttaMerson"});
}

// --- paths given relative to the working folder --------------------------------------------

// simbody-cmaes makes c-cmaes's scratch folder the process's working folder while it runs; a
// comparison with runs side by side wrote another run's files through the relative --out
// meanwhile ("cannot write rel/sphere/simbody-cmaes/seed-2/history.csv"). The MPI case is in
// distributed_test.cpp.
TEST_F(UntrustedCommandsTest, ARelativeResultsFolderHoldsWhileSimbodyCmaesRunsBesideOtherRuns) {
  // Copied into the test folder, which the relative paths below start from.
  writeFile(dir_ / "sphere.toml", readFile(kSource / "tests" / "data" / "studies" /
                                           "ga_beside_simbody_cmaes.toml"));
  const Output alone = run({"compare", (dir_ / "sphere.toml").string(), "--out",
                            (dir_ / "alone").string(), "--budget", "quick", "--jobs", "1"});
  ASSERT_EQ(alone.status, 0) << alone.err;
  const fs::path started_in = fs::current_path();
  fs::current_path(dir_);
  const Output side_by_side =
      run({"compare", "sphere.toml", "--out", "rel", "--budget", "quick", "--jobs", "2"});
  fs::current_path(started_in);
  ASSERT_EQ(side_by_side.status, 0) << side_by_side.err;
  EXPECT_EQ(withoutWallColumn(readFile(dir_ / "rel" / "comparison.csv")),
            withoutWallColumn(readFile(dir_ / "alone" / "comparison.csv")));
  EXPECT_EQ(readCsv(dir_ / "rel" / "comparison.csv").rows.size(), 8u);
}

}  // namespace
