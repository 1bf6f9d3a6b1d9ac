#include "gaitforge/opt/optimizer.h"

#include <algorithm>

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

}  // namespace gaitforge
