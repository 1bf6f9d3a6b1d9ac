#pragma once
// CMA-ES: the (mu/mu_w, lambda) covariance matrix adaptation evolution strategy with
// cumulative step-size adaptation and the active (negative-weight) covariance update, as in
// Hansen's tutorial ("The CMA Evolution Strategy: A Tutorial", arXiv:1604.00772, 2016) with
// the constants of pycma, the reference implementation, where they differ; IPOP or BIPOP
// restarts; optionally a diagonal covariance (sep-CMA, Ros and Hansen 2008). FITNESS IS
// MAXIMIZED; the strategy minimizes -fitness internally.
//
// The search space is the encoding e in [-1, 1]^n of problem.h; the Problem sees the genes
// decoded. One descent:
//   - initial mean: n draws uniform in [-1, 1) from the run's Rng (cmaes::initialMean);
//     sigma = initial_step (BIPOP's small regime: less, below); C = I; both paths zero;
//   - a generation samples lambda points x = m + sigma B D z, z ~ N(0, I), and evaluates them
//     as ONE batch (Problem::evaluate may run it in parallel);
//   - lambda weights w_i ~ ln((lambda + 1) / 2) - ln i: the best mu = floor(lambda / 2)
//     positive (summing to 1) move the mean; with the active update the worst are negative
//     and shrink C along their steps (their sum set by the tutorial's eq. 53, as pycma);
//   - m, p_sigma, p_c, C and sigma are updated by the tutorial's eqs. 41-47 with the h_sigma
//     stall of p_c; the sigma update's exponent is capped at 1 so that one generation cannot
//     blow sigma up (it never binds on smooth problems);
//   - C is symmetrized and eigendecomposed every generation (its diagonal read directly with a
//     diagonal covariance).
// cmaes::parameters gives every constant and its source.
//
// Bounds. No point outside [-1, 1]^n is ever evaluated. A candidate is drawn up to kMaxDraws
// times; the first draw inside the box is used as it is. When all draws fall outside, the last
// one is mirrored into the box coordinate by coordinate (cmaes::reflectIntoBox). The update
// uses the evaluated point, y = (x - m) / sigma, for a mirrored point shortened to Mahalanobis
// length sqrt(n) + 2n/(n+2) when longer (the tutorial's rule for injected solutions), so that a
// mirror image, which is no draw from N(m, sigma^2 C), cannot inflate sigma or C. The mean is
// a convex combination of evaluated points and stays in the box. (pycma maps the box with a
// smooth transformation instead; measured against it in doc/optimizers.md.)
//
// Stopping. A generation is evaluated whole or not at all: the run ends when the next
// generation does not fit in the remaining budget. *options.stop is checked after each
// generation. A descent ends, and the next starts while restarts remain, when (pycma's
// default thresholds, in the encoding's units):
//   - TolX:        sigma * max_i sqrt(C_ii) and sigma * max |p_c| below 1e-11;
//   - TolFun:      over the last 10 + ceil(30 n / lambda) generations and this one, the best
//                  and this generation's fitness range below 1e-11;
//   - TolFunHist:  the best of those generations within 1e-12;
//   - flat fitness: the best and the ceil(0.1 + lambda / 4)-th best point score the same for
//                  kFlatGenerations generations in a row (a plateau, e.g. every point of a
//                  gait falling alike: the run restarts instead of waiting for TolFun);
//   - NoEffectAxis: 0.1 sigma along a principal axis (one per generation, in turn) leaves the
//                  mean unchanged; NoEffectCoord: 0.2 sigma sqrt(C_ii) leaves a coordinate
//                  unchanged;
//   - ConditionCov: the condition number of C above 1e14, or C or sigma no longer finite and
//                  positive definite.
// With no restart left the run ends: the strategy has nothing left to learn.
//
// Restarts (Hansen's IPOP and BIPOP, the latter per "Benchmarking a BI-Population CMA-ES on
// the BBOB-2009 Function Testbed", 2009): IPOP doubles lambda at every restart. BIPOP
// interleaves that large regime with a small one, lambda_s = floor(lambda_0 (lambda_L /
// (2 lambda_0))^(U^2)) and sigma_s = initial_step * 10^(-2U), U uniform in [0, 1) from the run's
// Rng, lambda_L the last large population; a restart goes to the small regime while the
// evaluations it has used stay below the large regime's. A restart's mean is a new uniform
// draw in the box (restart_mean = random) or the first descent's (start, as pycma).
//
// All randomness comes from one Rng seeded with RunOptions::seed and drawn in the calling
// thread only, so a seed gives the same run for any thread count. Eigen is deterministic for a
// given build, so the run is bit-identical too.
#include <cstddef>
#include <string>
#include <vector>

#include "gaitforge/core/rng.h"
#include "gaitforge/opt/optimizer.h"
#include "gaitforge/settings/settings_table.h"

namespace gaitforge {

enum class CmaesRestarts { Ipop, Bipop };
enum class CmaesCovariance { Full, Diagonal };
// Where a restart's descent starts: a new uniform draw in the box, or the first descent's mean
// (pycma's fmin with a fixed x0).
enum class CmaesRestartMean { Random, Start };

struct CmaesSettings {
  int population = 0;         // lambda of the first descent; 0 = 4 + floor(3 ln n)
  double initial_step = 0.3;  // sigma0 in the [-1, 1] encoding (the box is 2 wide)
  int restarts = 0;           // most restarts after the first descent
  CmaesRestarts restart_strategy = CmaesRestarts::Ipop;
  // Random by default: a gait search whose first mean sits where every point falls must not
  // restart there (doc/optimizers.md, "Restarts").
  CmaesRestartMean restart_mean = CmaesRestartMean::Random;
  bool active = true;         // the negative-weight covariance update (pycma's CMA_active)
  // Diagonal: sep-CMA, n parameters learnt instead of n^2 / 2, each faster; for dimensions
  // above about 30, or separable problems.
  CmaesCovariance covariance = CmaesCovariance::Full;
};

// The study-file keys of CmaesSettings, with their ranges; population 1 is refused.
const SettingsTable<CmaesSettings>& cmaesSettingsTable();

// Hansen's default lambda for dimension n >= 1: 4 + floor(3 ln n).
int cmaesDefaultPopulation(std::size_t dimension);

class Cmaes : public Optimizer {
 public:
  explicit Cmaes(CmaesSettings settings = {});  // checks them against the table
  std::string name() const override { return "cmaes"; }
  const CmaesSettings& settings() const { return settings_; }
  long firstBatch(std::size_t dimension) const override {
    return settings_.population > 0 ? settings_.population : cmaesDefaultPopulation(dimension);
  }

  // Requires options.budget >= the first lambda. Ends as described above; `stopped` is set
  // only when *options.stop ended the run.
  OptimizationResult run(Problem& problem, const RunOptions& options) override;

 private:
  CmaesSettings settings_;
};

// The pieces, exposed for tests.
namespace cmaes {

// Most draws of a candidate before it is mirrored into the box instead.
constexpr int kMaxDraws = 10;
// Generations in a row of flat fitness that end a descent.
constexpr int kFlatGenerations = 3;

// Standard normal deviates from Rng::uniform() by Marsaglia's polar method: (u, v) uniform in
// the square (-1, 1)^2 is redrawn until 0 < s = u^2 + v^2 < 1, and then u sqrt(-2 ln s / s) and
// v sqrt(-2 ln s / s) are two independent N(0, 1) deviates; the second is kept for the next
// call. Chosen over Box-Muller because it needs no sin/cos, only log and sqrt, which are
// correctly rounded or nearly so on every libm we use.
class StandardNormal {
 public:
  explicit StandardNormal(Rng& rng) : rng_(rng) {}
  double operator()();

 private:
  Rng& rng_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// e mirrored into [-1, 1] at the bounds, as often as needed (period 4: 1.25 -> 0.75,
// 3.5 -> -0.5, -1.5 -> -0.5); a value inside, the bounds included, is returned unchanged.
double reflectIntoBox(double e);

// The initial mean of a descent: `dimension` draws of rng.uniform(-1, 1), in order.
std::vector<double> initialMean(std::size_t dimension, Rng& rng);

// The strategy parameters for dimension n and population lambda (cmaes_parameters.cpp cites
// each formula).
struct Parameters {
  int lambda = 0;
  int mu = 0;                   // positive weights
  // lambda weights, best first: mu positive, decreasing, summing to 1; then zero, and with
  // the active update negative (their sum -min(alpha_mu-, alpha_mueff-, alpha_posdef-)).
  std::vector<double> weights;
  double mu_eff = 0.0;          // (sum w+)^2 / sum (w+)^2
  double mu_eff_minus = 0.0;    // the same of the raw negative weights
  double c_sigma = 0.0;
  double d_sigma = 0.0;
  double c_c = 0.0;
  double c_1 = 0.0;
  double c_mu = 0.0;
  double chi_n = 0.0;           // E||N(0, I)|| ~ sqrt(n) (1 - 1/(4n) + 1/(21 n^2))
};

// Requires dimension >= 1 and lambda >= 2.
Parameters parameters(std::size_t dimension, int lambda, bool active = true,
                      CmaesCovariance covariance = CmaesCovariance::Full);

}  // namespace cmaes
}  // namespace gaitforge
