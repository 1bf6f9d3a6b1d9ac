#pragma once
// One CMA-ES descent between restarts (opt/cmaes.h describes the algorithm): its mean, step
// size, covariance and paths, the sampling of a generation and the update from its fitness,
// and the stopping rules that end it.
#include <Eigen/Dense>

#include <deque>
#include <string>
#include <vector>

#include "gaitforge/opt/cmaes.h"

namespace gaitforge::cmaes {

class Descent {
 public:
  Descent(const std::vector<double>& mean, double sigma, int lambda, bool active,
          CmaesCovariance covariance);

  int lambda() const { return p_.lambda; }
  // Draws this generation's lambda candidates (all in the box).
  void sample(StandardNormal& normal);
  const std::vector<Eigen::VectorXd>& points() const { return points_; }
  // Updates from the fitness of points() (maximized); false when a stopping rule ends the
  // descent, which stopReason() then names.
  bool update(const std::vector<double>& fitness);
  const std::string& stopReason() const { return stop_reason_; }

 private:
  // C^{-1/2} v = B D^{-1} B^T v.
  Eigen::VectorXd inverseSqrtC(const Eigen::VectorXd& v) const;
  // B and D from C; false when C (or sigma) is numerically broken or too ill-conditioned.
  bool decompose();
  // The rule that ends the descent after this generation, or "" (fitness sorted, best first).
  std::string stoppingRule(const std::vector<double>& sorted_fitness);

  Eigen::Index n_;
  bool diagonal_;
  Parameters p_;
  Eigen::VectorXd mean_;
  double sigma_;
  Eigen::MatrixXd c_;  // full covariance; with a diagonal one only its diagonal is used
  Eigen::MatrixXd b_;  // eigenvectors of C, as columns (the identity for a diagonal C)
  Eigen::VectorXd d_;  // square roots of the eigenvalues of C
  Eigen::VectorXd p_sigma_;
  Eigen::VectorXd p_c_;
  int updates_ = 0;
  std::size_t history_length_;
  std::deque<double> best_history_;
  int flat_generations_ = 0;
  std::vector<Eigen::VectorXd> points_;
  std::vector<Eigen::VectorXd> steps_;  // y = (x - m) / sigma, shortened if mirrored
  std::vector<bool> mirrored_;          // the point was mirrored into the box
  std::string stop_reason_;
};

}  // namespace gaitforge::cmaes
