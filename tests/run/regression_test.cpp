// Replays the best genes that the thesis studies found at their full budget with seed 1 (the
// runs reported in doc/results.md; their handover.json and best.json are stored under
// tests/data/regression/) and checks that the fitness and the key metrics come out the same,
// and that each still meets what the forelimb issue asks of it. A change to a model, a cost
// or the integration that moves these numbers shows up here.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gaitforge/report/gait_metrics.h"
#include "gaitforge/run/handover.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/run/stored_run.h"
#include "gaitforge/sim/recorder.h"

namespace gaitforge {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(GAITFORGE_SOURCE_DIR) / "tests" / "data" / "regression";

struct Stored {
  const char* name;         // <name>.handover.json and <name>.best.json
  double min_fitness;       // a floor: the requirement where the result meets it
  double min_speed;         // m/s over the phase (walking), else 0
  bool trots = false;       // its 6 s validation replay's feet are timed as a trot's
  // Its fitness at the tight reference integration when that is known to differ from the
  // stored one by more than the work-precision rule's 1 % (NaN: it does not).
  double known_reference_fitness = NAN;
  // m/s, negative: its mirrored replay (section 6.3's backward walk) goes backward at least
  // this fast, upright and with only the feet down (NaN: not checked).
  double max_mirrored_speed = NAN;
};

// What ctest lists beside each case, instead of the struct's bytes.
void PrintTo(const Stored& stored, std::ostream* os) {
  *os << stored.name;
}

class Regression : public ::testing::TestWithParam<Stored> {};

double metric(const std::vector<std::pair<std::string, double>>& metrics,
              const std::string& name) {
  for (const auto& [key, value] : metrics)
    if (key == name) return value;
  ADD_FAILURE() << "no metric " << name;
  return NAN;
}

TEST_P(Regression, StoredBestGenesReplayToTheStoredResult) {
  const Stored& stored = GetParam();
  const fs::path handover_path = kData / (std::string(stored.name) + ".handover.json");
  const fs::path best_path = kData / (std::string(stored.name) + ".best.json");
  ASSERT_TRUE(fs::exists(handover_path)) << handover_path;
  ASSERT_TRUE(fs::exists(best_path)) << best_path;
  const Handover handover = readHandoverFile(handover_path.string());
  std::ifstream in(best_path);
  const nlohmann::json best = nlohmann::json::parse(in);

  std::vector<HandoverStep> prelude = handover.steps;
  const HandoverStep last = prelude.back();
  prelude.pop_back();
  std::unique_ptr<Phase> phase = phaseFactory(last.spec, prelude)();
  Recorder recorder(phase->prepare(last.genes));
  const PhaseOutcome outcome = phase->run(last.genes, &recorder);
  ASSERT_FALSE(outcome.evaluation.failed) << outcome.status.failure;

  const double fitness = best.at("fitness").get<double>();
  EXPECT_NEAR(outcome.evaluation.fitness, fitness, 1e-6);
  for (const char* key : {"joint_A_height_m", "standing_height_m", "torso_pitch_deg",
                          "forward_speed_m_s", "lateral_drift_m", "touched_ground",
                          "validation_forward_speed_m_s", "backward_forward_speed_m_s",
                          "negated_forward_speed_m_s", "mirrored_forward_speed_m_s",
                          "pattern_term", "backward_term", "lag_diagonal_pairs",
                          "lag_front_left_hind_right", "lag_front_right_hind_left",
                          "lag_front_left_right", "lag_hind_left_right",
                          "pattern_by_touchdowns", "peak_effort_fraction"}) {
    if (!best.at("metrics").contains(key) || best["metrics"][key].is_null()) continue;
    EXPECT_NEAR(metric(outcome.metrics, key), best["metrics"][key].get<double>(), 1e-6) << key;
  }
  // The final state is the one the hand-over recorded.
  ASSERT_TRUE(outcome.final_state.has_value());
  ASSERT_EQ(static_cast<std::size_t>(outcome.final_state->getNQ()), handover.q.size());
  for (std::size_t i = 0; i < handover.q.size(); ++i)
    EXPECT_NEAR(outcome.final_state->getQ()[static_cast<int>(i)], handover.q[i], 1e-6) << i;

  EXPECT_GE(outcome.evaluation.fitness, stored.min_fitness);
  if (stored.min_speed > 0) {
    EXPECT_GE(metric(outcome.metrics, "forward_speed_m_s"), stored.min_speed);
    EXPECT_EQ(metric(outcome.metrics, "touched_ground"), 0.0);
  }
  if (stored.trots) {
    // A trot (report/gait_metrics.h): each diagonal pair's feet in phase, left and right half
    // a cycle apart, within an eighth of a cycle; every foot steps; the replay stays up.
    EXPECT_LT(circularDistance(metric(outcome.metrics, "lag_front_left_hind_right"), 0.0), 0.125);
    EXPECT_LT(circularDistance(metric(outcome.metrics, "lag_front_right_hind_left"), 0.0), 0.125);
    EXPECT_LT(circularDistance(metric(outcome.metrics, "lag_front_left_right"), 0.5), 0.125);
    EXPECT_LT(circularDistance(metric(outcome.metrics, "lag_hind_left_right"), 0.5), 0.125);
    for (const char* foot : {"duty_front_left", "duty_front_right", "duty_hind_left",
                             "duty_hind_right"}) {
      EXPECT_GT(metric(outcome.metrics, foot), 0.2) << foot;
      EXPECT_LT(metric(outcome.metrics, foot), 0.9) << foot;
    }
    EXPECT_EQ(metric(outcome.metrics, "validation_touched_ground"), 0.0);
    EXPECT_EQ(metric(outcome.metrics, "validation_tilted"), 0.0);
    EXPECT_GT(metric(outcome.metrics, "validation_forward_speed_m_s"), 0.0);
  }
  if (!std::isnan(stored.max_mirrored_speed)) {
    // Backward, and upright while doing it: only the feet touch, the torso within max_tilt.
    EXPECT_LE(metric(outcome.metrics, "mirrored_forward_speed_m_s"), stored.max_mirrored_speed);
    EXPECT_EQ(metric(outcome.metrics, "mirrored_touched_ground"), 0.0);
    EXPECT_EQ(metric(outcome.metrics, "mirrored_tilted"), 0.0);
  }
}

// The second half of the work-precision rule (doc/performance.md, "Per-study defaults"): an
// optimizer's best, found at its study's integration setting, must score the same within 1 %
// of the fitness range at the tight reference, RungeKuttaMerson 1e-7, or it owes its fitness
// to integration error. Only the last phase is re-integrated; its start stays the recorded one.
TEST_P(Regression, StoredBestScoresTheSameAtTheReferenceIntegration) {
  const Stored& stored = GetParam();
  StoredRun run = loadStoredRun((kData / (std::string(stored.name) + ".handover.json")).string());
  std::ifstream in(kData / (std::string(stored.name) + ".best.json"));
  const double fitness = nlohmann::json::parse(in).at("fitness").get<double>();

  run.spec.simulation.choices["integrator"] = "RungeKuttaMerson";
  run.spec.simulation.numbers["accuracy"] = 1e-7;
  std::unique_ptr<Phase> phase = phaseFactory(run.spec, run.prelude)();
  const PhaseOutcome outcome = phase->run(run.genes, nullptr);
  ASSERT_FALSE(outcome.evaluation.failed) << outcome.status.failure;
  if (std::isnan(stored.known_reference_fitness)) {
    EXPECT_NEAR(outcome.evaluation.fitness, fitness, 0.01);
  } else {
    // The documented exception (doc/results.md), held to its documented figure.
    EXPECT_NEAR(outcome.evaluation.fitness, stored.known_reference_fitness, 0.001);
    EXPECT_GT(std::abs(outcome.evaluation.fitness - fitness), 0.01);
  }
}

// Floors from the runs on the friction-spring contact (doc/results.md, "Every study on the
// contact model of issue 21"); where one is below the figure the model before reached, the
// comment says so.
INSTANTIATE_TEST_SUITE_P(ThesisStudies, Regression,
                         ::testing::Values(Stored{"ch3_standing", 0.9, 0},
                                           // 0.798: below the 0.837 before and the 0.9
                                           Stored{"ch4_standing", 0.79, 0},
                                           // 0.990 at SemiExplicitEuler2 1e-2 is 0.974 at
                                           // the reference: the rule's one exception
                                           Stored{"ch4_intermediate", 0.95, 0, false, 0.9737},
                                           // 0.773 (0.915 before)
                                           Stored{"ch4_standing_sbplx", 0.77, 0},
                                           // 0.773 (0.900 before)
                                           Stored{"ch4_standing_cmaes", 0.77, 0},
                                           // 0.886 (0.9995 before)
                                           Stored{"ch4_intermediate_cmaes", 0.88, 0},
                                           Stored{"ch5_walk_case1", 0.85, 0.08},
                                           // 0.079 m/s: just below the thesis's 0.08
                                           Stored{"ch5_walk_case2", 0.75, 0.075},
                                           Stored{"ch5_walk_case3", 0.95, 0.08},
                                           Stored{"ch5_walk_case4", 0.8, 0.09},
                                           Stored{"ch6_standing", 0.85, 0},
                                           // a trot by the rule at 0.110 m/s (ARKODE_RK4
                                           // since issue 39; 0.080 m/s before)
                                           Stored{"ch6_trot", 0.75, 0.083, true},
                                           // not a trot by the rule, -0.163 m/s mirrored
                                           // (ARKODE_RK4 since issue 39; -0.044 before,
                                           // short of the -0.05 asked: doc/results.md)
                                           Stored{"ch6_trot_backward", 0.75, 0.083, false, NAN,
                                                  -0.05},
                                           // the hexapod's closed-loop walk from its body
                                           // file, 20 s at 0.145 m/s, 0.569 on footfalls
                                           // without bounces: 0.001 of a cycle short of the
                                           // tripod rule (doc/results.md, issue 40)
                                           Stored{"hexapod_walk", 0.55, 0.14},
                                           // the octopod's closed-loop walk, 20 s at 0.178
                                           // m/s keeping the alternating tetrapod's rule
                                           // (doc/results.md, issue 40)
                                           Stored{"octopod_walk", 0.8, 0.17},
                                           // the 12-joint URDF quadruped's open-loop trot
                                           // from its starter study (CMA-ES, seed 1): 10 s
                                           // at 0.400 m/s keeping the trot rule on
                                           // touchdowns within its efforts (doc/results.md,
                                           // issue 41)
                                           Stored{"quadruped12_trot", 0.99, 0.39},
                                           // The flagship 20 s closed-loop trot at 1.6 Hz,
                                           // seed 3 (each of its five seeds a trot by
                                           // touchdowns over 20 s; this one holds at the
                                           // reference integration, seeds 4 and 5 do not;
                                           // doc/results.md, issue 40): the results page's
                                           // full-budget reference
                                           Stored{"flagship_trot", 0.7, 0.17}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace gaitforge
