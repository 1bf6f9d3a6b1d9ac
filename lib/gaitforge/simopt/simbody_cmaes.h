#pragma once
// Simbody's built-in CMA-ES (SimTK::Optimizer with SimTK::CMAES, which wraps Hansen's c-cmaes
// 3.20) behind the Optimizer interface, as "simbody-cmaes": an independent implementation to
// check gaitforge's own "cmaes" (opt/cmaes.h) against. FITNESS IS MAXIMIZED: c-cmaes minimizes
// -fitness. It lives in simopt/ rather than opt/ because it links Simbody.
//
// One run:
//   - c-cmaes works in the encoding [-1, 1]^n (parameter limits +-1); the Problem sees each
//     point decoded. c-cmaes redraws a sampled point until it lies in the box, so nothing
//     outside the genes' ranges is evaluated. Simbody's CMAES needs n >= 2.
//   - The initial mean is n draws of Rng(seed).uniform(-1, 1), as for "cmaes"; sigma0 is
//     initial_step; lambda is `population`, or c-cmaes's 4 + floor(3 ln n) when 0.
//   - Seeding: c-cmaes's "seed" option is RunOptions::seed mod 2e9, plus 1 (simbodyCmaesSeed):
//     its seed 0 means "from the clock", and it halves seeds above 2e9. With
//     maxTimeFractionForEigendecomposition = 1 (eigendecompositions on a fixed schedule instead
//     of by CPU time) a seed gives a bit-identical run.
//   - Simbody evaluates a generation one point per objective call (its "parallel" option is
//     not used: it would call the Problem from several threads at once). Each point goes to
//     Problem::evaluate as a batch of one, so this optimizer gets NO thread parallelism from
//     the Problem's pool: expect it to be slower per evaluation than "cmaes" or "ga".
//   - A failed evaluation (Evaluation::failed, NaN fitness, or a std::exception thrown by
//     Problem::evaluate) scores problem.failureFitness() (c-cmaes sees -failureFitness(), a
//     huge value) and is counted. Failures are equal values to c-cmaes: when more than half of
//     a generation fails it inflates sigma ("flat fitness"), and when a whole first generation
//     fails its TolFun ends the run there, with nothing but failures found.
//
// Budget. "stopMaxFunEvals" is the budget, but c-cmaes checks it only between generations and
// counts whole generations, so on its own it would evaluate up to lambda - 1 points too many.
// The budget is therefore also enforced here, exactly: a call past the budget is not evaluated.
// Such a call, and any call after the stop flag, returns the lowest finite double, and
// "stopFitness" is set to that value, so c-cmaes ends right after the current generation.
// (A "huge", i.e. worst, value would not end it: c-cmaes treats a generation of equal values as
// flat fitness and inflates sigma each time.) result.evaluations is the number of points the
// Problem evaluated, never more than the budget.
//
// Natural ends (c-cmaes's own criteria) may come before the budget: TolFun 1e-12 (gaitforge's
// "cmaes" uses the same; Simbody's default, 1e-3 from setConvergenceTolerance, would stop far
// from the optimum), TolFunHist 1e-13, a condition number of C above ~1e13, a coordinate or
// axis without effect on the mean, and TolUpX: a coordinate's standard deviation above 2 (the
// width of the box; c-cmaes's default, 1000 times sigma0, is replaced because a distribution
// much wider than the box makes c-cmaes's redraw-until-inside loop nearly endless).
//
// History: one GenerationRecord per generation of lambda evaluations, plus one for a final
// partial generation cut by the budget. RunOptions::stop is checked after each generation;
// `stopped` is set only when c-cmaes then asked for more points.
//
// Files and the working directory. Even at Simbody's lowest diagnostics level, 0, used here,
// c-cmaes appends its parameters to actparcmaes.par in the working directory at every start (a
// c-cmaes quirk: with no input file its file name stays NULL, which it does not take for
// "none"), and appends to errcmaes.err whenever it warns (e.g. "sigma increased due to equal
// function values"); it calls exit(1) if it cannot open errcmaes.err. Levels 2 and 3 add
// allcmaes.dat, levels 1 and 3 print to the console. Each run therefore creates a scratch
// directory, temp_directory_path()/gaitforge-simbody-cmaes-<pid>-XXXXXX, makes it the working
// directory while Simbody's code runs (Problem::evaluate and on_generation run in the original
// working directory), and restores the working directory and removes the scratch directory at
// the end, also when an exception ends the run. The working directory is process-wide, and
// c-cmaes's files and some of its buffers are global: two simbody-cmaes runs never overlap in
// one process (a static mutex serializes them), and other threads must not rely on relative
// paths while one is in progress.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

#include "gaitforge/opt/optimizer.h"
#include "gaitforge/settings/settings_table.h"

namespace gaitforge {

struct SimbodyCmaesSettings {
  int population = 0;         // lambda; 0 = Simbody's default, 4 + floor(3 ln n)
  double initial_step = 0.3;  // sigma0 in the [-1, 1] encoding (the box is 2 wide)
};

// The study-file keys of SimbodyCmaesSettings, with their ranges; population 1 is refused.
const SettingsTable<SimbodyCmaesSettings>& simbodyCmaesSettingsTable();

// c-cmaes redraws every sampled point until it lies in the box [-1, 1]^n: at the start, with
// a mean uniform in the box and step initial_step, about (1 - initial_step / sqrt(2 pi))^-n
// draws per point, each costing O(n^2), and its loop does not see the stop flag. Measured
// for 200 evaluations at initial_step 0.3 (expected draws in brackets): 60 genes 0.2 s
// (2e3), 80 genes 10 s (3e4), 90 genes over 20 s (1e5), 100 genes over 120 s (3e5), 1000
// genes still going after 30 min and deaf to SIGTERM. Settings above 1e4 draws (at
// initial_step 0.3: above 72 genes), where sampling a point starts to cost about what a
// simulated evaluation does, are refused at the study's [[optimizer]] line (problemWith).
inline constexpr double kSimbodyCmaesMaxStartingDraws = 1e4;
double simbodyCmaesStartingDraws(double initial_step, std::size_t dimension);

// The lambda c-cmaes uses for these settings in dimension n >= 1.
int simbodyCmaesPopulation(const SimbodyCmaesSettings& settings, std::size_t dimension);

// c-cmaes's seed for a RunOptions seed: seed mod 2e9, plus 1, in [1, 2e9]. Seeds equal
// modulo 2e9 share c-cmaes's random stream (their initial means still differ).
int simbodyCmaesSeed(std::uint64_t seed);

class SimbodyCmaes : public Optimizer {
 public:
  explicit SimbodyCmaes(SimbodyCmaesSettings settings = {});  // validates
  std::string name() const override { return "simbody-cmaes"; }
  const SimbodyCmaesSettings& settings() const { return settings_; }
  long firstBatch(std::size_t dimension) const override;
  // Simbody's CMAES refuses a problem of 1 gene only when it starts, and its sampling does
  // not end in a reasonable time past kSimbodyCmaesMaxStartingDraws: both said at parse time.
  std::string problemWith(std::size_t dimension, long budget) const override;

  // Requires a problem with at least 2 genes and options.budget >= 1. Ends as described above.
  OptimizationResult run(Problem& problem, const RunOptions& options) override;

 private:
  SimbodyCmaesSettings settings_;
};

}  // namespace gaitforge
