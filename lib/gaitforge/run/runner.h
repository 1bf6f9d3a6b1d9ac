#pragma once
// `gaitforge run`: every phase × optimizer × seed of a study, each optimized within the chosen
// budget, its best genes re-simulated with recording, its folder written (run/results.h).
#include <atomic>
#include <functional>
#include <map>
#include <tuple>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "gaitforge/opt/optimizer.h"
#include "gaitforge/run/checkpoint.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/run/results.h"
#include "gaitforge/study/study.h"

namespace gaitforge {

struct RunRequest {
  std::string out_dir;
  std::optional<std::uint64_t> seed;  // overrides the study's seeds with this one
  int threads = 0;                    // 0 = one per core; never changes the results
  std::string budget = "quick";       // a key of StudySpec::budgets
  // Keep finished runs, continue checkpointed ones, run the rest (RunControl::resume).
  bool resume = false;
};

// How one run is carried out, besides what it runs.
struct RunControl {
  const std::atomic<bool>* stop = nullptr;  // Ctrl-C: ends evaluations in flight, then the run
  std::function<void(const GenerationRecord&)> on_generation;  // may be empty
  std::ostream* log = nullptr;  // says when a run resumes from its checkpoint; may be null
  // Continue from the run folder's checkpoint (run/checkpoint.h) when it has one; without it,
  // the run starts over and replaces what the folder held.
  bool resume = false;
};

// One optimizer x seed on `instance`: optimizes within `budget` evaluations, every batch
// journaled to the run folder's checkpoint, re-simulates the best genes with recording
// (simulated phases), writes the run's folder under `out_dir` and returns its record. The
// checkpoint is removed once the folder is complete, and kept when the run was stopped.
RunRecord executeRun(const study::StudySpec& spec, const study::PhaseSpec& phase,
                     const study::OptimizerSpec& optimizer, std::uint64_t seed,
                     const std::string& budget_name, PhaseInstance& instance,
                     const std::string& out_dir, const std::vector<HandoverStep>& prelude,
                     const RunControl& control);

// What a checkpoint of this run records about it (checked on resume).
CheckpointIdentity checkpointIdentity(const study::StudySpec& spec, const std::string& phase,
                                      const std::string& optimizer, std::uint64_t seed,
                                      const std::string& budget_name);

// For --resume, before anything runs: every run folder of `spec` under `out_dir` whose
// checkpoint was written for another study text, budget, phase, optimizer or seed is refused
// (InputError naming the checkpoint and what differs), so nothing is lost by running over it.
void checkCheckpoints(const study::StudySpec& spec, const std::string& out_dir,
                      const std::string& budget_name,
                      const std::vector<std::uint64_t>& seeds);

// The run `folder` holds, as executeRun wrote it (on this or another rank of an MPI job), with
// its hand-over if it has one. Throws Error for a missing or damaged file, or tables that
// disagree with best.json.
FinishedRun readRunFolder(const std::string& folder, std::optional<Handover>* handover);

// For --resume: the finished run in `folder` to keep as it is, with its hand-over if it has
// one; nullopt when the run must still run (no run there, a checkpoint to continue, a stopped
// run, another study text or budget, or damaged files, which `log` is told about).
std::optional<FinishedRun> keptRun(const study::StudySpec& spec, const std::string& budget,
                                   const std::string& folder, std::optional<Handover>* handover,
                                   std::ostream& log);

// Where each phase × optimizer × seed run ended, for phases that start from it.
class HandoverBook {
 public:
  void add(const std::string& phase, const std::string& optimizer, std::uint64_t seed,
           const Handover& handover);
  // The prelude a run of `phase` starts from: its start_from phase's hand-over for the same
  // seed and optimizer (or the phase's start_optimizer), or its start_file's, or none. Throws gaitforge::Error if the earlier
  // run is missing (stopped, or not a phase that hands over).
  std::vector<HandoverStep> preludeFor(const study::PhaseSpec& phase,
                                       const std::string& optimizer, std::uint64_t seed) const;

 private:
  std::map<std::tuple<std::string, std::string, std::uint64_t>, Handover> handovers_;
};

// The evaluation budget `name` of a study; throws gaitforge::Error if it has none.
long studyBudget(const study::StudySpec& spec, const std::string& name);

// Runs the study; one progress line per generation goes to `progress`. When *stop becomes
// true the current run ends after its generation, its folder is written, and no further runs
// start. Throws gaitforge::Error for what cannot be run (e.g. an unknown budget name).
std::vector<FinishedRun> runStudy(const study::StudySpec& spec, const RunRequest& request,
                                 const std::atomic<bool>* stop, std::ostream& progress);

// A plain-text table of the runs, for the terminal.
std::string formatSummary(const std::vector<FinishedRun>& runs);

}  // namespace gaitforge
