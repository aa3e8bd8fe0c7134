#pragma once
// The error-state Kalman filter's model: constant velocity in position and constant angular
// velocity on the rotation manifold, driven by white acceleration noise. The nominal state
// holds the orientation as a quaternion; the 12-element error state is
//   [dp (m), dv (m/s), dtheta (rad), domega (rad/s)], all in camera axes,
// with the true orientation A = Exp(dtheta) A_hat (so3.hpp). Only the error state is Gaussian,
// so angles never wrap inside the filter.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "docksight/pose_solution.hpp"

namespace docksight::plugins::kalman {

using Matrix12d = Eigen::Matrix<double, 12, 12>;
using Vector12d = Eigen::Matrix<double, 12, 1>;

// Offsets of the blocks of the error state.
inline constexpr int kPosition = 0;
inline constexpr int kVelocity = 3;
inline constexpr int kAttitude = 6;
inline constexpr int kAngularVelocity = 9;

struct PoseState final {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body to camera axes (A)
  Eigen::Vector3d angular_velocity_rps = Eigen::Vector3d::Zero();   // camera axes
  Matrix12d covariance = Matrix12d::Identity();
};

// Spectral densities of the white accelerations: each velocity component random-walks by
// sqrt(density * t).
struct ProcessNoise final {
  double acceleration_m2ps3 = 0.0;
  double angular_acceleration_rad2ps3 = 0.0;
};

// A pose measurement in the filter's parameterisation: covariance over (position, dtheta).
struct PoseMeasurement final {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  core::Matrix6d covariance = core::Matrix6d::Identity();
  // The solver found another pose that fits about as well (a three-LED P3P): worth comparing
  // with a prediction, not worth starting from.
  bool ambiguous = false;
};

struct Innovation final {
  core::Vector6d residual = core::Vector6d::Zero();       // (position, rotation vector)
  core::Matrix6d covariance = core::Matrix6d::Identity();  // S = H P H^T + R
  core::Matrix6d covariance_inverse = core::Matrix6d::Identity();
  double nis = 0.0;                                        // residual^T S^-1 residual
  bool valid = false;                                      // S was positive definite
};

// Moves the state `dt_s` seconds on (dt_s >= 0) and grows its covariance.
void predict(PoseState& state, double dt_s, const ProcessNoise& noise);
// The measurement against the predicted state.
Innovation innovationOf(const PoseState& state, const PoseMeasurement& measurement);
// The Kalman update with that innovation (Joseph form, so the covariance stays symmetric and
// positive semi-definite), then the correction folded into the nominal state.
void correct(PoseState& state, const Innovation& innovation, const PoseMeasurement& measurement);

}  // namespace docksight::plugins::kalman
