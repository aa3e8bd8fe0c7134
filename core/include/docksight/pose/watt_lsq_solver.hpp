#pragma once
// The report's pose solver (Annex A, ALGORITHMS section 7).
//
// For each group of three LEDs the two camera-frame equations per LED are differenced
// against LED 1 (removing mu and nu); xi is solved from the equation with the largest |K21|
// and substituted into the other three, which are multiplied by K21 (weighting the group by
// its conditioning). All groups stack into B, and S(chi) = V^T (B^T B) V is minimised over the
// Euler angles chi = (phi, theta, psi) by Newton's method with the analytic gradient and
// Hessian, falling back to a restricted (trust-region) step when the Newton step is too long,
// S rises, or H is not positive definite. The position follows from sigma (xi, mu, nu) = Xi V.
#include <span>
#include <string>

#include <Eigen/Core>

#include "docksight/pose.hpp"
#include "docksight/pose/euler_least_squares.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

using Matrix39d = Eigen::Matrix<double, 3, 9>;

struct WattLsqResult final {
  bool converged = false;
  std::string message;                  // why not converged
  Pose pose;
  int iterations = 0;
  bool restricted_step_used = false;
  double cost = 0.0;                    // S at the solution
  double hessian_condition = 0.0;       // smallest / largest eigenvalue of H at the solution
};

// Everything of a result but the position, which each solver maps from the minimum's last
// iterate in its own way (one camera, or a rig's common frame); the angles and the cost only
// when that iterate is finite.
WattLsqResult resultWithoutPosition(const EulerMinimum& minimum);

class WattLsqSolver final {
 public:
  explicit WattLsqSolver(WattLsqOptions options = {}) : options_(options) {}

  // Builds B^T B and Xi from the LEDs' (P, Q) and body points (same order). Error for fewer
  // than three LEDs or when no group of three is usable.
  Status setObservations(std::span<const Eigen::Vector2d> normalised, std::span<const Eigen::Vector3d> body_m);

  // S, its gradient and Hessian at chi = (roll, pitch, yaw).
  double cost(const Eigen::Vector3d& chi) const;
  void costDerivatives(const Eigen::Vector3d& chi, double& s, Eigen::Vector3d& gradient,
                       Eigen::Matrix3d& hessian) const;
  // (xi, mu, nu) = Xi V / sigma for the rotation at chi.
  Eigen::Vector3d position(const Eigen::Vector3d& chi) const;

  // Minimises S from `start` (roll, pitch, yaw).
  WattLsqResult solve(const Eigen::Vector3d& start) const;

  const Matrix9d& normalMatrix() const { return cost_.quadratic; }
  const WattLsqOptions& options() const { return options_; }
  void setOptions(const WattLsqOptions& options) { options_ = options; }
  int groupCount() const { return groups_; }

 private:
  WattLsqOptions options_;
  EulerQuadraticCost cost_;             // B^T B only: one camera at the origin has no linear term
  Matrix39d xi_ = Matrix39d::Zero();    // Xi
  double sigma_ = 0.0;
  int groups_ = 0;
};

}  // namespace docksight::core
