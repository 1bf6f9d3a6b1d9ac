#pragma once
// NSGA-II (Deb, Pratap, Agarwal and Meyarivan 2002, IEEE Trans. Evol. Comput. 6:182), the
// multi-objective optimizer behind the one Optimizer interface. EVERY OBJECTIVE IS MAXIMIZED;
// they are an Evaluation's `objectives` (the fitness alone when a problem gives none).
//
// One run, in the [-1, 1] encoding of problem.h (continuous, not the GA's 0.01 grid):
//   - initial population: `population` points uniform in [-1, 1]^n;
//   - each generation breeds `population` children: parents by binary tournament on the
//     crowded comparison (lower non-domination rank, then larger crowding distance, then the
//     first drawn), pairs crossed with probability crossover_rate by simulated binary
//     crossover (SBX, distribution index eta_crossover, each gene with probability 1/2), every
//     child's gene mutated with probability mutation_rate (0 = 1/n) by bounded polynomial
//     mutation (eta_mutation);
//   - parents and children together are sorted into non-dominated fronts and the next
//     population filled front by front, the last front that does not fit by crowding
//     distance (largest first; ties by index).
// With constraints (an Evaluation's constraint_violation), domination is Deb's constrained
// domination: a feasible point dominates every infeasible one, the smaller violation of two
// infeasible ones dominates, and objectives decide between feasible ones.
// A failed evaluation has every objective at the problem's failure fitness and an infinite
// violation: every evaluation that ran dominates it. The run's best
// (best.json) is the best scalar fitness met, as for every optimizer; the result's `front` is
// the final population's first front, its feasible points only.
//
// All randomness from one Rng seeded with RunOptions::seed, drawn in the calling thread: a
// seed gives the same run for any thread count.
#include <cstddef>
#include <string>
#include <vector>

#include "gaitforge/core/rng.h"
#include "gaitforge/opt/optimizer.h"
#include "gaitforge/settings/settings_table.h"

namespace gaitforge {

struct Nsga2Settings {
  int population = 100;          // even, so that children come in pairs
  int generations = 0;           // generations evaluated, the initial one included; 0 = budget
  double crossover_rate = 0.9;
  double eta_crossover = 15.0;   // SBX distribution index: larger, children nearer the parents
  double mutation_rate = 0.0;    // per gene; 0 = 1 / number of genes
  double eta_mutation = 20.0;    // polynomial mutation distribution index
};

const SettingsTable<Nsga2Settings>& nsga2SettingsTable();

class Nsga2 : public Optimizer {
 public:
  explicit Nsga2(Nsga2Settings settings = {});  // checks them against the table
  std::string name() const override { return "nsga2"; }
  long firstBatch(std::size_t) const override { return settings_.population; }
  OptimizationResult run(Problem& problem, const RunOptions& options) override;

 private:
  Nsga2Settings settings_;
};

// The operators, exposed for tests. Objectives are maximized.
namespace nsga2 {

// a dominates b: no worse in every objective and better in one.
bool dominates(const std::vector<double>& a, const std::vector<double>& b);

// a dominates b under constraints: a feasible (violation 0) and b not; both infeasible and a's
// violation smaller; or both feasible and dominates(a, b).
bool constrainedDominates(const std::vector<double>& a, double a_violation,
                          const std::vector<double>& b, double b_violation);

// The fast non-dominated sort: fronts of indices into `objectives`, the first non-dominated,
// each in index order. With `violations` (one per point, >= 0), by constrainedDominates; empty
// = every point feasible.
std::vector<std::vector<std::size_t>> nondominatedFronts(
    const std::vector<std::vector<double>>& objectives,
    const std::vector<double>& violations = {});

// Crowding distance of each member of one front (indices into `objectives`), in the front's
// order: the sum over objectives of the normalized gap between its neighbours; the extremes of
// each objective infinite.
std::vector<double> crowdingDistances(const std::vector<std::vector<double>>& objectives,
                                      const std::vector<std::size_t>& front);

// SBX of two parents in [-1, 1]^n into two children, in place.
void simulatedBinaryCrossover(std::vector<double>& a, std::vector<double>& b, double eta,
                              Rng& rng);
// Bounded polynomial mutation of each gene with probability `rate`, in [-1, 1].
void polynomialMutation(std::vector<double>& x, double rate, double eta, Rng& rng);

}  // namespace nsga2

}  // namespace gaitforge
