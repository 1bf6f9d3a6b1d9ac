#include "gaitforge/run/runner.h"

#include <chrono>
#include <filesystem>
#include <optional>
#include <fmt/format.h>

#include "gaitforge/core/error.h"
#include "gaitforge/core/results_root.h"
#include "gaitforge/core/text_file.h"
#include "gaitforge/report/csv_table.h"
#include "gaitforge/opt/tracked_problem.h"
#include "gaitforge/run/distributed_run.h"
#include "gaitforge/run/phase_problem.h"
#include "gaitforge/sim/simulation_guard.h"  // interruptible

namespace gaitforge {

namespace {

std::string progressLine(const std::string& label, const GenerationRecord& g, long budget) {
  const double rate = g.wall_seconds > 0 ? g.evaluations / g.wall_seconds : 0.0;
  const double left = rate > 0 ? std::max(0L, budget - g.evaluations) / rate : 0.0;
  return fmt::format("{} gen {:3d}  evals {:6d}  best {:.4f}  mean {:.4f}  {:7.1f} evals/s"
                     "  at most {:.0f} s left\n",
                     label, g.generation, g.evaluations, g.best_so_far, g.mean, rate, left);
}

}  // namespace

long studyBudget(const study::StudySpec& spec, const std::string& name) {
  const auto it = spec.budgets.find(name);
  GF_CHECK(it != spec.budgets.end(), "study has no budget '" << name << "'");
  return it->second;
}

CheckpointIdentity checkpointIdentity(const study::StudySpec& spec, const std::string& phase,
                                      const std::string& optimizer, std::uint64_t seed,
                                      const std::string& budget_name) {
  return {{"study", fingerprint(spec.source)},
          {"phase", phase},
          {"optimizer", optimizer},
          {"seed", std::to_string(seed)},
          {"budget", budget_name + " " + std::to_string(studyBudget(spec, budget_name))},
          {"program", programFingerprint()}};
}

void checkCheckpoints(const study::StudySpec& spec, const std::string& out_dir,
                      const std::string& budget_name,
                      const std::vector<std::uint64_t>& seeds) {
  namespace fs = std::filesystem;
  for (const auto& phase : spec.phases)
    for (const auto& optimizer : spec.optimizers) {
      if (!study::runsPhase(phase, optimizer.name)) continue;
      for (const std::uint64_t seed : seeds) {
        const fs::path path =
            fs::path(runFolder(out_dir, phase.name, optimizer.name, seed)) / kCheckpointFile;
        if (!fs::exists(path)) continue;
        const JournalContents journal = readJournal(path.string(), /*header_only=*/true);
        if (journal.valid_bytes == 0) continue;  // a torn header: that run starts over
        refuseForeignJournal(path.string(), journal,
                             checkpointIdentity(spec, phase.name, optimizer.name, seed,
                                                budget_name));
      }
    }
}

FinishedRun readRunFolder(const std::string& folder, std::optional<Handover>* handover) {
  namespace fs = std::filesystem;
  const fs::path dir(folder);
  FinishedRun run{readBestRun((dir / "best.json").string()),
                  readImprovementsCsv((dir / "improvements.csv").string())};
  const BestRun& best = run.best;
  // The tables must agree with best.json: a table cut at a row boundary still parses.
  if (run.improvements.empty() || run.improvements.back().second != best.fitness ||
      run.improvements.back().first > best.evaluations)
    throw Error("improvements.csv does not end at best.json's fitness");
  const CsvTable history = readCsvFile((dir / "history.csv").string());
  if (static_cast<long>(history.rows.size()) != best.generations)
    throw Error("history.csv has " + std::to_string(history.rows.size()) +
                " generations, best.json says " + std::to_string(best.generations));
  if (fs::exists(dir / "handover.json"))
    *handover = readHandoverFile((dir / "handover.json").string());
  return run;
}

std::optional<FinishedRun> keptRun(const study::StudySpec& spec, const std::string& budget,
                                   const std::string& folder, std::optional<Handover>* handover,
                                   std::ostream& log) {
  namespace fs = std::filesystem;
  const fs::path dir(folder);
  // A checkpoint means the run has not finished (or finished just before it was removed):
  // resuming it replays its journal and rewrites the same files.
  if (!fs::exists(dir / "best.json") || fs::exists(dir / kCheckpointFile)) return std::nullopt;
  try {
    for (const char* file : {"improvements.csv", "history.csv", "study.toml"})
      if (!fs::exists(dir / file)) throw Error(std::string(file) + " is missing");
    if (readTextFile((dir / "study.toml").string()) != spec.source) return std::nullopt;
    const BestRun best = readBestRun((dir / "best.json").string());
    if (best.budget != budget || best.stopped_early) return std::nullopt;
    FinishedRun run = readRunFolder(folder, handover);
    log << fmt::format("[{}/{}/seed-{}] kept from an earlier run\n", best.phase, best.optimizer,
                       best.seed)
        << std::flush;
    return run;
  } catch (const Error& e) {
    log << fmt::format("{}: redone: the earlier run's files are damaged ({})\n", folder,
                       e.what())
        << std::flush;
    return std::nullopt;
  }
}

RunRecord executeRun(const study::StudySpec& spec, const study::PhaseSpec& phase,
                     const study::OptimizerSpec& optimizer_spec, std::uint64_t seed,
                     const std::string& budget_name, PhaseInstance& instance,
                     const std::string& out_dir, const std::vector<HandoverStep>& prelude,
                     const RunControl& control) {
  namespace fs = std::filesystem;
  const std::string folder = runFolder(out_dir, phase.name, optimizer_spec.name, seed);
  const fs::path journal_path = fs::path(folder) / kCheckpointFile;
  const bool continuing = control.resume && fs::exists(journal_path);
  // A run that starts over first takes away the old run's mark of completion, so that a kill
  // now cannot leave the old best.json beside the new checkpoint.
  if (!continuing) removeForWriting((fs::path(folder) / "best.json").string());

  CheckpointIdentity identity =
      checkpointIdentity(spec, phase.name, optimizer_spec.name, seed, budget_name);
  Handover chain;
  chain.steps = prelude;
  identity.emplace_back("prelude", fingerprint(handoverJson(chain).dump()));
  CheckpointedProblem checkpoint(*instance.problem, journal_path.string(), identity,
                                 control.resume, control.stop);
  if (control.log && checkpoint.journaledEvaluations() > 0)
    *control.log << fmt::format("[{}/{}/seed-{}] resuming: {} evaluations replayed from {}\n",
                                phase.name, optimizer_spec.name, seed,
                                checkpoint.journaledEvaluations(), journal_path.string())
                 << std::flush;

  auto optimizer = makeOptimizer(optimizer_spec);
  TrackedProblem tracked(checkpoint, spec.target_fitness);
  RunOptions options;
  options.budget = studyBudget(spec, budget_name);
  options.seed = seed;
  options.stop = control.stop;
  options.on_generation = [&](const GenerationRecord& g) {
    // Replayed generations are history, not progress.
    if (control.on_generation && g.evaluations > checkpoint.replayedEvaluations())
      control.on_generation(g);
  };

  RunRecord record;
  record.study = spec.name;
  record.phase = phase.name;
  record.optimizer = optimizer_spec.name;
  record.budget = budget_name;
  record.seed = seed;
  record.genes = phase.genes;
  record.target = spec.target_fitness;
  // Ctrl-C also ends the evaluations in flight; the best's recording below runs to its end.
  if (instance.simulated) instance.simulated->setStop(control.stop);
  const auto start = std::chrono::steady_clock::now();
  record.result = optimizer->run(tracked, options);
  // A run that reached its budget while Ctrl-C was ending its evaluations has failures that
  // are no outcome of their genes: it counts as stopped, keeps its checkpoint, and a resume
  // redoes the cut evaluations (seen as a kept run with 6 failed evaluations otherwise).
  if (control.stop && control.stop->load()) record.result.stopped = true;
  record.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  record.evaluations_to_target = tracked.evaluationsToTarget();
  record.improvements = tracked.improvements();

  std::string timeseries;
  record.simulated = instance.simulated != nullptr;
  if (record.simulated) {
    // The best individual again, this time with every channel recorded.
    Phase& replayed = instance.simulated->phase(0);
    Recorder recorder(replayed.prepare(record.result.best_genes));
    record.replay = replayed.run(record.result.best_genes, &recorder);
    timeseries = recorder.toCsv();
    if (record.replay.final_state)
      record.handover =
          handoverAfter(prelude, phase, record.result.best_genes, *record.replay.final_state);
  } else {
    record.replay.evaluation = {record.result.best_fitness, false};
    record.replay.metrics = {{"f", -record.result.best_fitness}};
  }
  // The front of a problem with objectives, its points run again for their figures.
  const std::vector<FrontPoint> front = tracked.front();
  if (!front.empty()) {
    record.front = frontRows(instance.simulated, front);
    record.replay.metrics.push_back({"front_points", static_cast<double>(front.size())});
    if (const auto hv = frontHypervolume(front, tracked.failureFitness()))
      record.replay.metrics.push_back({"front_hypervolume", *hv});
  }
  writeRunFolder(folder, record, timeseries, spec.source);
  // A stopped run keeps its checkpoint, to be resumed.
  if (!record.result.stopped) checkpoint.discard();
  return record;
}

void HandoverBook::add(const std::string& phase, const std::string& optimizer,
                       std::uint64_t seed, const Handover& handover) {
  handovers_[{phase, optimizer, seed}] = handover;
}

std::vector<HandoverStep> HandoverBook::preludeFor(const study::PhaseSpec& phase,
                                                   const std::string& optimizer,
                                                   std::uint64_t seed) const {
  if (!phase.start_file.empty()) return readHandoverFile(phase.start_file).steps;
  if (phase.start_from.empty()) return {};
  const std::string& source = phase.start_optimizer.empty() ? optimizer : phase.start_optimizer;
  const auto it = handovers_.find({phase.start_from, source, seed});
  GF_CHECK(it != handovers_.end(), "phase '" << phase.name << "' starts from phase '"
                                             << phase.start_from << "' (" << source
                                             << ", seed " << seed
                                             << "), which left no final state");
  return it->second.steps;
}

std::vector<FinishedRun> runStudy(const study::StudySpec& spec, const RunRequest& request,
                                 const std::atomic<bool>* stop, std::ostream& progress) {
  const long budget = studyBudget(spec, request.budget);
  const std::vector<std::uint64_t> seeds =
      request.seed ? std::vector<std::uint64_t>{*request.seed} : spec.seeds;

  if (request.resume) checkCheckpoints(spec, request.out_dir, request.budget, seeds);

  std::vector<FinishedRun> runs;
  HandoverBook book;
  for (const auto& phase_spec : spec.phases) {
    // A phase that starts from another's runs needs its own problem per optimizer and seed;
    // any other phase shares one across its runs.
    std::optional<PhaseInstance> shared;
    std::vector<HandoverStep> shared_prelude;
    if (phase_spec.start_from.empty()) {
      shared_prelude = book.preludeFor(phase_spec, "", 0);
      // Under MPI each batch is split over the job's ranks (run/distributed_run.h).
      // The hand-over chain is re-simulated as the phase is built: Ctrl-C ends it there too.
      shared = spreadOverRanks(interruptible(stop, [&] {
                                 return makePhaseInstance(phase_spec, request.threads,
                                                          shared_prelude);
                               }),
                               phase_spec, shared_prelude);
    }
    for (const auto& optimizer_spec : spec.optimizers) {
      if (!study::runsPhase(phase_spec, optimizer_spec.name)) continue;
      for (const std::uint64_t seed : seeds) {
        if (stop && stop->load()) return runs;
        if (request.resume) {
          std::optional<Handover> handover;
          std::optional<FinishedRun> kept =
              keptRun(spec, request.budget,
                      runFolder(request.out_dir, phase_spec.name, optimizer_spec.name, seed),
                      &handover, progress);
          if (kept) {
            if (handover) book.add(phase_spec.name, optimizer_spec.name, seed, *handover);
            runs.push_back(std::move(*kept));
            continue;
          }
        }
        std::optional<PhaseInstance> own;
        std::vector<HandoverStep> prelude = shared_prelude;
        if (!shared) {
          prelude = book.preludeFor(phase_spec, optimizer_spec.name, seed);
          own = spreadOverRanks(interruptible(stop, [&] {
                                  return makePhaseInstance(phase_spec, request.threads, prelude);
                                }),
                                phase_spec, prelude);
        }
        PhaseInstance& instance = shared ? *shared : *own;
        const std::string label =
            fmt::format("[{}/{}/seed-{}]", phase_spec.name, optimizer_spec.name, seed);
        RunControl control;
        control.stop = stop;
        control.log = &progress;
        control.resume = request.resume;
        control.on_generation = [&](const GenerationRecord& g) {
          progress << progressLine(label, g, budget) << std::flush;
        };
        const RunRecord record = executeRun(spec, phase_spec, optimizer_spec, seed,
                                            request.budget, instance, request.out_dir, prelude,
                                            control);
        if (record.handover) book.add(phase_spec.name, optimizer_spec.name, seed, *record.handover);
        runs.push_back(finishedRunOf(record));
      }
    }
  }
  return runs;
}

std::string formatSummary(const std::vector<FinishedRun>& runs) {
  std::string out = fmt::format("{:<16} {:<12} {:>6} {:>12} {:>8} {:>7} {:>5} {:>9}\n", "phase",
                                "optimizer", "seed", "best", "evals", "failed", "gens", "wall_s");
  for (const auto& run : runs) {
    const BestRun& r = run.best;
    out += fmt::format("{:<16} {:<12} {:>6} {:>12.6f} {:>8} {:>7} {:>5} {:>9.1f}{}\n", r.phase,
                       r.optimizer, r.seed, r.fitness, r.evaluations, r.failed_evaluations,
                       r.generations, r.wall_seconds, r.stopped_early ? "  (stopped)" : "");
  }
  return out;
}

}  // namespace gaitforge
