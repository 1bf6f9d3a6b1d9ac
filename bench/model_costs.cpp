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
//   build/bin/bench_model_costs [--repeats R] [--with SETTING]... [--baseline] SOURCE...
//
// --with runs each source once more per SETTING (bench/integrator_choice.h: the phase's own
// integrator replaced, the hand-over it starts from re-simulated as stored), side by side with
// the stored setting in the same repeats. --baseline times, in the same repeats, a plain
// Simbody program on the same system: the same Mechanism from the same initial state stepped
// by SimTK::SemiExplicitEulerIntegrator at a fixed 1 ms to the evaluation's simulated time,
// with no observer, no cost and no early end. It is what the tree costs in Simbody at the
// simplest integration; a row's "vs plain" is its time over that one's.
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
#include "integrator_choice.h"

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

// The plain Simbody program of the baseline: fixed 1 ms semi-explicit Euler steps from the
// mechanism's initial state to `duration`.
long plainSimbodySteps(const Mechanism& mechanism, double duration) {
  SimTK::SemiExplicitEulerIntegrator integ(mechanism.system, 1e-3);
  integ.setFinalTime(mechanism.initialState().getTime() + duration);
  integ.initialize(mechanism.initialState());
  // The first call returns at once (the start of the continuous interval).
  while (!integ.isSimulationOver()) integ.stepTo(mechanism.initialState().getTime() + duration);
  return integ.getNumStepsTaken();
}

struct Row {
  std::string label;
  std::unique_ptr<Phase> phase;  // null for the plain Simbody program
  const Mechanism* mechanism = nullptr;
  std::vector<double> ms;
  PhaseOutcome outcome;
  long realizations = 0;  // all the system's, over the last repeat
};

// Runs `work` once for `row`: its wall time joins row.ms, the system's Acceleration
// realizations during it become row.realizations.
template <typename Work>
void timeOnce(Row& row, Work&& work) {
  const SimTK::System& system = row.mechanism->system;
  const int before = system.getNumRealizationsOfThisStage(SimTK::Stage::Acceleration);
  const auto start = std::chrono::steady_clock::now();
  work();
  row.ms.push_back(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  row.realizations = system.getNumRealizationsOfThisStage(SimTK::Stage::Acceleration) - before;
}

int main(int argc, char** argv) try {
  int repeats = 5;
  bool baseline = false;
  std::vector<std::string> sources;
  std::vector<bench::IntegratorChoice> variants;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--repeats" && i + 1 < argc) repeats = std::max(1, std::atoi(argv[++i]));
    else if (arg == "--with" && i + 1 < argc) variants.push_back(bench::parseIntegratorChoice(argv[++i]));
    else if (arg == "--baseline") baseline = true;
    else sources.push_back(arg);
  }
  if (sources.empty()) sources = regressionHandovers();

  std::printf("%d repeats per run, median wall time of one evaluation on one thread; the rows "
              "of a source alternate within each repeat\n", repeats);
  std::printf("%-38s %-12s %6s %-34s %7s %7s %9s %9s %7s %9s %9s %8s\n", "source", "phase",
              "sim s", "integrator", "steps", "reject.", "realiz.", "by integ.", "/step",
              "ms/eval", "ms/sim s", "vs plain");
  for (const std::string& source : sources) {
    const StoredRun run = loadStoredRun(source);
    std::vector<Row> rows;
    auto addRow = [&](study::PhaseSpec spec, std::string label) {
      // No wall-time budget on a loaded machine: a starved evaluation must not fail.
      spec.simulation.numbers["max_wall_time"] = 86400;
      Row row;
      row.label = std::move(label);
      row.phase = phaseFactory(spec, run.prelude)();
      row.mechanism = &row.phase->prepare(run.genes);
      rows.push_back(std::move(row));
    };
    {
      const IntegratorSettings settings = integratorOf(run.spec);
      char label[64];
      std::snprintf(label, sizeof label, "%s %g", integratorName(settings.integrator).c_str(),
                    settings.accuracy);
      addRow(run.spec, label);
    }
    for (const auto& variant : variants) {
      study::PhaseSpec spec = run.spec;
      variant.applyTo(spec.simulation);
      addRow(spec, variant.label());
    }
    if (baseline) {
      Row plain;
      plain.label = "plain Simbody, SemiExplicitEuler 1 ms";
      plain.mechanism = rows.front().mechanism;  // the stored setting's
      rows.push_back(std::move(plain));
    }
    for (int r = 0; r < repeats; ++r) {
      for (Row& row : rows) {
        if (row.phase) {
          timeOnce(row, [&] { row.outcome = row.phase->run(run.genes, nullptr); });
          continue;
        }
        // The plain program over the stored setting's simulated time (rows.front() ran first).
        SimulationStatus& status = row.outcome.status;
        status.end_time = rows.front().outcome.status.end_time;
        timeOnce(row, [&] { status.steps = plainSimbodySteps(*row.mechanism, status.end_time); });
        status.integrator_realizations = row.realizations;
      }
    }
    const double plain_ms = baseline ? median(rows.back().ms) : 0.0;
    // The source's tail: a run folder's phase/optimizer/seed-N, a handover file's name.
    const std::string name = source.size() > 38 ? "..." + source.substr(source.size() - 35) : source;
    for (const Row& row : rows) {
      const double t = median(row.ms);
      const SimulationStatus& status = row.outcome.status;
      char versus[16] = "-";
      if (baseline) std::snprintf(versus, sizeof versus, "%.2f", t / plain_ms);
      std::printf("%-38s %-12s %6.2f %-34s %7ld %7ld %9ld %9ld %7.2f %9.1f %9.1f %8s%s\n",
                  name.c_str(), run.spec.name.c_str(), status.end_time, row.label.c_str(),
                  status.steps, status.rejected_steps, row.realizations,
                  status.integrator_realizations,
                  static_cast<double>(status.integrator_realizations) / std::max(status.steps, 1L),
                  t, t / std::max(status.end_time, 1e-9), versus,
                  row.phase && row.outcome.evaluation.failed ? "  FAILED" : "");
      if (row.phase)
        std::printf("%-38s fitness %.10g\n", "", row.outcome.evaluation.fitness);
    }
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "bench_model_costs: %s\n", e.what());
  return 1;
}
