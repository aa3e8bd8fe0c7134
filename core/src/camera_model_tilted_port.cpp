// The flat port when it is not square to the lens: its normal leans from the optical axis, so
// the refraction is no longer symmetric about the axis and the ray has to be traced in 3-D.
// The axially symmetric port keeps its own closed-form path in camera_model.cpp.
#include <cmath>

#include <Eigen/LU>

#include "docksight/camera_model.hpp"

namespace docksight::core {

namespace {

Eigen::Vector3d portNormal(const FlatPortRefraction& port) {
  return Eigen::Vector3d(1.0, std::tan(port.tilt_mu_rad), std::tan(port.tilt_nu_rad)).normalized();
}

// How far the water ray of `image_plane` misses `point`, as the difference of the tangents
// (mu / xi, nu / xi) of the direction to the point and of the ray: zero on the ray.
std::optional<Eigen::Vector2d> miss(const Eigen::Vector3d& point, const std::optional<Ray>& ray) {
  if (!ray) return std::nullopt;
  const Eigen::Vector3d to_point = point - ray->origin_m;
  if (!(to_point.x() > 0.0) || !(ray->direction.x() > 0.0)) return std::nullopt;
  return Eigen::Vector2d(to_point.y() / to_point.x() - ray->direction.y() / ray->direction.x(),
                         to_point.z() / to_point.x() - ray->direction.z() / ray->direction.x());
}

}  // namespace

std::optional<Ray> CameraModel::tiltedPortRay(const Eigen::Vector2d& image_plane) const {
  const FlatPortRefraction& port = *refraction;
  const double n = port.water_index;
  const Eigen::Vector3d normal = portNormal(port);
  // The air-side ray leaves the lens with tangents n * image_plane (C = n x' is the in-water
  // constant), meets the port plane through (d, 0, 0) and bends by Snell's law in vector form.
  const Eigen::Vector3d air = Eigen::Vector3d(1.0, n * image_plane.x(), n * image_plane.y()).normalized();
  const double cos_incidence = normal.dot(air);
  if (!(cos_incidence > 0.0)) return std::nullopt;
  const double reach = port.port_distance_m * normal.x() / cos_incidence;
  const double eta = 1.0 / n;
  const double cos_refracted = std::sqrt(1.0 - eta * eta * (1.0 - cos_incidence * cos_incidence));
  Ray ray;
  ray.origin_m = reach * air;
  ray.direction = (eta * air - (eta * cos_incidence - cos_refracted) * normal).normalized();
  if (!ray.origin_m.allFinite() || !ray.direction.allFinite() || !(ray.direction.x() > 0.0)) return std::nullopt;
  return ray;
}

std::optional<Eigen::Vector2d> CameraModel::tiltedPortImagePlane(const Eigen::Vector3d& point) const {
  const FlatPortRefraction& port = *refraction;
  // The point must be on the water side of the port.
  if (!(portNormal(port).dot(point - Eigen::Vector3d(port.port_distance_m, 0.0, 0.0)) > 0.0)) return std::nullopt;
  // Newton on the two image-plane coordinates, from the pinhole guess; the Jacobian by central
  // differences (the map is smooth and nearly linear, so a few steps reach rounding level).
  Eigen::Vector2d u(point.y() / point.x(), point.z() / point.x());
  constexpr int kMaxIterations = 40;
  constexpr double kStep = 1e-6;
  for (int i = 0; i < kMaxIterations; ++i) {
    const auto f = miss(point, tiltedPortRay(u));
    if (!f) return std::nullopt;
    Eigen::Matrix2d jacobian;
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d plus = u, minus = u;
      plus[k] += kStep;
      minus[k] -= kStep;
      const auto f_plus = miss(point, tiltedPortRay(plus));
      const auto f_minus = miss(point, tiltedPortRay(minus));
      if (!f_plus || !f_minus) return std::nullopt;
      jacobian.col(k) = (*f_plus - *f_minus) / (2.0 * kStep);
    }
    if (!(std::abs(jacobian.determinant()) > 1e-12)) return std::nullopt;
    const Eigen::Vector2d step = jacobian.inverse() * *f;
    u -= step;
    if (!u.allFinite()) return std::nullopt;
    if (step.norm() < 1e-15 * (1.0 + u.norm())) break;
  }
  const auto residual = miss(point, tiltedPortRay(u));
  if (!residual || residual->norm() > 1e-10) return std::nullopt;  // 1e-7 px at C = 1000 px
  return u;
}

}  // namespace docksight::core
