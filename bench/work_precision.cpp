// Work-precision of the integrator settings on a study's first phase: for a fixed set of gene
// vectors, how far each setting's fitness is from a tight reference, whether it ranks the
// vectors as the reference does, and what one evaluation costs.
//
//   build/bin/bench_work_precision STUDY [--random N] [--best best.json]... [--csv FILE]
//       [--reference INTEGRATOR:ACCURACY] [--settings I:A,I:A,...] [--range R]
//
// A setting may add [phase.simulation] keys: ARKODE_BS3:1e-3:step_controller=PI:max_step=0.01
// (bench/integrator_choice.h).
//
// Vectors: every --best file's genes (a study's best runs, found with the study's own setting)
// plus N random ones (seed 1, the GA's initial-population grid; default 8). A phase that starts
// from a hand-over file starts there, re-simulated with the hand-over's own settings, as in a
// run: only the phase's own integrator changes.
//
// A setting is acceptable when its largest |fitness - reference| over the vectors is at most
// 1 % of the fitness range (R, default 1: the thesis's costs all lie in [0, 1]) and its
// Spearman rank correlation with the reference is at least 0.95. The fastest acceptable
// setting is marked. Figures, not a test: record them in doc/performance.md.
//
// Passing here is half the rule. An optimizer pushes its best to where the cost is most
// sensitive (the two-link's optimum is on the edge of a drop to 0), which fixed vectors do not
// probe: before a study adopts a setting, run the study with it and pass that run's best
// back in with --best; it must pass too.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "gaitforge/core/error.h"
#include "gaitforge/core/rng.h"
#include "gaitforge/opt/ga.h"
#include "gaitforge/report/statistics.h"
#include "gaitforge/run/handover.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/run/stored_run.h"
#include "gaitforge/study/parser.h"
#include "integrator_choice.h"

using namespace gaitforge;

namespace {

using Setting = bench::IntegratorChoice;

struct Run {
  double fitness = 0.0;
  bool failed = false;
  double ms = 0.0;
  long steps = 0;
  long rejected = 0;  // steps redone smaller after the error test failed
  long realizations = 0;  // the main simulation's integrator's
  double end_time = 0.0;  // simulated time the main simulation reached (early end: a fall)
  std::string note;       // the phase's note (which body touched the ground when)
};

// Every vector once under one setting, single-threaded, each timed on its own.
std::vector<Run> runAll(study::PhaseSpec phase, const Setting& setting,
                        const std::vector<HandoverStep>& prelude,
                        const std::vector<std::vector<double>>& vectors) {
  setting.applyTo(phase.simulation);
  // A bench on a loaded machine must not fail evaluations by the study's wall-time budget
  // (seen: a 1e-7 reference starved of CPU failed at 60 s and scored as fallen).
  phase.simulation.numbers["max_wall_time"] = 86400;
  const std::unique_ptr<Phase> worker = phaseFactory(phase, prelude)();
  std::vector<Run> runs;
  for (const auto& genes : vectors) {
    const auto start = std::chrono::steady_clock::now();
    const PhaseOutcome outcome = worker->run(genes, nullptr);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    runs.push_back({outcome.evaluation.fitness, outcome.evaluation.countsAsFailed(),
                    1000.0 * seconds, outcome.status.steps, outcome.status.rejected_steps,
                    outcome.status.integrator_realizations, outcome.status.end_time,
                    outcome.note});
  }
  return runs;
}

}  // namespace

int main(int argc, char** argv) try {
  std::string study_path = "studies/thesis/ch2_two_link.toml", csv_path;
  int random_count = 8;
  double range = 1.0;
  std::vector<std::string> best_files;
  Setting reference{"RungeKuttaMerson", 1e-7};
  std::vector<Setting> settings = bench::parseIntegratorChoices(
      "RungeKuttaMerson:1e-3,RungeKuttaMerson:1e-4,RungeKuttaMerson:1e-5,"
      "RungeKuttaFeldberg:1e-3,RungeKuttaFeldberg:1e-4,RungeKutta3:1e-3,RungeKutta3:1e-4,"
      "SemiExplicitEuler2:1e-2,SemiExplicitEuler2:1e-3,Verlet:1e-3,Verlet:1e-4,"
      "CPodes:1e-3,CPodes:1e-4");
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--random" && has_value) random_count = std::atoi(argv[++i]);
    else if (arg == "--best" && has_value) best_files.push_back(argv[++i]);
    else if (arg == "--csv" && has_value) csv_path = argv[++i];
    else if (arg == "--reference" && has_value) reference = bench::parseIntegratorChoice(argv[++i]);
    else if (arg == "--settings" && has_value) settings = bench::parseIntegratorChoices(argv[++i]);
    else if (arg == "--range" && has_value) range = std::atof(argv[++i]);
    else study_path = arg;
  }
  const auto spec = study::parseStudyFile(study_path, catalog());
  const study::PhaseSpec& phase = spec.phases.front();

  std::vector<std::vector<double>> vectors;
  std::vector<std::string> names;
  for (const auto& file : best_files) {
    vectors.push_back(bestGenes(file, phase.genes));
    names.push_back(file);
  }
  Rng rng(1);
  for (const auto& encoded : ga::initialPopulation(random_count, phase.genes.size(), rng)) {
    vectors.push_back(decodeGenes(phase.genes, encoded));
    names.push_back("random-" + std::to_string(names.size() - best_files.size() + 1));
  }

  const std::vector<HandoverStep> prelude =
      phase.start_file.empty() ? std::vector<HandoverStep>{} : readHandoverFile(phase.start_file).steps;

  std::printf("study %s, phase %s: %zu vectors (%zu best, %d random), reference %s, range %g\n",
              spec.name.c_str(), phase.name.c_str(), vectors.size(), best_files.size(),
              random_count, reference.label().c_str(), range);
  const std::vector<Run> ref = runAll(phase, reference, prelude, vectors);
  std::vector<double> ref_fitness;
  for (const Run& r : ref) ref_fitness.push_back(r.fitness);

  std::ofstream csv;
  if (!csv_path.empty()) {
    csv.open(csv_path);
    csv << "setting,vector,fitness,reference_fitness,failed,ms,steps,rejected,realizations,"
           "end_time,note\n";
  }
  auto writeRows = [&](const Setting& s, const std::vector<Run>& runs) {
    if (!csv) return;
    for (std::size_t v = 0; v < runs.size(); ++v)
      csv << s.label() << ',' << names[v] << ',' << fmt::format("{:.17g}", runs[v].fitness) << ','
          << fmt::format("{:.17g}", ref[v].fitness) << ',' << (runs[v].failed ? 1 : 0) << ','
          << runs[v].ms << ',' << runs[v].steps << ',' << runs[v].rejected << ','
          << runs[v].realizations << ',' << runs[v].end_time << ",\"" << runs[v].note << "\"\n";
  };
  writeRows(reference, ref);

  std::printf("%-26s %10s %8s %8s %7s %12s %12s %9s %7s  %s\n", "setting", "ms/eval", "steps",
              "rejected", "/step", "max|dfit|", "best |dfit|", "spearman", "failed", "acceptable");
  auto medianOf = [](const std::vector<Run>& runs, auto field) {
    std::vector<double> v;
    for (const Run& r : runs) v.push_back(field(r));
    return median(v);
  };
  // Realizations per accepted step: the integrator's stages and retries over the accepted
  // steps, summed over the vectors.
  auto perStep = [](const std::vector<Run>& runs) {
    double realizations = 0, steps = 0;
    for (const Run& r : runs) { realizations += r.realizations; steps += r.steps; }
    return realizations / std::max(steps, 1.0);
  };
  std::printf("%-26s %10.1f %8.0f %8.0f %7.2f %12s %12s %9s %7s  reference\n",
              reference.label().c_str(), medianOf(ref, [](const Run& r) { return r.ms; }),
              medianOf(ref, [](const Run& r) { return double(r.steps); }),
              medianOf(ref, [](const Run& r) { return double(r.rejected); }), perStep(ref), "-",
              "-", "-", "-");
  std::string fastest;
  double fastest_ms = INFINITY;
  for (const Setting& s : settings) {
    const std::vector<Run> runs = runAll(phase, s, prelude, vectors);
    writeRows(s, runs);
    double worst = 0.0, best_vectors = 0.0;
    int failed = 0;
    std::vector<double> fitness;
    for (std::size_t v = 0; v < runs.size(); ++v) {
      const double d = std::fabs(runs[v].fitness - ref[v].fitness);
      worst = std::max(worst, d);
      if (v < best_files.size()) best_vectors = std::max(best_vectors, d);
      failed += runs[v].failed ? 1 : 0;
      fitness.push_back(runs[v].fitness);
    }
    double rho = NAN;
    try {
      rho = spearmanRankCorrelation(ref_fitness, fitness);
    } catch (const Error&) {
    }
    const double ms = medianOf(runs, [](const Run& r) { return r.ms; });
    const bool ok = worst <= 0.01 * range && rho >= 0.95;
    if (ok && ms < fastest_ms) {
      fastest_ms = ms;
      fastest = s.label();
    }
    std::printf("%-26s %10.1f %8.0f %8.0f %7.2f %12.2e %12.2e %9.4f %7d  %s\n", s.label().c_str(),
                ms, medianOf(runs, [](const Run& r) { return double(r.steps); }),
                medianOf(runs, [](const Run& r) { return double(r.rejected); }), perStep(runs),
                worst,
                best_files.empty() ? NAN : best_vectors, rho, failed, ok ? "yes" : "no");
    std::fflush(stdout);
  }
  std::printf("fastest acceptable: %s (%.1f ms per evaluation)\n",
              fastest.empty() ? "none" : fastest.c_str(), fastest_ms);
  if (!fastest.empty())
    std::printf("on these vectors only: run the study with it and pass its best back with "
                "--best before adopting it\n");
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "bench_work_precision: %s\n", e.what());
  return 2;
}
