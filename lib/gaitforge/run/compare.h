#pragma once
// `gaitforge compare`: every optimizer of a study over every seed on the same phase, cost and
// budget, then the tables that say which does better:
//   comparison.csv  one row per phase x optimizer x seed: final best, evaluations to the
//                   study's target (empty if never), wall seconds, failed evaluations
//   convergence.csv best so far against evaluations for every run (at every improvement)
//   summary.md      per optimizer: median and interquartile range of the final best, best,
//                   worst, success rate at the target, aRT (COCO's average running time) and
//                   the Wilcoxon rank-sum p-value against the study's reference optimizer
// Runs go side by side (one per core, each single-threaded): NLopt and Simbody's CMA-ES
// evaluate one point at a time, so parallel runs use the cores where batches cannot. Every
// run also writes its own results folder; the three tables are rewritten after each finished
// run, so a stopped comparison keeps every run that finished; with `resume`, a later
// comparison into the same folder takes those runs as they are, continues every run that left
// a checkpoint (run/checkpoint.h) and runs only the others.
#include <atomic>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "gaitforge/run/results.h"
#include "gaitforge/run/runner.h"
#include "gaitforge/study/study.h"

namespace gaitforge {

struct CompareRequest {
  std::string out_dir;
  std::string budget = "quick";  // a key of StudySpec::budgets
  int jobs = 0;                  // runs side by side; 0 = one per core
  // Reuse every run whose folder is complete (best.json, improvements.csv) and was made by
  // the same study text at the same budget, without being stopped; continue the checkpointed
  // ones (runner.h keptRun, RunControl::resume).
  bool resume = false;
};

// Under MPI the runs are handed out to the job's ranks instead (run/distributed_compare.h).
std::vector<FinishedRun> runComparison(const study::StudySpec& spec,
                                      const CompareRequest& request,
                                      const std::atomic<bool>* stop, std::ostream& progress);

// The parts of a comparison, shared by runComparison and its MPI form.
// One run of a comparison: a phase x optimizer x seed.
struct ComparisonTask {
  const study::PhaseSpec* phase;
  const study::OptimizerSpec* optimizer;
  std::uint64_t seed;
};
// Every run of the study, phase by phase, in study order (the same list on every rank).
std::vector<ComparisonTask> comparisonTasks(const study::StudySpec& spec);
// Says what will run; with `resume`, refuses checkpoints of another study (InputError); moves
// the folders of runs the study no longer has to OUT/.stale/.
void prepareComparisonFolder(const study::StudySpec& spec, const CompareRequest& request,
                             const std::vector<ComparisonTask>& tasks, std::ostream& progress);
// Runs one task single-threaded after `prelude` and writes its folder (runner.h executeRun).
RunRecord runComparisonTask(const study::StudySpec& spec, const CompareRequest& request,
                            const ComparisonTask& task, const std::vector<HandoverStep>& prelude,
                            const std::atomic<bool>* stop, std::ostream& progress);
// "[phase/optimizer/seed-N] best …  (finished/runs runs)", for each run as it ends.
std::string comparisonProgressLine(const BestRun& done, std::size_t finished, std::size_t runs);
// comparison.csv, convergence.csv and summary.md of `runs`, each written atomically.
void writeComparisonTables(const study::StudySpec& spec, const CompareRequest& request,
                           const std::vector<FinishedRun>& runs);

// The three tables, from runs in any order (they are sorted by phase, optimizer, seed).
std::string comparisonCsv(std::vector<FinishedRun> runs);
std::string convergenceCsv(std::vector<FinishedRun> runs);
std::string summaryMarkdown(const study::StudySpec& spec, const std::string& budget,
                            std::vector<FinishedRun> runs);

}  // namespace gaitforge
