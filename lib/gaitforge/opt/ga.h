#pragma once
// The genetic algorithm of the thesis (section 2.4.2). FITNESS IS MAXIMIZED.
//
// Individuals are vectors of encoded genes e in [-1, 1] (problem.h); the Problem sees them
// decoded. One run:
//   - initial population: every gene uniform on the grid {-1, -0.99, ..., 1};
//   - each generation is evaluated as one batch (Problem::evaluate may run it in parallel);
//   - breeding from the generation sorted by fitness, best first (stable: ties keep order):
//     * elitism: the best `elites` individuals pass unchanged;
//     * binary tournament: every other slot gets the fitter of two distinct individuals drawn
//       uniformly (a tie goes to the first drawn);
//     * crossover: the non-elite offspring are paired (elites, elites+1), (elites+2, ...); a pair
//       crosses with probability crossover_rate, and then each gene position swaps between the
//       two with probability swap_probability (thesis Fig. 2.6); an odd last one is not crossed;
//     * mutation: every gene of a non-elite offspring, with probability mutation_rate, moves by
//       uniform(-mutation_step, mutation_step) / (g + 1), g being the generation bred from
//       (eq. 2.1), and is wrapped back into [-1, 1] with period 2 (1.1 -> -0.9).
//
// Unlike the thesis, elites are NOT re-evaluated: fitness is a deterministic function of the
// genes, so their fitness is carried over. A later generation costs population - elites
// evaluations, and 50 generations of 100 with 5 elites cost 100 + 49 * 95 = 4755 evaluations
// instead of the thesis's 5000.
//
// All randomness comes from one Rng seeded with RunOptions::seed and drawn in the calling
// thread only, so a seed gives the same run for any thread count.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "gaitforge/core/rng.h"
#include "gaitforge/opt/optimizer.h"
#include "gaitforge/settings/settings_table.h"

namespace gaitforge {

struct GaSettings {
  int population = 100;
  int generations = 50;           // generations evaluated, the initial one included;
                                  // 0 = as many as the budget allows
  int elites = 5;
  double crossover_rate = 0.85;   // probability that a pair crosses
  double swap_probability = 0.5;  // per gene position, in a crossing pair
  double mutation_rate = 0.05;    // per gene of a non-elite offspring
  double mutation_step = 0.25;    // in the encoding; divided by (generation + 1)
};

// The study-file keys of GaSettings, with their ranges; elites must stay below population.
const SettingsTable<GaSettings>& gaSettingsTable();

class GeneticAlgorithm : public Optimizer {
 public:
  explicit GeneticAlgorithm(GaSettings settings = {});  // checks them against the table
  std::string name() const override { return "ga"; }
  const GaSettings& settings() const { return settings_; }
  long firstBatch(std::size_t) const override { return settings_.population; }

  // Requires options.budget >= population. Stops after `generations` generations, before a
  // generation that would exceed the budget, or after the generation during which
  // *options.stop became true.
  OptimizationResult run(Problem& problem, const RunOptions& options) override;

 private:
  GaSettings settings_;
};

// The operators, exposed for tests. Individuals are encoded genes in [-1, 1].
namespace ga {

using Individual = std::vector<double>;

// `size` individuals of `dimension` genes, each -1 + 0.01 k with k uniform in [0, 200].
std::vector<Individual> initialPopulation(std::size_t size, std::size_t dimension, Rng& rng);

// Indices of `fitness` from best to worst; equal fitness keeps index order.
std::vector<std::size_t> rankByFitness(const std::vector<double>& fitness);

// Binary tournament: the index of the fitter of two distinct uniform draws from [0, n),
// the first drawn on a tie. Requires fitness.size() >= 2.
std::size_t tournament(const std::vector<double>& fitness, Rng& rng);

// Uniform crossover of a pair in place. Returns whether the pair crossed (then each position
// swapped with probability swap_probability; the genes may still all stay put).
bool crossover(Individual& a, Individual& b, double crossover_rate, double swap_probability,
               Rng& rng);

// Mutates each gene with probability mutation_rate by uniform(-step, step) / (generation + 1),
// then wraps it into [-1, 1]. Returns how many genes were mutated.
std::size_t mutate(Individual& genes, double mutation_rate, double mutation_step,
                   int generation, Rng& rng);

// e wrapped into [-1, 1] with period 2 when outside it (1.1 -> -0.9, -1.25 -> 0.75); a value
// inside, the bounds included, is returned unchanged.
double wrapEncoded(double e);

struct Offspring {
  std::vector<Individual> individuals;  // elites first, in rank order, then the bred ones
  std::vector<double> elite_fitness;    // fitness of individuals[0..elites), carried over
};

// The next generation bred from `population` (generation number `generation`) and its fitness.
Offspring breed(const std::vector<Individual>& population, const std::vector<double>& fitness,
                int generation, const GaSettings& settings, Rng& rng);

}  // namespace ga
}  // namespace gaitforge
