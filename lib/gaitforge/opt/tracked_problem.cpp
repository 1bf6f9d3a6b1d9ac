#include "gaitforge/opt/tracked_problem.h"


namespace gaitforge {

TrackedProblem::TrackedProblem(Problem& inner, std::optional<double> target)
    : inner_(inner), target_(target) {}

std::vector<Evaluation> TrackedProblem::evaluate(const std::vector<std::vector<double>>& batch) {
  std::vector<Evaluation> results = inner_.evaluate(batch);
  for (std::size_t i = 0; i < results.size(); ++i) {
    const Evaluation& e = results[i];
    ++evaluations_;
    front_.add(batch[i], e, evaluations_);
    // A failure scores the failure fitness, as the optimizers themselves count it.
    const bool failed = e.countsAsFailed();
    if (failed) ++failed_;
    const double fitness = failed ? inner_.failureFitness() : e.fitness;
    if (improvements_.empty() || fitness > improvements_.back().second)
      improvements_.emplace_back(evaluations_, fitness);
    if (target_ && !to_target_ && fitness >= *target_) to_target_ = evaluations_;
  }
  return results;
}

}  // namespace gaitforge
