#include "so3.hpp"

#include <cmath>

namespace docksight::plugins::kalman {

namespace {

// Below this angle the closed forms divide small by small: their Taylor series take over.
constexpr double kSmallAngle_rad = 1e-6;

}  // namespace

Eigen::Quaterniond expMap(const Eigen::Vector3d& phi_rad) {
  const double angle = phi_rad.norm();
  if (angle < kSmallAngle_rad) {
    // sin(a/2)/a ~ 1/2: first order, renormalised.
    return Eigen::Quaterniond(1.0, 0.5 * phi_rad.x(), 0.5 * phi_rad.y(), 0.5 * phi_rad.z()).normalized();
  }
  const double half = 0.5 * angle;
  const Eigen::Vector3d axis_sin = phi_rad * (std::sin(half) / angle);
  return Eigen::Quaterniond(std::cos(half), axis_sin.x(), axis_sin.y(), axis_sin.z());
}

Eigen::Vector3d logMap(const Eigen::Quaterniond& q_in) {
  // q and -q are one rotation: the one with w >= 0 gives the angle within [0, pi].
  Eigen::Quaterniond q = q_in.normalized();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const double sin_half = q.vec().norm();
  if (sin_half < 0.5 * kSmallAngle_rad) return 2.0 * q.vec() / q.w();
  const double angle = 2.0 * std::atan2(sin_half, q.w());
  return q.vec() * (angle / sin_half);
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(),
       v.z(), 0.0, -v.x(),
       -v.y(), v.x(), 0.0;
  return m;
}

Eigen::Matrix3d leftJacobian(const Eigen::Vector3d& phi_rad) {
  const double angle = phi_rad.norm();
  const Eigen::Matrix3d k = skew(phi_rad);
  if (angle < kSmallAngle_rad) return Eigen::Matrix3d::Identity() + 0.5 * k;
  const double a2 = angle * angle;
  return Eigen::Matrix3d::Identity() + ((1.0 - std::cos(angle)) / a2) * k +
         ((angle - std::sin(angle)) / (a2 * angle)) * (k * k);
}

}  // namespace docksight::plugins::kalman
