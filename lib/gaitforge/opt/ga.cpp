#include "gaitforge/opt/ga.h"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <numeric>
#include <utility>

#include "gaitforge/core/error.h"

namespace gaitforge {

const SettingsTable<GaSettings>& gaSettingsTable() {
  static const SettingsTable<GaSettings> table =
      SettingsTable<GaSettings>("ga")
          .integer("population", &GaSettings::population, SettingRange::closed(2, 100000),
                   "individuals per generation (thesis: 100)")
          .integer("generations", &GaSettings::generations, SettingRange::closed(0, 1e6),
                   "generations, the initial one included; 0 = as many as the budget allows")
          .integer("elites", &GaSettings::elites, SettingRange::closed(0, 100000),
                   "best individuals kept unchanged (thesis: 5)")
          .number("crossover_rate", &GaSettings::crossover_rate, SettingRange::closed(0, 1), "",
                  "probability that an adjacent pair crosses (thesis: 0.85)")
          .number("swap_probability", &GaSettings::swap_probability, SettingRange::closed(0, 1),
                  "", "per gene of a crossing pair (thesis: 0.5)")
          .number("mutation_rate", &GaSettings::mutation_rate, SettingRange::closed(0, 1), "",
                  "per gene (thesis: 0.05)")
          .number("mutation_step", &GaSettings::mutation_step, SettingRange::closed(1e-9, 2), "",
                  "largest mutation in the [-1, 1] encoding, divided by generation + 1 "
                  "(thesis: 0.25)")
          .rule("elites", [](const GaSettings& s) {
            return s.elites < s.population
                       ? std::string()
                       : "must be below population (" + std::to_string(s.population) +
                             "), got " + std::to_string(s.elites);
          });
  return table;
}

GeneticAlgorithm::GeneticAlgorithm(GaSettings settings) : settings_(settings) {
  gaSettingsTable().check(settings_);
}

namespace ga {

std::vector<Individual> initialPopulation(std::size_t size, std::size_t dimension, Rng& rng) {
  std::vector<Individual> population(size, Individual(dimension));
  for (auto& individual : population) {
    for (auto& gene : individual) {
      // (k - 100) / 100 rather than -1 + 0.01 k: one rounding, so the grid points are the
      // doubles nearest to the decimals and 0 is exactly 0.
      const auto k = static_cast<long>(rng.below(201));
      gene = static_cast<double>(k - 100) / 100.0;
    }
  }
  return population;
}

std::vector<std::size_t> rankByFitness(const std::vector<double>& fitness) {
  for (double f : fitness) GF_CHECK(!std::isnan(f), "ga: cannot rank a NaN fitness");
  std::vector<std::size_t> order(fitness.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return fitness[a] > fitness[b]; });
  return order;
}

std::size_t tournament(const std::vector<double>& fitness, Rng& rng) {
  const std::size_t n = fitness.size();
  GF_CHECK(n >= 2, "ga: a tournament needs at least 2 individuals, got " << n);
  const auto first = static_cast<std::size_t>(rng.below(n));
  // Distinct without rejection: draw among the n - 1 others and skip over `first`.
  auto second = static_cast<std::size_t>(rng.below(n - 1));
  if (second >= first) ++second;
  return fitness[second] > fitness[first] ? second : first;
}

bool crossover(Individual& a, Individual& b, double crossover_rate, double swap_probability,
               Rng& rng) {
  GF_CHECK(a.size() == b.size(), "ga: crossover of individuals of different sizes");
  if (!rng.bernoulli(crossover_rate)) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (rng.bernoulli(swap_probability)) std::swap(a[i], b[i]);
  }
  return true;
}

std::size_t mutate(Individual& genes, double mutation_rate, double mutation_step,
                   int generation, Rng& rng) {
  // Eq. 2.1: steps shrink as the run goes on, from exploration towards refinement.
  const double scale = 1.0 / static_cast<double>(generation + 1);
  std::size_t mutated = 0;
  for (auto& gene : genes) {
    if (!rng.bernoulli(mutation_rate)) continue;
    gene = wrapEncoded(gene + rng.uniform(-mutation_step, mutation_step) * scale);
    ++mutated;
  }
  return mutated;
}

double wrapEncoded(double e) {
  if (e >= -1.0 && e <= 1.0) return e;
  // Period 2, onto [-1, 1): the encoding is treated as a circle so that a mutation near a
  // bound keeps its size instead of piling individuals up on the bound.
  return e - 2.0 * std::floor((e + 1.0) / 2.0);
}

Offspring breed(const std::vector<Individual>& population, const std::vector<double>& fitness,
                int generation, const GaSettings& settings, Rng& rng) {
  GF_CHECK(population.size() == fitness.size(),
           "ga: " << population.size() << " individuals but " << fitness.size() << " fitnesses");
  GF_CHECK(population.size() >= 2, "ga: cannot breed from fewer than 2 individuals");
  const std::size_t size = population.size();
  const auto elites = static_cast<std::size_t>(settings.elites);
  GF_CHECK(elites < size, "ga: " << elites << " elites for a population of " << size);

  const std::vector<std::size_t> order = rankByFitness(fitness);
  std::vector<double> ranked_fitness(size);
  for (std::size_t r = 0; r < size; ++r) ranked_fitness[r] = fitness[order[r]];

  Offspring out;
  out.individuals.reserve(size);
  for (std::size_t r = 0; r < elites; ++r) {
    out.individuals.push_back(population[order[r]]);
    out.elite_fitness.push_back(ranked_fitness[r]);
  }
  // The tournament draws positions in the ranked generation, as the thesis describes breeding
  // from the sorted population; only the fitness comparison matters for who wins.
  while (out.individuals.size() < size) {
    out.individuals.push_back(population[order[tournament(ranked_fitness, rng)]]);
  }
  for (std::size_t i = elites; i + 1 < size; i += 2) {
    crossover(out.individuals[i], out.individuals[i + 1], settings.crossover_rate,
              settings.swap_probability, rng);
  }
  for (std::size_t i = elites; i < size; ++i) {
    mutate(out.individuals[i], settings.mutation_rate, settings.mutation_step, generation, rng);
  }
  return out;
}

}  // namespace ga

OptimizationResult GeneticAlgorithm::run(Problem& problem, const RunOptions& options) {
  const GaSettings& s = settings_;
  const std::vector<Gene>& genes = problem.genes();
  GF_CHECK(!genes.empty(), "ga: the problem has no genes");
  GF_CHECK(options.budget >= s.population,
           "ga: a budget of " << options.budget << " evaluations does not fit the initial "
                              << "population of " << s.population);
  const long later_cost = s.population - s.elites;

  OptimizationResult result;
  RunLedger ledger(problem, result, std::chrono::steady_clock::now());
  Rng rng(options.seed);
  std::vector<ga::Individual> population =
      ga::initialPopulation(static_cast<std::size_t>(s.population), genes.size(), rng);
  std::vector<double> fitness(population.size());

  // Evaluates population[from..) as one batch into fitness[from..) and updates the best.
  auto evaluateFrom = [&](std::size_t from) {
    std::vector<std::vector<double>> batch;
    batch.reserve(population.size() - from);
    for (std::size_t i = from; i < population.size(); ++i) {
      batch.push_back(decodeGenes(genes, population[i]));
    }
    const std::vector<Evaluation> evaluations = problem.evaluate(batch);
    GF_CHECK(evaluations.size() == batch.size(),
             "ga: the problem returned " << evaluations.size() << " evaluations for a batch of "
                                         << batch.size());
    for (std::size_t j = 0; j < evaluations.size(); ++j) {
      fitness[from + j] = ledger.record(evaluations[j], population[from + j]);
    }
  };

  evaluateFrom(0);
  for (int generation = 0;; ++generation) {
    const GenerationRecord record = ledger.addGeneration(fitness);
    if (options.on_generation) options.on_generation(record);

    // A natural end is checked first: `stopped` means the run was cut short.
    if (s.generations > 0 && generation + 1 >= s.generations) break;
    if (result.evaluations + later_cost > options.budget) break;
    if (options.stop != nullptr && options.stop->load()) {
      result.stopped = true;
      break;
    }

    ga::Offspring next = ga::breed(population, fitness, generation, s, rng);
    population = std::move(next.individuals);
    std::copy(next.elite_fitness.begin(), next.elite_fitness.end(), fitness.begin());
    evaluateFrom(static_cast<std::size_t>(s.elites));
  }

  result.best_genes = decodeGenes(genes, result.best_encoded);
  return result;
}

}  // namespace gaitforge
