#include "gaitforge/opt/analytic.h"

#include <cmath>

#include "gaitforge/core/error.h"

namespace gaitforge {

namespace {

constexpr double kPi = 3.14159265358979323846;

double sphere(const std::vector<double>& x) {
  double f = 0;
  for (double v : x) f += v * v;
  return f;
}

double ellipsoid(const std::vector<double>& x) {
  const std::size_t n = x.size();
  double f = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double exponent = n > 1 ? 6.0 * double(i) / double(n - 1) : 0.0;
    f += std::pow(10.0, exponent) * x[i] * x[i];
  }
  return f;
}

double rosenbrock(const std::vector<double>& x) {
  double f = 0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double a = x[i + 1] - x[i] * x[i];
    const double b = 1.0 - x[i];
    f += 100.0 * a * a + b * b;
  }
  return f;
}

double rastrigin(const std::vector<double>& x) {
  double f = 10.0 * double(x.size());
  for (double v : x) f += v * v - 10.0 * std::cos(2 * kPi * v);
  return f;
}

double ackley(const std::vector<double>& x) {
  const double n = double(x.size());
  double squares = 0, cosines = 0;
  for (double v : x) {
    squares += v * v;
    cosines += std::cos(2 * kPi * v);
  }
  const double f = -20.0 * std::exp(-0.2 * std::sqrt(squares / n)) - std::exp(cosines / n) +
                   20.0 + std::exp(1.0);
  return std::max(0.0, f);  // rounding can leave -4e-16 at the optimum
}

}  // namespace

const std::vector<std::string>& analyticFunctionNames() {
  static const std::vector<std::string> names = {"sphere", "ellipsoid", "rosenbrock",
                                                 "rastrigin", "ackley"};
  return names;
}

double analyticValue(const std::string& function, const std::vector<double>& x) {
  if (function == "sphere") return sphere(x);
  if (function == "ellipsoid") return ellipsoid(x);
  if (function == "rosenbrock") return rosenbrock(x);
  if (function == "rastrigin") return rastrigin(x);
  if (function == "ackley") return ackley(x);
  throw Error("unknown analytic function '" + function +
              "'; valid: sphere, ellipsoid, rosenbrock, rastrigin, ackley");
}

AnalyticProblem::AnalyticProblem(std::string function, int dimension, double lower, double upper,
                                 int threads)
    : function_(std::move(function)), pool_(std::make_unique<ThreadPool>(threads)) {
  GF_CHECK(dimension >= 1, "analytic problem: dimension must be at least 1, got " << dimension);
  GF_CHECK(lower < upper, "analytic problem: lower (" << lower << ") must be below upper ("
                                                      << upper << ")");
  analyticValue(function_, std::vector<double>(dimension, 0.0));  // refuses unknown names
  for (int i = 0; i < dimension; ++i)
    genes_.push_back({"x" + std::to_string(i), lower, upper, 0.0, ""});
}

std::vector<Evaluation> AnalyticProblem::evaluate(
    const std::vector<std::vector<double>>& batch) {
  std::vector<Evaluation> results(batch.size());
  pool_->parallelFor(batch.size(), [&](std::size_t i, int) {
    const double f = analyticValue(function_, batch[i]);
    results[i] = {-f, !std::isfinite(f)};
  });
  evaluations_ += static_cast<long>(batch.size());
  return results;
}

double AnalyticProblem::failureFitness() const { return -1e300; }

}  // namespace gaitforge
