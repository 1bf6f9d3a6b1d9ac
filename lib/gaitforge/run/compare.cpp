#include "gaitforge/run/compare.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "gaitforge/core/atomic_file.h"
#include "gaitforge/core/error.h"
#include "gaitforge/core/results_root.h"
#include "gaitforge/core/text_file.h"
#include "gaitforge/core/thread_pool.h"
#include "gaitforge/report/best_run.h"
#include "gaitforge/report/csv_table.h"
#include "gaitforge/report/result_folders.h"
#include "gaitforge/report/statistics.h"
#include "gaitforge/run/handover.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/run/results.h"
#include "gaitforge/run/runner.h"
#include "gaitforge/sim/simulation_guard.h"  // interruptible

namespace gaitforge {

namespace {

void sortRuns(std::vector<FinishedRun>& runs, const study::StudySpec* spec = nullptr) {
  // Study order when known (phases and optimizers as written), else by name.
  auto rank = [&](const std::string& name, bool phase) -> long {
    if (spec == nullptr) return 0;
    if (phase) {
      for (std::size_t i = 0; i < spec->phases.size(); ++i)
        if (spec->phases[i].name == name) return long(i);
    } else {
      for (std::size_t i = 0; i < spec->optimizers.size(); ++i)
        if (spec->optimizers[i].name == name) return long(i);
    }
    return 0;
  };
  std::sort(runs.begin(), runs.end(), [&](const FinishedRun& x, const FinishedRun& y) {
    const BestRun& a = x.best;
    const BestRun& b = y.best;
    const auto ka = std::make_tuple(rank(a.phase, true), a.phase, rank(a.optimizer, false),
                                    a.optimizer, a.seed);
    const auto kb = std::make_tuple(rank(b.phase, true), b.phase, rank(b.optimizer, false),
                                    b.optimizer, b.seed);
    return ka < kb;
  });
}

std::string number(double x) { return fmt::format("{:.10g}", x); }

// Run folders in `out_dir` that the study no longer has (an optimizer, phase or seed removed
// since an earlier comparison there) are moved to out_dir/.stale/, so that export and plot,
// which skip folders whose name starts with a dot (report/result_folders.h), never pick them.
void moveStaleRuns(const std::string& out_dir, const std::set<std::string>& expected,
                   std::ostream& progress) {
  namespace fs = std::filesystem;
  const fs::path root(out_dir);
  std::vector<fs::path> stale;
  for (const fs::path& folder : resultFolders(root)) {
    const fs::path relative = fs::relative(folder, root);  // phase/optimizer/seed-N
    if (std::distance(relative.begin(), relative.end()) == 3 &&
        fs::exists(folder / "best.json") &&
        expected.count(folder.lexically_normal().string()) == 0)
      stale.push_back(folder);
  }
  for (const fs::path& folder : stale) {
    const fs::path target = root / ".stale" / fs::relative(folder, root);
    // Inside the results folder only (core/results_root.h): a .stale that is a link out is
    // refused, not emptied or filled.
    removeForWriting(target.string());
    renameForWriting(folder.string(), target.string());
    // The optimizer's and the phase's folders go too once empty.
    for (fs::path parent = folder.parent_path(); parent != root && fs::is_empty(parent);
         parent = parent.parent_path())
      fs::remove(parent);
    progress << fmt::format("{}: not a run of this study, moved to {}\n",
                            fs::relative(folder, root).string(), target.string())
             << std::flush;
  }
}

}  // namespace

std::vector<ComparisonTask> comparisonTasks(const study::StudySpec& spec) {
  std::vector<ComparisonTask> tasks;
  for (const auto& phase : spec.phases)
    for (const auto& optimizer : spec.optimizers)
      if (study::runsPhase(phase, optimizer.name))
        for (const std::uint64_t seed : spec.seeds) tasks.push_back({&phase, &optimizer, seed});
  return tasks;
}

void prepareComparisonFolder(const study::StudySpec& spec, const CompareRequest& request,
                             const std::vector<ComparisonTask>& tasks, std::ostream& progress) {
  progress << fmt::format("compare {}: {} runs of {} evaluations\n", spec.name, tasks.size(),
                          studyBudget(spec, request.budget))
           << std::flush;
  std::set<std::string> expected;
  for (const auto& task : tasks)
    expected.insert(std::filesystem::path(runFolder(request.out_dir, task.phase->name,
                                                    task.optimizer->name, task.seed))
                        .lexically_normal()
                        .string());
  if (request.resume) checkCheckpoints(spec, request.out_dir, request.budget, spec.seeds);
  moveStaleRuns(request.out_dir, expected, progress);
}

RunRecord runComparisonTask(const study::StudySpec& spec, const CompareRequest& request,
                            const ComparisonTask& task, const std::vector<HandoverStep>& prelude,
                            const std::atomic<bool>* stop, std::ostream& progress) {
  // Each run owns its problem (its own Simbody systems) and runs single-threaded.
  // Its hand-over chain is re-simulated as the phase is built: Ctrl-C ends it there too.
  PhaseInstance instance =
      interruptible(stop, [&] { return makePhaseInstance(*task.phase, 1, prelude); });
  RunControl control;
  control.stop = stop;
  control.resume = request.resume;
  control.log = &progress;  // one line per resumed run, before it starts
  return executeRun(spec, *task.phase, *task.optimizer, task.seed, request.budget, instance,
                    request.out_dir, prelude, control);
}

std::string comparisonProgressLine(const BestRun& done, std::size_t finished, std::size_t runs) {
  return fmt::format("[{}/{}/seed-{}] best {:.6g}  evals {}  to target {}  {:.1f} s{}"
                     "  ({}/{} runs)\n",
                     done.phase, done.optimizer, done.seed, done.fitness, done.evaluations,
                     done.evaluations_to_target ? std::to_string(*done.evaluations_to_target)
                                                : std::string("-"),
                     done.wall_seconds, done.stopped_early ? "  (stopped)" : "", finished, runs);
}

void writeComparisonTables(const study::StudySpec& spec, const CompareRequest& request,
                           const std::vector<FinishedRun>& runs) {
  const std::filesystem::path dir(request.out_dir);
  writeFileAtomically((dir / "comparison.csv").string(), comparisonCsv(runs));
  writeFileAtomically((dir / "convergence.csv").string(), convergenceCsv(runs));
  writeFileAtomically((dir / "summary.md").string(),
                      summaryMarkdown(spec, request.budget, runs));
  // Each phase's front over every run (run/front.h), where its runs have fronts.
  for (const auto& phase : spec.phases) {
    const std::filesystem::path phase_dir = dir / phase.name;
    std::vector<std::pair<std::string, std::string>> fronts;
    for (const auto& optimizer : spec.optimizers)
      if (study::runsPhase(phase, optimizer.name))
        for (const std::uint64_t seed : spec.seeds) {
          const std::filesystem::path folder(
              runFolder(request.out_dir, phase.name, optimizer.name, seed));
          if (std::filesystem::exists(folder / "front.csv"))
            fronts.push_back({std::filesystem::relative(folder, phase_dir).generic_string(),
                              (folder / "front.csv").string()});
        }
    const std::string csv = studyFrontCsv(fronts);
    if (!csv.empty()) writeFileAtomically((phase_dir / "front.csv").string(), csv);
  }
}

std::vector<FinishedRun> runComparison(const study::StudySpec& spec,
                                      const CompareRequest& request,
                                      const std::atomic<bool>* stop, std::ostream& progress) {
  const std::vector<ComparisonTask> tasks = comparisonTasks(spec);
  prepareComparisonFolder(spec, request, tasks, progress);
  std::vector<FinishedRun> runs;
  std::mutex mutex;
  HandoverBook book;
  ThreadPool pool(request.jobs);
  // Phase by phase: a phase may start where an earlier phase's runs ended.
  for (const auto& phase : spec.phases) {
    std::vector<const ComparisonTask*> phase_tasks;
    for (const auto& task : tasks)
      if (task.phase == &phase) phase_tasks.push_back(&task);
    pool.parallelFor(phase_tasks.size(), [&](std::size_t i, int) {
      const ComparisonTask& task = *phase_tasks[i];
      if (stop && stop->load()) return;
      if (request.resume) {
        std::optional<Handover> handover;
        std::optional<FinishedRun> done;
        {
          const std::lock_guard<std::mutex> lock(mutex);
          done = keptRun(spec, request.budget,
                         runFolder(request.out_dir, task.phase->name, task.optimizer->name,
                                   task.seed),
                         &handover, progress);
          if (done) {
            const BestRun& b = done->best;
            if (handover) book.add(b.phase, b.optimizer, b.seed, *handover);
            runs.push_back(std::move(*done));
            return;
          }
        }
      }
      std::vector<HandoverStep> prelude;
      {
        const std::lock_guard<std::mutex> lock(mutex);
        prelude = book.preludeFor(*task.phase, task.optimizer->name, task.seed);
      }
      const RunRecord record = runComparisonTask(spec, request, task, prelude, stop, progress);
      const std::lock_guard<std::mutex> lock(mutex);
      if (record.handover)
        book.add(task.phase->name, task.optimizer->name, task.seed, *record.handover);
      runs.push_back(finishedRunOf(record));
      progress << comparisonProgressLine(runs.back().best, runs.size(), tasks.size())
               << std::flush;
      writeComparisonTables(spec, request, runs);
    });
  }
  // Once more with every run, kept ones included (a kept run does not rewrite the tables).
  if (!runs.empty()) writeComparisonTables(spec, request, runs);
  sortRuns(runs, &spec);
  return runs;
}

std::string comparisonCsv(std::vector<FinishedRun> runs) {
  sortRuns(runs);
  std::ostringstream out;
  out << "phase,optimizer,seed,final_best,evaluations,evaluations_to_target,wall_s,failed,"
         "stopped\n";
  for (const auto& run : runs) {
    const BestRun& r = run.best;
    out << r.phase << ',' << r.optimizer << ',' << r.seed << ',' << number(r.fitness) << ','
        << r.evaluations << ','
        << (r.evaluations_to_target ? std::to_string(*r.evaluations_to_target) : "") << ','
        << number(r.wall_seconds) << ',' << r.failed_evaluations << ','
        << (r.stopped_early ? 1 : 0) << '\n';
  }
  return out.str();
}

std::string convergenceCsv(std::vector<FinishedRun> runs) {
  sortRuns(runs);
  std::ostringstream out;
  out << "phase,optimizer,seed,evaluations,best_so_far\n";
  for (const auto& run : runs) {
    const BestRun& r = run.best;
    for (const auto& [evaluations, best] : run.improvements)
      out << r.phase << ',' << r.optimizer << ',' << r.seed << ',' << evaluations << ','
          << number(best) << '\n';
    // The final point, so every curve reaches the run's end on the evaluation axis.
    if (!run.improvements.empty() && run.improvements.back().first != r.evaluations)
      out << r.phase << ',' << r.optimizer << ',' << r.seed << ',' << r.evaluations << ','
          << number(run.improvements.back().second) << '\n';
  }
  return out.str();
}

std::string summaryMarkdown(const study::StudySpec& spec, const std::string& budget,
                            std::vector<FinishedRun> runs) {
  sortRuns(runs, &spec);
  std::ostringstream out;
  const auto budget_it = spec.budgets.find(budget);
  out << "# Comparison: " << spec.name << "\n\n"
      << "Budget `" << budget << "`: "
      << (budget_it != spec.budgets.end() ? std::to_string(budget_it->second) : "?")
      << " evaluations per run; fitness is maximized. ";
  if (spec.target_fitness)
    out << "Target fitness " << number(*spec.target_fitness) << ". ";
  out << "IQR = first to third quartile of the final best. aRT = evaluations spent over all "
         "runs (a successful run counted up to the target) / successful runs (COCO's average "
         "running time); to target = the median evaluations of the successful runs. p = "
         "two-sided Wilcoxon rank-sum p-value of the final best against the reference "
         "optimizer. Median CoT: the bests' cost of transport from their recorded runs "
         "(cot_positive, over the whole run; a front's scored_cot_positive stops at a fall). "
         "Front hypervolume (runs whose evaluations have objectives, run/front.h): "
         "the area the run's non-dominated evaluations dominate above the reference point "
         "where every objective scores as a failed evaluation; a run without a front (no "
         "feasible evaluation) counts 0.\n";
  for (const auto& phase : spec.phases) {
    // The study's reference, or the first optimizer of a phase the reference does not run.
    std::string reference = spec.reference;
    if (!study::runsPhase(phase, reference)) {
      reference.clear();
      for (const auto& o : spec.optimizers)
        if (reference.empty() && study::runsPhase(phase, o.name)) reference = o.name;
    }
    // A value of each finished run of `optimizer` on this phase, where `of` gives one.
    auto perRun = [&](const std::string& optimizer,
                      const std::function<std::optional<double>(const BestRun&)>& of) {
      std::vector<double> v;
      for (const auto& run : runs) {
        const BestRun& r = run.best;
        if (r.phase != phase.name || r.optimizer != optimizer || r.stopped_early) continue;
        if (const std::optional<double> x = of(r)) v.push_back(*x);
      }
      return v;
    };
    const std::vector<double> reference_finals =
        perRun(reference, [](const BestRun& r) { return std::optional<double>(r.fitness); });
    // Gaits judged by the touchdown trot rule (report/touchdown_gait.h) get a column: how many
    // of an optimizer's best runs are trots by it; gaits of other bodies or patterns, by their
    // pattern's rule (td_pattern); gaits that travel, their bests' median cost of transport
    // (positive work; phase/phase.h).
    bool by_trot = false;
    for (const auto& run : runs)
      if (run.best.phase == phase.name && run.best.metric("td_trot")) by_trot = true;
    const char* rule_metric = by_trot ? "td_trot" : "td_pattern";
    auto trotRule = [&](const BestRun& r) -> std::optional<bool> {
      const std::optional<double> v = r.metric(rule_metric);
      return v ? std::optional<bool>(*v == 1.0) : std::nullopt;
    };
    // Runs with a front (run/front.h): its hypervolume's median and IQR, and the rank-sum p
    // against the reference optimizer's.
    bool judged = false, travels = false, fronts = false;
    for (const auto& run : runs) {
      if (run.best.phase != phase.name) continue;
      if (trotRule(run.best)) judged = true;
      if (run.best.metric("cot_positive")) travels = true;
      if (run.best.metric("front_hypervolume")) fronts = true;
    }
    // In a phase whose runs have fronts, a run without one (no feasible evaluation, under a
    // constraint) dominates nothing: 0, not left out, which would flatter its optimizer.
    auto hypervolumes = [&](const std::string& optimizer) {
      return perRun(optimizer, [&](const BestRun& r) {
        return std::optional<double>(r.metric("front_hypervolume").value_or(0.0));
      });
    };
    const std::vector<double> reference_hypervolumes = hypervolumes(reference);
    out << "\n## Phase `" << phase.name << "` (" << phase.model << ", " << phase.cost
        << ")\n\n"
        << "| optimizer | runs | median | IQR | best | worst | success | aRT | to target | p vs "
        << reference << " | failed evals | mean wall s |"
        << (judged ? (by_trot ? " trots by touchdowns |" : " keep their pattern by touchdowns |")
                   : "")
        << (travels ? " median CoT |" : "")
        << (fronts ? " front hypervolume (median, IQR) | hypervolume p vs " + reference + " |"
                   : "")
        << "\n|---|---|---|---|---|---|---|---|---|---|---|---|" << (judged ? "---|" : "")
        << (travels ? "---|" : "") << (fronts ? "---|---|" : "") << "\n";
    for (const auto& optimizer : spec.optimizers) {
      if (!study::runsPhase(phase, optimizer.name)) continue;
      std::vector<double> v;
      std::vector<long> used;
      std::vector<double> to_target;
      std::vector<bool> success;
      long failed = 0;
      double wall = 0.0;
      int trots = 0;
      std::vector<double> cots;
      for (const auto& run : runs) {
        const BestRun& r = run.best;
        if (r.phase != phase.name || r.optimizer != optimizer.name || r.stopped_early) continue;
        v.push_back(r.fitness);
        if (trotRule(r).value_or(false)) ++trots;
        if (const std::optional<double> cot = r.metric("cot_positive")) cots.push_back(*cot);
        const bool ok = r.evaluations_to_target.has_value();
        success.push_back(ok);
        used.push_back(ok ? *r.evaluations_to_target : r.evaluations);
        if (ok) to_target.push_back(static_cast<double>(*r.evaluations_to_target));
        failed += r.failed_evaluations;
        wall += r.wall_seconds;
      }
      if (v.empty()) {
        out << "| " << optimizer.name << " | 0 | | | | | | | | | | |" << (judged ? " |" : "")
            << (travels ? " |" : "") << (fronts ? " | |" : "") << "\n";
        continue;
      }
      const Quartiles q = quartiles(v);
      const double best = *std::max_element(v.begin(), v.end());
      const double worst = *std::min_element(v.begin(), v.end());
      std::string success_text = "-", art_text = "-", to_target_text = "-";
      if (spec.target_fitness) {
        success_text = fmt::format("{:.0f} %", 100.0 * successRate(success));
        const double art = expectedRunningTime(used, success);
        art_text = std::isfinite(art) ? fmt::format("{:.0f}", art) : "∞";
        if (!to_target.empty()) to_target_text = fmt::format("{:.0f}", quartiles(to_target).median);
      }
      const std::string p_text =
          optimizer.name == reference || reference_finals.empty()
              ? "-"
              : fmt::format("{:.3g}", wilcoxonRankSumPValue(v, reference_finals));
      out << fmt::format("| {} | {} | {:.6g} | {:.6g} – {:.6g} | {:.6g} | {:.6g} | {} | {} | {} "
                         "| {} | {} | {:.1f} |",
                         optimizer.name, v.size(), q.median, q.q1, q.q3, best, worst,
                         success_text, art_text, to_target_text, p_text, failed,
                         wall / double(v.size()))
          << (judged ? fmt::format(" {} of {} |", trots, v.size()) : "")
          << (travels ? (cots.empty() ? std::string(" - |")
                                      : fmt::format(" {:.3g} |", quartiles(cots).median))
                      : "");
      if (fronts) {
        const std::vector<double> hv = hypervolumes(optimizer.name);
        if (hv.empty()) {
          out << " - | - |";
        } else {
          const Quartiles h = quartiles(hv);
          out << fmt::format(" {:.4g} ({:.4g} – {:.4g}) | {} |", h.median, h.q1, h.q3,
                             optimizer.name == reference || reference_hypervolumes.empty()
                                 ? std::string("-")
                                 : fmt::format("{:.3g}", wilcoxonRankSumPValue(
                                                             hv, reference_hypervolumes)));
        }
      }
      out << "\n";
    }
  }
  return out.str();
}

}  // namespace gaitforge
