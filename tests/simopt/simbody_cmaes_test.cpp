#include "gaitforge/simopt/simbody_cmaes.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "gaitforge/core/error.h"
#include "gaitforge/opt/analytic.h"

namespace gaitforge {
namespace {

namespace fs = std::filesystem;

// Wraps a Problem: counts the points it is really asked for, checks that every one is inside
// the genes' ranges, and lets a test fail or inspect chosen points.
class WatchedProblem : public Problem {
 public:
  explicit WatchedProblem(Problem& inner) : inner_(inner) {}
  const std::vector<Gene>& genes() const override { return inner_.genes(); }
  double failureFitness() const override { return inner_.failureFitness(); }

  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& batch) override {
    batch_sizes.push_back(batch.size());
    for (const auto& x : batch) {
      ++points;
      for (std::size_t i = 0; i < x.size(); ++i) {
        if (x[i] < genes()[i].min || x[i] > genes()[i].max) ++outside;
      }
      if (on_point) on_point(x);
    }
    std::vector<Evaluation> out = inner_.evaluate(batch);
    if (transform) {
      for (std::size_t j = 0; j < batch.size(); ++j) transform(batch[j], out[j]);
    }
    return out;
  }

  long points = 0;
  long outside = 0;
  std::vector<std::size_t> batch_sizes;
  std::function<void(const std::vector<double>&)> on_point;  // before evaluation; may throw
  std::function<void(const std::vector<double>&, Evaluation&)> transform;

 private:
  Problem& inner_;
};

double sphereValue(const OptimizationResult& r) { return -r.best_fitness; }

TEST(SimbodyCmaesSettings, ReadDefaultsAndValidation) {
  auto read = [](std::map<std::string, double> numbers) {
    return simbodyCmaesSettingsTable().read({std::move(numbers), {}});
  };
  const SimbodyCmaesSettings defaults = read({});
  EXPECT_EQ(defaults.population, 0);
  EXPECT_EQ(defaults.initial_step, 0.3);
  const SimbodyCmaesSettings s = read({{"population", 12}, {"initial_step", 0.5}});
  EXPECT_EQ(s.population, 12);
  EXPECT_EQ(s.initial_step, 0.5);
  EXPECT_THROW(read({{"sigma", 0.3}}), Error);
  EXPECT_THROW(read({{"population", 6.5}}), Error);

  EXPECT_NO_THROW(SimbodyCmaes(SimbodyCmaesSettings{2, 2.0}));
  EXPECT_THROW(SimbodyCmaes(SimbodyCmaesSettings{1, 0.3}), Error);
  EXPECT_THROW(SimbodyCmaes(SimbodyCmaesSettings{-3, 0.3}), Error);
  EXPECT_THROW(SimbodyCmaes(SimbodyCmaesSettings{0, 0.0}), Error);
  EXPECT_THROW(SimbodyCmaes(SimbodyCmaesSettings{0, 2.5}), Error);
  EXPECT_THROW(SimbodyCmaes(SimbodyCmaesSettings{0, std::nan("")}), Error);
  EXPECT_EQ(SimbodyCmaes().name(), "simbody-cmaes");
}

TEST(SimbodyCmaesSettings, PopulationAndSeedMapping) {
  // 4 + floor(3 ln n): ln 2 = 0.69, ln 5 = 1.61, ln 10 = 2.30.
  EXPECT_EQ(simbodyCmaesPopulation({}, 2), 6);
  EXPECT_EQ(simbodyCmaesPopulation({}, 5), 8);
  EXPECT_EQ(simbodyCmaesPopulation({}, 10), 10);
  EXPECT_EQ(simbodyCmaesPopulation({14, 0.3}, 5), 14);
  // c-cmaes's seed 0 is the clock; every seed of ours maps to [1, 2e9].
  EXPECT_EQ(simbodyCmaesSeed(0), 1);
  EXPECT_EQ(simbodyCmaesSeed(1), 2);
  EXPECT_EQ(simbodyCmaesSeed(1999999999), 2000000000);
  EXPECT_EQ(simbodyCmaesSeed(2000000000), 1);
  EXPECT_EQ(simbodyCmaesSeed(std::numeric_limits<std::uint64_t>::max()),
            static_cast<int>(std::numeric_limits<std::uint64_t>::max() % 2000000000) + 1);
}

TEST(SimbodyCmaes, RejectsOneGeneAndAnEmptyBudget) {
  AnalyticProblem one("sphere", 1, -5.0, 5.0);
  RunOptions options;
  options.budget = 100;
  EXPECT_THROW(SimbodyCmaes().run(one, options), Error);
  AnalyticProblem two("sphere", 2, -5.0, 5.0);
  options.budget = 0;
  EXPECT_THROW(SimbodyCmaes().run(two, options), Error);
}

TEST(SimbodyCmaes, SolvesTheFiveDimensionalSphere) {
  // Measured within 1500 evaluations: f = 1.6e-15 (seed 1, 1144 evaluations), 4.7e-15
  // (seed 2, 1216), 1.7e-16 (seed 3, 1256); each run ended on c-cmaes's TolFun 1e-12 before
  // the budget. A uniform start has f = 42 on average. The threshold leaves 4 decades.
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    AnalyticProblem sphere("sphere", 5, -5.0, 5.0);
    RunOptions options;
    options.budget = 1500;
    options.seed = seed;
    const OptimizationResult r = SimbodyCmaes().run(sphere, options);
    std::printf("simbody-cmaes 5-D sphere seed %d: f = %.3g after %ld evaluations\n",
                static_cast<int>(seed), sphereValue(r), r.evaluations);
    EXPECT_LT(sphereValue(r), 1e-10) << "seed " << seed;
    EXPECT_LE(r.evaluations, 1500);
    EXPECT_EQ(r.evaluations, sphere.evaluations());
    EXPECT_EQ(r.failed_evaluations, 0);
    EXPECT_FALSE(r.stopped);
    ASSERT_EQ(r.best_genes.size(), 5u);
    EXPECT_NEAR(-analyticValue("sphere", r.best_genes), r.best_fitness, 1e-18);
  }
}

TEST(SimbodyCmaes, BudgetIsExactAndCountsOnlyRealEvaluations) {
  // lambda = 8 in 5-D; c-cmaes on its own evaluates whole generations (budget 9 -> 16 calls).
  for (long budget : {1L, 7L, 8L, 9L, 100L, 203L}) {
    AnalyticProblem sphere("sphere", 5, -5.0, 5.0);
    WatchedProblem watched(sphere);
    RunOptions options;
    options.budget = budget;
    options.seed = 4;
    long callbacks = 0;
    options.on_generation = [&](const GenerationRecord&) { ++callbacks; };
    const OptimizationResult r = SimbodyCmaes().run(watched, options);
    // Budgets this small end before c-cmaes's own criteria can: the budget is used exactly.
    EXPECT_EQ(r.evaluations, budget);
    EXPECT_EQ(watched.points, budget);
    EXPECT_EQ(sphere.evaluations(), budget);
    for (std::size_t size : watched.batch_sizes) EXPECT_EQ(size, 1u);

    // One row per generation of 8, plus a partial one.
    const long rows = (budget + 7) / 8;
    ASSERT_EQ(static_cast<long>(r.history.size()), rows) << "budget " << budget;
    EXPECT_EQ(callbacks, rows);
    for (long g = 0; g < rows; ++g) {
      EXPECT_EQ(r.history[g].generation, g);
      EXPECT_EQ(r.history[g].evaluations, std::min(budget, 8 * (g + 1)));
      if (g > 0) EXPECT_GE(r.history[g].best_so_far, r.history[g - 1].best_so_far);
    }
    EXPECT_EQ(r.history.back().best_so_far, r.best_fitness);
    EXPECT_FALSE(r.stopped);
  }
}

TEST(SimbodyCmaes, ExplicitDefaultPopulationIsTheDefault) {
  // Checks our lambda (which groups the history) against c-cmaes's own choice: the same run.
  AnalyticProblem a("rosenbrock", 5, -2.0, 2.0);
  AnalyticProblem b("rosenbrock", 5, -2.0, 2.0);
  RunOptions options;
  options.budget = 400;
  options.seed = 9;
  const OptimizationResult ra = SimbodyCmaes().run(a, options);
  const OptimizationResult rb = SimbodyCmaes(SimbodyCmaesSettings{8, 0.3}).run(b, options);
  EXPECT_EQ(ra.best_fitness, rb.best_fitness);
  EXPECT_EQ(ra.best_encoded, rb.best_encoded);
  const OptimizationResult rc = SimbodyCmaes(SimbodyCmaesSettings{12, 0.3}).run(b, options);
  EXPECT_NE(ra.best_fitness, rc.best_fitness);
  ASSERT_FALSE(rc.history.empty());
  EXPECT_EQ(rc.history[0].evaluations, 12);
}

TEST(SimbodyCmaes, SameSeedIsBitIdenticalAndSeedsDiffer) {
  auto runOnce = [](std::uint64_t seed) {
    AnalyticProblem rastrigin("rastrigin", 4, -5.12, 5.12);
    RunOptions options;
    options.budget = 600;
    options.seed = seed;
    return SimbodyCmaes().run(rastrigin, options);
  };
  const OptimizationResult first = runOnce(5);
  const OptimizationResult second = runOnce(5);
  EXPECT_EQ(first.best_fitness, second.best_fitness);
  EXPECT_EQ(first.best_genes, second.best_genes);
  EXPECT_EQ(first.best_encoded, second.best_encoded);
  EXPECT_EQ(first.evaluations, second.evaluations);
  ASSERT_EQ(first.history.size(), second.history.size());
  for (std::size_t g = 0; g < first.history.size(); ++g) {
    EXPECT_EQ(first.history[g].mean, second.history[g].mean);
  }
  const OptimizationResult other = runOnce(6);
  EXPECT_NE(first.best_fitness, other.best_fitness);
  EXPECT_NE(first.best_encoded, other.best_encoded);
}

// Makes a fresh empty directory the working directory for the test's duration.
class InFreshDirectory {
 public:
  InFreshDirectory() : original_(fs::current_path()) {
    path_ = fs::temp_directory_path() /
            ("gaitforge-scmaes-test-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
    fs::current_path(path_);
  }
  ~InFreshDirectory() {
    std::error_code ignored;
    fs::current_path(original_, ignored);
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path original_;
  fs::path path_;
};

// This process's simbody-cmaes scratch directories that exist now.
std::vector<fs::path> scratchDirectories() {
  const std::string prefix = "gaitforge-simbody-cmaes-" + std::to_string(::getpid()) + "-";
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(fs::temp_directory_path())) {
    if (entry.path().filename().string().rfind(prefix, 0) == 0) out.push_back(entry.path());
  }
  return out;
}

TEST(SimbodyCmaes, ScratchFilesStayOutOfTheWorkingDirectory) {
  ASSERT_TRUE(scratchDirectories().empty());
  InFreshDirectory fresh;
  AnalyticProblem sphere("sphere", 3, -5.0, 5.0);
  WatchedProblem watched(sphere);
  std::vector<fs::path> seen;
  bool saw_parameter_file = false;
  long wrong_directory = 0;
  watched.on_point = [&](const std::vector<double>&) {
    // The Problem runs in the caller's working directory, not in the scratch one.
    if (fs::current_path() != fresh.path()) ++wrong_directory;
    if (seen.empty()) seen = scratchDirectories();
    // c-cmaes wrote its parameters at start, even at diagnostics level 0: into the scratch.
    if (seen.size() == 1 && fs::exists(seen[0] / "actparcmaes.par")) saw_parameter_file = true;
  };
  RunOptions options;
  options.budget = 50;
  const OptimizationResult r = SimbodyCmaes().run(watched, options);
  EXPECT_EQ(r.evaluations, 50);
  EXPECT_EQ(wrong_directory, 0);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_TRUE(saw_parameter_file);
  EXPECT_FALSE(fs::exists(seen[0]));
  EXPECT_TRUE(scratchDirectories().empty());
  EXPECT_EQ(fs::current_path(), fresh.path());
  EXPECT_TRUE(fs::is_empty(fresh.path()));
}

TEST(SimbodyCmaes, AnErrorRestoresTheWorkingDirectoryAndRemovesTheScratch) {
  InFreshDirectory fresh;
  AnalyticProblem sphere("sphere", 3, -5.0, 5.0);
  WatchedProblem watched(sphere);
  long n = 0;
  // A throwing progress callback is the caller's error, not a failed individual: it ends the
  // run and reaches the caller as it was thrown.
  RunOptions options;
  options.budget = 100;
  options.on_generation = [&](const GenerationRecord&) {
    if (++n == 2) throw std::logic_error("callback broke");
  };
  EXPECT_THROW(SimbodyCmaes().run(watched, options), std::logic_error);
  EXPECT_EQ(watched.points, 2 * simbodyCmaesPopulation({}, 3));
  EXPECT_EQ(fs::current_path(), fresh.path());
  EXPECT_TRUE(fs::is_empty(fresh.path()));
  EXPECT_TRUE(scratchDirectories().empty());

  // A Problem that breaks its contract (a wrong number of evaluations) is an Error too.
  class Broken : public WatchedProblem {
   public:
    using WatchedProblem::WatchedProblem;
    std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& batch) override {
      std::vector<Evaluation> out = WatchedProblem::evaluate(batch);
      if (points == 5) out.push_back(out.back());
      return out;
    }
  } broken(sphere);
  options.on_generation = nullptr;
  EXPECT_THROW(SimbodyCmaes().run(broken, options), Error);
  EXPECT_EQ(broken.points, 5);
  EXPECT_EQ(fs::current_path(), fresh.path());
  EXPECT_TRUE(scratchDirectories().empty());
}

// A run killed outright (SIGKILL) cannot remove its scratch directory; the next run removes
// it, since its process is gone, and keeps one whose process lives.
TEST(SimbodyCmaes, ARunRemovesTheScratchOfKilledRunsOnly) {
  // Process 999999999 cannot exist (pid_max is at most 2^22).
  const fs::path gone = fs::temp_directory_path() / "gaitforge-simbody-cmaes-999999999-Killed";
  // The test runner's parent lives while the test runs.
  const fs::path alive = fs::temp_directory_path() /
                         ("gaitforge-simbody-cmaes-" + std::to_string(::getppid()) + "-AtWork");
  const fs::path unlike = fs::temp_directory_path() / "gaitforge-simbody-cmaes-notapid-X";
  for (const fs::path& folder : {gone, alive, unlike}) {
    fs::create_directories(folder);
    std::FILE* file = std::fopen((folder / "actparcmaes.par").c_str(), "w");
    ASSERT_NE(file, nullptr);
    std::fclose(file);
  }
  AnalyticProblem sphere("sphere", 3, -5.0, 5.0);
  RunOptions options;
  options.budget = 20;
  SimbodyCmaes().run(sphere, options);
  EXPECT_FALSE(fs::exists(gone));
  EXPECT_TRUE(fs::exists(alive / "actparcmaes.par"));
  EXPECT_TRUE(fs::exists(unlike / "actparcmaes.par"));
  fs::remove_all(alive);
  fs::remove_all(unlike);
}

TEST(SimbodyCmaes, NeverEvaluatesOutsideTheBox) {
  // f = sum x^2 on [1, 3]: the optimum is the corner at the lower bounds, so the search
  // presses against them; a wide sigma0 makes c-cmaes redraw often.
  for (double step : {0.3, 2.0}) {
    AnalyticProblem sphere("sphere", 4, 1.0, 3.0);
    WatchedProblem watched(sphere);
    RunOptions options;
    options.budget = 800;
    options.seed = 2;
    const OptimizationResult r = SimbodyCmaes(SimbodyCmaesSettings{0, step}).run(watched, options);
    EXPECT_GT(watched.points, 100);
    EXPECT_EQ(watched.outside, 0) << "initial_step " << step;
    for (double e : r.best_encoded) {
      EXPECT_GE(e, -1.0);
      EXPECT_LE(e, 1.0);
    }
    EXPECT_LT(sphereValue(r), 4.0 + 1e-3);  // the corner's f is 4
  }
}

TEST(SimbodyCmaes, CountsFailuresOfEveryKind) {
  // By evaluation number k: k % 10 == 1 is flagged as failed (with a tempting fitness that must
  // not be believed), 2 returns NaN, 3 throws; the rest are real. Spread over every generation
  // so that none fails entirely (see AnAllFailingFirstGenerationEndsTheRun).
  AnalyticProblem sphere("sphere", 3, -5.0, 5.0);
  WatchedProblem watched(sphere);
  long flagged = 0;
  long nans = 0;
  long thrown = 0;
  watched.on_point = [&](const std::vector<double>&) {
    if (watched.points % 10 == 3) {
      ++thrown;
      throw std::runtime_error("simulation blew up");
    }
  };
  watched.transform = [&](const std::vector<double>&, Evaluation& e) {
    if (watched.points % 10 == 1) {
      ++flagged;
      e.failed = true;
      e.fitness = 1e9;
    } else if (watched.points % 10 == 2) {
      ++nans;
      e.fitness = std::nan("");
    }
  };
  RunOptions options;
  options.budget = 600;
  options.seed = 3;
  const OptimizationResult r = SimbodyCmaes().run(watched, options);
  EXPECT_EQ(r.evaluations, watched.points);
  EXPECT_GT(r.evaluations, 300);
  EXPECT_GT(flagged, 0);
  EXPECT_GT(nans, 0);
  EXPECT_GT(thrown, 0);
  EXPECT_EQ(r.failed_evaluations, flagged + nans + thrown);
  EXPECT_EQ(r.history.back().failed, r.failed_evaluations);
  EXPECT_LE(r.best_fitness, 0.0);
  EXPECT_GT(r.best_fitness, -1e-4);  // measured: -3.0e-8
  ASSERT_EQ(r.best_genes.size(), 3u);
  EXPECT_NEAR(-analyticValue("sphere", r.best_genes), r.best_fitness, 1e-15);
}

TEST(SimbodyCmaes, AnAllFailingFirstGenerationEndsTheRun) {
  // A generation of equal values is flat fitness to c-cmaes: its TolFun (range of values
  // <= 1e-12) ends the run after the first generation instead of searching blindly.
  AnalyticProblem sphere("sphere", 6, -5.0, 5.0);
  WatchedProblem watched(sphere);
  watched.transform = [](const std::vector<double>&, Evaluation& e) { e.failed = true; };
  RunOptions options;
  options.budget = 5000;
  const OptimizationResult r = SimbodyCmaes().run(watched, options);
  EXPECT_EQ(r.evaluations, simbodyCmaesPopulation({}, 6));
  EXPECT_EQ(r.failed_evaluations, r.evaluations);
  EXPECT_EQ(r.best_fitness, sphere.failureFitness());
  EXPECT_EQ(r.best_genes.size(), 6u);
  EXPECT_FALSE(r.stopped);
}

TEST(SimbodyCmaes, StopFlagEndsTheRunAfterTheCurrentGeneration) {
  AnalyticProblem sphere("sphere", 5, -5.0, 5.0);
  std::atomic<bool> stop{false};
  RunOptions options;
  options.budget = 1500;
  options.stop = &stop;
  options.on_generation = [&](const GenerationRecord& g) {
    if (g.generation == 2) stop = true;
  };
  const OptimizationResult r = SimbodyCmaes().run(sphere, options);
  EXPECT_TRUE(r.stopped);
  EXPECT_EQ(r.evaluations, 3 * 8);
  EXPECT_EQ(sphere.evaluations(), 3 * 8);
  EXPECT_EQ(r.history.size(), 3u);

  // Set before the run: the first generation is still evaluated.
  AnalyticProblem again("sphere", 5, -5.0, 5.0);
  options.on_generation = nullptr;
  const OptimizationResult early = SimbodyCmaes().run(again, options);
  EXPECT_TRUE(early.stopped);
  EXPECT_EQ(early.evaluations, 8);

  // When the budget ends at the same boundary, the run was not cut short.
  AnalyticProblem last("sphere", 5, -5.0, 5.0);
  options.budget = 8;
  const OptimizationResult natural = SimbodyCmaes().run(last, options);
  EXPECT_EQ(natural.evaluations, 8);
  EXPECT_FALSE(natural.stopped);
}

}  // namespace
}  // namespace gaitforge
