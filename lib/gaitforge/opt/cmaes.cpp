#include "gaitforge/opt/cmaes.h"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <deque>
#include <numeric>
#include <utility>

#include "gaitforge/core/error.h"

namespace gaitforge {

namespace {

// Stagnation thresholds (see cmaes.h).
constexpr double kTolX = 1e-12;
constexpr double kMaxCondition = 1e14;
constexpr double kTolFun = 1e-12;

bool insideBox(const Eigen::VectorXd& x) {
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (!(x[i] >= -1.0 && x[i] <= 1.0)) return false;
  }
  return true;
}

std::vector<double> toStd(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

// The state of one descent (between restarts).
class Descent {
 public:
  Descent(const std::vector<double>& mean, double sigma, int lambda)
      : n_(static_cast<Eigen::Index>(mean.size())),
        p_(cmaes::parameters(mean.size(), lambda)),
        mean_(Eigen::Map<const Eigen::VectorXd>(mean.data(), n_)),
        sigma_(sigma),
        c_(Eigen::MatrixXd::Identity(n_, n_)),
        b_(Eigen::MatrixXd::Identity(n_, n_)),
        d_(Eigen::VectorXd::Ones(n_)),
        p_sigma_(Eigen::VectorXd::Zero(n_)),
        p_c_(Eigen::VectorXd::Zero(n_)),
        history_length_(10 + static_cast<std::size_t>(
                                 std::ceil(30.0 * static_cast<double>(n_) / lambda))) {}

  int lambda() const { return p_.lambda; }

  // Draws this generation's lambda candidates into points_ (all in the box) and steps_.
  void sample(cmaes::StandardNormal& normal) {
    points_.assign(static_cast<std::size_t>(p_.lambda), Eigen::VectorXd(n_));
    steps_.assign(points_.size(), Eigen::VectorXd(n_));
    Eigen::VectorXd z(n_);
    for (std::size_t k = 0; k < points_.size(); ++k) {
      Eigen::VectorXd& x = points_[k];
      Eigen::VectorXd& y = steps_[k];
      bool inside = false;
      for (int draw = 0; draw < cmaes::kMaxDraws && !inside; ++draw) {
        for (Eigen::Index i = 0; i < n_; ++i) z[i] = normal();
        y = b_ * d_.cwiseProduct(z);
        x = mean_ + sigma_ * y;
        inside = insideBox(x);
      }
      if (inside) continue;
      for (Eigen::Index i = 0; i < n_; ++i) x[i] = cmaes::reflectIntoBox(x[i]);
      // The step the update sees is the one to the point evaluated; shortened (not the point)
      // so that a reflection cannot pass for a long, successful step.
      y = (x - mean_) / sigma_;
      const double length = inverseSqrtC(y).norm();
      const double c_y = std::sqrt(static_cast<double>(n_)) +
                         2.0 * static_cast<double>(n_) / static_cast<double>(n_ + 2);
      if (length > c_y) y *= c_y / length;
    }
  }

  const std::vector<Eigen::VectorXd>& points() const { return points_; }

  // The tutorial's update from the fitness of points_ (maximized). Returns false when the
  // descent stagnates (tolX, condition, tolFun; see cmaes.h).
  bool update(const std::vector<double>& fitness) {
    const auto lambda = static_cast<std::size_t>(p_.lambda);
    std::vector<std::size_t> order(lambda);
    std::iota(order.begin(), order.end(), std::size_t{0});
    // Best (largest fitness) first; stable so that ties keep sampling order, deterministically.
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return fitness[a] > fitness[b]; });

    Eigen::VectorXd y_w = Eigen::VectorXd::Zero(n_);
    for (int i = 0; i < p_.mu; ++i) {
      y_w += p_.weights[static_cast<std::size_t>(i)] * steps_[order[static_cast<std::size_t>(i)]];
    }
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

    // delta(h_sigma) makes up for the variance p_c lost in a stalled step.
    const double delta = h_sigma ? 0.0 : p_.c_c * (2.0 - p_.c_c);
    Eigen::MatrixXd rank_mu = Eigen::MatrixXd::Zero(n_, n_);
    for (int i = 0; i < p_.mu; ++i) {
      const Eigen::VectorXd& y = steps_[order[static_cast<std::size_t>(i)]];
      rank_mu += p_.weights[static_cast<std::size_t>(i)] * (y * y.transpose());
    }
    // The weights sum to 1, so the decay of the old C is 1 - c_1 - c_mu (+ c_1 delta).
    c_ = (1.0 + p_.c_1 * delta - p_.c_1 - p_.c_mu) * c_ +
         p_.c_1 * (p_c_ * p_c_.transpose()) + p_.c_mu * rank_mu;

    const double exponent = (p_.c_sigma / p_.d_sigma) * (p_sigma_norm / p_.chi_n - 1.0);
    sigma_ *= std::exp(std::min(1.0, exponent));

    // tolFun history: the best fitness of each generation of this descent.
    best_history_.push_back(fitness[order[0]]);
    if (best_history_.size() > history_length_) best_history_.pop_front();

    return decompose() && !stagnated();
  }

 private:
  // C^{-1/2} v = B D^{-1} B^T v.
  Eigen::VectorXd inverseSqrtC(const Eigen::VectorXd& v) const {
    return b_ * (b_.transpose() * v).cwiseQuotient(d_);
  }

  // B and D from C; false when C (or sigma) is numerically broken.
  bool decompose() {
    // Rounding makes C slightly asymmetric; the solver reads one triangle only, so the other
    // would drift away from it unseen.
    const Eigen::MatrixXd symmetric = 0.5 * (c_ + c_.transpose());
    c_ = symmetric;
    if (!c_.allFinite() || !std::isfinite(sigma_) || !(sigma_ > 0.0)) return false;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(c_);
    if (solver.info() != Eigen::Success) return false;
    const Eigen::VectorXd& eigenvalues = solver.eigenvalues();  // ascending
    if (!(eigenvalues[0] > 0.0)) return false;
    if (eigenvalues[n_ - 1] > kMaxCondition * eigenvalues[0]) return false;
    b_ = solver.eigenvectors();
    d_ = eigenvalues.cwiseSqrt();
    return true;
  }

  bool stagnated() const {
    if (sigma_ * c_.diagonal().cwiseSqrt().maxCoeff() < kTolX) return true;
    if (best_history_.size() >= history_length_) {
      const auto [lo, hi] = std::minmax_element(best_history_.begin(), best_history_.end());
      if (*hi - *lo < kTolFun) return true;
    }
    return false;
  }

  Eigen::Index n_;
  cmaes::Parameters p_;
  Eigen::VectorXd mean_;
  double sigma_;
  Eigen::MatrixXd c_;
  Eigen::MatrixXd b_;  // eigenvectors of C, as columns
  Eigen::VectorXd d_;  // square roots of the eigenvalues of C
  Eigen::VectorXd p_sigma_;
  Eigen::VectorXd p_c_;
  int updates_ = 0;
  std::size_t history_length_;
  std::deque<double> best_history_;
  std::vector<Eigen::VectorXd> points_;
  std::vector<Eigen::VectorXd> steps_;  // y = (x - m) / sigma, shortened if reflected
};

}  // namespace

const SettingsTable<CmaesSettings>& cmaesSettingsTable() {
  static const SettingsTable<CmaesSettings> table =
      SettingsTable<CmaesSettings>("cmaes")
          .integer("population", &CmaesSettings::population, SettingRange::closed(0, 100000),
                   "points per generation; 0 = 4 + floor(3 ln n)")
          .number("initial_step", &CmaesSettings::initial_step, SettingRange::closed(1e-6, 2), "",
                  "initial step size sigma in the [-1, 1] encoding")
          .integer("restarts", &CmaesSettings::restarts, SettingRange::closed(0, 20),
                   "IPOP restarts, each doubling the population")
          // Recombination needs two parents at least.
          .rule("population", [](const CmaesSettings& s) {
            return s.population == 1 ? "must be 0 (the default) or at least 2, got 1" : "";
          });
  return table;
}

int cmaesDefaultPopulation(std::size_t dimension) {
  GF_CHECK(dimension >= 1, "cmaes: dimension must be at least 1");
  return 4 + static_cast<int>(std::floor(3.0 * std::log(static_cast<double>(dimension))));
}

Cmaes::Cmaes(CmaesSettings settings) : settings_(settings) { cmaesSettingsTable().check(settings_); }

namespace cmaes {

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

Parameters parameters(std::size_t dimension, int lambda) {
  GF_CHECK(dimension >= 1, "cmaes: dimension must be at least 1");
  GF_CHECK(lambda >= 2, "cmaes: lambda must be at least 2, got " << lambda);
  const double n = static_cast<double>(dimension);
  Parameters p;
  p.lambda = lambda;
  p.mu = lambda / 2;
  p.weights.resize(static_cast<std::size_t>(p.mu));
  double sum = 0.0;
  for (int i = 0; i < p.mu; ++i) {
    p.weights[static_cast<std::size_t>(i)] =
        std::log((lambda + 1.0) / 2.0) - std::log(static_cast<double>(i + 1));
    sum += p.weights[static_cast<std::size_t>(i)];
  }
  double sum_squares = 0.0;
  for (double& w : p.weights) {
    w /= sum;
    sum_squares += w * w;
  }
  p.mu_eff = 1.0 / sum_squares;
  p.c_sigma = (p.mu_eff + 2.0) / (n + p.mu_eff + 5.0);
  p.d_sigma =
      1.0 + 2.0 * std::max(0.0, std::sqrt((p.mu_eff - 1.0) / (n + 1.0)) - 1.0) + p.c_sigma;
  p.c_c = (4.0 + p.mu_eff / n) / (n + 4.0 + 2.0 * p.mu_eff / n);
  p.c_1 = 2.0 / ((n + 1.3) * (n + 1.3) + p.mu_eff);
  p.c_mu = std::min(1.0 - p.c_1, 2.0 * (p.mu_eff - 2.0 + 1.0 / p.mu_eff) /
                                     ((n + 2.0) * (n + 2.0) + p.mu_eff));
  p.chi_n = std::sqrt(n) * (1.0 - 1.0 / (4.0 * n) + 1.0 / (21.0 * n * n));
  return p;
}

}  // namespace cmaes

OptimizationResult Cmaes::run(Problem& problem, const RunOptions& options) {
  const CmaesSettings& s = settings_;
  const std::vector<Gene>& genes = problem.genes();
  GF_CHECK(!genes.empty(), "cmaes: the problem has no genes");
  const std::size_t n = genes.size();
  int lambda = s.population > 0 ? s.population : cmaesDefaultPopulation(n);
  GF_CHECK(options.budget >= lambda,
           "cmaes: a budget of " << options.budget << " evaluations does not fit the first "
                                 << "generation of " << lambda);

  OptimizationResult result;
  RunLedger ledger(problem, result, std::chrono::steady_clock::now());
  Rng rng(options.seed);
  // The mean is drawn before any normal deviate, as cmaes::initialMean documents.
  std::vector<double> mean = cmaes::initialMean(n, rng);
  cmaes::StandardNormal normal(rng);
  Descent descent(mean, s.initial_step, lambda);
  int restarts_left = s.restarts;

  for (;;) {
    descent.sample(normal);
    std::vector<std::vector<double>> encoded;
    encoded.reserve(descent.points().size());
    for (const auto& x : descent.points()) encoded.push_back(toStd(x));
    std::vector<std::vector<double>> batch;
    batch.reserve(encoded.size());
    for (const auto& e : encoded) batch.push_back(decodeGenes(genes, e));
    const std::vector<Evaluation> evaluations = problem.evaluate(batch);
    GF_CHECK(evaluations.size() == batch.size(),
             "cmaes: the problem returned " << evaluations.size()
                                            << " evaluations for a batch of " << batch.size());

    std::vector<double> fitness(encoded.size());
    for (std::size_t i = 0; i < encoded.size(); ++i) {
      fitness[i] = ledger.record(evaluations[i], encoded[i]);
    }

    const GenerationRecord record = ledger.addGeneration(fitness);
    if (options.on_generation) options.on_generation(record);

    // A natural end is checked first: `stopped` means the run was cut short.
    if (!descent.update(fitness)) {
      // Doubling is refused when it could not fit an int; no budget would reach it anyway.
      if (restarts_left == 0 || lambda > INT_MAX / 2) break;
      --restarts_left;
      lambda *= 2;
      mean = cmaes::initialMean(n, rng);
      descent = Descent(mean, s.initial_step, lambda);
    }
    if (result.evaluations + descent.lambda() > options.budget) break;
    if (options.stop != nullptr && options.stop->load()) {
      result.stopped = true;
      break;
    }
  }

  result.best_genes = decodeGenes(genes, result.best_encoded);
  return result;
}

}  // namespace gaitforge
