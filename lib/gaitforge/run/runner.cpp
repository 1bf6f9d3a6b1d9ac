#include "gaitforge/run/runner.h"

#include <chrono>
#include <fmt/format.h>

#include "gaitforge/core/error.h"
#include "gaitforge/run/phase_problem.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/run/results.h"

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

std::vector<RunSummary> runStudy(const study::StudySpec& spec, const RunRequest& request,
                                 const std::atomic<bool>* stop, std::ostream& progress) {
  const auto budget_it = spec.budgets.find(request.budget);
  GF_CHECK(budget_it != spec.budgets.end(), "study has no budget '" << request.budget << "'");
  const long budget = budget_it->second;
  const std::vector<std::uint64_t> seeds =
      request.seed ? std::vector<std::uint64_t>{*request.seed} : spec.seeds;

  std::vector<RunSummary> runs;
  for (const auto& phase_spec : spec.phases) {
    PhaseProblem problem(phase_spec.genes, phaseFactory(phase_spec), request.threads);
    for (const auto& optimizer_spec : spec.optimizers) {
      for (const std::uint64_t seed : seeds) {
        if (stop && stop->load()) return runs;
        const std::string label =
            fmt::format("[{}/{}/seed-{}]", phase_spec.name, optimizer_spec.name, seed);
        auto optimizer = makeOptimizer(optimizer_spec);
        RunOptions options;
        options.budget = budget;
        options.seed = seed;
        options.stop = stop;
        options.on_generation = [&](const GenerationRecord& g) {
          progress << progressLine(label, g, budget) << std::flush;
        };
        const auto start = std::chrono::steady_clock::now();
        RunRecord record;
        record.study = spec.name;
        record.phase = phase_spec.name;
        record.optimizer = optimizer_spec.name;
        record.budget = request.budget;
        record.seed = seed;
        record.genes = phase_spec.genes;
        record.result = optimizer->run(problem, options);
        record.wall_seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

        // The best individual again, this time with every channel recorded.
        Phase& phase = problem.phase(0);
        Recorder recorder(phase.mechanism());
        record.replay = phase.run(record.result.best_genes, &recorder);

        const std::string folder = runFolder(request.out_dir, phase_spec.name,
                                             optimizer_spec.name, seed);
        writeRunFolder(folder, record, recorder.toCsv(), spec.source);
        runs.push_back({phase_spec.name, optimizer_spec.name, seed, record.result.best_fitness,
                        record.result.evaluations, record.result.failed_evaluations,
                        static_cast<int>(record.result.history.size()), record.wall_seconds,
                        record.result.stopped, folder});
      }
    }
  }
  return runs;
}

std::string formatSummary(const std::vector<RunSummary>& runs) {
  std::string out = fmt::format("{:<16} {:<12} {:>6} {:>12} {:>8} {:>7} {:>5} {:>9}\n", "phase",
                                "optimizer", "seed", "best", "evals", "failed", "gens", "wall_s");
  for (const auto& r : runs)
    out += fmt::format("{:<16} {:<12} {:>6} {:>12.6f} {:>8} {:>7} {:>5} {:>9.1f}{}\n", r.phase,
                       r.optimizer, r.seed, r.best_fitness, r.evaluations, r.failed,
                       r.generations, r.wall_seconds, r.stopped ? "  (stopped)" : "");
  return out;
}

}  // namespace gaitforge
