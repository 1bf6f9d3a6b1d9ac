#include "gaitforge/opt/optimizer.h"

#include <algorithm>
#include <cmath>

#include "gaitforge/core/error.h"

namespace gaitforge {

GenerationRecord summarizeGeneration(int generation, const std::vector<double>& fitness) {
  GF_CHECK(!fitness.empty(), "summarizeGeneration: generation " << generation << " is empty");
  std::vector<double> sorted = fitness;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();

  double sum = 0.0;
  for (double f : sorted) sum += f;

  GenerationRecord record;
  record.generation = generation;
  record.best = sorted.back();
  record.worst = sorted.front();
  record.mean = sum / static_cast<double>(n);
  record.median = n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  // Only this generation is known here; the optimizer raises it to the run's best.
  record.best_so_far = record.best;
  return record;
}

RunLedger::RunLedger(const Problem& problem, OptimizationResult& result,
                     std::chrono::steady_clock::time_point start)
    : problem_(problem), result_(result), start_(start) {}

double RunLedger::record(const Evaluation& evaluation, const std::vector<double>& encoded) {
  ++result_.evaluations;
  double fitness = evaluation.fitness;
  if (evaluation.countsAsFailed()) {
    ++result_.failed_evaluations;
    fitness = problem_.failureFitness();
  }
  // Strictly better only: among equals the first found stays the best.
  if (!have_best_ || fitness > result_.best_fitness) {
    have_best_ = true;
    result_.best_fitness = fitness;
    result_.best_encoded = encoded;
  }
  return fitness;
}

GenerationRecord RunLedger::addGeneration(const std::vector<double>& fitness) {
  GenerationRecord record = summarizeGeneration(next_generation_++, fitness);
  record.evaluations = result_.evaluations;
  record.failed = result_.failed_evaluations;
  record.best_so_far = result_.best_fitness;
  record.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  result_.history.push_back(record);
  return record;
}

std::string Optimizer::problemWith(std::size_t dimension, long budget) const {
  const long first = firstBatch(dimension);
  if (first <= budget) return "";
  return "its first generation of " + std::to_string(first) +
         " evaluations (population) does not fit the budget; lower the population or raise "
         "the budget";
}

}  // namespace gaitforge
