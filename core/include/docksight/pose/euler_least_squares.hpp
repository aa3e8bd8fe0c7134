#pragma once
// The least squares on the Euler angles that Annex A (one camera) and Annex B (several cameras)
// share: a cost quadratic in V, the rows of A = Rz(psi) Ry(theta) Rx(phi) laid end to end,
//     S(chi) = V^T M V + 2 m^T V + s0,      chi = (phi, theta, psi),
// minimised by Newton's method with the analytic gradient and Hessian, falling back to a
// restricted (trust-region) step when the Newton step is too long, S rises, or H is not
// positive definite (ALGORITHMS section 7). One camera at the common frame's origin gives
// m = 0 and s0 = 0; a camera mounted away from the origin adds the linear and constant terms.
#include <string>

#include <Eigen/Core>

#include "docksight/pose/euler_derivatives.hpp"

namespace docksight::core {

using Matrix9d = Eigen::Matrix<double, 9, 9>;

struct WattLsqOptions final {
  double step_tolerance_rad = 1e-4;     // converged when |Delta| is below this (the report's)
  int max_iterations = 50;
  double max_newton_step_rad = 0.5;     // Delta_max: a longer plain Newton step is restricted
  bool allow_restricted_step = true;    // false: plain Newton only (for comparison)
  bool sort_and_weight = true;          // false: the report's unsorted, unweighted variant
};

struct EulerQuadraticCost final {
  Matrix9d quadratic = Matrix9d::Zero();  // M = B^T B
  Vector9d linear = Vector9d::Zero();     // m = B^T d
  double constant = 0.0;                  // s0 = d^T d

  double value(const Eigen::Vector3d& chi) const;
  void derivatives(const Eigen::Vector3d& chi, double& s, Eigen::Vector3d& gradient, Eigen::Matrix3d& hessian) const;
};

struct EulerMinimum final {
  bool converged = false;
  std::string message;              // why not converged
  Eigen::Vector3d chi = Eigen::Vector3d::Zero();  // canonical: each angle in (-pi, pi], |pitch| <= pi/2
  // The last iterate itself (the same rotation as chi up to rounding): positions are computed
  // from it so that the canonical rewrite cannot move them by even a rounding error.
  Eigen::Vector3d iterate = Eigen::Vector3d::Zero();
  int iterations = 0;
  bool restricted_step_used = false;
  double cost = 0.0;                // S at the solution
  double hessian_condition = 0.0;   // smallest / largest eigenvalue of H at the solution
};

// Minimises `cost` from `start`; `prefix` begins every message ("<solver>: ").
EulerMinimum minimiseEulerCost(const EulerQuadraticCost& cost, const Eigen::Vector3d& start,
                               const WattLsqOptions& options, const std::string& prefix);

// The restricted step: (H + lambda I) Delta = -G with |Delta| = radius (lambda >= 0), or the
// Newton step when H is positive definite and that step is inside the radius.
Eigen::Vector3d restrictedStep(const Eigen::Matrix3d& hessian, const Eigen::Vector3d& gradient, double radius);

// Pitch beyond +-90 deg is the same rotation as (phi + pi, pi - theta, psi + pi): the canonical
// triple, each angle wrapped to (-pi, pi], so that comparisons with truth are meaningful.
Eigen::Vector3d canonicalEulerAngles(const Eigen::Vector3d& chi);

}  // namespace docksight::core
