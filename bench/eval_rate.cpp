// Evaluations per second of a study's first phase on 1 and 2 threads. A phase that starts from
// a hand-over file (start_file) starts there, as in a run.
//
//   build/bin/bench_eval_rate [STUDY] [--batch N] [--repeats R]
//
// A fixed batch of N random individuals (seed 1, the GA's initial-population grid) is
// evaluated R times per thread count, the thread counts alternating so both see the same
// machine load; the median rate of each and their ratio are printed. Figures, not a test:
// record them in doc/performance.md with the machine.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "gaitforge/core/rng.h"
#include "gaitforge/opt/ga.h"
#include "gaitforge/report/statistics.h"
#include "gaitforge/run/handover.h"
#include "gaitforge/run/phase_problem.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/study/parser.h"

using namespace gaitforge;

int main(int argc, char** argv) {
  std::string study_path = "studies/thesis/ch2_two_link.toml";
  int batch_size = 100, repeats = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--batch" && i + 1 < argc) batch_size = std::atoi(argv[++i]);
    else if (arg == "--repeats" && i + 1 < argc) repeats = std::atoi(argv[++i]);
    else study_path = arg;
  }
  const auto spec = study::parseStudyFile(study_path, catalog());
  const auto& phase = spec.phases.front();

  Rng rng(1);
  std::vector<std::vector<double>> batch;
  for (const auto& encoded : ga::initialPopulation(batch_size, phase.genes.size(), rng))
    batch.push_back(decodeGenes(phase.genes, encoded));

  const std::vector<HandoverStep> prelude =
      phase.start_file.empty() ? std::vector<HandoverStep>{} : readHandoverFile(phase.start_file).steps;
  const std::vector<int> thread_counts = {1, 2};
  std::vector<std::unique_ptr<PhaseProblem>> problems;
  for (int t : thread_counts)
    problems.push_back(
        std::make_unique<PhaseProblem>(phase.genes, phaseFactory(phase, prelude), t));

  std::vector<std::vector<double>> rates(thread_counts.size());
  for (int r = 0; r < repeats; ++r) {
    for (std::size_t k = 0; k < thread_counts.size(); ++k) {
      const auto start = std::chrono::steady_clock::now();
      const auto results = problems[k]->evaluate(batch);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      rates[k].push_back(results.size() / seconds);
    }
  }
  std::printf("study %s, phase %s, batch %d, %d repeats (median)\n", spec.name.c_str(),
              phase.name.c_str(), batch_size, repeats);
  for (std::size_t k = 0; k < thread_counts.size(); ++k) {
    const double rate = median(rates[k]);
    std::printf("threads %d: %8.1f evaluations/s  (%.1f ms per evaluation per thread)\n",
                thread_counts[k], rate, 1000.0 * thread_counts[k] / rate);
  }
  std::printf("speed-up 2 threads / 1 thread: %.2f\n", median(rates[1]) / median(rates[0]));
  return 0;
}
