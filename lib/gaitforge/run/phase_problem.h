#pragma once
// A study phase as an optimization Problem: a batch of gene vectors is simulated on a thread
// pool, each worker on its own Phase (its own Simbody system). Results are stored by index and
// every simulation starts from the same initial state, so any thread count gives bit-identical
// fitness values.
#include <atomic>
#include <memory>
#include <vector>

#include "gaitforge/core/thread_pool.h"
#include "gaitforge/opt/problem.h"
#include "gaitforge/run/registry.h"  // PhaseFactory

namespace gaitforge {

class PhaseProblem : public Problem {
 public:
  PhaseProblem(std::vector<Gene> genes, const PhaseFactory& factory, int threads);

  const std::vector<Gene>& genes() const override { return genes_; }
  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& batch) override;
  double failureFitness() const override { return workers_.front()->failureFitness(); }

  // Each gene vector run unrecorded on the pool, with its metrics (a front's points again,
  // run/front.h); not while evaluate() runs.
  std::vector<PhaseOutcome> outcomes(const std::vector<std::vector<double>>& batch);
  // A worker's Phase, for replays between batches (not while evaluate() runs).
  Phase& phase(int worker = 0) { return *workers_.at(worker); }
  int threads() const { return pool_.size(); }
  // Once *stop is true, evaluations in flight end at their next integrator step and score as
  // failed (sim/simulation_guard.h); the optimizer then ends after the generation.
  void setStop(const std::atomic<bool>* stop) { stop_ = stop; }

 private:
  std::vector<Gene> genes_;
  ThreadPool pool_;
  std::vector<std::unique_ptr<Phase>> workers_;
  const std::atomic<bool>* stop_ = nullptr;
};

}  // namespace gaitforge
