// What one evaluation costs on each model at the settings its study ran with: the stored best
// genes of each study, simulated as an optimizer evaluates them (no recorder, early
// termination on), R times. Prints the median wall time, the integrator's steps (accepted and
// rejected by its error test) and the realizations per evaluation: Simbody's count of
// Acceleration-stage realizations over the whole evaluation, and those of its main simulation's
// integrator (its stages and retries), also per accepted step. The difference is what else
// realized the system: the observers and costs, and the replays a phase scores beside its main
// run (a mirrored or backward replay simulates again, and its steps are not among the main
// run's).
//
//   build/bin/bench_model_costs [--repeats R] SOURCE...
//
// A SOURCE is a run folder or a handover.json file (lib/gaitforge/run/stored_run.h). Without
// sources it takes every tests/data/regression/*.handover.json of the checkout it was built
// from. Figures, not a test: record them in doc/performance.md with the machine.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <Simbody.h>

#include "gaitforge/report/statistics.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/run/stored_run.h"

using namespace gaitforge;

namespace {


std::vector<std::string> regressionHandovers() {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(fs::path(GAITFORGE_SOURCE_DIR) / "tests" /
                                                  "data" / "regression")) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 14 && name.substr(name.size() - 14) == ".handover.json")
      files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

int main(int argc, char** argv) try {
  int repeats = 5;
  std::vector<std::string> sources;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--repeats" && i + 1 < argc) repeats = std::max(1, std::atoi(argv[++i]));
    else sources.push_back(arg);
  }
  if (sources.empty()) sources = regressionHandovers();

  std::printf("%d repeats per run, median wall time of one evaluation on one thread\n", repeats);
  std::printf("%-38s %-12s %6s %-22s %7s %7s %9s %9s %7s %9s %9s\n", "source", "phase", "sim s",
              "integrator", "steps", "reject.", "realiz.", "by integ.", "/step", "ms/eval",
              "ms/sim s");
  for (const std::string& source : sources) {
    const StoredRun run = loadStoredRun(source);
    const std::unique_ptr<Phase> phase = phaseFactory(run.spec, run.prelude)();
    const Mechanism& mechanism = phase->prepare(run.genes);
    const SimTK::System& system = mechanism.system;

    std::vector<double> ms;
    PhaseOutcome outcome;
    long realizations = 0;
    for (int r = 0; r < repeats; ++r) {
      const int before = system.getNumRealizationsOfThisStage(SimTK::Stage::Acceleration);
      const auto start = std::chrono::steady_clock::now();
      outcome = phase->run(run.genes, nullptr);
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count());
      realizations = system.getNumRealizationsOfThisStage(SimTK::Stage::Acceleration) - before;
    }
    const double t = median(ms);
    // The source's tail: a run folder's phase/optimizer/seed-N, a handover file's name.
    const std::string name = source.size() > 38 ? "..." + source.substr(source.size() - 35) : source;
    char integrator[64];
    const IntegratorSettings settings = integratorOf(run.spec);
    std::snprintf(integrator, sizeof integrator, "%s %g",
                  integratorName(settings.integrator).c_str(), settings.accuracy);
    const SimulationStatus& status = outcome.status;
    std::printf("%-38s %-12s %6.2f %-22s %7ld %7ld %9ld %9ld %7.1f %9.1f %9.1f%s\n",
                name.c_str(), run.spec.name.c_str(), status.end_time, integrator, status.steps,
                status.rejected_steps, realizations, status.integrator_realizations,
                static_cast<double>(status.integrator_realizations) / std::max(status.steps, 1L),
                t, t / std::max(status.end_time, 1e-9),
                outcome.evaluation.failed ? "  FAILED" : "");
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "bench_model_costs: %s\n", e.what());
  return 1;
}
