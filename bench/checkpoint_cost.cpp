// What a checkpoint costs (run/checkpoint.h), apart from any simulation: an optimizer run on
// an analytic problem of the trot's size (40 genes, 3000 evaluations) with no checkpoint, with
// a journal written, and resumed from the finished journal (every evaluation replayed). The
// analytic function costs microseconds, so the differences are the journal's writing and
// reading and the optimizer's own arithmetic; against a trot evaluation (about 75 ms each,
// doc/performance.md) they are what a run pays for its checkpoints and a resume for its
// replay. Medians of REPEATS runs, side by side.
//
//   build/bin/bench_checkpoint_cost [OPTIMIZER] [REPEATS]     (default: ga 5)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "gaitforge/opt/analytic.h"
#include "gaitforge/run/checkpoint.h"
#include "gaitforge/run/registry.h"

using namespace gaitforge;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const std::string name = argc > 1 ? argv[1] : "ga";
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
  const study::OptimizerInfo* info = nullptr;
  for (const auto& o : catalog().optimizers)
    if (o.name == name) info = &o;
  if (info == nullptr) {
    std::fprintf(stderr, "unknown optimizer %s\n", name.c_str());
    return 2;
  }
  study::OptimizerSpec spec;
  spec.name = spec.algorithm = name;
  spec.settings = info->settings.defaults();
  if (name == "ga") spec.settings.numbers["generations"] = 0;

  const std::filesystem::path journal =
      std::filesystem::temp_directory_path() / "gaitforge-checkpoint-cost.journal";
  const CheckpointIdentity identity = {{"bench", "1"}};
  RunOptions options;
  options.budget = 3000;
  options.seed = 1;

  std::vector<double> plain, journaled, resumed;
  long evaluations = 0;
  for (int r = 0; r < repeats; ++r) {
    auto timed = [&](auto&& body) {
      const auto start = std::chrono::steady_clock::now();
      body();
      return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
          .count();
    };
    plain.push_back(timed([&] {
      AnalyticProblem problem("rastrigin", 40, -5.12, 5.12);
      evaluations = makeOptimizer(spec)->run(problem, options).evaluations;
    }));
    journaled.push_back(timed([&] {
      AnalyticProblem problem("rastrigin", 40, -5.12, 5.12);
      CheckpointedProblem checkpoint(problem, journal.string(), identity, false, nullptr);
      makeOptimizer(spec)->run(checkpoint, options);
    }));
    resumed.push_back(timed([&] {
      AnalyticProblem problem("rastrigin", 40, -5.12, 5.12);
      CheckpointedProblem checkpoint(problem, journal.string(), identity, true, nullptr);
      makeOptimizer(spec)->run(checkpoint, options);
      if (checkpoint.replayedEvaluations() != evaluations) std::fprintf(stderr, "not replayed\n");
    }));
  }
  const auto bytes = std::filesystem::file_size(journal);
  std::filesystem::remove(journal);
  std::printf("%s, 40 genes, %ld evaluations, median of %d:\n", name.c_str(), evaluations,
              repeats);
  std::printf("  no checkpoint        %8.1f ms\n", median(plain));
  std::printf("  journal written      %8.1f ms  (+%.1f us per evaluation)\n", median(journaled),
              1e3 * (median(journaled) - median(plain)) / static_cast<double>(evaluations));
  std::printf("  resumed, all replayed %7.1f ms\n", median(resumed));
  std::printf("  journal size         %8.0f kB  (%.0f bytes per evaluation)\n", bytes / 1e3,
              static_cast<double>(bytes) / static_cast<double>(evaluations));
  return 0;
}
