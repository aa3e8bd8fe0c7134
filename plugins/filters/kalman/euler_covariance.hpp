#pragma once
// Between the solvers' pose parameterisation, (xi, mu, nu, roll, pitch, yaw), and the filter's,
// (xi, mu, nu) and a rotation error dtheta in camera axes with A = Exp(dtheta) A_hat (so3.hpp).
// To first order a change of the Euler angles d(chi) turns A by dtheta = E(chi) d(chi), where
// for A = Rz(psi) Ry(theta) Rx(phi) the columns of E are the camera-axis directions of the
// three rotation axes: Rz Ry x (roll), Rz y (pitch), z (yaw). det E = cos(pitch), so the map
// is singular only at pitch +-90 deg, where Euler angles themselves fail.
#include <optional>

#include "docksight/pose.hpp"
#include "docksight/pose_solution.hpp"

namespace docksight::plugins::kalman {

// E(chi): Euler-angle rates (roll, pitch, yaw) to the angular velocity in camera axes.
Eigen::Matrix3d eulerRateMatrix(const core::Pose& pose);
// E^-1; none within a hair of gimbal lock.
std::optional<Eigen::Matrix3d> inverseEulerRateMatrix(const core::Pose& pose);

// A 6x6 covariance over (position, Euler angles) as one over (position, dtheta): J C J^T with
// J = diag(I, E).
core::Matrix6d eulerToRotationErrorCovariance(const core::Matrix6d& euler_covariance, const core::Pose& pose);
// The way back, J^-1 C J^-T; none near gimbal lock, where the Euler variances are unbounded.
std::optional<core::Matrix6d> rotationErrorToEulerCovariance(const core::Matrix6d& covariance, const core::Pose& pose);

}  // namespace docksight::plugins::kalman
