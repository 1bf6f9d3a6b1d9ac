#include "gaitforge/phase/analytic.h"

#include "gaitforge/opt/analytic.h"

namespace gaitforge {

PhaseDescriptor analyticDescriptor() {
  PhaseDescriptor d;
  d.info.name = "analytic";
  // The genes are named by the phase's dimension, not by the cost.
  for (const auto& function : analyticFunctionNames()) d.info.costs.push_back({function, {}, {}});
  d.info.analytic = true;
  d.problem = [](const study::PhaseSpec& spec, int threads) -> std::unique_ptr<Problem> {
    return std::make_unique<AnalyticProblem>(spec.cost, static_cast<int>(spec.genes.size()),
                                             spec.genes.front().min, spec.genes.front().max,
                                             threads);
  };
  return d;
}

}  // namespace gaitforge
