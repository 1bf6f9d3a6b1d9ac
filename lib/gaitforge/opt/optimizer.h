#pragma once
// The one face every optimizer shows: run a Problem within an evaluation budget from a seed,
// return the best genes and a per-generation history. Fitness is maximized (see problem.h).
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gaitforge/opt/problem.h"

namespace gaitforge {

// One row of history.csv: statistics of one generation (one evaluated batch).
struct GenerationRecord {
  int generation = 0;           // 0 = the initial population
  long evaluations = 0;         // evaluations so far, this generation included
  long failed = 0;              // failed evaluations so far
  double best = 0.0;            // over this generation's individuals
  double mean = 0.0;
  double median = 0.0;
  double worst = 0.0;
  double best_so_far = 0.0;     // over the whole run
  double wall_seconds = 0.0;    // since the run started
};

struct RunOptions {
  long budget = 0;              // maximum number of evaluations (failed ones count)
  std::uint64_t seed = 1;
  // Called after every generation, in the calling thread (progress lines, checkpoints).
  std::function<void(const GenerationRecord&)> on_generation;
  // When set and true, the run stops after the current generation and returns what it has.
  const std::atomic<bool>* stop = nullptr;
};

// A member of a multi-objective run's final non-dominated set.
struct FrontPoint {
  std::vector<double> genes;       // decoded values
  std::vector<double> objectives;  // each maximized
  double fitness = 0.0;            // the scalar fitness of the same evaluation
  long evaluation = 0;             // its number in the run (1 = first); 0 = not known
};

struct OptimizationResult {
  std::vector<double> best_genes;   // decoded values, in the genes' units
  std::vector<double> best_encoded; // the same individual in the [-1, 1] encoding
  double best_fitness = 0.0;
  long evaluations = 0;
  long failed_evaluations = 0;
  bool stopped = false;             // true when RunOptions::stop ended the run early
  std::vector<GenerationRecord> history;
  std::vector<FrontPoint> front;    // multi-objective optimizers only, else empty
};

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  virtual std::string name() const = 0;
  virtual OptimizationResult run(Problem& problem, const RunOptions& options) = 0;
  // Evaluations its first generation needs on a problem of `dimension` genes: a smaller budget
  // cannot run (checked when a study is parsed, and again by run()).
  virtual long firstBatch(std::size_t /*dimension*/) const { return 1; }
  // What makes a run on `dimension` genes within `budget` evaluations impossible, or "": the
  // first generation against the budget, and what an algorithm refuses only when it starts.
  // The parser reports it at the [[optimizer]] line before anything runs.
  virtual std::string problemWith(std::size_t dimension, long budget) const;
};

// Statistics of one generation's fitness values (best/mean/median/worst; maximization).
GenerationRecord summarizeGeneration(int generation, const std::vector<double>& fitness);

// The bookkeeping every optimizer shares, filling one OptimizationResult: record() each
// evaluation as it comes back, then addGeneration() with the fitness values record() returned
// for a generation's points. Counts, the best and history rows then agree across optimizers.
// The ledger keeps references to `problem` and `result`: both must outlive it.
class RunLedger {
 public:
  // Wall seconds in the history are measured from `start`, the start of the run.
  RunLedger(const Problem& problem, OptimizationResult& result,
            std::chrono::steady_clock::time_point start);
  RunLedger(const RunLedger&) = delete;
  RunLedger& operator=(const RunLedger&) = delete;

  // Counts one evaluation of `encoded` (the point in the [-1, 1] encoding) and returns the
  // fitness to use for it: problem.failureFitness() if it failed or its fitness is NaN (also
  // counted as a failure), else its fitness. A strictly better fitness makes the point the
  // run's best; among equals the first found stays.
  double record(const Evaluation& evaluation, const std::vector<double>& encoded);

  // Appends to result.history, and returns, the row of the next generation (numbered from 0)
  // with these fitness values: summarizeGeneration plus the counts so far, the run's best and
  // the wall seconds since the start. Reporting it (RunOptions::on_generation) is the caller's.
  GenerationRecord addGeneration(const std::vector<double>& fitness);

 private:
  const Problem& problem_;
  OptimizationResult& result_;
  std::chrono::steady_clock::time_point start_;
  bool have_best_ = false;
  int next_generation_ = 0;
};

}  // namespace gaitforge
