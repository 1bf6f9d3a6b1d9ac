#pragma once
// CMA-ES: the (mu/mu_w, lambda) covariance matrix adaptation evolution strategy with
// cumulative step-size adaptation, as in Hansen's tutorial ("The CMA Evolution Strategy: A
// Tutorial", arXiv:1604.00772), with optional IPOP restarts. FITNESS IS MAXIMIZED; the strategy
// minimizes -fitness internally.
//
// The search space is the encoding e in [-1, 1]^n of problem.h; the Problem sees the genes
// decoded. One run:
//   - initial mean: n draws uniform in [-1, 1) from the run's Rng, the first it draws (see
//     cmaes::initialMean); sigma = initial_step; C = I; both evolution paths zero;
//   - a generation samples lambda points x = m + sigma B D z, z ~ N(0, I), and evaluates them as
//     ONE batch (Problem::evaluate may run it in parallel);
//   - mu = floor(lambda / 2) positive weights w_i ~ ln((lambda + 1) / 2) - ln i; the update of
//     m, p_sigma, p_c, C and sigma is the tutorial's (eqs. 41-47 of the 2016 version) with its
//     default constants and the h_sigma stall of p_c; the sigma update's exponent is capped at
//     1 so that a single generation cannot blow sigma up (it never binds on smooth problems);
//   - C is symmetrized and eigendecomposed (Eigen::SelfAdjointEigenSolver) every generation.
//
// Bounds. No point outside [-1, 1]^n is ever evaluated. A candidate is drawn up to
// kMaxDraws times; the first draw inside the box is used as it is. When all draws fall
// outside, the last one is reflected into the box coordinate by coordinate
// (cmaes::reflectIntoBox). The update always uses the evaluated point: y = (x - m) / sigma.
// For a reflected point only, y is shortened to Mahalanobis length c_y = sqrt(n) + 2n/(n+2)
// when longer (the tutorial's rule for injected solutions), so that a reflection, which is not
// a draw from N(m, sigma^2 C), cannot inflate sigma or C. Since the mean is a convex
// combination of evaluated points (or of points between them and the old mean), it stays in
// the box too.
//
// Stopping. A generation is evaluated whole or not at all: the run ends when the next
// generation's lambda points do not fit in the remaining budget (so up to lambda - 1
// evaluations may stay unused; no truncated generations). *options.stop is checked after each
// generation. A restart (fresh uniform mean, sigma = initial_step, C = I, paths zero, lambda
// doubled: IPOP) happens while restarts remain when the current descent stagnates:
//   - tolX:   sigma * max_i sqrt(C_ii) < 1e-12;
//   - cond:   the condition number of C exceeds 1e14, or C or sigma is no longer finite and
//             positive definite;
//   - tolFun: over the last 10 + ceil(30 n / lambda) generations of this descent, the range of
//             the per-generation best fitness is below 1e-12.
// Stagnation with no restart left ends the run: the strategy has nothing left to learn.
//
// All randomness comes from one Rng seeded with RunOptions::seed and drawn in the calling
// thread only, so a seed gives the same run for any thread count. Eigen is deterministic for a
// given build, so the run is bit-identical too.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "gaitforge/core/rng.h"
#include "gaitforge/opt/optimizer.h"
#include "gaitforge/settings/settings_table.h"

namespace gaitforge {

struct CmaesSettings {
  int population = 0;         // lambda of the first descent; 0 = 4 + floor(3 ln n)
  double initial_step = 0.3;  // sigma0 in the [-1, 1] encoding (the box is 2 wide)
  int restarts = 0;           // IPOP restarts; lambda doubles at each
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

  // Requires options.budget >= the first lambda. Ends as described above; `stopped` is set
  // only when *options.stop ended the run.
  OptimizationResult run(Problem& problem, const RunOptions& options) override;

 private:
  CmaesSettings settings_;
};

// The pieces, exposed for tests.
namespace cmaes {

// Most draws of a candidate before it is reflected into the box instead.
constexpr int kMaxDraws = 10;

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

// The strategy parameters of the tutorial's Table 1 for dimension n and population lambda.
struct Parameters {
  int lambda = 0;
  int mu = 0;
  std::vector<double> weights;  // mu positive weights, decreasing, summing to 1
  double mu_eff = 0.0;          // (sum w)^2 / sum w^2
  double c_sigma = 0.0;
  double d_sigma = 0.0;
  double c_c = 0.0;
  double c_1 = 0.0;
  double c_mu = 0.0;
  double chi_n = 0.0;           // E||N(0, I)|| ~ sqrt(n) (1 - 1/(4n) + 1/(21 n^2))
};

// Requires dimension >= 1 and lambda >= 2.
Parameters parameters(std::size_t dimension, int lambda);

}  // namespace cmaes
}  // namespace gaitforge
