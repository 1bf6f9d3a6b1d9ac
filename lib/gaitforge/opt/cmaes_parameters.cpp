// CMA-ES's parts that need no descent state: the normal deviates, the mirror into the box,
// the initial mean and the strategy parameters, each constant with its source.
#include <algorithm>
#include <cmath>

#include "gaitforge/core/error.h"
#include "gaitforge/opt/cmaes.h"

namespace gaitforge::cmaes {

double StandardNormal::operator()() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u = 0.0;
  double v = 0.0;
  double s = 0.0;
  do {
    u = rng_.uniform(-1.0, 1.0);
    v = rng_.uniform(-1.0, 1.0);
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double factor = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * factor;
  has_spare_ = true;
  return u * factor;
}

double reflectIntoBox(double e) {
  if (e >= -1.0 && e <= 1.0) return e;
  GF_CHECK(std::isfinite(e), "cmaes: cannot reflect a non-finite value into the box");
  // Mirroring at both bounds is periodic with period 4: fold t = e + 1 into [0, 4), then
  // the second half [2, 4) is the mirror image of the first.
  double t = std::fmod(e + 1.0, 4.0);
  if (t < 0.0) t += 4.0;
  if (t > 2.0) t = 4.0 - t;
  return std::clamp(t - 1.0, -1.0, 1.0);  // the clamp only guards against rounding
}

std::vector<double> initialMean(std::size_t dimension, Rng& rng) {
  std::vector<double> mean(dimension);
  for (auto& m : mean) m = rng.uniform(-1.0, 1.0);
  return mean;
}

Parameters parameters(std::size_t dimension, int lambda, bool active,
                      CmaesCovariance covariance) {
  GF_CHECK(dimension >= 1, "cmaes: dimension must be at least 1");
  GF_CHECK(lambda >= 2, "cmaes: lambda must be at least 2, got " << lambda);
  const double n = static_cast<double>(dimension);
  Parameters p;
  p.lambda = lambda;
  p.mu = lambda / 2;

  // Raw weights for every rank (tutorial eq. 49): the best half positive, the middle one of
  // an odd lambda zero, the worst half negative.
  std::vector<double> raw(static_cast<std::size_t>(lambda));
  double positive = 0.0, negative = 0.0, negative_squares = 0.0;
  for (int i = 0; i < lambda; ++i) {
    raw[std::size_t(i)] = std::log((lambda + 1.0) / 2.0) - std::log(static_cast<double>(i + 1));
    if (i < p.mu) positive += raw[std::size_t(i)];
    else if (raw[std::size_t(i)] < 0) {
      negative -= raw[std::size_t(i)];
      negative_squares += raw[std::size_t(i)] * raw[std::size_t(i)];
    }
  }
  p.weights.assign(raw.size(), 0.0);
  double sum_squares = 0.0;
  for (int i = 0; i < p.mu; ++i) {
    p.weights[std::size_t(i)] = raw[std::size_t(i)] / positive;
    sum_squares += p.weights[std::size_t(i)] * p.weights[std::size_t(i)];
  }
  p.mu_eff = 1.0 / sum_squares;
  p.mu_eff_minus = negative > 0 ? negative * negative / negative_squares : 0.0;

  // Step size: c_sigma as pycma (sigma_adaptation.py, CMAAdaptSigmaCSA: (mu_eff + 2) /
  // (n + mu_eff + 3); the tutorial's eq. 55 has + 5); d_sigma the tutorial's eq. 55, which
  // pycma's equals without mirrored sampling.
  p.c_sigma = (p.mu_eff + 2.0) / (n + p.mu_eff + 3.0);
  p.d_sigma =
      1.0 + 2.0 * std::max(0.0, std::sqrt((p.mu_eff - 1.0) / (n + 1.0)) - 1.0) + p.c_sigma;
  if (covariance == CmaesCovariance::Full) {
    // Tutorial eq. 56 (as pycma); pycma's c_1 (options_parameters.py) adds min(1, lambda / 6)
    // to the tutorial's eq. 57, and its c_mu uses alpha_cov = 2 with rank-mu offset 0.25:
    // 2 (mu_eff - 1.75 + 1 / mu_eff) where the tutorial's eq. 58 has - 2.
    p.c_c = (4.0 + p.mu_eff / n) / (n + 4.0 + 2.0 * p.mu_eff / n);
    p.c_1 = std::min(1.0, lambda / 6.0) * 2.0 / ((n + 1.3) * (n + 1.3) + p.mu_eff);
    p.c_mu = std::min(1.0 - p.c_1, 2.0 * (0.25 + p.mu_eff + 1.0 / p.mu_eff - 2.0) /
                                       ((n + 2.0) * (n + 2.0) + p.mu_eff));
  } else {
    // sep-CMA's rates, as pycma's cc_sep, c1_sep and cmu_sep (options_parameters.py): a
    // diagonal learns n parameters, so each may be learnt about n times faster.
    p.c_c = (1.0 + 1.0 / n + p.mu_eff / n) / (std::sqrt(n) + 1.0 / n + 2.0 * p.mu_eff / n);
    p.c_1 = 1.0 / (n + 2.0 * std::sqrt(n) + p.mu_eff / n);
    p.c_mu = std::min(1.0 - p.c_1, (0.25 + p.mu_eff + 1.0 / p.mu_eff - 2.0) /
                                       (n + 4.0 * std::sqrt(n) + p.mu_eff / 2.0));
  }
  if (active && negative > 0) {
    // Tutorial eq. 53 (pycma's RecombinationWeights.finalize_negative_weights): the negative
    // weights sum to -min(alpha_mu-, alpha_mueff-, alpha_posdef-): no decay of C
    // (c_1 + c_mu sum w = 0), a rate that respects mu_eff, and C positive definite.
    const double alpha_mu = 1.0 + p.c_1 / p.c_mu;
    const double alpha_mu_eff = 1.0 + 2.0 * p.mu_eff_minus / (p.mu_eff + 2.0);
    const double alpha_pos_def = (1.0 - p.c_1 - p.c_mu) / (n * p.c_mu);
    const double sum = std::min({alpha_mu, alpha_mu_eff, alpha_pos_def});
    for (std::size_t i = std::size_t(p.mu); i < raw.size(); ++i)
      if (raw[i] < 0) p.weights[i] = sum * raw[i] / negative;
  }
  p.chi_n = std::sqrt(n) * (1.0 - 1.0 / (4.0 * n) + 1.0 / (21.0 * n * n));
  return p;
}

}  // namespace gaitforge::cmaes
