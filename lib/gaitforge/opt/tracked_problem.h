#pragma once
// Wraps a Problem and remembers, evaluation by evaluation, the best fitness so far: the common
// axis on which optimizers with different generation sizes (or none, as NLopt) are compared.
// Evaluations are numbered in batch order, which every optimizer makes deterministic. For a
// problem whose evaluations carry objectives it also keeps their non-dominated set (front()).
#include <optional>
#include <utility>
#include <vector>

#include "gaitforge/opt/pareto_archive.h"
#include "gaitforge/opt/problem.h"

namespace gaitforge {

class TrackedProblem : public Problem {
 public:
  // `target`: a fitness whose first reaching is recorded (evaluationsToTarget).
  explicit TrackedProblem(Problem& inner, std::optional<double> target = std::nullopt);

  const std::vector<Gene>& genes() const override { return inner_.genes(); }
  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& batch) override;
  double failureFitness() const override { return inner_.failureFitness(); }

  long evaluations() const { return evaluations_; }
  long failed() const { return failed_; }
  // (evaluation number, best fitness so far) at every improvement, from the first evaluation.
  const std::vector<std::pair<long, double>>& improvements() const { return improvements_; }
  // Evaluations up to and including the first one at or above the target; empty if never.
  std::optional<long> evaluationsToTarget() const { return to_target_; }
  // The non-dominated evaluations so far (opt/pareto_archive.h); empty when none had objectives.
  std::vector<FrontPoint> front() const { return front_.points(); }

 private:
  Problem& inner_;
  std::optional<double> target_;
  long evaluations_ = 0;
  long failed_ = 0;
  std::vector<std::pair<long, double>> improvements_;
  std::optional<long> to_target_;
  ParetoArchive front_;
};

}  // namespace gaitforge
