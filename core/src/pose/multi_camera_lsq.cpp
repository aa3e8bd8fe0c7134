#include "docksight/pose/multi_camera_lsq.hpp"

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace docksight::core {

namespace {

// One sighting equation in common-frame unknowns: w . T + b . V + d = 0.
struct SightingEquation final {
  Eigen::Vector3d w;
  Vector9d b;
  double d = 0.0;
};

SightingEquation equation(const Eigen::Vector3d& w, const Eigen::Vector3d& body_m, const Eigen::Vector3d& camera_m) {
  SightingEquation e;
  e.w = w;
  for (int r = 0; r < 3; ++r) e.b.segment<3>(3 * r) = w[r] * body_m;
  e.d = -w.dot(camera_m);
  return e;
}

// The 20 ways to take three of a group's six equations (sighting s owns equations 2s, 2s + 1),
// in the order ties are broken: first both equations of one sighting with one of a later
// sighting, as Annex A's "LED 1" pair with its P21 or Q21 pivot; then the rest.
constexpr std::array<std::array<int, 3>, 20> kSubsystems = {{
    {0, 1, 2}, {0, 1, 3}, {0, 1, 4}, {0, 1, 5}, {2, 3, 4}, {2, 3, 5},
    {0, 2, 3}, {1, 2, 3}, {0, 4, 5}, {1, 4, 5}, {2, 4, 5}, {3, 4, 5},
    {0, 2, 4}, {0, 2, 5}, {0, 3, 4}, {0, 3, 5}, {1, 2, 4}, {1, 2, 5}, {1, 3, 4}, {1, 3, 5},
}};

// Equal |det K| to this relative tolerance counts as a tie.
constexpr double kTieTolerance = 1e-12;

}  // namespace

Status MultiCameraLsq::setObservations(std::span<const RigView> views) {
  cost_ = EulerQuadraticCost{};
  xi_.setZero();
  xi0_.setZero();
  sigma_ = 0.0;
  groups_ = 0;
  std::vector<SightingEquation> equations;
  equations.reserve(2 * sightingCount(views));
  for (const RigView& view : views) {
    const PoseObservations& obs = *view.observations;
    for (std::size_t i = 0; i < obs.size(); ++i) {
      const Eigen::Vector2d& pq = obs.normalised[i];
      if (!pq.allFinite() || !obs.body_m[i].allFinite() || !view.rotation.allFinite() || !view.position_m.allFinite())
        return Status::error("multi-camera: non-finite input");
      equations.push_back(equation(view.rotation * Eigen::Vector3d(pq.x(), -1.0, 0.0), obs.body_m[i], view.position_m));
      equations.push_back(equation(view.rotation * Eigen::Vector3d(pq.y(), 0.0, -1.0), obs.body_m[i], view.position_m));
    }
  }
  const std::size_t n = equations.size() / 2;
  if (n < 3) return Status::error("multi-camera: " + std::to_string(n) + " LED sightings, at least 3 are needed");
  const std::size_t group_count = n * (n - 1) * (n - 2) / 6;
  rows_.resize(10, static_cast<Eigen::Index>(3 * group_count));
  // Every pair of equations' cross product, once: each group's 20 determinants and its
  // adjugate are then dot products and look-ups (most of the build's time otherwise).
  const std::size_t m = equations.size();
  crosses_.resize(m * m);
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b) crosses_[a * m + b] = equations[a].w.cross(equations[b].w);
  Eigen::Index used = 0;
  std::array<const SightingEquation*, 6> e{};
  std::array<std::size_t, 6> index{};  // into `equations`
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      for (std::size_t k = j + 1; k < n; ++k) {
        const std::array<std::size_t, 3> sightings{i, j, k};
        for (std::size_t s = 0; s < 3; ++s) {
          index[2 * s] = 2 * sightings[s];
          index[2 * s + 1] = 2 * sightings[s] + 1;
          e[2 * s] = &equations[index[2 * s]];
          e[2 * s + 1] = &equations[index[2 * s + 1]];
        }
        // Equations a < b of this group: their cross product.
        const auto cross = [&](int a, int b) -> const Eigen::Vector3d& {
          return crosses_[index[static_cast<std::size_t>(a)] * m + index[static_cast<std::size_t>(b)]];
        };
        std::array<double, 20> det{};
        double largest = 0.0;
        for (std::size_t c = 0; c < kSubsystems.size(); ++c) {
          const auto& sub = kSubsystems[c];
          det[c] = e[sub[0]]->w.dot(cross(sub[1], sub[2]));
          largest = std::max(largest, std::abs(det[c]));
        }
        if (!(largest > 0.0)) continue;  // no three of the six fix the position
        std::size_t chosen = 0;
        while (std::abs(det[chosen]) < largest * (1.0 - kTieTolerance)) ++chosen;
        const auto& sub = kSubsystems[chosen];
        const double d = det[chosen];
        // adj(K) = det(K) K^-1 has the columns k1 x k2, k2 x k0, k0 x k1 (k the rows of K).
        Eigen::Matrix3d adjugate;
        adjugate.col(0) = cross(sub[1], sub[2]);
        adjugate.col(1) = -cross(sub[0], sub[2]);
        adjugate.col(2) = cross(sub[0], sub[1]);
        Eigen::Matrix<double, 3, 9> bk;
        Eigen::Vector3d dk;
        for (int r = 0; r < 3; ++r) {
          bk.row(r) = e[sub[r]]->b.transpose();
          dk[r] = e[sub[r]]->d;
        }
        // det T = -adj(K) (B_K V + d_K); weighted by |det|: |det| T = -sign(det) adj(K) (...).
        const double sign = d > 0.0 ? 1.0 : -1.0;
        xi_.noalias() -= sign * adjugate * bk;
        xi0_.noalias() -= sign * adjugate * dk;
        sigma_ += std::abs(d);
        std::array<bool, 6> in_subsystem{};
        for (int r : sub) in_subsystem[static_cast<std::size_t>(r)] = true;
        for (std::size_t r = 0; r < 6; ++r) {
          if (in_subsystem[r]) continue;
          // det (w_r . T) = -(w_r^T adj(K)) (B_K V + d_K).
          const Eigen::RowVector3d u = e[r]->w.transpose() * adjugate;
          rows_.col(used).head<9>() = d * e[r]->b - (u * bk).transpose();
          rows_(9, used) = d * e[r]->d - u.dot(dk);
          ++used;
        }
        ++groups_;
      }
    }
  }
  if (groups_ == 0 || !(sigma_ > 0.0))
    return Status::error("multi-camera: no group of three sightings fixes the position");
  Eigen::Matrix<double, 10, 10> normal = Eigen::Matrix<double, 10, 10>::Zero();
  normal.selfadjointView<Eigen::Lower>().rankUpdate(rows_.leftCols(used));
  normal.triangularView<Eigen::StrictlyUpper>() = normal.transpose();
  cost_.quadratic = normal.topLeftCorner<9, 9>();
  cost_.linear = normal.block<9, 1>(0, 9);
  cost_.constant = normal(9, 9);
  return Status::ok();
}

Eigen::Vector3d MultiCameraLsq::position(const Eigen::Vector3d& chi) const {
  const EulerRotation e = eulerRotation(chi, false);
  return (xi_ * rowMajor(e.a) + xi0_) / sigma_;
}

WattLsqResult MultiCameraLsq::solve(const Eigen::Vector3d& start) const {
  WattLsqResult result;
  if (groups_ == 0) {
    result.message = "multi-camera: no observations";
    return result;
  }
  const EulerMinimum minimum = minimiseEulerCost(cost_, start, options_, "multi-camera: ");
  result = resultWithoutPosition(minimum);
  if (minimum.iterate.allFinite()) result.pose.position_m = position(minimum.iterate);
  return result;
}

}  // namespace docksight::core
