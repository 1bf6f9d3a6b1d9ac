#include "gaitforge/opt/pareto_archive.h"

#include <algorithm>

#include "gaitforge/opt/nsga2.h"

namespace gaitforge {

void ParetoArchive::add(const std::vector<double>& genes, const Evaluation& e, long evaluation) {
  if (e.objectives.empty() || e.countsAsFailed() || !e.feasible()) return;
  // A NaN objective is never dominated nor equal: it would pile up.
  for (double o : e.objectives)
    if (o != o) return;
  for (const FrontPoint& p : points_)
    if (p.objectives == e.objectives || nsga2::dominates(p.objectives, e.objectives)) return;
  points_.erase(std::remove_if(points_.begin(), points_.end(),
                               [&](const FrontPoint& p) {
                                 return nsga2::dominates(e.objectives, p.objectives);
                               }),
                points_.end());
  points_.push_back({genes, e.objectives, e.fitness, evaluation});
}

std::vector<FrontPoint> ParetoArchive::points() const {
  std::vector<FrontPoint> sorted = points_;
  std::stable_sort(sorted.begin(), sorted.end(), [](const FrontPoint& a, const FrontPoint& b) {
    return a.objectives[0] > b.objectives[0];
  });
  return sorted;
}

}  // namespace gaitforge
