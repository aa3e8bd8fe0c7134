#include "docksight/calibration/least_squares.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

namespace docksight::core {

namespace {

constexpr double kInitialDamping = 1e-3;
constexpr double kMaxDamping = 1e12;

}  // namespace

Result<LeastSquaresSolution> solveLevenbergMarquardt(const ResidualFunction& function, const Eigen::VectorXd& x0,
                                                     const LeastSquaresOptions& options) {
  LeastSquaresSolution solution;
  solution.x = x0;
  if (!function(solution.x, solution.residuals, &solution.jacobian))
    return Status::error("the model cannot be evaluated at the starting values");
  solution.cost = solution.residuals.squaredNorm();
  double damping = kInitialDamping;
  Eigen::VectorXd trial_residuals;
  while (solution.iterations < options.max_iterations) {
    ++solution.iterations;
    const Eigen::MatrixXd normal = solution.jacobian.transpose() * solution.jacobian;
    const Eigen::VectorXd gradient = solution.jacobian.transpose() * solution.residuals;
    // A parameter the residuals do not depend on keeps a tiny diagonal so the system stays
    // solvable; the covariance step reports it as unobservable.
    Eigen::VectorXd scale = normal.diagonal().cwiseMax(1e-300);
    bool accepted = false;
    while (!accepted && damping < kMaxDamping) {
      Eigen::MatrixXd damped = normal;
      damped.diagonal() += damping * scale;
      const Eigen::VectorXd step = damped.ldlt().solve(-gradient);
      if (!step.allFinite()) {
        damping *= 10.0;
        continue;
      }
      const Eigen::VectorXd trial = solution.x + step;
      if (!function(trial, trial_residuals, nullptr) || !(trial_residuals.squaredNorm() < solution.cost)) {
        damping *= 10.0;
        continue;
      }
      const double trial_cost = trial_residuals.squaredNorm();
      const double decrease = solution.cost - trial_cost;
      const bool small_step = step.norm() <= options.relative_tolerance * (solution.x.norm() + options.relative_tolerance);
      solution.x = trial;
      if (!function(solution.x, solution.residuals, &solution.jacobian))
        return Status::error("the model's derivatives cannot be evaluated at an accepted step");
      solution.cost = solution.residuals.squaredNorm();
      accepted = true;
      damping = std::max(damping / 10.0, 1e-12);
      if (decrease <= options.relative_tolerance * trial_cost || small_step) {
        solution.converged = true;
        return solution;
      }
    }
    // No step lowers the cost at any damping: x is a minimum to the residuals' precision.
    if (!accepted) {
      solution.converged = true;
      return solution;
    }
  }
  return solution;
}

}  // namespace docksight::core
