#include "gaitforge/opt/cmaes.h"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <memory>
#include <numeric>
#include <utility>

#include "gaitforge/core/error.h"
#include "gaitforge/opt/cmaes_descent.h"

namespace gaitforge {

namespace {

std::vector<double> toStd(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

}  // namespace

const SettingsTable<CmaesSettings>& cmaesSettingsTable() {
  using S = CmaesSettings;
  static const SettingsTable<S> table =
      SettingsTable<S>("cmaes")
          .integer("population", &S::population, SettingRange::closed(0, 100000),
                   "points per generation; 0 = 4 + floor(3 ln n)")
          .number("initial_step", &S::initial_step, SettingRange::closed(1e-6, 2), "",
                  "initial step size sigma in the [-1, 1] encoding")
          .integer("restarts", &S::restarts, SettingRange::closed(0, 1000),
                   "most restarts after the first descent (the budget ends the run anyway)")
          .choice("restart_strategy", &S::restart_strategy,
                  {{"ipop", CmaesRestarts::Ipop}, {"bipop", CmaesRestarts::Bipop}},
                  "ipop: lambda doubles at every restart; bipop: that, interleaved with small "
                  "populations and steps")
          .choice("restart_mean", &S::restart_mean,
                  {{"random", CmaesRestartMean::Random}, {"start", CmaesRestartMean::Start}},
                  "a restart's mean: a new uniform draw in the box, or the first descent's "
                  "(pycma's behaviour with a fixed x0)")
          .choice("active", &S::active, {{"on", true}, {"off", false}},
                  "the negative-weight covariance update (pycma's default)")
          .choice("covariance", &S::covariance,
                  {{"full", CmaesCovariance::Full}, {"diagonal", CmaesCovariance::Diagonal}},
                  "full, or diagonal (sep-CMA: for dimensions above about 30)")
          // Recombination needs two parents at least.
          .rule("population", [](const S& s) {
            return s.population == 1 ? "must be 0 (the default) or at least 2, got 1" : "";
          });
  return table;
}

int cmaesDefaultPopulation(std::size_t dimension) {
  GF_CHECK(dimension >= 1, "cmaes: dimension must be at least 1");
  return 4 + static_cast<int>(std::floor(3.0 * std::log(static_cast<double>(dimension))));
}

Cmaes::Cmaes(CmaesSettings settings) : settings_(settings) { cmaesSettingsTable().check(settings_); }


OptimizationResult Cmaes::run(Problem& problem, const RunOptions& options) {
  const CmaesSettings& s = settings_;
  const std::vector<Gene>& genes = problem.genes();
  GF_CHECK(!genes.empty(), "cmaes: the problem has no genes");
  const std::size_t n = genes.size();
  const int lambda_0 = static_cast<int>(firstBatch(n));
  GF_CHECK(options.budget >= lambda_0,
           "cmaes: a budget of " << options.budget << " evaluations does not fit the first "
                                 << "generation of " << lambda_0);

  OptimizationResult result;
  RunLedger ledger(problem, result, std::chrono::steady_clock::now());
  Rng rng(options.seed);
  // The mean is drawn before any normal deviate, as cmaes::initialMean documents.
  const std::vector<double> start_mean = cmaes::initialMean(n, rng);
  std::vector<double> mean = start_mean;
  cmaes::StandardNormal normal(rng);
  auto descent = std::make_unique<cmaes::Descent>(mean, s.initial_step, lambda_0, s.active,
                                                  s.covariance);
  int restarts_left = s.restarts;
  // BIPOP's bookkeeping: the large regime's last population and what each regime has spent.
  int lambda_large = lambda_0;
  long spent_large = 0, spent_small = 0;
  bool small_regime = false;

  for (;;) {
    descent->sample(normal);
    std::vector<std::vector<double>> encoded;
    encoded.reserve(descent->points().size());
    for (const auto& x : descent->points()) encoded.push_back(toStd(x));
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
    (small_regime ? spent_small : spent_large) += descent->lambda();

    const GenerationRecord record = ledger.addGeneration(fitness);
    if (options.on_generation) options.on_generation(record);

    // A natural end is checked first: `stopped` means the run was cut short.
    if (!descent->update(fitness)) {
      if (restarts_left == 0) break;
      --restarts_left;
      int lambda = 0;
      double sigma = s.initial_step;
      small_regime = s.restart_strategy == CmaesRestarts::Bipop && spent_small < spent_large;
      if (small_regime) {
        const double u = rng.uniform(0.0, 1.0);
        lambda = std::max(2, static_cast<int>(std::floor(
                                 lambda_0 * std::pow(0.5 * lambda_large / lambda_0, u * u))));
        sigma = s.initial_step * std::pow(10.0, -2.0 * u);
      } else {
        // Doubling is refused when it could not fit an int; no budget would reach it anyway.
        if (lambda_large > INT_MAX / 2) break;
        lambda_large *= 2;
        lambda = lambda_large;
      }
      mean = s.restart_mean == CmaesRestartMean::Random ? cmaes::initialMean(n, rng) : start_mean;
      descent = std::make_unique<cmaes::Descent>(mean, sigma, lambda, s.active, s.covariance);
    }
    if (result.evaluations + descent->lambda() > options.budget) break;
    if (options.stop != nullptr && options.stop->load()) {
      result.stopped = true;
      break;
    }
  }

  result.best_genes = decodeGenes(genes, result.best_encoded);
  return result;
}

}  // namespace gaitforge
