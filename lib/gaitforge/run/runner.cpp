#include "gaitforge/run/runner.h"

#include <chrono>
#include <optional>
#include <fmt/format.h>

#include "gaitforge/core/error.h"
#include "gaitforge/opt/tracked_problem.h"
#include "gaitforge/run/phase_problem.h"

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

RunRecord executeRun(const study::StudySpec& spec, const study::PhaseSpec& phase,
                     const study::OptimizerSpec& optimizer_spec, std::uint64_t seed,
                     const std::string& budget_name, PhaseInstance& instance,
                     const std::string& out_dir, const std::atomic<bool>* stop,
                     const std::function<void(const GenerationRecord&)>& on_generation,
                     const std::vector<HandoverStep>& prelude) {
  auto optimizer = makeOptimizer(optimizer_spec);
  TrackedProblem tracked(*instance.problem, spec.target_fitness);
  RunOptions options;
  options.budget = studyBudget(spec, budget_name);
  options.seed = seed;
  options.stop = stop;
  options.on_generation = on_generation;

  RunRecord record;
  record.study = spec.name;
  record.phase = phase.name;
  record.optimizer = optimizer_spec.name;
  record.budget = budget_name;
  record.seed = seed;
  record.genes = phase.genes;
  record.target = spec.target_fitness;
  // Ctrl-C also ends the evaluations in flight; the best's recording below runs to its end.
  if (instance.simulated) instance.simulated->setStop(stop);
  const auto start = std::chrono::steady_clock::now();
  record.result = optimizer->run(tracked, options);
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
  writeRunFolder(runFolder(out_dir, phase.name, optimizer_spec.name, seed), record, timeseries,
                 spec.source);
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

  std::vector<FinishedRun> runs;
  HandoverBook book;
  for (const auto& phase_spec : spec.phases) {
    // A phase that starts from another's runs needs its own problem per optimizer and seed;
    // any other phase shares one across its runs.
    std::optional<PhaseInstance> shared;
    std::vector<HandoverStep> shared_prelude;
    if (phase_spec.start_from.empty()) {
      shared_prelude = book.preludeFor(phase_spec, "", 0);
      shared = makePhaseInstance(phase_spec, request.threads, shared_prelude);
    }
    for (const auto& optimizer_spec : spec.optimizers) {
      if (!study::runsPhase(phase_spec, optimizer_spec.name)) continue;
      for (const std::uint64_t seed : seeds) {
        if (stop && stop->load()) return runs;
        std::optional<PhaseInstance> own;
        std::vector<HandoverStep> prelude = shared_prelude;
        if (!shared) {
          prelude = book.preludeFor(phase_spec, optimizer_spec.name, seed);
          own = makePhaseInstance(phase_spec, request.threads, prelude);
        }
        PhaseInstance& instance = shared ? *shared : *own;
        const std::string label =
            fmt::format("[{}/{}/seed-{}]", phase_spec.name, optimizer_spec.name, seed);
        const RunRecord record = executeRun(
            spec, phase_spec, optimizer_spec, seed, request.budget, instance, request.out_dir,
            stop,
            [&](const GenerationRecord& g) {
              progress << progressLine(label, g, budget) << std::flush;
            },
            prelude);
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
