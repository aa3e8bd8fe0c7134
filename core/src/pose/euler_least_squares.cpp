#include "docksight/pose/euler_least_squares.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "docksight/pose.hpp"

namespace docksight::core {

double EulerQuadraticCost::value(const Eigen::Vector3d& chi) const {
  const EulerRotation e = eulerRotation(chi, false);
  const Vector9d v = rowMajor(e.a);
  return v.dot(quadratic * v) + 2.0 * linear.dot(v) + constant;
}

void EulerQuadraticCost::derivatives(const Eigen::Vector3d& chi, double& s, Eigen::Vector3d& g,
                                     Eigen::Matrix3d& h) const {
  const EulerRotation e = eulerRotation(chi, true);
  const Vector9d v = rowMajor(e.a);
  Eigen::Matrix<double, 9, 3> dv;
  for (int k = 0; k < 3; ++k) dv.col(k) = rowMajor(e.first[k]);
  // dS/dV / 2 = M V + m; every derivative of S goes through it.
  const Vector9d mv = quadratic * v + linear;
  const Eigen::Matrix<double, 9, 3> mdv = quadratic * dv;
  s = v.dot(mv) + linear.dot(v) + constant;
  g = 2.0 * dv.transpose() * mv;
  h = 2.0 * dv.transpose() * mdv;
  for (int j = 0; j < 3; ++j) {
    for (int k = j; k < 3; ++k) {
      const double term = 2.0 * rowMajor(e.second[j][k]).dot(mv);
      h(j, k) += term;
      if (k != j) h(k, j) += term;
    }
  }
}

Eigen::Vector3d canonicalEulerAngles(const Eigen::Vector3d& chi) {
  Eigen::Vector3d out(wrapAngle(chi[0]), wrapAngle(chi[1]), wrapAngle(chi[2]));
  if (std::abs(out[1]) > std::numbers::pi / 2.0) {
    out[0] = wrapAngle(out[0] + std::numbers::pi);
    out[1] = wrapAngle(std::numbers::pi - out[1]);
    out[2] = wrapAngle(out[2] + std::numbers::pi);
  }
  return out;
}

// H is 3 x 3, so its eigen-decomposition makes |Delta(lambda)| explicit and lambda is found by
// bisection.
Eigen::Vector3d restrictedStep(const Eigen::Matrix3d& h, const Eigen::Vector3d& g, double radius) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(h);
  const Eigen::Vector3d values = eig.eigenvalues();    // ascending
  const Eigen::Matrix3d vectors = eig.eigenvectors();
  const Eigen::Vector3d gu = vectors.transpose() * g;
  const auto stepFor = [&](double lambda) -> Eigen::Vector3d {
    Eigen::Vector3d coefficients;
    for (int i = 0; i < 3; ++i) {
      const double d = values[i] + lambda;
      coefficients[i] = d > 0.0 ? -gu[i] / d : 0.0;
    }
    return vectors * coefficients;
  };
  const double scale = std::max(1.0, values.cwiseAbs().maxCoeff());
  const double lambda_low = std::max(0.0, -values[0]) + 1e-12 * scale;
  Eigen::Vector3d step = stepFor(lambda_low);
  if (values[0] > 0.0 && step.norm() <= radius) return step;
  if (step.norm() < radius) {
    // Hard case: G has (almost) no component along the lowest eigenvector; move along it to
    // the boundary, which lowers the quadratic model when that eigenvalue is not positive.
    const double extra = std::sqrt(std::max(0.0, radius * radius - step.squaredNorm()));
    return step + extra * vectors.col(0);
  }
  double lo = lambda_low;
  double hi = lambda_low + g.norm() / radius + scale;
  while (stepFor(hi).norm() > radius) hi *= 2.0;
  constexpr int kBisections = 60;
  for (int i = 0; i < kBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (stepFor(mid).norm() > radius) lo = mid; else hi = mid;
  }
  return stepFor(hi);
}

EulerMinimum minimiseEulerCost(const EulerQuadraticCost& cost, const Eigen::Vector3d& start,
                               const WattLsqOptions& options, const std::string& prefix) {
  EulerMinimum result;
  if (!start.allFinite()) {
    result.message = prefix + "the starting angles are not finite";
    return result;
  }
  Eigen::Vector3d chi = start;
  double trust_radius = options.max_newton_step_rad;
  double s = 0.0;
  Eigen::Vector3d g;
  Eigen::Matrix3d h;
  for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
    cost.derivatives(chi, s, g, h);
    const Eigen::LLT<Eigen::Matrix3d> llt(h);
    const bool positive_definite = llt.info() == Eigen::Success;
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    bool accepted = false;
    double step_norm = std::numeric_limits<double>::infinity();
    if (positive_definite) {
      step = -llt.solve(g);
      step_norm = step.norm();
      if (step_norm < options.step_tolerance_rad) {
        // Inside the tolerance S can only change by rounding; take the step and stop.
        chi += step;
        result.iterations = iteration;
        result.converged = true;
        break;
      }
      if (step_norm <= options.max_newton_step_rad) {
        const double s_new = cost.value(chi + step);
        if (s_new <= s || !options.allow_restricted_step) accepted = true;
      }
    } else if (!options.allow_restricted_step) {
      result.iterations = iteration;
      result.message = prefix + "Hessian not positive definite and the restricted step is off";
      break;
    }
    if (!accepted && !options.allow_restricted_step) {
      // Plain Newton only: take the step as it is (it may diverge; that is the comparison).
      accepted = std::isfinite(step_norm);
    }
    if (!accepted) {
      result.restricted_step_used = true;
      double radius = trust_radius;
      // A short Newton step that raised S: the quadratic model is poor even that far out.
      if (positive_definite && step_norm <= options.max_newton_step_rad) radius = std::min(radius, 0.5 * step_norm);
      constexpr int kMaxShrinks = 40;
      for (int shrink = 0; shrink < kMaxShrinks && !accepted; ++shrink) {
        step = restrictedStep(h, g, radius);
        const double s_new = cost.value(chi + step);
        const double predicted = -(g.dot(step) + 0.5 * step.dot(h * step));
        if (s_new < s) {
          accepted = true;
          const double ratio = predicted > 0.0 ? (s - s_new) / predicted : 0.0;
          const bool on_boundary = step.norm() >= 0.99 * radius;
          if (ratio > 0.75 && on_boundary) trust_radius = std::min(2.0 * radius, 4.0 * options.max_newton_step_rad);
          else if (ratio < 0.25) trust_radius = 0.25 * radius;
          else trust_radius = radius;
        } else {
          radius *= 0.25;
          if (radius < 1e-3 * options.step_tolerance_rad) break;
        }
      }
      if (!accepted) {
        // No descent even in a tiny region: chi is a stationary point of S to rounding.
        result.iterations = iteration;
        result.converged = true;
        break;
      }
      step_norm = step.norm();
    }
    chi += step;
    result.iterations = iteration;
    if (!chi.allFinite()) {
      result.message = prefix + "the iteration diverged";
      break;
    }
    if (step_norm < options.step_tolerance_rad) {
      result.converged = true;
      break;
    }
  }
  if (!result.converged && result.message.empty())
    result.message = prefix + "no convergence in " + std::to_string(options.max_iterations) + " iterations";
  result.iterate = chi;
  if (!chi.allFinite()) {
    result.converged = false;
    return result;
  }
  cost.derivatives(chi, s, g, h);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(h, Eigen::EigenvaluesOnly);
  const double largest = eig.eigenvalues().cwiseAbs().maxCoeff();
  result.hessian_condition = largest > 0.0 ? eig.eigenvalues()[0] / largest : 0.0;
  result.cost = s;
  result.chi = canonicalEulerAngles(chi);
  return result;
}

}  // namespace docksight::core
