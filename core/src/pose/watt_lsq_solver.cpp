#include "docksight/pose/watt_lsq_solver.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace docksight::core {

namespace {

// One LED-pair difference equation: c xi + r . V = 0.
struct DifferenceRow final {
  double c = 0.0;
  Vector9d r = Vector9d::Zero();
};

// Rows "21" (b = LED 2) or "31" (b = LED 3) against LED 1 (index a); P uses row a2 of A, Q row a3.
DifferenceRow differenceP(const Eigen::Vector2d& k1, const Eigen::Vector3d& x1, const Eigen::Vector2d& k2,
                          const Eigen::Vector3d& x2) {
  DifferenceRow row;
  row.c = k2.x() - k1.x();
  row.r.segment<3>(0) = k2.x() * x2 - k1.x() * x1;
  row.r.segment<3>(3) = -(x2 - x1);
  return row;
}

DifferenceRow differenceQ(const Eigen::Vector2d& k1, const Eigen::Vector3d& x1, const Eigen::Vector2d& k2,
                          const Eigen::Vector3d& x2) {
  DifferenceRow row;
  row.c = k2.y() - k1.y();
  row.r.segment<3>(0) = k2.y() * x2 - k1.y() * x1;
  row.r.segment<3>(6) = -(x2 - x1);
  return row;
}

}  // namespace

Status WattLsqSolver::setObservations(std::span<const Eigen::Vector2d> pq, std::span<const Eigen::Vector3d> x) {
  cost_ = EulerQuadraticCost{};
  xi_.setZero();
  sigma_ = 0.0;
  groups_ = 0;
  const std::size_t n = pq.size();
  if (x.size() != n) return Status::error("watt-lsq: normalised points and body points differ in count");
  if (n < 3) return Status::error("watt-lsq: " + std::to_string(n) + " LEDs, at least 3 are needed");
  for (std::size_t i = 0; i < n; ++i)
    if (!pq[i].allFinite() || !x[i].allFinite()) return Status::error("watt-lsq: non-finite input");

  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      for (std::size_t k = j + 1; k < n; ++k) {
        std::array<std::size_t, 3> order{i, j, k};
        if (options_.sort_and_weight) {
          // LEDs 1 and 2 are the pair with the largest |P21| or |Q21|.
          const auto spread = [&](std::size_t a, std::size_t b) { return (pq[a] - pq[b]).cwiseAbs().maxCoeff(); };
          const double sij = spread(i, j), sik = spread(i, k), sjk = spread(j, k);
          if (sik >= sij && sik >= sjk) order = {i, k, j};
          else if (sjk >= sij && sjk >= sik) order = {j, k, i};
        }
        const auto& k1 = pq[order[0]]; const auto& x1 = x[order[0]];
        const auto& k2 = pq[order[1]]; const auto& x2 = x[order[1]];
        const auto& k3 = pq[order[2]]; const auto& x3 = x[order[2]];
        const std::array<DifferenceRow, 4> rows{differenceP(k1, x1, k2, x2), differenceQ(k1, x1, k2, x2),
                                                differenceP(k1, x1, k3, x3), differenceQ(k1, x1, k3, x3)};
        const int pivot = std::abs(rows[0].c) >= std::abs(rows[1].c) ? 0 : 1;
        const double k21 = rows[pivot].c;
        if (!(std::abs(k21) > 0.0)) continue;  // three LEDs on one pixel: the group carries nothing
        const double weight = options_.sort_and_weight ? 1.0 : 1.0 / k21;
        for (int r = 0; r < 4; ++r) {
          if (r == pivot) continue;
          const Vector9d b = weight * (k21 * rows[r].r - rows[r].c * rows[pivot].r);
          cost_.quadratic.noalias() += b * b.transpose();
        }
        // Position: |K21| xi = -sign(K21) r_p . V, then mu and nu from LED 1's equations.
        const double sign = k21 > 0.0 ? 1.0 : -1.0;
        const double magnitude = std::abs(k21);
        const Vector9d xi_row = -sign * rows[pivot].r;
        Vector9d mu_row = k1.x() * xi_row;
        mu_row.segment<3>(0) += magnitude * k1.x() * x1;
        mu_row.segment<3>(3) -= magnitude * x1;
        Vector9d nu_row = k1.y() * xi_row;
        nu_row.segment<3>(0) += magnitude * k1.y() * x1;
        nu_row.segment<3>(6) -= magnitude * x1;
        xi_.row(0) += xi_row.transpose();
        xi_.row(1) += mu_row.transpose();
        xi_.row(2) += nu_row.transpose();
        sigma_ += magnitude;
        ++groups_;
      }
    }
  }
  if (groups_ == 0 || !(sigma_ > 0.0))
    return Status::error("watt-lsq: every group of three LEDs projects onto one pixel");
  return Status::ok();
}

double WattLsqSolver::cost(const Eigen::Vector3d& chi) const { return cost_.value(chi); }

void WattLsqSolver::costDerivatives(const Eigen::Vector3d& chi, double& s, Eigen::Vector3d& g,
                                    Eigen::Matrix3d& h) const {
  cost_.derivatives(chi, s, g, h);
}

Eigen::Vector3d WattLsqSolver::position(const Eigen::Vector3d& chi) const {
  const EulerRotation e = eulerRotation(chi, false);
  return xi_ * rowMajor(e.a) / sigma_;
}

WattLsqResult WattLsqSolver::solve(const Eigen::Vector3d& start) const {
  WattLsqResult result;
  if (groups_ == 0) {
    result.message = "watt-lsq: no observations";
    return result;
  }
  const EulerMinimum minimum = minimiseEulerCost(cost_, start, options_, "watt-lsq: ");
  result = resultWithoutPosition(minimum);
  if (minimum.iterate.allFinite()) result.pose.position_m = position(minimum.iterate);
  return result;
}

WattLsqResult resultWithoutPosition(const EulerMinimum& minimum) {
  WattLsqResult result;
  result.converged = minimum.converged;
  result.message = minimum.message;
  result.iterations = minimum.iterations;
  result.restricted_step_used = minimum.restricted_step_used;
  if (!minimum.iterate.allFinite()) return result;
  result.cost = minimum.cost;
  result.hessian_condition = minimum.hessian_condition;
  result.pose.roll_rad = minimum.chi[0];
  result.pose.pitch_rad = minimum.chi[1];
  result.pose.yaw_rad = minimum.chi[2];
  return result;
}

}  // namespace docksight::core
