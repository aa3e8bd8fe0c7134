#pragma once
// Levenberg-Marquardt for a small dense nonlinear least-squares problem: minimise |r(x)|^2
// given r and its Jacobian. Marquardt's scaling (the damping is proportional to diag(J^T J))
// makes the steps independent of the parameters' units (pixels, metres, dimensionless).
#include <functional>

#include <Eigen/Core>

#include "docksight/status.hpp"

namespace docksight::core {

// Residuals at x and, when `jacobian` is given, dr/dx (rows: residuals, columns: parameters).
// False when the model cannot be evaluated at x (a step went where a point no longer projects);
// the solver then takes a shorter step.
using ResidualFunction = std::function<bool(const Eigen::VectorXd& x, Eigen::VectorXd& residuals,
                                            Eigen::MatrixXd* jacobian)>;

struct LeastSquaresOptions final {
  int max_iterations = 100;
  // Converged when an accepted step lowers the cost by less than this fraction of it, or
  // moves x by less than this fraction of |x|.
  double relative_tolerance = 1e-12;
};

struct LeastSquaresSolution final {
  Eigen::VectorXd x;
  Eigen::VectorXd residuals;
  Eigen::MatrixXd jacobian;  // at x
  double cost = 0.0;         // |residuals|^2
  int iterations = 0;
  bool converged = false;
};

// Error when r cannot be evaluated at x0.
Result<LeastSquaresSolution> solveLevenbergMarquardt(const ResidualFunction& function, const Eigen::VectorXd& x0,
                                                     const LeastSquaresOptions& options = {});

}  // namespace docksight::core
