#include "gaitforge/run/phase_problem.h"

#include "gaitforge/sim/simulation_guard.h"

namespace gaitforge {

PhaseProblem::PhaseProblem(std::vector<Gene> genes, const PhaseFactory& factory, int threads)
    : genes_(std::move(genes)), pool_(threads) {
  for (int w = 0; w < pool_.size(); ++w) workers_.push_back(factory());
}

std::vector<Evaluation> PhaseProblem::evaluate(const std::vector<std::vector<double>>& batch) {
  std::vector<Evaluation> results(batch.size());
  pool_.parallelFor(batch.size(), [&](std::size_t i, int worker) {
    const EvaluationStopScope interruptible(stop_);
    results[i] = workers_[worker]->run(batch[i], nullptr).evaluation;
  });
  return results;
}

std::vector<PhaseOutcome> PhaseProblem::outcomes(const std::vector<std::vector<double>>& batch) {
  std::vector<PhaseOutcome> results(batch.size());
  pool_.parallelFor(batch.size(), [&](std::size_t i, int worker) {
    results[i] = workers_[worker]->run(batch[i], nullptr);
  });
  return results;
}

}  // namespace gaitforge
