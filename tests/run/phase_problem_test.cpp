// Batch evaluation on the thread pool gives the same numbers for any thread count.
#include <gtest/gtest.h>

#include "gaitforge/core/rng.h"
#include "gaitforge/opt/ga.h"
#include "gaitforge/run/phase_problem.h"
#include "gaitforge/run/registry.h"

namespace gaitforge {
namespace {

study::PhaseSpec twoLinkPhase(double duration) {
  study::PhaseSpec spec;
  spec.name = "spring";
  spec.model = "two_link";
  spec.cost = "min_spring_length";
  spec.duration = duration;
  spec.genes = {{"top_amplitude", -2, 2, 0, "rad/s"},   {"top_frequency", 0, 1.6, 0, "rad/s"},
                {"top_phase", 0, 1.6, 0, "rad"},        {"bottom_amplitude", -2, 2, 0, "rad/s"},
                {"bottom_frequency", 0, 1.6, 0, "rad/s"}, {"bottom_phase", 0, 1.6, 0, "rad"}};
  return spec;
}

TEST(PhaseProblem, FitnessIsBitIdenticalForOneAndTwoThreads) {
  const auto spec = twoLinkPhase(1.5);
  PhaseProblem serial(spec.genes, phaseFactory(spec), 1);
  PhaseProblem parallel(spec.genes, phaseFactory(spec), 2);
  ASSERT_EQ(parallel.threads(), 2);
  Rng rng(7);
  std::vector<std::vector<double>> batch;
  for (int i = 0; i < 12; ++i) {
    std::vector<double> e;
    for (int j = 0; j < 6; ++j) e.push_back(rng.uniform(-1, 1));
    batch.push_back(decodeGenes(spec.genes, e));
  }
  const auto a = serial.evaluate(batch);
  const auto b = parallel.evaluate(batch);
  ASSERT_EQ(a.size(), batch.size());
  bool varied = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].fitness, b[i].fitness) << i;  // exact, not near
    EXPECT_EQ(a[i].failed, b[i].failed);
    if (a[i].fitness != a[0].fitness) varied = true;
  }
  EXPECT_TRUE(varied) << "the batch should not all score alike";
}

TEST(PhaseProblem, GaRunIsIdenticalForOneAndTwoThreads) {
  const auto spec = twoLinkPhase(1.0);
  GaSettings settings;
  settings.population = 12;
  settings.generations = 3;
  settings.elites = 2;
  RunOptions options;
  options.budget = 1000;
  options.seed = 3;
  PhaseProblem serial(spec.genes, phaseFactory(spec), 1);
  PhaseProblem parallel(spec.genes, phaseFactory(spec), 2);
  const auto a = GeneticAlgorithm(settings).run(serial, options);
  const auto b = GeneticAlgorithm(settings).run(parallel, options);
  EXPECT_EQ(a.best_fitness, b.best_fitness);
  EXPECT_EQ(a.best_genes, b.best_genes);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t g = 0; g < a.history.size(); ++g) {
    EXPECT_EQ(a.history[g].mean, b.history[g].mean);
    EXPECT_EQ(a.history[g].worst, b.history[g].worst);
  }
}

}  // namespace
}  // namespace gaitforge
