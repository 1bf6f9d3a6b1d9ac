#pragma once
// The non-dominated set of every evaluation a run made, for problems whose evaluations carry
// objectives (problem.h). Kept beside the optimizer, not inside it, so that any optimizer's
// run has a front to compare: NSGA-II's, and the weighted-sum GA's on the same objectives.
// Objectives are maximized; a failed or infeasible evaluation (constraint_violation > 0), or
// one with a NaN objective, never enters; a
// point equal in every objective to one kept is not added (the first that reached it stays).
#include <cstddef>
#include <vector>

#include "gaitforge/opt/optimizer.h"

namespace gaitforge {

class ParetoArchive {
 public:
  // `evaluation`: the evaluation's number in the run (1 = first).
  void add(const std::vector<double>& genes, const Evaluation& e, long evaluation);
  // Ordered by the first objective, descending.
  std::vector<FrontPoint> points() const;
  std::size_t size() const { return points_.size(); }

 private:
  std::vector<FrontPoint> points_;
};

}  // namespace gaitforge
