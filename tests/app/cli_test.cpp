// End-to-end tests of the command line: the gaitforge binary run on the thesis two-link study
// (studies/thesis/ch2_two_link.toml) and on broken copies of it. Each test works in a fresh
// temporary folder that is removed afterwards.
#include "cli_harness.h"

namespace {

// --- a whole run -------------------------------------------------------------------------------

TEST_F(CliTest, QuickBudgetRunOfTheTwoLinkStudy) {
  const Output result = run({"run", kStudy.string(), "--out", out().string(), "--seed", "1",
                             "--budget", "quick", "--threads", "2"});
  ASSERT_EQ(result.status, 0) << result.err;

  const fs::path folder = out() / "spring" / "ga" / "seed-1";
  for (const char* name : {"best.json", "history.csv", "timeseries.csv", "study.toml"})
    ASSERT_TRUE(fs::exists(folder / name)) << name;

  // best.json
  const json best = json::parse(readFile(folder / "best.json"));
  for (const char* key : {"fitness", "replay_fitness", "genes", "seed", "evaluations",
                          "optimizer", "phase", "metrics", "generations"})
    ASSERT_TRUE(best.contains(key)) << key;
  EXPECT_EQ(best["seed"], 1);
  EXPECT_EQ(best["evaluations"], 955);  // 100 + 9 * 95: elites are not re-evaluated
  EXPECT_EQ(best["optimizer"], "ga");
  EXPECT_EQ(best["phase"], "spring");
  EXPECT_EQ(best["generations"], 10);
  EXPECT_EQ(best["stopped_early"], false);

  // Table 2.3 ranges.
  const std::vector<std::pair<std::string, std::pair<double, double>>> ranges = {
      {"top_amplitude", {-2.0, 2.0}},    {"top_frequency", {0.0, 1.6}},
      {"top_phase", {0.0, 1.6}},         {"bottom_amplitude", {-2.0, 2.0}},
      {"bottom_frequency", {0.0, 1.6}},  {"bottom_phase", {0.0, 1.6}}};
  ASSERT_TRUE(best["genes"].is_object());
  EXPECT_EQ(best["genes"].size(), ranges.size());
  for (const auto& [name, range] : ranges) {
    ASSERT_TRUE(best["genes"].contains(name)) << name;
    const double value = best["genes"][name].get<double>();
    EXPECT_GE(value, range.first) << name;
    EXPECT_LE(value, range.second) << name;
  }

  ASSERT_TRUE(best["metrics"].is_object());
  ASSERT_TRUE(best["metrics"].contains("shortest_spring_fraction"));
  ASSERT_TRUE(best["fitness"].is_number());
  ASSERT_TRUE(best["replay_fitness"].is_number());
  const double fitness = best["fitness"].get<double>();
  const double shortest = best["metrics"]["shortest_spring_fraction"].get<double>();
  EXPECT_GE(fitness, 0.99);  // the study's target_fitness
  EXPECT_NEAR(best["replay_fitness"].get<double>(), fitness, 1e-12);
  EXPECT_NEAR(fitness, 1.3 - shortest, 1e-9);  // eq. 2.3

  // history.csv: one row per generation.
  const Csv history = readCsv(folder / "history.csv");
  ASSERT_EQ(history.rows.size(), 10u);
  const auto best_so_far = history.numbers("best_so_far");
  for (std::size_t i = 1; i < best_so_far.size(); ++i)
    EXPECT_GE(best_so_far[i], best_so_far[i - 1]) << "generation " << i;
  EXPECT_NEAR(best_so_far.back(), fitness, 1e-9);
  const auto evaluations = history.numbers("evaluations");
  for (std::size_t i = 0; i < evaluations.size(); ++i)
    EXPECT_EQ(evaluations[i], 100.0 + 95.0 * static_cast<double>(i)) << "generation " << i;

  // timeseries.csv: the best individual replayed, 6 s at 100 Hz including both ends.
  const Csv series = readCsv(folder / "timeseries.csv");
  ASSERT_FALSE(series.header.empty());
  EXPECT_EQ(series.header.front(), "time_s");
  for (const char* name : {"top_pitch_angle_rad", "top_pitch_torque_Nm", "top_pitch_power_W",
                           "bottom_pitch_speed_rad_s", "spring_length_m", "kinetic_J", "work_J"})
    EXPECT_NE(std::find(series.header.begin(), series.header.end(), name), series.header.end())
        << name;
  EXPECT_EQ(series.rows.size(), 601u);
  const auto lengths = series.numbers("spring_length_m");
  ASSERT_FALSE(lengths.empty());
  const double sampled_shortest = *std::min_element(lengths.begin(), lengths.end()) / 0.05;
  // The metric is the shortest length over the integrator's steps; the CSV's 100 Hz rows are
  // interpolated between steps, so the two agree closely but neither bounds the other.
  EXPECT_NEAR(sampled_shortest, shortest, 0.002);

  // study.toml is the study file as it was read.
  EXPECT_EQ(readFile(folder / "study.toml"), readFile(kStudy));

  // Every file was written atomically: no temporary file is left.
  for (const auto& entry : fs::recursive_directory_iterator(out()))
    EXPECT_EQ(entry.path().filename().string().find(".gaitforge-tmp."), std::string::npos)
        << entry.path();

  // The summary table on stdout, the progress lines on stderr.
  bool summary = false;
  std::istringstream lines(result.out);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string phase, optimizer, seed;
    words >> phase >> optimizer >> seed;
    summary = summary || (phase == "spring" && optimizer == "ga" && seed == "1");
  }
  EXPECT_TRUE(summary) << result.out;
  EXPECT_EQ(count(result.err, "gen"), 10) << result.err;

  // export --format sto: the same series as an OpenSim Storage file, angles in degrees.
  const Output exported = run({"export", out().string(), "--format", "sto"});
  ASSERT_EQ(exported.status, 0) << exported.err;
  const fs::path sto = out() / "export" / "spring_ga_seed-1.sto";
  EXPECT_NE(exported.out.find(sto.string()), std::string::npos) << exported.out;
  const std::string sto_text = readFile(sto);
  EXPECT_NE(sto_text.find("version=1\nnRows=601\n"), std::string::npos);
  EXPECT_NE(sto_text.find("inDegrees=yes\nendheader\ntime\t"), std::string::npos);
  EXPECT_NE(sto_text.find("\ttop_pitch_angle_deg\t"), std::string::npos);
  const Output bad_format = run({"export", out().string(), "--format", "mot"});
  EXPECT_EQ(bad_format.status, 2) << bad_format.err;
  EXPECT_NE(bad_format.err.find("sto"), std::string::npos) << bad_format.err;
}

// --- evaluate: one phase, given genes ---------------------------------------------------------

TEST_F(CliTest, EvaluateSimulatesGivenGenesOnceAndWritesTheFolderOnRequest) {
  const std::string genes = "1.2,0.8,0.3,-0.9,0.8,1.1";
  const Output printed = run({"evaluate", kStudy.string(), "--phase", "spring", "--genes", genes});
  ASSERT_EQ(printed.status, 0) << printed.err;
  const json shown = json::parse(printed.out);
  EXPECT_EQ(shown["genes"]["top_amplitude"], 1.2);
  EXPECT_EQ(shown["genes"]["bottom_phase"], 1.1);
  ASSERT_TRUE(shown["fitness"].is_number());
  EXPECT_GT(shown["fitness"].get<double>(), 0.0);

  const Output written = run({"evaluate", kStudy.string(), "--phase", "spring", "--genes", genes,
                              "--out", out().string()});
  ASSERT_EQ(written.status, 0) << written.err;
  const json stored = json::parse(readFile(out() / "evaluation.json"));
  EXPECT_EQ(stored["fitness"], shown["fitness"]);  // the same simulation, bit for bit
  const Csv series = readCsv(out() / "timeseries.csv");
  EXPECT_GT(series.rows.size(), 500u);  // 6 s at 100 Hz

  const Output refused = run({"evaluate", kStudy.string(), "--phase", "spring", "--genes", "1,2",
                              "--out", (dir_ / "other").string()});
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("has 6 genes"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(dir_ / "other"));
}

// The slip term (slip_weight): each foot's slip per stance against the stride, the feet's mean,
// joins the fitness with its weight. The closed-loop trot scored over 20 s (doc/results.md, its
// feet slide several cm per stance), run for 8 s with an 8 s validation, so the validation's
// slip figures (sampled at the output rate, not every step) come from the same run.
TEST_F(CliTest, TheSlipTermScoresEachFootsSlipAgainstTheStride) {
  std::string text =
      readFile(kSource / "studies" / "closed_loop" / "ch6_quadruped_trot_closed_loop.toml");
  text = replaceOnce(text, "validation_duration = 20.0", "validation_duration = 8.0");
  text = replaceOnce(text, "joint_start = \"mid_range\"",
                     "joint_start = \"centred\"\nelbow_phase_deg = -90.0\nslip_weight = 1.0");
  text = replaceOnce(
      text, "\"../thesis/handover/ch6_standing.json\"",
      "\"" + (kSource / "studies/thesis/handover/ch6_standing.json").string() + "\"");
  text = replaceOnce(text, "\"../bodies/thesis_quadruped.toml\"",
                     "\"" + (kSource / "studies/bodies/thesis_quadruped.toml").string() + "\"");
  const fs::path study = dir_ / "slip.toml";
  writeFile(study, text);
  const std::string genes =
      "0.72,-0.17481055371340815,2.129293666674724,0.51,0.592760640698949,0.15000000000000002,"
      "-1.2226150685492165,0.31499999999999995,0.911512985495058,0.5843509860173783,"
      "0.20000000000000018,0.1884954000000003,6.82506038943079,1.5999999999999996,"
      "5.477346032110173";
  const Output done = run({"evaluate", study.string(), "--phase", "trot", "--genes", genes});
  ASSERT_EQ(done.status, 0) << done.err;
  const json m = json::parse(done.out)["metrics"];
  ASSERT_EQ(m["touched_ground"], 0.0);
  const double stride = m["forward_speed_m_s"].get<double>() / 0.8;  // m/s over 0.8 Hz
  ASSERT_GT(stride, 0.1);
  double expected = 0.0;
  for (const char* foot : {"front_left", "front_right", "hind_left", "hind_right"})
    expected +=
        std::max(0.0, 1.0 - m[std::string("td_slip_mean_m_") + foot].get<double>() / stride) / 4;
  const double term = m["slip_term"].get<double>();
  EXPECT_GT(term, 0.2);
  EXPECT_LT(term, 0.8);  // its feet slide 7-10 cm per stance of a 17 cm stride
  EXPECT_NEAR(term, expected, 0.02);
  // The five terms of the study (weights 1, gated by the speed term) and the slip term.
  const double gate = m["speed_term"].get<double>();
  const double mean = (m["height_term"].get<double>() + gate +
                       gate * (m["pattern_term"].get<double>() +
                               m["touchdown_term"].get<double>() +
                               m["heading_term"].get<double>() + term)) / 6;
  EXPECT_NEAR(json::parse(done.out)["fitness"].get<double>(), mean, 1e-12);
}

// --- evaluate --trials: a gait under pushes, slopes, bumps, friction -------------------------

TEST_F(CliTest, EvaluateTrialsReportsEachTrialAndRefusesABadFileBeforeRunning) {
  const fs::path study =
      kSource / "studies" / "closed_loop" / "ch6_quadruped_trot_closed_loop.toml";
  const std::string genes =
      "0.058,1.914,1.455,0.431,2.0,0.089,0.163,2.934,1.869,0.876,0,0,0,2,2";
  const fs::path trials = dir_ / "trials.toml";
  writeFile(trials, "[[trial]]\nname = \"flat\"\nduration = 1.0\n\n"
                    "[[trial]]\nname = \"shoved, sideways\"\nduration = 1.0\npush_time = 0.3\n"
                    "push_sideways = 8.0\n");
  const Output done = run({"evaluate", study.string(), "--phase", "trot", "--genes", genes,
                           "--trials", trials.string(), "--out", out().string()});
  ASSERT_EQ(done.status, 0) << done.err;
  EXPECT_NE(done.out.find("| flat | yes | yes |"), std::string::npos) << done.out;
  EXPECT_NE(done.out.find("| shoved, sideways | no | no |"), std::string::npos) << done.out;
  EXPECT_NE(done.out.find("survived 1 of 2 trials"), std::string::npos) << done.out;
  const Csv table = readCsv(out() / "trials.csv");
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.header.at(0), "trial");
  EXPECT_EQ(table.header.at(1), "survived");
  // A name with a comma stays one cell: quoted.
  EXPECT_NE(readFile(out() / "trials.csv").find("\n\"shoved, sideways\",0,0,"), std::string::npos);

  const fs::path bad = dir_ / "bad.toml";
  writeFile(bad, "[[trial]]\nname = \"flat\"\nslope = 5\n");
  const fs::path unused = dir_ / "unused";
  const Output refused = run({"evaluate", study.string(), "--phase", "trot", "--genes", genes,
                              "--trials", bad.string(), "--out", unused.string()});
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find(bad.string() + ":3"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("slope_deg"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(unused));
}

// --- bad input: exit status 2, a message at file:line, no results folder ---------------------

TEST_F(CliTest, UnknownKeyIsRefused) {
  const std::string text =
      replaceOnce(readFile(kStudy), "seeds = [1, 2, 3]", "seedz = [1, 2, 3]");
  expectRefused(text, lineOf(text, "seedz"), {"seedz"}, {"seeds"});
}

TEST_F(CliTest, WrongTypeIsRefused) {
  const std::string text = replaceOnce(readFile(kStudy), "duration = 6.0", "duration = \"six\"");
  expectRefused(text, lineOf(text, "duration = \"six\""), {"duration", "number"});
}

TEST_F(CliTest, MissingFieldIsRefused) {
  const std::string text = replaceOnce(readFile(kStudy), "duration = 6.0", "");
  // The missing key is reported at the table that lacks it.
  expectRefused(text, lineOf(text, "[[phase]]"), {"duration", "missing"});
}

TEST_F(CliTest, TrialsOnAModelWithoutThemAreRefused) {
  const std::string text = readFile(kStudy) + "\n[[phase.trial]]\nname = \"uphill\"\n";
  expectRefused(text, lineOf(text, "[[phase.trial]]"), {"two_link", "no robustness trials"});
}

TEST_F(CliTest, GeneMinAboveMaxIsRefused) {
  const std::string gene = "name = \"top_amplitude\"\nmin = -2.0\nmax = 2.0";
  const std::string text =
      replaceOnce(readFile(kStudy), gene, "name = \"top_amplitude\"\nmin = 3.0\nmax = 2.0");
  // Reported at max, two lines below the gene's name.
  expectRefused(text, lineOf(text, "name = \"top_amplitude\"") + 2,
                {"top_amplitude", "min", "max"});
}

TEST_F(CliTest, UnknownModelIsRefused) {
  const std::string text =
      replaceOnce(readFile(kStudy), "model = \"two_link\"", "model = \"three_link\"");
  expectRefused(text, lineOf(text, "model = \"three_link\""), {"model", "three_link"},
                {"two_link"});
}

TEST_F(CliTest, UnknownOptimizerIsRefused) {
  const std::string text = replaceOnce(readFile(kStudy), "name = \"ga\"", "name = \"pso\"");
  expectRefused(text, lineOf(text, "name = \"pso\""), {"optimizer", "pso"}, {"ga"});
}

// A body file's mistakes (doc/bodies.md) stop the run as a study's do: exit 2 at the body
// file's line, nothing written. A wrong key, a length out of range, a posture a leg cannot
// reach (from a hip height of 0.4 m the hind legs' chain cannot close on the ground).
TEST_F(CliTest, ABodyFilesMistakeIsRefusedAtItsLine) {
  const std::string body = readFile(kSource / "studies/bodies/thesis_quadruped.toml");
  const std::string study = replaceOnce(
      readFile(kSource / "studies/thesis/ch6_quadruped_stand.toml"),
      "body = \"../bodies/thesis_quadruped.toml\"", "body = \"body.toml\"");
  const fs::path study_path = dir_ / "stand.toml";
  writeFile(study_path, study);
  const struct {
    std::string from, to, at;
    std::vector<std::string> words;
  } cases[] = {
      {"length = 0.3", "lenght = 0.3", "lenght", {"lenght", "valid keys: length"}},
      {"length = 0.3", "length = 30.0", "length = 30", {"length", "between 0.02 and 5"}},
      {"hip_height = 0.0", "hip_height = 0.4", "name = \"hind_left\"", {"hind_left", "hind"}},
  };
  for (const auto& c : cases) {
    const std::string text = replaceOnce(body, c.from, c.to);
    writeFile(dir_ / "body.toml", text);
    // A leg's posture is refused at its [[leg]] table, the line above its name.
    const int line = lineOf(text, c.at) - (c.at.rfind("name", 0) == 0 ? 1 : 0);
    const Output result =
        run({"run", study_path.string(), "--out", out().string(), "--seed", "1"});
    EXPECT_EQ(result.status, 2) << result.err;
    const std::string where = (dir_ / "body.toml").string() + ":" + std::to_string(line) + ":";
    EXPECT_NE(result.err.find(where), std::string::npos) << where << " in " << result.err;
    for (const auto& word : c.words)
      EXPECT_NE(result.err.find(word), std::string::npos) << word << " in " << result.err;
    EXPECT_FALSE(fs::exists(out())) << "bad input must not create the results folder";
  }
}

TEST_F(CliTest, MissingStudyFileIsRefused) {
  const fs::path missing = dir_ / "no-such-study.toml";
  const Output result = run({"run", missing.string(), "--out", out().string()});
  EXPECT_EQ(result.status, 2) << result.err;
  EXPECT_NE(result.err.find(missing.string()), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(CliTest, VersionNamesTheSimbodyTheProgramUses) {
  const Output result = run({"--version"});
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("gaitforge 0."), std::string::npos) << result.out;
  const bool names_one = result.out.find("Release build in") != std::string::npos ||
                         result.out.find("Debian package") != std::string::npos;
  EXPECT_TRUE(names_one) << result.out;
}

// The catalog the program checks studies against, printed from its settings tables.
TEST_F(CliTest, CatalogListsTheRealModelsOptionsAndOptimizerSettings) {
  const Output result = run({"catalog"});
  EXPECT_EQ(result.status, 0) << result.err;
  for (const char* line :
       {"### `quadruped`", "| `trot` | `front_scapula_amplitude`,",
        "| `max_tilt_deg` | number | `0` | between 0 and 90 | degrees |",
        "| `joint_start` | choice | `rest` | `rest`, `mid_range`, `centred` |",
        "| `integrator` | choice | `RungeKuttaMerson` |",
        "| `population` | integer | `100` | between 2 and 100000 |",
        "`nlopt:LN_SBPLX`"})
    EXPECT_NE(result.out.find(line), std::string::npos) << line << "\n" << result.out;
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(CliTest, UnknownBudgetIsRefused) {
  const Output result =
      run({"run", kStudy.string(), "--out", out().string(), "--budget", "medium"});
  EXPECT_EQ(result.status, 2) << result.err;
  EXPECT_NE(result.err.find("medium"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(out()));
}

// --- Ctrl-C --------------------------------------------------------------------------------------

TEST_F(CliTest, CtrlCStopsAfterTheCurrentGenerationAndKeepsResults) {
  // A small population and no generation limit: the run would go on to the quick budget.
  std::string text = readFile(kStudy);
  text = replaceOnce(text, "population = 100", "population = 20");
  text = replaceOnce(text, "generations = 50", "generations = 0");
  const fs::path study = writeStudy(text);

  start({"run", study.string(), "--out", out().string(), "--seed", "1", "--budget", "quick",
         "--threads", "2"});
  ASSERT_TRUE(waitForStderr("gen   1", std::chrono::seconds(120))) << readFile(errPath());
  ASSERT_EQ(::kill(child_, SIGINT), 0);
  const std::optional<int> status = waitForExit(std::chrono::seconds(120));
  ASSERT_TRUE(status.has_value()) << "gaitforge did not exit after SIGINT";
  EXPECT_EQ(*status, 130) << readFile(errPath());

  const fs::path folder = out() / "spring" / "ga" / "seed-1";
  ASSERT_TRUE(fs::exists(folder / "best.json")) << readFile(errPath());
  const json best = json::parse(readFile(folder / "best.json"));
  EXPECT_EQ(best["stopped_early"], true);
  EXPECT_LT(best["evaluations"].get<long>(), 1000);
  const Csv history = readCsv(folder / "history.csv");
  EXPECT_EQ(static_cast<long>(history.rows.size()), best["generations"].get<long>());
  EXPECT_GE(history.rows.size(), 2u);  // at least generations 0 and 1 had been reported
  EXPECT_NE(readFile(outPath()).find("(stopped)"), std::string::npos) << readFile(outPath());
}

}  // namespace

// --- compare -------------------------------------------------------------------------------------

namespace {

const fs::path kAnalyticStudy =
    fs::path(GAITFORGE_SOURCE_DIR) / "studies" / "compare" / "analytic.toml";

TEST_F(CliTest, CompareAnalyticStudyWritesTheThreeTables) {
  const Output result =
      run({"compare", kAnalyticStudy.string(), "--out", out().string(), "--budget", "quick"});
  ASSERT_EQ(result.status, 0) << result.err;
  for (const char* name : {"comparison.csv", "convergence.csv", "summary.md"})
    EXPECT_TRUE(fs::exists(out() / name)) << name;
  // 5 phases x 7 optimizers x 5 seeds, one row each plus the header.
  const std::string csv = readFile(out() / "comparison.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 5 * 7 * 5);
  EXPECT_NE(result.out.find("## Phase `rosenbrock`"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("| cmaes | 5 |"), std::string::npos) << result.out;
  EXPECT_TRUE(fs::exists(out() / "sphere" / "nlopt_LN_SBPLX" / "seed-5" / "best.json"));
}

TEST_F(CliTest, CompareRefusesAnUnknownNloptAlgorithmListingTheValidOnes) {
  std::string text = readFile(kAnalyticStudy);
  text.replace(text.find("nlopt:GN_ISRES"), 14, "nlopt:GN_NOPE");
  const fs::path study = dir_ / "bad.toml";
  std::ofstream(study) << text;
  const Output result = run({"compare", study.string(), "--out", out().string()});
  EXPECT_EQ(result.status, 2) << result.err;
  EXPECT_NE(result.err.find("nlopt:GN_NOPE"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("nlopt:GN_ISRES"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(out()));
}

}  // namespace

// --- the thesis studies of chapters 3-6 at the quick budget -----------------------------------

class ThesisStudyTest : public CliTest {
 protected:
  // Runs `study` (under studies/thesis/) at the quick budget with seed 1 and checks that every
  // phase's folder is complete, its fitness in [0, 1], its replay agreeing with it.
  // `study` relative to studies/.
  std::vector<json> runQuick(const std::string& study, const std::vector<std::string>& phases) {
    const fs::path path = kSource / "studies" / study;
    const Output result = run({"run", path.string(), "--out", out().string(), "--seed", "1",
                               "--budget", "quick", "--threads", "2"});
    EXPECT_EQ(result.status, 0) << result.err;
    std::vector<json> bests;
    for (const auto& phase : phases) {
      const fs::path folder = out() / phase / "ga" / "seed-1";
      EXPECT_TRUE(fs::exists(folder / "best.json")) << folder;
      EXPECT_TRUE(fs::exists(folder / "timeseries.csv")) << folder;
      if (!fs::exists(folder / "best.json")) continue;
      const json best = json::parse(readFile(folder / "best.json"));
      const double fitness = best.at("fitness").get<double>();
      EXPECT_GE(fitness, 0.0) << phase;
      EXPECT_LE(fitness, 1.0) << phase;
      EXPECT_NEAR(best.at("replay_fitness").get<double>(), fitness, 1e-12) << phase;
      bests.push_back(best);
    }
    return bests;
  }
};

TEST_F(ThesisStudyTest, SingleForelimbQuickRun) {
  const auto bests = runQuick("thesis/ch3_single_forelimb.toml", {"standing"});
  ASSERT_EQ(bests.size(), 1u);
  const json& metrics = bests[0].at("metrics");
  for (const char* key : {"scapula_stretch_term", "humerus_stretch_term", "stillness_term",
                          "balance_term", "joint_A_height_m", "touched_ground",
                          "limb_shoulder_pitch_energy_J"})
    EXPECT_TRUE(metrics.contains(key)) << key;
  EXPECT_EQ(bests[0].at("genes").size(), 11u);
}

TEST_F(ThesisStudyTest, ForelimbStandingAndIntermediateQuickRunHandsOver) {
  const auto bests = runQuick("thesis/ch4_forelimbs_stand.toml", {"standing", "intermediate"});
  ASSERT_EQ(bests.size(), 2u);
  // The study's other optimizers ran both phases too.
  EXPECT_TRUE(fs::exists(out() / "intermediate" / "nlopt_LN_SBPLX" / "seed-1" / "handover.json"));
  EXPECT_TRUE(fs::exists(out() / "intermediate" / "cmaes" / "seed-1" / "handover.json"));
  for (const char* key : {"joint_A_height_m", "forward_speed_m_s", "lateral_drift_m",
                          "touched_ground", "left_elbow_pitch_energy_J"})
    EXPECT_TRUE(bests[1].at("metrics").contains(key)) << key;
  // The intermediate phase started from the standing run: its hand-over holds both steps,
  // and the standing step's genes are the standing run's best.
  const json handover =
      json::parse(readFile(out() / "intermediate" / "ga" / "seed-1" / "handover.json"));
  ASSERT_EQ(handover.at("steps").size(), 2u);
  EXPECT_EQ(handover["steps"][0]["phase"]["name"], "standing");
  EXPECT_EQ(handover["steps"][1]["phase"]["name"], "intermediate");
  std::vector<double> genes;
  for (const auto& gene : handover["steps"][0]["phase"]["genes"])
    genes.push_back(bests[0]["genes"][gene["name"].get<std::string>()].get<double>());
  EXPECT_EQ(handover["steps"][0]["genes"].get<std::vector<double>>(), genes);
  EXPECT_FALSE(handover["final_state"]["q"].empty());
}

// The walking cases start from the stored chapter 4 hand-over (studies/thesis/handover/).
void expectWalkingQuickRun(const std::vector<json>& bests) {
  ASSERT_EQ(bests.size(), 1u);
  for (const char* key : {"forward_speed_m_s", "lateral_drift_m", "joint_A_height_m",
                          "touched_ground", "left_elbow_pitch_energy_J", "speed_term"})
    EXPECT_TRUE(bests[0].at("metrics").contains(key)) << key;
}

TEST_F(ThesisStudyTest, WalkingCase1QuickRun) {
  expectWalkingQuickRun(runQuick("thesis/ch5_forelimbs_walk_case1.toml", {"walking"}));
}
TEST_F(ThesisStudyTest, WalkingCase2QuickRun) {
  expectWalkingQuickRun(runQuick("thesis/ch5_forelimbs_walk_case2.toml", {"walking"}));
}
TEST_F(ThesisStudyTest, WalkingCase3QuickRunHasRollAndYaw) {
  const auto bests = runQuick("thesis/ch5_forelimbs_walk_case3.toml", {"walking"});
  expectWalkingQuickRun(bests);
  if (!bests.empty()) {
    EXPECT_EQ(bests[0].at("genes").size(), 7u);
    EXPECT_TRUE(bests[0].at("metrics").contains("left_scapula_roll_energy_J"));
  }
}
TEST_F(ThesisStudyTest, WalkingCase4QuickRunHasRollAndYaw) {
  const auto bests = runQuick("thesis/ch5_forelimbs_walk_case4.toml", {"walking"});
  expectWalkingQuickRun(bests);
  if (!bests.empty()) EXPECT_EQ(bests[0].at("genes").size(), 7u);
}

// The quadruped: standing, then the trot from the stored chapter 6 standing hand-over.
TEST_F(ThesisStudyTest, QuadrupedStandingQuickRun) {
  const auto bests = runQuick("thesis/ch6_quadruped_stand.toml", {"standing"});
  ASSERT_EQ(bests.size(), 1u);
  EXPECT_EQ(bests[0].at("genes").size(), 9u);
  for (const char* key : {"level_term", "front_height_m", "hind_height_m", "torso_pitch_deg",
                          "torso_roll_max_deg", "touched_ground",
                          "hind_left_elbow_pitch_energy_J"})
    EXPECT_TRUE(bests[0].at("metrics").contains(key)) << key;
}

TEST_F(ThesisStudyTest, QuadrupedTrotQuickRunReportsGaitAndReplays) {
  const auto bests = runQuick("thesis/ch6_quadruped_trot.toml", {"trot"});
  ASSERT_EQ(bests.size(), 1u);
  EXPECT_EQ(bests[0].at("genes").size(), 10u);
  const json& metrics = bests[0].at("metrics");
  for (const char* key : {"forward_speed_m_s", "validation_forward_speed_m_s",
                          "backward_forward_speed_m_s", "duty_front_left", "duty_hind_right",
                          "lag_diagonal_pairs", "lag_front_left_hind_right", "lateral_drift_m",
                          "torso_roll_min_deg", "torso_pitch_max_deg", "touched_ground"})
    EXPECT_TRUE(metrics.contains(key)) << key;
  const std::string timeseries =
      readFile(out() / "trot" / "ga" / "seed-1" / "timeseries.csv");
  for (const char* foot : {"front_left", "front_right", "hind_left", "hind_right"})
    EXPECT_NE(timeseries.find(std::string(foot) + "_foot_contact"), std::string::npos) << foot;
}

TEST_F(ThesisStudyTest, QuadrupedClosedLoopTrotQuickRunScoresItsTerms) {
  const auto bests = runQuick("closed_loop/ch6_quadruped_trot_closed_loop.toml", {"trot"});
  ASSERT_EQ(bests.size(), 1u);
  EXPECT_EQ(bests[0].at("genes").size(), 15u);
  const json& metrics = bests[0].at("metrics");
  for (const char* key : {"heading_term", "touchdown_term", "pattern_term", "td_trot",
                          "td_yaw_amplitude_deg", "validation_forward_speed_m_s"})
    EXPECT_TRUE(metrics.contains(key)) << key;
}

// The energy study (issue 25) cut to 2 seeds of 40 evaluations: both optimizers keep the front
// of their evaluations, its hypervolume lands in best.json and in the comparison's summary,
// and plot draws it.
TEST_F(CliTest, EnergyStudyComparesFrontsByHypervolume) {
  const fs::path source = kSource / "studies" / "energy" / "quadruped_trot_speed_cot.toml";
  std::string text = readFile(source);
  text = replaceOnce(text, "seeds = [1, 2, 3, 4, 5]", "seeds = [1, 2]");
  text = replaceOnce(text, "quick = 200", "quick = 40");
  text = replaceOnce(text, "population = 100", "population = 20");
  text = replaceOnce(text, "population = 50 ", "population = 10 ");
  text = replaceOnce(text, "\"../thesis/handover/ch6_standing.json\"",
                     "\"" + (kSource / "studies/thesis/handover/ch6_standing.json").string() +
                         "\"");
  text = replaceOnce(text, "\"../bodies/thesis_quadruped.toml\"",
                     "\"" + (kSource / "studies/bodies/thesis_quadruped.toml").string() + "\"");
  const fs::path study = dir_ / "energy.toml";
  writeFile(study, text);
  const Output result = run({"compare", study.string(), "--out", out().string(), "--budget",
                             "quick", "--jobs", "2"});
  ASSERT_EQ(result.status, 0) << result.err;
  for (const char* optimizer : {"ga", "nsga2"}) {
    for (const char* seed : {"seed-1", "seed-2"}) {
      SCOPED_TRACE(std::string(optimizer) + "/" + seed);
      const fs::path folder = out() / "trot" / optimizer / seed;
      ASSERT_TRUE(fs::exists(folder / "front.csv"));
      const json best = json::parse(readFile(folder / "best.json"));
      const double hv = best.at("metrics").at("front_hypervolume").get<double>();
      // Read the front back: each point's objectives in [0, 1]; the hypervolume at least each
      // point's own box above (0, 0) and at most the box of the best of each objective.
      std::istringstream rows(readFile(folder / "front.csv"));
      std::string header, line;
      std::getline(rows, header);
      ASSERT_EQ(header.rfind("evaluation,fitness,objective_1,objective_2,", 0), 0u) << header;
      for (const char* column : {"forward_speed_m_s", "scored_cot_positive", "scored_td_trot"})
        EXPECT_NE(header.find(column), std::string::npos) << column;
      double best1 = 0, best2 = 0, largest_box = 0;
      int points = 0;
      while (std::getline(rows, line)) {
        std::istringstream cells(line);
        std::string cell;
        std::vector<double> v;
        for (int k = 0; k < 4 && std::getline(cells, cell, ','); ++k) v.push_back(std::stod(cell));
        ASSERT_EQ(v.size(), 4u);
        EXPECT_GE(v[2], 0.0);
        EXPECT_LE(v[2], 1.0);
        EXPECT_GE(v[3], 0.0);
        EXPECT_LE(v[3], 1.0);
        best1 = std::max(best1, v[2]);
        best2 = std::max(best2, v[3]);
        largest_box = std::max(largest_box, v[2] * v[3]);
        ++points;
      }
      EXPECT_EQ(points, best.at("metrics").at("front_points").get<double>());
      EXPECT_GE(hv, largest_box - 1e-12);
      EXPECT_LE(hv, best1 * best2 + 1e-12);
    }
  }
  const std::string summary = readFile(out() / "summary.md");
  EXPECT_NE(summary.find("front hypervolume (median, IQR) | hypervolume p vs ga"),
            std::string::npos)
      << summary;
  // The phase's front over all four runs: its rows come from theirs, each naming its run.
  std::istringstream study_front(readFile(out() / "trot" / "front.csv"));
  std::string header, line;
  std::getline(study_front, header);
  EXPECT_EQ(header.rfind("run,evaluation,fitness,objective_1,objective_2,", 0), 0u) << header;
  int rows = 0;
  while (std::getline(study_front, line)) {
    const std::string run_name = line.substr(0, line.find(','));
    EXPECT_TRUE(fs::exists(out() / "trot" / run_name / "front.csv")) << run_name;
    EXPECT_NE(readFile(out() / "trot" / run_name / "front.csv").find(line.substr(run_name.size() + 1)),
              std::string::npos)
        << line;
    ++rows;
  }
  EXPECT_GE(rows, 1);
  const Output plotted = run({"plot", out().string()});
  ASSERT_EQ(plotted.status, 0) << plotted.err;
  EXPECT_TRUE(fs::exists(out() / "trot" / "nsga2" / "seed-1" / "front.png"));
  EXPECT_TRUE(fs::exists(out() / "trot" / "front.png"));
}

// --- replay: Simbody's visualizer ------------------------------------------------------------

namespace {

// A two-link run folder as `gaitforge run` leaves it, with given genes (no optimization).
void writeTwoLinkRun(const fs::path& dir) {
  const fs::path run = dir / "spring" / "ga" / "seed-1";
  fs::create_directories(run);
  writeFile(run / "study.toml", readFile(kStudy));
  writeFile(run / "best.json",
            R"({"phase": "spring", "optimizer": "ga", "seed": 1, "fitness": 0.5, "genes": {
                "top_amplitude": 1.2, "top_frequency": 0.8, "top_phase": 0.3,
                "bottom_amplitude": -0.9, "bottom_frequency": 0.8, "bottom_phase": 1.1}})");
  writeFile(run / "timeseries.csv", "time_s\n0\n");
}

// Distinct pixel values (up to 1000) of an X window dump (XWD, as Xvfb -fbdir writes it).
std::size_t xwdColours(const fs::path& path) {
  const std::string d = readFile(path);
  if (d.size() < 100) return 0;
  auto field = [&](int i) {
    const auto* p = reinterpret_cast<const unsigned char*>(d.data()) + 4 * i;
    return static_cast<std::size_t>(p[0]) << 24 | p[1] << 16 | p[2] << 8 | p[3];
  };
  const std::size_t header = field(0), height = field(5), bytes_per_line = field(12),
                    colours = field(19);
  const std::size_t start = header + 12 * colours;
  std::set<std::string> seen;
  for (std::size_t i = start; i + 4 <= d.size() && i < start + bytes_per_line * height &&
                              seen.size() < 1000;
       i += 4 * 31)
    seen.insert(d.substr(i, 4));
  return seen.size();
}

}  // namespace

TEST_F(CliTest, ReplayWithoutADisplaySaysSo) {
  writeTwoLinkRun(dir_ / "results");
  const char* saved = std::getenv("DISPLAY");
  const std::string display = saved ? saved : "";
  ::unsetenv("DISPLAY");
  const Output result = run({"replay", (dir_ / "results").string()});
  if (!display.empty()) ::setenv("DISPLAY", display.c_str(), 1);
  EXPECT_EQ(result.status, 2) << result.err;
  EXPECT_NE(result.err.find("DISPLAY"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("xvfb-run"), std::string::npos) << result.err;
}

TEST_F(CliTest, ReplayUnderXvfbShowsTheModelAndExitsCleanly) {
  const fs::path xvfb = "/usr/bin/Xvfb";
  ASSERT_TRUE(fs::exists(xvfb)) << "Xvfb (Debian package xvfb) is needed; scripts/setup.sh installs it";
  writeTwoLinkRun(dir_ / "results");
  const fs::path fb = dir_ / "fb";
  fs::create_directories(fb);
  const std::string display = ":" + std::to_string(100 + ::getpid() % 400);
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
  const fs::path screen = fb / "Xvfb_screen0";
  for (int i = 0; i < 50 && !fs::exists(screen); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_TRUE(fs::exists(screen));
  const std::size_t blank = xwdColours(screen);

  const char* saved = std::getenv("DISPLAY");
  const std::string old_display = saved ? saved : "";
  ::setenv("DISPLAY", display.c_str(), 1);
  start({"replay", (dir_ / "results").string(), "--speed", "2"});  // 6 s simulated: 3 s
  if (old_display.empty()) ::unsetenv("DISPLAY");
  else ::setenv("DISPLAY", old_display.c_str(), 1);
  // The screen is read while the replay runs, the most colours seen kept: on a loaded machine
  // the window may take more than a second or two to draw.
  std::size_t shown = 0;
  std::optional<int> status;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!status && std::chrono::steady_clock::now() < deadline) {
    shown = std::max(shown, xwdColours(screen));
    int raw = 0;
    if (::waitpid(child_, &raw, WNOHANG) == child_) {
      child_ = -1;
      status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  ::kill(server, SIGTERM);
  ::waitpid(server, nullptr, 0);

  ASSERT_TRUE(status.has_value()) << "replay did not end";
  EXPECT_EQ(*status, 0) << readFile(errPath());
  EXPECT_LE(blank, 2u);     // the empty screen
  EXPECT_GT(shown, 20u);    // ground, sky and the model: not blank
  EXPECT_NE(readFile(errPath()).find("replaying"), std::string::npos) << readFile(errPath());
}

// --- animate: the recorded run as a GIF ------------------------------------------------------

TEST_F(CliTest, AnimateDrawsARealTimeGifOfTheRecordedRun) {
  const fs::path folder = dir_ / "evaluated";
  ASSERT_EQ(run({"evaluate", kStudy.string(), "--phase", "spring", "--genes", "1,0.8,0,1,0.8,0",
                 "--out", folder.string()})
                .status,
            0);
  const Output animated = run({"animate", folder.string()});
  ASSERT_EQ(animated.status, 0) << animated.err;
  const fs::path gif = folder / "animation.gif";
  EXPECT_NE(animated.out.find(gif.string()), std::string::npos) << animated.out;
  const std::string bytes = readFile(gif);
  EXPECT_EQ(bytes.substr(0, 6), "GIF89a");
  EXPECT_NE(bytes.find("NETSCAPE2.0"), std::string::npos) << "not an animation";
  // The 6 s run at 25 frames per second, its first and last samples included.
  EXPECT_EQ(count(readFile(folder / "animation.gp"), "set multiplot layout"), 151);

  const Output refused = run({"animate", folder.string(), "--fps", "30"});
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("10, 20, 25 or 50"), std::string::npos) << refused.err;
}

// --- export-urdf: a body file as URDF ----------------------------------------------------------

TEST_F(CliTest, ExportUrdfWritesTheBodyAndRefusesABrokenOneWritingNothing) {
  const fs::path bodies = fs::path(GAITFORGE_SOURCE_DIR) / "studies" / "bodies";
  const fs::path urdf = dir_ / "hexapod.urdf";
  const Output written =
      run({"export-urdf", (bodies / "hexapod.toml").string(), "--out", urdf.string()});
  ASSERT_EQ(written.status, 0) << written.err;
  EXPECT_NE(written.out.find(urdf.string()), std::string::npos) << written.out;
  const std::string text = readFile(urdf);
  EXPECT_NE(text.find("<robot name=\"hexapod\">"), std::string::npos);
  for (const char* leg : {"front_left", "middle_right", "hind_left"})
    EXPECT_NE(text.find(std::string("<link name=\"") + leg + "_foot\">"), std::string::npos)
        << leg;

  const fs::path broken = dir_ / "broken.toml";
  writeFile(broken.string(),
            replaceOnce(readFile(bodies / "hexapod.toml"), "length = 0.5", "length = -0.5"));
  const fs::path refused_out = dir_ / "broken.urdf";
  const Output refused = run({"export-urdf", broken.string(), "--out", refused_out.string()});
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find(broken.string() + ":"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(refused_out));
}

// The thesis quadruped exported, then named by a body file's `urdf` (doc/bodies.md "From a
// URDF"): its standing phase runs on the mechanism read back and scores the stored standing
// genes as the body file does; a body whose URDF lacks a leg's joint is refused before
// anything runs.
TEST_F(CliTest, ABodyFileBuiltFromItsExportedUrdfStandsAsTheBodyFileDoes) {
  const fs::path source = fs::path(GAITFORGE_SOURCE_DIR) / "studies";
  const fs::path urdf = dir_ / "thesis.urdf";
  ASSERT_EQ(run({"export-urdf", (source / "bodies" / "thesis_quadruped.toml").string(), "--out",
                 urdf.string()}).status, 0);
  writeFile((dir_ / "body.toml").string(),
            "urdf = \"thesis.urdf\"\n" + readFile(source / "bodies" / "thesis_quadruped.toml"));
  const fs::path study = dir_ / "stand.toml";
  writeFile(study.string(), replaceOnce(readFile(source / "thesis" / "ch6_quadruped_stand.toml"),
                                        "../bodies/thesis_quadruped.toml", "body.toml"));
  // The stored standing best (tests/data/regression/ch6_standing.best.json), fitness 0.8611.
  const std::string genes =
      "-0.2102490349030166,0.5674367837065684,2.618765127147746,1.4072373714116821,"
      "0.4974178844999795,1.4698084068952844,-1.0513175395261154,0.5978722579010008,"
      "1.7676259907228102";
  const Output stood = run({"evaluate", study.string(), "--phase", "standing", "--genes", genes});
  ASSERT_EQ(stood.status, 0) << stood.err;
  EXPECT_NEAR(json::parse(stood.out)["fitness"].get<double>(), 0.8611, 0.02) << stood.out;

  writeFile(urdf.string(), replaceOnce(readFile(urdf), "name=\"hind_right_elbow\"",
                                       "name=\"hind_right_knee\""));
  const Output refused =
      run({"evaluate", study.string(), "--phase", "standing", "--genes", genes});
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("hind_right_elbow"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("thesis.urdf"), std::string::npos) << refused.err;
}


// --- new-study: a starter study for a URDF robot ----------------------------------------------

TEST_F(CliTest, NewStudyWritesAStarterThatRunsAndRefusesWhatTheRobotLacksWritingNothing) {
  const fs::path urdf = fs::path(GAITFORGE_SOURCE_DIR) / "studies" / "robots" / "quadruped12.urdf";
  const fs::path study = dir_ / "starter.toml";
  const Output written =
      run({"new-study", "--urdf", urdf.string(), "--feet", "FL_foot,FR_foot,HL_foot,HR_foot",
           "--posture", "FL_hip_pitch=0.7,FR_hip_pitch=0.7,HL_hip_pitch=0.7,HR_hip_pitch=0.7,"
           "FL_knee=-1.4,FR_knee=-1.4,HL_knee=-1.4,HR_knee=-1.4", "--out", study.string()});
  ASSERT_EQ(written.status, 0) << written.err;
  const std::string text = readFile(study);
  EXPECT_NE(text.find("gait_pattern = \"trot\""), std::string::npos);  // four feet: a trot
  EXPECT_NE(text.find("name = \"FL_knee_amplitude\""), std::string::npos);
  EXPECT_NE(text.find("\"HL_knee\" = -1.4"), std::string::npos);
  // The knee's range is [-2.6, -0.5]: its angle swings at most 2.1 / 8 rad at 2 Hz.
  EXPECT_NE(text.find("name = \"FL_knee_amplitude\"\nmin = -3.299\nmax = 3.299"),
            std::string::npos);
  // Runs as written: both phases, the walk starting where the stand ended.
  const Output ran = run({"run", study.string(), "--out", (dir_ / "out").string(), "--seed", "1",
                          "--budget", "quick", "--threads", "2"});
  ASSERT_EQ(ran.status, 0) << ran.err;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "walk" / "cmaes" / "seed-1" / "best.json"));
  // An existing file is kept.
  const Output again = run({"new-study", "--urdf", urdf.string(), "--feet",
                            "FL_foot,FR_foot,HL_foot,HR_foot", "--out", study.string()});
  EXPECT_EQ(again.status, 2);
  EXPECT_EQ(readFile(study), text);

  // A foot link without a sphere, a posture naming no joint: exit 2 naming the URDF, no file.
  const fs::path refused_out = dir_ / "refused.toml";
  const Output no_sphere = run({"new-study", "--urdf", urdf.string(), "--feet",
                                "FL_thigh,FR_foot,HL_foot,HR_foot", "--out", refused_out.string()});
  EXPECT_EQ(no_sphere.status, 2);
  EXPECT_NE(no_sphere.err.find("quadruped12.urdf:"), std::string::npos) << no_sphere.err;
  EXPECT_NE(no_sphere.err.find("link 'FL_thigh' is named as a foot"), std::string::npos)
      << no_sphere.err;
  const Output no_joint = run({"new-study", "--urdf", urdf.string(), "--feet",
                               "FL_foot,FR_foot,HL_foot,HR_foot", "--posture", "FL_ankle=0.1",
                               "--out", refused_out.string()});
  EXPECT_EQ(no_joint.status, 2);
  EXPECT_NE(no_joint.err.find("'FL_ankle'"), std::string::npos) << no_joint.err;
  EXPECT_FALSE(fs::exists(refused_out));
}

TEST_F(CliTest, ARunOnAHostileUrdfExitsTwoNamingTheFileElementAndLineWritingNothing) {
  const fs::path urdf = dir_ / "hostile.urdf";
  // The shank has two parents, joints 'knee' (line 7) and 'again' (line 8).
  writeFile(urdf.string(),
            "<robot name=\"hostile\">\n"
            "<link name=\"base\"><inertial><mass value=\"1\"/>"
            "<inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
            "</inertial></link>\n"
            "<link name=\"thigh\"><inertial><mass value=\"1\"/>"
            "<inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
            "</inertial></link>\n"
            "<link name=\"shank\"><inertial><mass value=\"1\"/>"
            "<inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
            "</inertial><collision><geometry><sphere radius=\"0.02\"/></geometry></collision>"
            "</link>\n"
            "<joint name=\"hip\" type=\"continuous\"><parent link=\"base\"/>"
            "<child link=\"thigh\"/></joint>\n"
            "<joint name=\"knee\" type=\"continuous\"><parent link=\"thigh\"/>"
            "<child link=\"shank\"/></joint>\n"
            "<joint name=\"again\" type=\"continuous\"><parent link=\"base\"/>"
            "<child link=\"shank\"/></joint>\n"
            "</robot>\n");
  const fs::path study = dir_ / "hostile.toml";
  writeFile(study.string(),
            "[study]\nname = \"hostile\"\nseeds = [1]\n[budget]\nquick = 100\nfull = 100\n"
            "[[phase]]\nname = \"stand\"\nmodel = \"urdf\"\ncost = \"stand\"\nduration = 1.0\n"
            "[phase.robot]\nfile = \"hostile.urdf\"\nfeet = [\"shank\"]\n"
            "[[optimizer]]\nname = \"ga\"\n");
  const fs::path out = dir_ / "hostile_out";
  const Output refused =
      run({"run", study.string(), "--out", out.string(), "--budget", "quick"});
  EXPECT_EQ(refused.status, 2);
  // At the study's [phase.robot] line, naming the URDF's line and element.
  EXPECT_NE(refused.err.find(study.string() + ":12:"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("hostile.urdf:7: link 'shank' has two parents: joints 'knee' and "
                             "'again'"),
            std::string::npos)
      << refused.err;
  EXPECT_FALSE(fs::exists(out));
}
