// NSGA-II against known behaviour: its operators on hand-made cases, and the whole run on
// ZDT1 (Zitzler, Deb and Thiele 2000), whose Pareto front f2 = 1 - sqrt(f1), f1 in [0, 1], is
// known: hypervolume 2/3 against (1, 1) in the minimized objectives.
#include <cmath>

#include <gtest/gtest.h>

#include "gaitforge/opt/nsga2.h"
#include "gaitforge/report/hypervolume.h"

namespace gaitforge {
namespace {

// ZDT1 on [0, 1]^n, both objectives minimized: reported negated (maximized), the fitness
// their mean.
class Zdt1 : public Problem {
 public:
  explicit Zdt1(int n) {
    for (int i = 0; i < n; ++i) genes_.push_back({"x" + std::to_string(i), 0.0, 1.0});
  }
  const std::vector<Gene>& genes() const override { return genes_; }
  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& batch) override {
    std::vector<Evaluation> out;
    for (const auto& x : batch) {
      double sum = 0.0;
      for (std::size_t i = 1; i < x.size(); ++i) sum += x[i];
      const double g = 1.0 + 9.0 * sum / double(x.size() - 1);
      const double f1 = x[0], f2 = g * (1.0 - std::sqrt(f1 / g));
      Evaluation e(-(f1 + f2) / 2, false);
      e.objectives = {-f1, -f2};
      out.push_back(e);
    }
    return out;
  }
  double failureFitness() const override { return -1e300; }

 private:
  std::vector<Gene> genes_;
};

double frontHypervolume(const OptimizationResult& r) {
  std::vector<Objectives2> points;
  for (const FrontPoint& p : r.front) points.push_back({p.objectives[0], p.objectives[1]});
  return hypervolume2(points, {-1.0, -1.0});
}

TEST(Nsga2, DominanceAndFrontsOnAHandMadeSet) {
  using nsga2::dominates;
  EXPECT_TRUE(dominates({2, 2}, {1, 2}));
  EXPECT_FALSE(dominates({2, 2}, {2, 2}));  // equal: neither
  EXPECT_FALSE(dominates({3, 0}, {0, 3}));  // a trade-off: neither
  // 0 (3,1) and 1 (1,3) and 3 (2,2) non-dominated; 2 (1,1) behind 3; 4 (0,0) behind all.
  const auto fronts = nsga2::nondominatedFronts({{3, 1}, {1, 3}, {1, 1}, {2, 2}, {0, 0}});
  ASSERT_EQ(fronts.size(), 3u);
  EXPECT_EQ(fronts[0], (std::vector<std::size_t>{0, 1, 3}));
  EXPECT_EQ(fronts[1], (std::vector<std::size_t>{2}));
  EXPECT_EQ(fronts[2], (std::vector<std::size_t>{4}));
  // Crowding on the first front: the extremes infinite, (2, 2) the sum of its neighbours'
  // normalized gaps, (3 - 1) / 2 in each objective.
  const auto d = nsga2::crowdingDistances({{3, 1}, {1, 3}, {1, 1}, {2, 2}, {0, 0}}, fronts[0]);
  EXPECT_TRUE(std::isinf(d[0]));
  EXPECT_TRUE(std::isinf(d[1]));
  EXPECT_DOUBLE_EQ(d[2], 2.0);
}

TEST(Nsga2, ConstrainedDominationPutsFeasiblePointsFirst) {
  using nsga2::constrainedDominates;
  EXPECT_TRUE(constrainedDominates({0, 0}, 0.0, {5, 5}, 0.1));   // feasible over infeasible
  EXPECT_FALSE(constrainedDominates({5, 5}, 0.1, {0, 0}, 0.0));
  EXPECT_TRUE(constrainedDominates({0, 0}, 0.1, {5, 5}, 0.2));   // the smaller violation
  EXPECT_FALSE(constrainedDominates({5, 5}, 0.2, {5, 5}, 0.2));  // equal violations: neither
  EXPECT_TRUE(constrainedDominates({2, 2}, 0.0, {1, 2}, 0.0));   // feasible: by objectives
  EXPECT_FALSE(constrainedDominates({3, 0}, 0.0, {0, 3}, 0.0));
  // 0 and 1 feasible trade-offs; 2 dominates all in objectives but violates by 0.5; 3 by 0.1.
  const auto fronts =
      nsga2::nondominatedFronts({{3, 1}, {1, 3}, {9, 9}, {0, 0}}, {0.0, 0.0, 0.5, 0.1});
  ASSERT_EQ(fronts.size(), 3u);
  EXPECT_EQ(fronts[0], (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(fronts[1], (std::vector<std::size_t>{3}));
  EXPECT_EQ(fronts[2], (std::vector<std::size_t>{2}));
}

TEST(Nsga2, OperatorsKeepChildrenInTheEncodingAndNearTheirParents) {
  Rng rng(7);
  double mean_gap = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<double> a = {-0.99, 0.2, 0.9}, b = {-0.5, 0.3, 1.0};
    nsga2::simulatedBinaryCrossover(a, b, 15.0, rng);
    nsga2::polynomialMutation(a, 1.0, 20.0, rng);
    for (double v : a) {
      EXPECT_GE(v, -1.0);
      EXPECT_LE(v, 1.0);
    }
    mean_gap += std::abs(a[1] - 0.25) / 2000;
  }
  // Large distribution indices keep children close: well inside the encoding's width.
  EXPECT_LT(mean_gap, 0.15);
}

TEST(Nsga2, ApproachesTheZdt1FrontAndRepeats) {
  Zdt1 problem(30);
  Nsga2 optimizer;
  RunOptions options;
  options.budget = 25000;  // 250 generations of 100, the usual ZDT budget
  options.seed = 3;
  const OptimizationResult r = optimizer.run(problem, options);
  EXPECT_EQ(r.evaluations, 25000);
  ASSERT_GE(r.front.size(), 50u);
  // The true front's hypervolume is 2/3 (0.6667); NSGA-II is reported near 0.66 at this budget
  // (measured here: 0.6589), random search of the same budget at 0 (the test below).
  const double hv = frontHypervolume(r);
  EXPECT_GT(hv, 0.64) << hv;
  EXPECT_LT(hv, 2.0 / 3.0 + 1e-9);
  // Spread along the front: its ends near f1 = 0 and f1 = 1.
  double f1_min = 1, f1_max = 0;
  for (const FrontPoint& p : r.front) {
    f1_min = std::min(f1_min, -p.objectives[0]);
    f1_max = std::max(f1_max, -p.objectives[0]);
  }
  EXPECT_LT(f1_min, 0.02);
  EXPECT_GT(f1_max, 0.95);

  const OptimizationResult again = optimizer.run(problem, options);
  ASSERT_EQ(again.front.size(), r.front.size());
  for (std::size_t i = 0; i < r.front.size(); ++i)
    EXPECT_EQ(again.front[i].objectives, r.front[i].objectives);
}

// ZDT1 under the constraint x0 >= 0.5 (violation 0.5 - x0): the feasible front is the true
// front's part f1 in [0.5, 1], hypervolume (2/3)(1 - 0.5^1.5) = 0.4310 against (1, 1) in the
// minimized objectives.
class ConstrainedZdt1 : public Zdt1 {
 public:
  ConstrainedZdt1() : Zdt1(10) {}
  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& batch) override {
    std::vector<Evaluation> out = Zdt1::evaluate(batch);
    for (std::size_t i = 0; i < batch.size(); ++i)
      out[i].constraint_violation = std::max(0.0, 0.5 - batch[i][0]);
    return out;
  }
};

TEST(Nsga2, UnderAConstraintTheFrontIsTheFeasiblePartOfTheTrueOne) {
  ConstrainedZdt1 problem;
  RunOptions options;
  options.budget = 10000;
  options.seed = 5;
  const OptimizationResult r = Nsga2().run(problem, options);
  ASSERT_GE(r.front.size(), 20u);
  double f1_min = 1;
  for (const FrontPoint& p : r.front) {
    EXPECT_GE(-p.objectives[0], 0.5);  // none infeasible
    f1_min = std::min(f1_min, -p.objectives[0]);
  }
  EXPECT_LT(f1_min, 0.52);  // it reaches the constraint's edge
  const double exact = 2.0 / 3.0 * (1.0 - std::pow(0.5, 1.5));
  const double hv = frontHypervolume(r);
  EXPECT_GT(hv, exact - 0.02) << hv;
  EXPECT_LT(hv, exact + 1e-9) << hv;
}

// ZDT1 whose evaluations fail (no objectives, as a simulation that blew up reports) wherever
// x0 < 0.2, the whole first point included: the run goes on, counts them, and keeps them off
// the front.
class FailingZdt1 : public Zdt1 {
 public:
  FailingZdt1() : Zdt1(10) {}
  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& batch) override {
    std::vector<Evaluation> out = Zdt1::evaluate(batch);
    for (std::size_t i = 0; i < batch.size(); ++i)
      if (batch[i][0] < 0.2 || calls_ == 0) out[i] = Evaluation(failureFitness(), true);
    ++calls_;
    return out;
  }

 private:
  int calls_ = 0;
};

TEST(Nsga2, FailedEvaluationsWithoutObjectivesAreCountedAndNeverOnTheFront) {
  FailingZdt1 problem;
  Nsga2Settings settings;
  settings.population = 20;
  RunOptions options;
  options.budget = 2000;
  options.seed = 4;
  const OptimizationResult r = Nsga2(settings).run(problem, options);
  EXPECT_EQ(r.evaluations, 2000);
  EXPECT_GE(r.failed_evaluations, 20);  // the whole first generation, and more
  ASSERT_GE(r.front.size(), 5u);
  for (const FrontPoint& p : r.front) {
    ASSERT_EQ(p.objectives.size(), 2u);
    EXPECT_GE(-p.objectives[0], 0.2);  // none from the failing region
  }
}

TEST(Nsga2, RandomSearchOfTheSameBudgetIsFarBehind) {
  // The floor the test above is measured against: 25 000 uniform points.
  Zdt1 problem(30);
  Rng rng(3);
  std::vector<std::vector<double>> batch(25000, std::vector<double>(30));
  for (auto& x : batch)
    for (double& v : x) v = rng.uniform();
  std::vector<Objectives2> points;
  for (const Evaluation& e : problem.evaluate(batch))
    points.push_back({e.objectives[0], e.objectives[1]});
  const double hv = hypervolume2(points, {-1.0, -1.0});
  EXPECT_LT(hv, 0.1);  // measured: 0, no uniform point reaches the reference box
}

}  // namespace
}  // namespace gaitforge
