#include "gaitforge/opt/cmaes_descent.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace gaitforge::cmaes {

namespace {
// pycma's default thresholds (options_parameters.py), in the encoding's units.
constexpr double kTolX = 1e-11;
constexpr double kTolFun = 1e-11;
constexpr double kTolFunHist = 1e-12;
constexpr double kMaxCondition = 1e14;

bool insideBox(const Eigen::VectorXd& x) {
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (!(x[i] >= -1.0 && x[i] <= 1.0)) return false;
  return true;
}
}  // namespace

Descent::Descent(const std::vector<double>& mean, double sigma, int lambda, bool active,
                 CmaesCovariance covariance)
    : n_(static_cast<Eigen::Index>(mean.size())),
      diagonal_(covariance == CmaesCovariance::Diagonal),
      p_(parameters(mean.size(), lambda, active, covariance)),
      mean_(Eigen::Map<const Eigen::VectorXd>(mean.data(), n_)),
      sigma_(sigma),
      c_(Eigen::MatrixXd::Identity(n_, n_)),
      b_(Eigen::MatrixXd::Identity(n_, n_)),
      d_(Eigen::VectorXd::Ones(n_)),
      p_sigma_(Eigen::VectorXd::Zero(n_)),
      p_c_(Eigen::VectorXd::Zero(n_)),
      history_length_(10 + static_cast<std::size_t>(
                               std::ceil(30.0 * static_cast<double>(n_) / lambda))) {}

Eigen::VectorXd Descent::inverseSqrtC(const Eigen::VectorXd& v) const {
  if (diagonal_) return v.cwiseQuotient(d_);
  return b_ * (b_.transpose() * v).cwiseQuotient(d_);
}

void Descent::sample(StandardNormal& normal) {
  points_.assign(static_cast<std::size_t>(p_.lambda), Eigen::VectorXd(n_));
  steps_.assign(points_.size(), Eigen::VectorXd(n_));
  mirrored_.assign(points_.size(), false);
  Eigen::VectorXd z(n_);
  for (std::size_t k = 0; k < points_.size(); ++k) {
    Eigen::VectorXd& x = points_[k];
    Eigen::VectorXd& y = steps_[k];
    bool inside = false;
    for (int draw = 0; draw < kMaxDraws && !inside; ++draw) {
      for (Eigen::Index i = 0; i < n_; ++i) z[i] = normal();
      y = diagonal_ ? Eigen::VectorXd(d_.cwiseProduct(z)) : Eigen::VectorXd(b_ * d_.cwiseProduct(z));
      x = mean_ + sigma_ * y;
      inside = insideBox(x);
    }
    if (inside) continue;
    mirrored_[k] = true;
    for (Eigen::Index i = 0; i < n_; ++i) x[i] = reflectIntoBox(x[i]);
    // The step the update sees is the one to the point evaluated; shortened (not the point)
    // so that a mirror image cannot pass for a long, successful step.
    y = (x - mean_) / sigma_;
    const double length = inverseSqrtC(y).norm();
    const double c_y = std::sqrt(static_cast<double>(n_)) +
                       2.0 * static_cast<double>(n_) / static_cast<double>(n_ + 2);
    if (length > c_y) y *= c_y / length;
  }
}

bool Descent::update(const std::vector<double>& fitness) {
  const auto lambda = static_cast<std::size_t>(p_.lambda);
  std::vector<std::size_t> order(lambda);
  std::iota(order.begin(), order.end(), std::size_t{0});
  // Best (largest fitness) first; stable so that ties keep sampling order, deterministically.
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return fitness[a] > fitness[b]; });

  Eigen::VectorXd y_w = Eigen::VectorXd::Zero(n_);
  for (int i = 0; i < p_.mu; ++i) y_w += p_.weights[std::size_t(i)] * steps_[order[std::size_t(i)]];
  ++updates_;
  const double n = static_cast<double>(n_);

  mean_ += sigma_ * y_w;  // c_m = 1

  p_sigma_ = (1.0 - p_.c_sigma) * p_sigma_ +
             std::sqrt(p_.c_sigma * (2.0 - p_.c_sigma) * p_.mu_eff) * inverseSqrtC(y_w);
  const double p_sigma_norm = p_sigma_.norm();
  // h_sigma stalls p_c while ||p_sigma|| is large, i.e. right after sigma was too small,
  // so that C does not grow too fast along the path in a linear surrounding.
  const double bias = std::sqrt(1.0 - std::pow(1.0 - p_.c_sigma, 2.0 * updates_));
  const bool h_sigma = p_sigma_norm / bias < (1.4 + 2.0 / (n + 1.0)) * p_.chi_n;

  p_c_ = (1.0 - p_.c_c) * p_c_;
  if (h_sigma) p_c_ += std::sqrt(p_.c_c * (2.0 - p_.c_c) * p_.mu_eff) * y_w;

  // Rank-mu with every weight; a negative weight's step is rescaled to Mahalanobis length
  // sqrt(n) (tutorial eq. 46), so that a long bad step cannot make C indefinite. A mirrored
  // point takes no negative weight (pycma's CMA_active_injected = 0): it was not drawn from
  // the distribution, and against a bound the worst points are mostly mirror images, whose
  // negative update would shrink C along the bound's normal and stall the descent there.
  double weight_sum = 0.0;
  Eigen::MatrixXd rank_mu = Eigen::MatrixXd::Zero(diagonal_ ? 1 : n_, diagonal_ ? 1 : n_);
  Eigen::VectorXd rank_mu_diagonal = Eigen::VectorXd::Zero(n_);
  for (std::size_t i = 0; i < lambda; ++i) {
    double w = p_.weights[i];
    if (w < 0.0 && mirrored_[order[i]]) w = 0.0;
    if (w == 0.0) continue;
    weight_sum += w;
    const Eigen::VectorXd& y = steps_[order[i]];
    if (w < 0.0) w *= n / std::max(inverseSqrtC(y).squaredNorm(), 1e-300);
    if (diagonal_) rank_mu_diagonal += w * y.cwiseProduct(y);
    else rank_mu += w * (y * y.transpose());
  }
  // delta(h_sigma) makes up for the variance p_c lost in a stalled step.
  const double delta = h_sigma ? 0.0 : p_.c_c * (2.0 - p_.c_c);
  const double decay = 1.0 + p_.c_1 * delta - p_.c_1 - p_.c_mu * weight_sum;
  if (diagonal_) {
    const Eigen::VectorXd diagonal = decay * c_.diagonal() + p_.c_1 * p_c_.cwiseProduct(p_c_) +
                                     p_.c_mu * rank_mu_diagonal;
    c_ = diagonal.asDiagonal();
  } else {
    c_ = decay * c_ + p_.c_1 * (p_c_ * p_c_.transpose()) + p_.c_mu * rank_mu;
  }

  const double exponent = (p_.c_sigma / p_.d_sigma) * (p_sigma_norm / p_.chi_n - 1.0);
  sigma_ *= std::exp(std::min(1.0, exponent));

  std::vector<double> sorted(lambda);
  for (std::size_t i = 0; i < lambda; ++i) sorted[i] = fitness[order[i]];
  if (!decompose()) {
    stop_reason_ = "ConditionCov";
    return false;
  }
  stop_reason_ = stoppingRule(sorted);
  return stop_reason_.empty();
}

bool Descent::decompose() {
  if (!c_.allFinite() || !std::isfinite(sigma_) || !(sigma_ > 0.0)) return false;
  if (diagonal_) {
    const Eigen::VectorXd diagonal = c_.diagonal();
    if (!(diagonal.minCoeff() > 0.0)) return false;
    if (diagonal.maxCoeff() > kMaxCondition * diagonal.minCoeff()) return false;
    d_ = diagonal.cwiseSqrt();
    return true;
  }
  // Rounding makes C slightly asymmetric; the solver reads one triangle only, so the other
  // would drift away from it unseen.
  const Eigen::MatrixXd symmetric = 0.5 * (c_ + c_.transpose());
  c_ = symmetric;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(c_);
  if (solver.info() != Eigen::Success) return false;
  const Eigen::VectorXd& eigenvalues = solver.eigenvalues();  // ascending
  if (!(eigenvalues[0] > 0.0)) return false;
  if (eigenvalues[n_ - 1] > kMaxCondition * eigenvalues[0]) return false;
  b_ = solver.eigenvectors();
  d_ = eigenvalues.cwiseSqrt();
  return true;
}

std::string Descent::stoppingRule(const std::vector<double>& sorted) {
  best_history_.push_back(sorted.front());
  if (best_history_.size() > history_length_) best_history_.pop_front();
  const bool history_full = best_history_.size() >= history_length_;
  if (history_full) {
    const auto [lo, hi] = std::minmax_element(best_history_.begin(), best_history_.end());
    if (*hi - *lo < kTolFunHist) return "TolFunHist";
    if (std::max(*hi, sorted.front()) - std::min(*lo, sorted.back()) < kTolFun) return "TolFun";
  }
  // A plateau: the best quarter of the population scores alike.
  const std::size_t k = static_cast<std::size_t>(std::ceil(0.1 + p_.lambda / 4.0)) - 1;
  flat_generations_ = sorted.front() == sorted[std::min(k, sorted.size() - 1)]
                          ? flat_generations_ + 1
                          : 0;
  if (flat_generations_ >= kFlatGenerations) return "flat fitness";
  if (sigma_ * c_.diagonal().cwiseSqrt().maxCoeff() < kTolX &&
      sigma_ * p_c_.cwiseAbs().maxCoeff() < kTolX)
    return "TolX";
  const Eigen::Index axis = updates_ % n_;
  const Eigen::VectorXd shifted =
      mean_ + 0.1 * sigma_ * d_[axis] * (diagonal_ ? Eigen::VectorXd(Eigen::VectorXd::Unit(n_, axis))
                                                   : Eigen::VectorXd(b_.col(axis)));
  if (shifted == mean_) return "NoEffectAxis";
  for (Eigen::Index i = 0; i < n_; ++i)
    if (mean_[i] + 0.2 * sigma_ * std::sqrt(c_(i, i)) == mean_[i]) return "NoEffectCoord";
  return "";
}

}  // namespace gaitforge::cmaes
