// The non-dominated archive every run keeps of evaluations with objectives
// (opt/pareto_archive.h), against a brute-force non-dominated filter, and through
// TrackedProblem.
#include "gaitforge/opt/pareto_archive.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "gaitforge/core/rng.h"
#include "gaitforge/opt/nsga2.h"
#include "gaitforge/opt/tracked_problem.h"

namespace gaitforge {
namespace {

Evaluation withObjectives(double a, double b, bool failed = false) {
  Evaluation e((a + b) / 2, failed);
  e.objectives = {a, b};
  return e;
}

TEST(ParetoArchive, KeepsExactlyTheNonDominatedOfRandomPoints) {
  Rng rng(3);
  std::vector<std::vector<double>> all;
  ParetoArchive archive;
  for (long i = 1; i <= 400; ++i) {
    // On a grid of 0.05, so that equal points and equal single objectives occur.
    const double a = std::round(rng.uniform(0, 1) * 20) / 20;
    const double b = std::round(rng.uniform(0, 1 - a * a) * 20) / 20;
    all.push_back({a, b});
    archive.add({double(i)}, withObjectives(a, b), i);
  }
  // Brute force: the first of each distinct non-dominated point.
  std::vector<std::vector<double>> expected;
  for (std::size_t i = 0; i < all.size(); ++i) {
    bool dominated = false, seen = false;
    for (std::size_t j = 0; j < all.size(); ++j) {
      if (nsga2::dominates(all[j], all[i])) dominated = true;
      if (j < i && all[j] == all[i]) seen = true;
    }
    if (!dominated && !seen) expected.push_back(all[i]);
  }
  const std::vector<FrontPoint> kept = archive.points();
  ASSERT_EQ(kept.size(), expected.size());
  ASSERT_GT(kept.size(), 3u);
  for (std::size_t k = 0; k < kept.size(); ++k) {
    EXPECT_TRUE(std::find(expected.begin(), expected.end(), kept[k].objectives) != expected.end());
    // The evaluation number is the first one that reached the point (gene = its number).
    EXPECT_EQ(kept[k].genes[0], double(kept[k].evaluation));
    EXPECT_EQ(all[kept[k].evaluation - 1], kept[k].objectives);
    if (k > 0) EXPECT_GE(kept[k - 1].objectives[0], kept[k].objectives[0]);  // sorted
  }
}

TEST(ParetoArchive, FailedAndSingleObjectiveEvaluationsNeverEnter) {
  ParetoArchive archive;
  archive.add({0}, withObjectives(5, 5, /*failed=*/true), 1);
  archive.add({0}, Evaluation(9.0, false), 2);
  EXPECT_EQ(archive.size(), 0u);
  archive.add({0}, withObjectives(1, 2), 3);
  archive.add({0}, withObjectives(2, 1), 4);
  archive.add({0}, withObjectives(2, 2), 5);  // dominates both
  ASSERT_EQ(archive.size(), 1u);
  EXPECT_EQ(archive.points()[0].evaluation, 5);
}

TEST(ParetoArchive, InfeasibleEvaluationsNeverEnterNorPushOthersOut) {
  ParetoArchive archive;
  archive.add({0}, withObjectives(1, 1), 1);
  Evaluation better = withObjectives(3, 3);
  better.constraint_violation = 1e-9;  // however little
  archive.add({0}, better, 2);
  ASSERT_EQ(archive.size(), 1u);
  EXPECT_EQ(archive.points()[0].evaluation, 1);
  better.constraint_violation = 0.0;
  archive.add({0}, better, 3);
  ASSERT_EQ(archive.size(), 1u);
  EXPECT_EQ(archive.points()[0].evaluation, 3);
}

// Evaluations numbered across batches, as the improvements are.
class TwoObjectives : public Problem {
 public:
  const std::vector<Gene>& genes() const override { return genes_; }
  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& batch) override {
    std::vector<Evaluation> out;
    for (const auto& x : batch) out.push_back(withObjectives(x[0], 1 - x[0] * x[0] - x[1]));
    return out;
  }
  double failureFitness() const override { return -1.0; }

 private:
  std::vector<Gene> genes_ = {{"a", 0, 1}, {"b", 0, 1}};
};

TEST(TrackedProblem, KeepsTheFrontOfEveryEvaluation) {
  TwoObjectives problem;
  TrackedProblem tracked(problem);
  tracked.evaluate({{0.5, 0.5}, {0.2, 0.0}});  // (0.5, 0.25), (0.2, 0.96)
  tracked.evaluate({{0.5, 0.1}, {0.1, 0.2}});  // (0.5, 0.65) beats the first; (0.1, 0.79) behind
  const std::vector<FrontPoint> front = tracked.front();
  ASSERT_EQ(front.size(), 2u);
  EXPECT_EQ(front[0].evaluation, 3);
  EXPECT_EQ(front[0].genes, (std::vector<double>{0.5, 0.1}));
  EXPECT_NEAR(front[0].objectives[1], 0.65, 1e-12);
  EXPECT_EQ(front[1].evaluation, 2);
}

}  // namespace
}  // namespace gaitforge
