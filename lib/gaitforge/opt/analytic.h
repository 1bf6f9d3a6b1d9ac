#pragma once
// Standard analytic test functions as Problems, so optimizer behaviour is tested in
// milliseconds without physics. Each function f is MINIMIZED with f = 0 at its optimum; the
// Problem's fitness is -f (fitness is maximized everywhere in gaitforge), so "f < 1e-8" means
// "fitness > -1e-8".
//   sphere      f = sum x_i^2                                   optimum x = 0
//   ellipsoid   f = sum 10^(6 i/(n-1)) x_i^2 (conditioning 1e6) optimum x = 0
//   rosenbrock  f = sum 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2   optimum x = 1
//   rastrigin   f = 10 n + sum x_i^2 - 10 cos(2 pi x_i)         optimum x = 0, many local minima
//   ackley      f = -20 exp(-0.2 sqrt(mean x^2)) - exp(mean cos 2 pi x) + 20 + e   optimum x = 0
#include <memory>
#include <string>
#include <vector>

#include "gaitforge/core/thread_pool.h"
#include "gaitforge/opt/problem.h"

namespace gaitforge {

// The names accepted by analyticValue and AnalyticProblem.
const std::vector<std::string>& analyticFunctionNames();

// f(x) of the named function (minimized, 0 at the optimum). Throws Error for an unknown name.
double analyticValue(const std::string& function, const std::vector<double>& x);

class AnalyticProblem : public Problem {
 public:
  // Genes x0..x{n-1}, each in [lower, upper]. `threads` only splits batches (for tests that
  // check thread-count independence); the numbers never depend on it.
  AnalyticProblem(std::string function, int dimension, double lower, double upper,
                  int threads = 1);

  const std::vector<Gene>& genes() const override { return genes_; }
  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& batch) override;
  double failureFitness() const override;  // a very low finite value: -1e300

  const std::string& function() const { return function_; }
  long evaluations() const { return evaluations_; }  // total points evaluated so far

 private:
  std::string function_;
  std::vector<Gene> genes_;
  std::unique_ptr<ThreadPool> pool_;
  long evaluations_ = 0;
};

}  // namespace gaitforge
