#include "euler_covariance.hpp"

#include <cmath>

namespace docksight::plugins::kalman {

namespace {

// |cos(pitch)| below this is taken for gimbal lock: E^-1 would amplify noise by more than 1e9.
constexpr double kGimbalLockCos = 1e-9;

core::Matrix6d blockJacobian(const Eigen::Matrix3d& angle_block) {
  core::Matrix6d j = core::Matrix6d::Identity();
  j.bottomRightCorner<3, 3>() = angle_block;
  return j;
}

}  // namespace

Eigen::Matrix3d eulerRateMatrix(const core::Pose& pose) {
  const double sp = std::sin(pose.pitch_rad), cp = std::cos(pose.pitch_rad);
  const double sy = std::sin(pose.yaw_rad), cy = std::cos(pose.yaw_rad);
  Eigen::Matrix3d e;
  e << cp * cy, -sy, 0.0,
       cp * sy, cy, 0.0,
       -sp, 0.0, 1.0;
  return e;
}

std::optional<Eigen::Matrix3d> inverseEulerRateMatrix(const core::Pose& pose) {
  const double sp = std::sin(pose.pitch_rad), cp = std::cos(pose.pitch_rad);
  if (std::abs(cp) < kGimbalLockCos) return std::nullopt;
  const double sy = std::sin(pose.yaw_rad), cy = std::cos(pose.yaw_rad);
  // Inverted by hand from eulerRateMatrix (det = cos(pitch)).
  Eigen::Matrix3d inverse;
  inverse << cy / cp, sy / cp, 0.0,
             -sy, cy, 0.0,
             sp * cy / cp, sp * sy / cp, 1.0;
  return inverse;
}

core::Matrix6d eulerToRotationErrorCovariance(const core::Matrix6d& euler_covariance, const core::Pose& pose) {
  const core::Matrix6d j = blockJacobian(eulerRateMatrix(pose));
  return j * euler_covariance * j.transpose();
}

std::optional<core::Matrix6d> rotationErrorToEulerCovariance(const core::Matrix6d& covariance, const core::Pose& pose) {
  const auto inverse = inverseEulerRateMatrix(pose);
  if (!inverse) return std::nullopt;
  const core::Matrix6d j = blockJacobian(*inverse);
  return j * covariance * j.transpose();
}

}  // namespace docksight::plugins::kalman
