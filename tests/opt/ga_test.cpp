#include "gaitforge/opt/ga.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <set>
#include <vector>

#include "gaitforge/core/error.h"
#include "same_run.h"
#include "gaitforge/core/rng.h"
#include "gaitforge/core/thread_pool.h"

namespace gaitforge {
namespace {

using test_support::expectSameRun;

// f = -sum x^2 on genes in [-5, 5]: maximum 0 at the origin, which is on the encoding grid.
class SphereProblem : public Problem {
 public:
  SphereProblem(std::size_t dimension, int threads) : pool_(threads) {
    for (std::size_t i = 0; i < dimension; ++i) {
      Gene gene;
      gene.name = "x" + std::to_string(i);
      gene.min = -5.0;
      gene.max = 5.0;
      genes_.push_back(gene);
    }
  }
  const std::vector<Gene>& genes() const override { return genes_; }
  double failureFitness() const override { return -1e6; }

  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& batch) override {
    batch_sizes.push_back(batch.size());
    std::vector<Evaluation> out(batch.size());
    pool_.parallelFor(batch.size(), [&](std::size_t i, int) { out[i] = evaluateOne(batch[i]); });
    return out;
  }

  std::vector<std::size_t> batch_sizes;

 protected:
  virtual Evaluation evaluateOne(const std::vector<double>& x) {
    EXPECT_EQ(x.size(), genes_.size());
    Evaluation e;
    for (double v : x) {
      EXPECT_GE(v, -5.0);
      EXPECT_LE(v, 5.0);
      e.fitness -= v * v;
    }
    return e;
  }

 private:
  std::vector<Gene> genes_;
  ThreadPool pool_;
};

// Fails whenever x0 > 2, and then reports a tempting fitness the GA must not believe.
class FailingSphere : public SphereProblem {
 public:
  using SphereProblem::SphereProblem;
  std::atomic<long> failures{0};

 protected:
  Evaluation evaluateOne(const std::vector<double>& x) override {
    if (x[0] > 2.0) {
      failures.fetch_add(1);
      Evaluation e;
      e.failed = true;
      e.fitness = 1e9;
      return e;
    }
    return SphereProblem::evaluateOne(x);
  }
};

RunOptions options(long budget, std::uint64_t seed) {
  RunOptions o;
  o.budget = budget;
  o.seed = seed;
  return o;
}

// Best of `budget` uniform random points of the sphere: what the GA must clearly beat.
double randomSearchBest(std::size_t dimension, long budget, std::uint64_t seed) {
  Rng rng = Rng::forStream(seed, 1000);
  double best = -1e300;
  for (long i = 0; i < budget; ++i) {
    double f = 0.0;
    for (std::size_t d = 0; d < dimension; ++d) {
      const double x = rng.uniform(-5.0, 5.0);
      f -= x * x;
    }
    best = std::max(best, f);
  }
  return best;
}

// --- operators ---------------------------------------------------------------------------

TEST(GaOperators, WrapEncoded) {
  EXPECT_NEAR(ga::wrapEncoded(1.1), -0.9, 1e-12);
  EXPECT_NEAR(ga::wrapEncoded(-1.25), 0.75, 1e-12);
  EXPECT_NEAR(ga::wrapEncoded(3.5), -0.5, 1e-12);
  EXPECT_NEAR(ga::wrapEncoded(-2.2), -0.2, 1e-12);
  EXPECT_EQ(ga::wrapEncoded(0.3), 0.3);
  EXPECT_EQ(ga::wrapEncoded(1.0), 1.0);
  EXPECT_EQ(ga::wrapEncoded(-1.0), -1.0);
  EXPECT_EQ(ga::wrapEncoded(0.0), 0.0);
}

TEST(GaOperators, InitialPopulationIsOnTheGrid) {
  Rng rng(17);
  const auto population = ga::initialPopulation(300, 20, rng);
  ASSERT_EQ(population.size(), 300u);
  std::set<long> seen;
  double sum = 0.0;
  for (const auto& individual : population) {
    ASSERT_EQ(individual.size(), 20u);
    for (double e : individual) {
      ASSERT_GE(e, -1.0);
      ASSERT_LE(e, 1.0);
      const long k = std::lround(e * 100.0) + 100;
      // Exactly the double the formula gives: no accumulated drift.
      ASSERT_EQ(e, static_cast<double>(k - 100) / 100.0);
      seen.insert(k);
      sum += e;
    }
  }
  // 6000 draws over 201 values: every value, both endpoints included, shows up.
  EXPECT_EQ(seen.size(), 201u);
  EXPECT_EQ(*seen.begin(), 0);
  EXPECT_EQ(*seen.rbegin(), 200);
  // Variance of the grid is about 1/3, so the mean of 6000 has sigma 0.0075.
  EXPECT_NEAR(sum / 6000.0, 0.0, 5 * 0.0075);
}

TEST(GaOperators, RankIsDescendingAndStable) {
  const std::vector<double> fitness = {1.0, 3.0, -2.0, 3.0, 1.0, 7.0};
  EXPECT_EQ(ga::rankByFitness(fitness), (std::vector<std::size_t>{5, 1, 3, 0, 4, 2}));
  // Large enough that an unstable sort would not fall back to (stable) insertion sort.
  std::vector<double> many(500);
  for (std::size_t i = 0; i < many.size(); ++i) many[i] = static_cast<double>((i * 7) % 5);
  const std::vector<std::size_t> order = ga::rankByFitness(many);
  ASSERT_EQ(order.size(), many.size());
  for (std::size_t r = 1; r < order.size(); ++r) {
    const double previous = many[order[r - 1]];
    ASSERT_GE(previous, many[order[r]]);
    if (previous == many[order[r]]) {
      ASSERT_LT(order[r - 1], order[r]) << "rank " << r;
    }
  }
}

TEST(GaOperators, TournamentPicksDistinctAndFitter) {
  // With two individuals, distinct picks mean the better one always wins.
  Rng rng(4);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(ga::tournament({-1.0, 2.0}, rng), 1u);

  // Rank r of n wins with probability 2 (n - 1 - r) / (n (n - 1)); the worst never.
  const std::vector<double> fitness = {5.0, 4.0, 3.0, 2.0, 1.0};
  const int n = 5;
  const int draws = 100000;
  std::vector<int> wins(n, 0);
  for (int i = 0; i < draws; ++i) ++wins[ga::tournament(fitness, rng)];
  EXPECT_EQ(wins[4], 0);
  for (int r = 0; r < n; ++r) {
    const double p = 2.0 * (n - 1 - r) / (n * (n - 1));
    EXPECT_NEAR(static_cast<double>(wins[r]) / draws, p, 5 * std::sqrt(p * (1 - p) / draws) + 1e-9)
        << "rank " << r;
  }
}

TEST(GaOperators, TournamentTieGoesToFirstPicked) {
  const std::vector<double> equal(7, 1.5);
  Rng rng(8);
  for (int i = 0; i < 200; ++i) {
    Rng probe = rng;  // replays the first draw of the tournament
    const std::size_t first = probe.below(equal.size());
    ASSERT_EQ(ga::tournament(equal, rng), first);
  }
}

TEST(GaOperators, CrossoverRatesWithinStatisticalBounds) {
  Rng rng(21);
  const int pairs = 20000;
  const std::size_t dimension = 10;
  int crossed = 0;
  long swapped = 0;
  for (int p = 0; p < pairs; ++p) {
    ga::Individual a(dimension), b(dimension);
    for (std::size_t i = 0; i < dimension; ++i) {
      a[i] = 0.01 * i;
      b[i] = -0.01 * (i + 1);
    }
    const bool did = ga::crossover(a, b, 0.85, 0.5, rng);
    crossed += did;
    for (std::size_t i = 0; i < dimension; ++i) {
      const bool swap = a[i] == -0.01 * (i + 1);
      // Either both genes stay or both move: a swap, never a copy.
      ASSERT_EQ(swap, b[i] == 0.01 * i);
      ASSERT_TRUE(swap || a[i] == 0.01 * i);
      if (!did) {
        ASSERT_FALSE(swap);
      }
      swapped += swap;
    }
  }
  const double rate = static_cast<double>(crossed) / pairs;
  EXPECT_NEAR(rate, 0.85, 5 * std::sqrt(0.85 * 0.15 / pairs));
  const double genes = static_cast<double>(crossed) * dimension;
  EXPECT_NEAR(swapped / genes, 0.5, 5 * std::sqrt(0.25 / genes));
}

TEST(GaOperators, MutationRateAndSizeWithinBounds) {
  Rng rng(33);
  const int generation = 3;
  const double limit = 0.25 / (generation + 1);
  const std::size_t n = 200000;
  ga::Individual genes(n, 0.0);
  const std::size_t reported = ga::mutate(genes, 0.05, 0.25, generation, rng);
  std::size_t changed = 0;
  double largest = 0.0;
  double sum = 0.0;
  for (double g : genes) {
    if (g == 0.0) continue;
    ++changed;
    ASSERT_LE(std::abs(g), limit);
    largest = std::max(largest, std::abs(g));
    sum += g;
  }
  EXPECT_EQ(changed, reported);
  EXPECT_NEAR(static_cast<double>(changed) / n, 0.05, 5 * std::sqrt(0.05 * 0.95 / n));
  // The steps fill the whole range (uniform, not smaller) and are centred.
  EXPECT_GT(largest, 0.99 * limit);
  EXPECT_NEAR(sum / changed, 0.0, 5 * limit / std::sqrt(3.0 * changed));
}

TEST(GaOperators, MutationAtGenerationZeroUsesFullStepAndWraps) {
  Rng rng(34);
  ga::Individual genes(5000, 0.95);
  EXPECT_EQ(ga::mutate(genes, 1.0, 0.25, 0, rng), 5000u);
  int wrapped = 0;
  double largest_up = 0.0;
  for (double g : genes) {
    ASSERT_GE(g, -1.0);
    ASSERT_LE(g, 1.0);
    if (g < 0.0) {
      ++wrapped;
      // 0.95 + d > 1 wraps to 0.95 + d - 2, with d <= 0.25.
      ASSERT_LE(g, -1.0 + 0.2 + 1e-12);
    } else {
      largest_up = std::max(largest_up, 0.95 - g);
    }
  }
  // d > 0.05 happens with probability 0.4.
  EXPECT_NEAR(wrapped / 5000.0, 0.4, 5 * std::sqrt(0.24 / 5000));
  EXPECT_GT(largest_up, 0.24);
  ga::Individual untouched(100, 0.5);
  EXPECT_EQ(ga::mutate(untouched, 0.0, 0.25, 0, rng), 0u);
  EXPECT_EQ(untouched, ga::Individual(100, 0.5));
}

TEST(GaBreed, ElitesAreTheBestUnchanged) {
  GaSettings s;
  s.population = 12;
  s.elites = 3;
  s.crossover_rate = 1.0;
  s.mutation_rate = 1.0;  // everything else changes; elites must not
  std::vector<ga::Individual> population;
  std::vector<double> fitness;
  for (int i = 0; i < s.population; ++i) {
    population.push_back(ga::Individual(4, -0.9 + 0.1 * i));
    fitness.push_back(i == 2 || i == 7 || i == 9 ? 10.0 : static_cast<double>(i % 5));
  }
  Rng rng(2);
  const ga::Offspring next = ga::breed(population, fitness, 0, s, rng);
  ASSERT_EQ(next.individuals.size(), 12u);
  // Three tied at 10.0: rank order keeps their index order.
  EXPECT_EQ(next.individuals[0], population[2]);
  EXPECT_EQ(next.individuals[1], population[7]);
  EXPECT_EQ(next.individuals[2], population[9]);
  EXPECT_EQ(next.elite_fitness, (std::vector<double>{10.0, 10.0, 10.0}));
  int changed = 0;
  for (int i = 3; i < 12; ++i) {
    bool is_copy = false;
    for (const auto& p : population) is_copy = is_copy || next.individuals[i] == p;
    changed += !is_copy;
  }
  EXPECT_EQ(changed, 9);
}

TEST(GaBreed, CrossoverPairsAdjacentOffspringAndLeavesOddOneOut) {
  // Each individual carries one tag on all its genes, so mixing shows who crossed with whom.
  GaSettings s;
  s.population = 402;
  s.elites = 1;  // 401 bred: 200 pairs and one left over
  s.crossover_rate = 1.0;
  s.swap_probability = 0.5;
  s.mutation_rate = 0.0;
  const std::size_t dimension = 24;
  std::vector<ga::Individual> population;
  std::vector<double> fitness;
  for (int i = 0; i < s.population; ++i) {
    population.push_back(ga::Individual(dimension, -1.0 + 0.004 * i));
    fitness.push_back(static_cast<double>((i * 37) % 101));
  }
  Rng rng(5);
  const ga::Offspring next = ga::breed(population, fitness, 4, s, rng);
  const auto& kids = next.individuals;
  auto tags = [](const ga::Individual& x) { return std::set<double>(x.begin(), x.end()); };
  int mixed_pairs = 0;
  for (std::size_t i = 1; i + 1 < kids.size(); i += 2) {
    std::set<double> both = tags(kids[i]);
    const std::set<double> other = tags(kids[i + 1]);
    both.insert(other.begin(), other.end());
    ASSERT_LE(both.size(), 2u) << "pair " << i << " mixes more than two parents";
    // Position by position the pair holds the same two genes as before: swaps only.
    for (std::size_t d = 0; d < dimension; ++d) {
      ASSERT_EQ(std::min(kids[i][d], kids[i + 1][d]), *both.begin());
      ASSERT_EQ(std::max(kids[i][d], kids[i + 1][d]), *both.rbegin());
    }
    mixed_pairs += tags(kids[i]).size() == 2;
  }
  EXPECT_EQ(tags(kids.back()).size(), 1u);  // the odd one out was not crossed
  // All pairs cross; only pairs of two copies of one parent (rare) cannot show it.
  EXPECT_GE(mixed_pairs, 190);
}

// --- whole runs --------------------------------------------------------------------------

TEST(GeneticAlgorithm, NameAndSettingsValidation) {
  EXPECT_EQ(GeneticAlgorithm().name(), "ga");
  auto bad = [](auto change) {
    GaSettings s;
    change(s);
    return s;
  };
  EXPECT_THROW(GeneticAlgorithm(bad([](GaSettings& s) { s.population = 1; })), Error);
  EXPECT_THROW(GeneticAlgorithm(bad([](GaSettings& s) { s.elites = 100; })), Error);
  EXPECT_THROW(GeneticAlgorithm(bad([](GaSettings& s) { s.elites = -1; })), Error);
  EXPECT_THROW(GeneticAlgorithm(bad([](GaSettings& s) { s.crossover_rate = 1.1; })), Error);
  EXPECT_THROW(GeneticAlgorithm(bad([](GaSettings& s) { s.swap_probability = -0.1; })), Error);
  EXPECT_THROW(GeneticAlgorithm(bad([](GaSettings& s) { s.mutation_rate = 2; })), Error);
  EXPECT_THROW(GeneticAlgorithm(bad([](GaSettings& s) { s.mutation_step = 0; })), Error);
  EXPECT_THROW(GeneticAlgorithm(bad([](GaSettings& s) { s.generations = -1; })), Error);
  EXPECT_NO_THROW(GeneticAlgorithm(bad([](GaSettings& s) { s.elites = 0; })));
  EXPECT_NO_THROW(GeneticAlgorithm(bad([](GaSettings& s) { s.generations = 0; })));
}

TEST(GeneticAlgorithm, SettingsReadFromStudyValues) {
  auto read = [](std::map<std::string, double> numbers) {
    return gaSettingsTable().read({std::move(numbers), {}});
  };
  const GaSettings s =
      read({{"population", 40}, {"mutation_rate", 0.1}, {"elites", 2}, {"swap_probability", 0.3}});
  EXPECT_EQ(s.population, 40);
  EXPECT_EQ(s.elites, 2);
  EXPECT_EQ(s.mutation_rate, 0.1);
  EXPECT_EQ(s.swap_probability, 0.3);
  const GaSettings defaults;
  EXPECT_EQ(s.generations, defaults.generations);
  EXPECT_EQ(s.crossover_rate, defaults.crossover_rate);
  EXPECT_EQ(s.mutation_step, defaults.mutation_step);
  const GaSettings all = read({{"generations", 0}, {"crossover_rate", 0.7}, {"mutation_step", 0.5}});
  EXPECT_EQ(all.generations, 0);
  EXPECT_EQ(all.crossover_rate, 0.7);
  EXPECT_EQ(all.mutation_step, 0.5);
  EXPECT_THROW(read({{"populaton", 40}}), Error);
  EXPECT_THROW(read({{"population", 40.5}}), Error);
  // Elites must stay below the population: a rule the study parser checks with its line.
  const auto broken = gaSettingsTable().schema().checkRules({{{"population", 10}, {"elites", 10}}, {}});
  ASSERT_TRUE(broken.has_value());
  EXPECT_EQ(broken->key, "elites");
  EXPECT_FALSE(gaSettingsTable().schema().checkRules({{{"population", 10}, {"elites", 9}}, {}}));
}

TEST(GeneticAlgorithm, ElitismNeverLosesTheBest) {
  SphereProblem problem(8, 2);
  GaSettings s;
  s.population = 30;
  s.elites = 2;
  s.generations = 40;
  const OptimizationResult r = GeneticAlgorithm(s).run(problem, options(100000, 3));
  ASSERT_EQ(r.history.size(), 40u);
  double best = -1e300;
  for (std::size_t g = 0; g < r.history.size(); ++g) {
    const GenerationRecord& h = r.history[g];
    EXPECT_EQ(h.generation, static_cast<int>(g));
    if (g > 0) {
      EXPECT_GE(h.best, r.history[g - 1].best) << "generation " << g;
      EXPECT_GE(h.best_so_far, r.history[g - 1].best_so_far);
      EXPECT_GE(h.wall_seconds, r.history[g - 1].wall_seconds);
    }
    best = std::max(best, h.best);
    // With elites the generation's best is the run's best.
    EXPECT_EQ(h.best_so_far, best);
    EXPECT_EQ(h.best, h.best_so_far);
    EXPECT_LE(h.worst, h.median);
    EXPECT_LE(h.median, h.best);
    EXPECT_LE(h.worst, h.mean);
    EXPECT_LE(h.mean, h.best);
  }
  EXPECT_EQ(r.best_fitness, best);
  EXPECT_GT(r.history.back().best, r.history.front().best);
}

TEST(GeneticAlgorithm, ResultIsConsistent) {
  SphereProblem problem(5, 1);
  GaSettings s;
  s.population = 20;
  s.generations = 10;
  s.elites = 2;
  const OptimizationResult r = GeneticAlgorithm(s).run(problem, options(1000, 9));
  ASSERT_EQ(r.best_encoded.size(), 5u);
  ASSERT_EQ(r.best_genes.size(), 5u);
  double f = 0.0;
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_GE(r.best_encoded[i], -1.0);
    EXPECT_LE(r.best_encoded[i], 1.0);
    EXPECT_DOUBLE_EQ(r.best_genes[i], decodeGene(problem.genes()[i], r.best_encoded[i]));
    f -= r.best_genes[i] * r.best_genes[i];
  }
  EXPECT_EQ(r.best_fitness, f);
  EXPECT_EQ(r.best_fitness, r.history.back().best_so_far);
  EXPECT_FALSE(r.stopped);
}

TEST(GeneticAlgorithm, SameSeedSameRunForAnyThreadCount) {
  GaSettings s;
  s.population = 40;
  s.generations = 25;
  SphereProblem one(6, 1);
  SphereProblem two(6, 2);
  SphereProblem four(6, 4);
  const OptimizationResult a = GeneticAlgorithm(s).run(one, options(100000, 77));
  const OptimizationResult b = GeneticAlgorithm(s).run(two, options(100000, 77));
  const OptimizationResult c = GeneticAlgorithm(s).run(four, options(100000, 77));
  expectSameRun(a, b);
  expectSameRun(a, c);
}

TEST(GeneticAlgorithm, DifferentSeedsDiffer) {
  GaSettings s;
  s.population = 30;
  s.generations = 10;
  SphereProblem problem(6, 2);
  const OptimizationResult a = GeneticAlgorithm(s).run(problem, options(100000, 1));
  const OptimizationResult b = GeneticAlgorithm(s).run(problem, options(100000, 2));
  EXPECT_NE(a.best_encoded, b.best_encoded);
  EXPECT_NE(a.history.front().mean, b.history.front().mean);
  EXPECT_NE(a.best_fitness, b.best_fitness);
}

TEST(GeneticAlgorithm, BeatsRandomSearchOnTheSphere) {
  // Thesis defaults: 50 generations of 100, 4755 evaluations, 10 genes in [-5, 5].
  // Thresholds from 300 seeds of this GA: its best ranged -3.4 .. -0.015 (median -0.45) and
  // was always at least 3 times closer to 0 than random search with the same budget (median
  // -13.7); the final generation's median ranged -3.5 .. -0.02. Without selection (elites
  // only) the final median is around -8.7, and keeping the loser of each tournament gives
  // about -240, so each check below fails if selection breaks.
  const std::size_t dimension = 10;
  std::vector<double> bests;
  for (std::uint64_t seed : {1, 2, 3, 4, 5}) {
    SphereProblem problem(dimension, 2);
    const OptimizationResult r = GeneticAlgorithm().run(problem, options(4755, seed));
    const double random_best = randomSearchBest(dimension, r.evaluations, seed);
    EXPECT_EQ(r.evaluations, 4755);
    EXPECT_GT(r.best_fitness, -5.0) << "seed " << seed;
    EXPECT_GT(r.best_fitness, random_best / 2.0) << "seed " << seed;
    EXPECT_GT(r.best_fitness, r.history.front().best / 4.0) << "seed " << seed;
    EXPECT_GT(r.history.back().median, -5.0) << "seed " << seed;
    bests.push_back(r.best_fitness);
  }
  std::sort(bests.begin(), bests.end());
  EXPECT_GT(bests[2], -2.0);  // the median of five seeds
}

TEST(GeneticAlgorithm, EvaluationCountAndBudget) {
  GaSettings s;  // population 100, elites 5, 50 generations
  {
    SphereProblem problem(4, 2);
    const OptimizationResult r = GeneticAlgorithm(s).run(problem, options(100000, 1));
    EXPECT_EQ(r.history.size(), 50u);
    EXPECT_EQ(r.evaluations, 100 + 49 * 95);
    // Elites are not sent again: the first batch is full, every later one is 95.
    ASSERT_EQ(problem.batch_sizes.size(), 50u);
    EXPECT_EQ(problem.batch_sizes.front(), 100u);
    for (std::size_t g = 1; g < 50; ++g) EXPECT_EQ(problem.batch_sizes[g], 95u);
    for (std::size_t g = 0; g < 50; ++g) {
      EXPECT_EQ(r.history[g].evaluations, 100 + static_cast<long>(g) * 95);
    }
  }
  for (long budget : {100L, 194L, 195L, 1000L, 4754L}) {
    SphereProblem problem(4, 2);
    const OptimizationResult r = GeneticAlgorithm(s).run(problem, options(budget, 1));
    const long generations = std::min(50L, 1 + (budget - 100) / 95);
    EXPECT_EQ(static_cast<long>(r.history.size()), generations) << "budget " << budget;
    EXPECT_EQ(r.evaluations, 100 + (generations - 1) * 95) << "budget " << budget;
    EXPECT_LE(r.evaluations, budget);
    long sent = 0;
    for (std::size_t n : problem.batch_sizes) sent += static_cast<long>(n);
    EXPECT_EQ(sent, r.evaluations);
    EXPECT_FALSE(r.stopped);
  }
  {
    // generations = 0: as many as the budget allows.
    GaSettings open = s;
    open.generations = 0;
    SphereProblem problem(4, 2);
    const OptimizationResult r = GeneticAlgorithm(open).run(problem, options(10000, 1));
    EXPECT_EQ(r.history.size(), static_cast<std::size_t>(1 + (10000 - 100) / 95));
    EXPECT_EQ(r.evaluations, 100 + (10000 - 100) / 95 * 95);
  }
  SphereProblem problem(4, 1);
  EXPECT_THROW(GeneticAlgorithm(s).run(problem, options(99, 1)), Error);
}

TEST(GeneticAlgorithm, StopFlagStopsAfterCurrentGeneration) {
  std::atomic<bool> stop{false};
  std::vector<GenerationRecord> seen;
  RunOptions o = options(100000, 5);
  o.stop = &stop;
  o.on_generation = [&](const GenerationRecord& record) {
    seen.push_back(record);
    if (record.generation == 2) stop = true;
  };
  SphereProblem problem(4, 2);
  GaSettings s;
  s.population = 20;
  s.elites = 4;
  const OptimizationResult r = GeneticAlgorithm(s).run(problem, o);
  EXPECT_TRUE(r.stopped);
  ASSERT_EQ(r.history.size(), 3u);
  EXPECT_EQ(r.evaluations, 20 + 2 * 16);
  ASSERT_EQ(seen.size(), 3u);
  for (std::size_t g = 0; g < 3; ++g) {
    EXPECT_EQ(seen[g].generation, r.history[g].generation);
    EXPECT_EQ(seen[g].best_so_far, r.history[g].best_so_far);
    EXPECT_EQ(seen[g].evaluations, r.history[g].evaluations);
  }
}

TEST(GeneticAlgorithm, FailedEvaluationsAreCountedAndNeverBest) {
  FailingSphere problem(3, 2);
  GaSettings s;
  s.population = 50;
  s.generations = 10;
  const OptimizationResult r = GeneticAlgorithm(s).run(problem, options(100000, 6));
  // x0 > 2 is e0 > 0.4: about 30% of the initial population alone.
  EXPECT_GT(r.failed_evaluations, 10);
  EXPECT_EQ(r.failed_evaluations, problem.failures.load());
  EXPECT_EQ(r.history.back().failed, r.failed_evaluations);
  for (std::size_t g = 1; g < r.history.size(); ++g) {
    EXPECT_GE(r.history[g].failed, r.history[g - 1].failed);
  }
  // The reported 1e9 of a failure is replaced by failureFitness().
  EXPECT_LT(r.best_fitness, 0.0);
  EXPECT_LE(r.best_genes[0], 2.0);
  EXPECT_EQ(r.history.front().worst, problem.failureFitness());
}

}  // namespace
}  // namespace gaitforge
