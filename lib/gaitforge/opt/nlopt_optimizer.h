#pragma once
// NLopt's derivative-free algorithms behind the Optimizer interface, as "nlopt:<ALGORITHM>".
// FITNESS IS MAXIMIZED: NLopt minimizes -fitness.
//
// One run:
//   - NLopt works in the encoding [-1, 1]^n (bounds +-1); the Problem sees each point decoded,
//     as a batch of one (NLopt has no batch evaluation). A point NLopt proposes outside the box
//     is clamped into it first, so nothing outside the genes' ranges is ever evaluated.
//   - nlopt::srand(seed) is called in the calling thread before the run, since NLopt's seed is
//     per thread and otherwise taken from the clock; x0 is uniform in [-1, 1]^n from an Rng
//     seeded with RunOptions::seed. A seed thus gives the same run for any thread count.
//   - The budget is exact: the objective counts evaluations and throws nlopt::forced_stop
//     instead of evaluating past the budget (NLopt's maxeval is not a strict limit).
//   - When NLopt returns before the budget is used (a local method converged, roundoff), the
//     run restarts from a new uniform x0 drawn from the same Rng, until the budget is used, so
//     that every optimizer is compared on "best within the budget". A restart that evaluates
//     nothing ends the run instead of spinning.
//   - A failed evaluation (Evaluation::failed, NaN fitness, or an exception from
//     Problem::evaluate) scores problem.failureFitness(), is counted, and never ends the run.
//     NLopt itself sees -fitness clamped to +-kNloptObjectiveLimit: the model-based methods
//     square function values, and -failureFitness() of 1e300 overflows them (NEWUOA stalls,
//     COBYLA proposes NaN points; doc/optimizers.md). The recorded fitness (best,
//     history) is the true one. A NaN point from NLopt is not evaluated: that start is
//     abandoned and the run restarts.
//   - History: one GenerationRecord per `report_every` evaluations ("generation" = chunk
//     index from 0, statistics over that chunk's points), plus one for a final partial chunk.
//     RunOptions::stop is checked at chunk boundaries.
//
// Local searches (LN_*, and MLSL's) stop at kNloptXtolAbs in the encoding (or a relative
// change of the objective below kNloptFtolRel) and are then restarted; global algorithms get
// no tolerance and run until the budget, because restarting a deterministic global method
// such as DIRECT would only repeat its points.
//
// GN_MLSL_LDS needs a local algorithm. Study settings are numbers only, so the local one is
// part of the name: "GN_MLSL_LDS+LN_BOBYQA" uses LN_BOBYQA; plain "GN_MLSL_LDS" uses
// NloptSettings::local_algorithm (LN_SBPLX by default).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gaitforge/opt/optimizer.h"
#include "gaitforge/settings/settings_table.h"

namespace gaitforge {

// Stopping tolerances of local searches (see above).
constexpr double kNloptXtolAbs = 1e-7;   // per gene, in the [-1, 1] encoding
constexpr double kNloptFtolRel = 1e-12;
// Bound on the objective values NLopt sees (see above).
constexpr double kNloptObjectiveLimit = 1e100;

// The algorithm names (without the "nlopt:" prefix) that makeNloptOptimizer accepts, global
// ones first.
const std::vector<std::string>& nloptAlgorithmNames();

struct NloptSettings {
  std::string local_algorithm = "LN_SBPLX";  // for plain GN_MLSL_LDS; an LN_* name
  double initial_step = 0.0;  // 0 = NLopt's default; else in the [-1, 1] encoding, in (0, 2]
  int report_every = 0;       // a history row every this many evaluations; 0 = 10 * dimension
};

// The study-file keys of NloptSettings, with their ranges (local_algorithm is chosen by the
// optimizer's name, GN_MLSL_LDS+LN_..., not by a key).
const SettingsTable<NloptSettings>& nloptSettingsTable();

class NloptOptimizer : public Optimizer {
 public:
  // `algorithm` is one of nloptAlgorithmNames(); otherwise, or for invalid settings, Error.
  explicit NloptOptimizer(std::string algorithm, NloptSettings settings = {});
  std::string name() const override { return "nlopt:" + algorithm_; }
  const std::string& algorithm() const { return algorithm_; }
  const NloptSettings& settings() const { return settings_; }

  // Requires options.budget >= 1. Uses exactly the budget unless stopped, or unless NLopt
  // returns without evaluating anything.
  OptimizationResult run(Problem& problem, const RunOptions& options) override;
  // GN_AGS takes at most 10 genes, LN_NEWUOA_BOUND (alone or inside MLSL) at least 2, and
  // BOBYQA's first trust region (initial_step) must fit in the box: NLopt refuses these only
  // when it starts.
  std::string problemWith(std::size_t dimension, long budget) const override;

 private:
  std::string algorithm_;
  NloptSettings settings_;
};

// The optimizer for a study's "nlopt:<name_after_prefix>". Throws Error listing the valid
// names for an unknown algorithm.
std::unique_ptr<Optimizer> makeNloptOptimizer(const std::string& name_after_prefix,
                                              const NloptSettings& settings);

}  // namespace gaitforge
