// gaitforge evaluate's library side: one phase simulated with given genes. The thesis's own
// walking genes (Table 5.2) must walk our forelimbs forward from the stored chapter 4
// hand-over, and bad gene lists are refused naming what is wrong.
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <unistd.h>

#include "gaitforge/core/error.h"
#include "gaitforge/run/evaluate.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/sim/simulation_guard.h"
#include "gaitforge/study/parser.h"

namespace gaitforge {
namespace {

namespace fs = std::filesystem;
const fs::path kStudies = fs::path(GAITFORGE_SOURCE_DIR) / "studies" / "thesis";

double metric(const PhaseOutcome& outcome, const std::string& name) {
  for (const auto& [key, value] : outcome.metrics)
    if (key == name) return value;
  ADD_FAILURE() << "no metric " << name;
  return NAN;
}

std::string errorOf(const study::StudySpec& spec, const std::string& phase,
                    const std::vector<double>& values, const std::string& start = "") {
  try {
    evaluateGenes(spec, phase, values, start);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Table 5.2, case 1 (pitch-only scapula, passive cart): the thesis measured 0.087, 0.105 and
// 0.092 m/s. Over 6 s from the stored hand-over each must move forward at >= 0.08 m/s (the
// forelimb issue's figure). On the friction-spring feet of issue 21 the first and third keep
// the cart off the ground and veer about 22 degrees; the second drops the cart at 0.52 s
// (doc/results.md, "The thesis's own genes on the new contact").
TEST(EvaluateGenes, ThesisCase1GenesWalkForward) {
  const auto spec =
      study::parseStudyFile((kStudies / "ch5_forelimbs_walk_case1.toml").string(), catalog());
  struct ThesisGenes {
    std::vector<double> genes;
    bool cart_stays_up;
  };
  for (const ThesisGenes& thesis : {ThesisGenes{{0.94, 0.05, 2.415}, true},
                                    ThesisGenes{{1.31, 0.24, 2.34}, false},
                                    ThesisGenes{{1.05, 0.46, 1.88}, true}}) {
    const GeneEvaluation e = evaluateGenes(spec, "walking", thesis.genes, "");
    ASSERT_FALSE(e.outcome.evaluation.failed) << e.outcome.status.failure;
    EXPECT_EQ(metric(e.outcome, "touched_ground"), thesis.cart_stays_up ? 0.0 : 1.0)
        << thesis.genes[0] << ": " << e.outcome.note;
    EXPECT_GE(metric(e.outcome, "forward_speed_m_s"), 0.08) << thesis.genes[0];
    EXPECT_LT(std::abs(metric(e.outcome, "cart_heading_deg")), 30.0) << thesis.genes[0];
    EXPECT_FALSE(e.timeseries_csv.empty());
    ASSERT_TRUE(e.handover.has_value());
    EXPECT_EQ(e.handover->steps.size(), 3u);  // standing, intermediate, this walk
  }
}

TEST(EvaluateGenes, BadGeneListsAreRefusedSayingWhy) {
  const auto walk =
      study::parseStudyFile((kStudies / "ch5_forelimbs_walk_case1.toml").string(), catalog());
  const std::string unknown = errorOf(walk, "walk", {1, 1, 1});
  EXPECT_NE(unknown.find("valid phases: walking"), std::string::npos) << unknown;
  const std::string count = errorOf(walk, "walking", {1, 1});
  EXPECT_NE(count.find("has 3 genes (scapula_amplitude, shoulder_amplitude, elbow_amplitude)"),
            std::string::npos)
      << count;
  const std::string range = errorOf(walk, "walking", {1, -1, 1});
  EXPECT_NE(range.find("shoulder_amplitude = -1 is outside its range [0, 2]"), std::string::npos)
      << range;
  const auto stand =
      study::parseStudyFile((kStudies / "ch4_forelimbs_stand.toml").string(), catalog());
  const std::string chained = errorOf(stand, "intermediate", {-1, -1, -1});
  EXPECT_NE(chained.find("--start"), std::string::npos) << chained;
  EXPECT_THROW(parseGeneList("1,x,3"), InputError);
  EXPECT_THROW(parseGeneList("1,,3"), InputError);
  EXPECT_EQ(parseGeneList("1.5, -2,3e-1"), (std::vector<double>{1.5, -2, 0.3}));
}

// --- Ctrl-C: an evaluation cut short is no result ------------------------------------------

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Runs `work` with a stop flag that is raised 300 ms in; expects it to throw Interrupted within
// 2 s of the flag (`work` alone would take minutes).
template <typename Work>
void expectInterruptedSoon(Work work) {
  std::atomic<bool> stop{false};
  std::chrono::steady_clock::time_point raised;
  std::thread raiser([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    raised = std::chrono::steady_clock::now();
    stop = true;
  });
  bool interrupted = false;
  try {
    work(&stop);
  } catch (const Interrupted&) {
    interrupted = true;
  }
  const auto ended = std::chrono::steady_clock::now();
  raiser.join();
  EXPECT_TRUE(interrupted) << "the work ended as if it had not been stopped";
  EXPECT_LT(std::chrono::duration<double>(ended - raised).count(), 2.0);
}

TEST(EvaluateGenes, AStopRequestEndsALongPhaseWithoutAResult) {
  // Ten minutes of simulated two-link hopping: about half a minute of work.
  const auto spec = study::parseStudyText(
      replaced(readText(kStudies / "ch2_two_link.toml"), "duration = 6.0", "duration = 600.0"),
      "long.toml", catalog());
  expectInterruptedSoon([&](const std::atomic<bool>* stop) {
    evaluateGenes(spec, "spring", {1, 0.8, 0, 1, 0.8, 0}, "", stop);
  });
}

TEST(EvaluateGenes, AStopRequestEndsTheReplayOfALongHandOverChain) {
  // The chapter 4 chain with its standing step made ten steps of ten minutes each.
  nlohmann::json chain =
      nlohmann::json::parse(readText(kStudies / "handover" / "ch4_intermediate.json"));
  nlohmann::json standing = chain["steps"][0];
  standing["phase"]["duration"] = 600.0;
  nlohmann::json steps = nlohmann::json::array();
  for (int i = 0; i < 10; ++i) steps.push_back(standing);
  steps.push_back(chain["steps"][1]);
  chain["steps"] = steps;
  std::string folder = (fs::temp_directory_path() / "gaitforge-chain-XXXXXX").string();
  ASSERT_NE(::mkdtemp(folder.data()), nullptr);
  const fs::path file = fs::path(folder) / "handover.json";
  std::ofstream(file) << chain.dump(1);
  const auto spec =
      study::parseStudyFile((kStudies / "ch5_forelimbs_walk_case1.toml").string(), catalog());
  expectInterruptedSoon([&](const std::atomic<bool>* stop) {
    evaluateGenes(spec, "walking", {0.94, 0.05, 2.415}, file.string(), stop);
  });
  fs::remove_all(folder);
}

TEST(EvaluateTrials, AStopRequestEndsTheTrialsWithoutAResult) {
  const auto spec = study::parseStudyFile(
      (kStudies.parent_path() / "closed_loop" / "ch6_quadruped_trot_closed_loop.toml").string(),
      catalog());
  TrialSpec flat;
  flat.name = "ten minutes on the flat";
  flat.duration = 600.0;
  const std::vector<double> genes = {0.058, 1.914, 1.455, 0.431, 2.0, 0.089, 0.163, 2.934,
                                     1.869, 0.876, 0,     0,     0,     2,   2};
  expectInterruptedSoon([&](const std::atomic<bool>* stop) {
    evaluateTrials(spec, "trot", genes, "", {flat, flat, flat}, stop);
  });
}

TEST(EvaluateGenes, AStopRequestAfterTheWorkStillDiscardsIt) {
  const auto spec =
      study::parseStudyFile((kStudies / "ch2_two_link.toml").string(), catalog());
  const std::atomic<bool> stop{true};
  EXPECT_THROW(evaluateGenes(spec, "spring", {1, 0.8, 0, 1, 0.8, 0}, "", &stop), Interrupted);
  const std::atomic<bool> go_on{false};
  EXPECT_NO_THROW(evaluateGenes(spec, "spring", {1, 0.8, 0, 1, 0.8, 0}, "", &go_on));
}

}  // namespace
}  // namespace gaitforge
