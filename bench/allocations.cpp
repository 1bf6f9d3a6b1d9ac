// Heap allocations per evaluation and per integrator step of a study's first phase, for one
// gene vector (a best.json's genes): counts every operator new while the phase runs the genes
// as an optimizer's evaluation does (no recorder), after one warm-up run.
//
//   build/bin/bench_allocations STUDY BEST_JSON
//
// Figures, not a test: record them in doc/performance.md. The count includes Simbody's own
// allocations inside realize and the integrator, which gaitforge cannot change.
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "gaitforge/run/handover.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/run/stored_run.h"
#include "gaitforge/study/parser.h"

namespace {
std::atomic<long> g_allocations{0};

void* counted(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return counted(n); }
void* operator new[](std::size_t n) { return counted(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace gaitforge;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s STUDY BEST_JSON\n", argv[0]);
    return 2;
  }
  const auto spec = study::parseStudyFile(argv[1], catalog());
  const study::PhaseSpec& phase = spec.phases.front();
  const std::vector<double> genes = bestGenes(argv[2], phase.genes);

  const std::vector<HandoverStep> prelude =
      phase.start_file.empty() ? std::vector<HandoverStep>{}
                               : readHandoverFile(phase.start_file).steps;
  const std::unique_ptr<Phase> p = phaseFactory(phase, prelude)();
  p->run(genes, nullptr);  // warm-up: caches sized once
  std::printf("study %s, phase %s, genes of %s\n", spec.name.c_str(), phase.name.c_str(), argv[2]);
  for (int k = 0; k < 3; ++k) {
    const long before = g_allocations;
    const PhaseOutcome outcome = p->run(genes, nullptr);
    const long count = g_allocations - before;
    std::printf("fitness %.6f  steps %ld  allocations %ld  per step %.2f\n",
                outcome.evaluation.fitness, outcome.status.steps, count,
                static_cast<double>(count) / std::max(1L, outcome.status.steps));
  }
}
