#pragma once
// Shared by the filter tests: poses along simple trajectories, solver-like measurements of them
// with seeded Gaussian noise, and the errors between poses.
#include <cmath>
#include <cstdint>
#include <optional>
#include <random>

#include <Eigen/Cholesky>

#include "docksight/pose.hpp"
#include "docksight/pose_solution.hpp"
#include "docksight/units.hpp"

namespace docksight::test {

inline constexpr std::int64_t kFramePeriod_ns = 100'000'000;  // 10 Hz, the docking camera's rate

inline std::int64_t frameTime_ns(int frame) { return static_cast<std::int64_t>(frame) * kFramePeriod_ns; }

// A UUV closing nose-on at constant velocity and turn rate (angles in degrees and deg/s).
struct ConstantVelocityTrajectory final {
  Eigen::Vector3d start_m{10.0, 0.5, 0.2};
  Eigen::Vector3d velocity_mps{-0.4, -0.05, 0.02};
  double roll_deg = 5.4, pitch_deg = 2.0, yaw_deg = 170.0;
  double yaw_rate_dps = 0.0;

  core::Pose at(double t_s) const {
    core::Pose pose;
    pose.position_m = start_m + velocity_mps * t_s;
    pose.roll_rad = core::degToRad(roll_deg);
    pose.pitch_rad = core::degToRad(pitch_deg);
    pose.yaw_rad = core::wrapAngle(core::degToRad(yaw_deg + yaw_rate_dps * t_s));
    return pose;
  }
};

// Euler-angle noise of these sigmas (and an optional correlation between every pair of
// components), as a solver's covariance means it: the pose's six numbers plus the noise.
struct MeasurementNoise final {
  double position_sigma_m = 0.05;
  double angle_sigma_deg = 1.0;
  double correlation = 0.0;

  core::Matrix6d covariance() const {
    core::Vector6d sigma;
    const double a = core::degToRad(angle_sigma_deg);
    sigma << position_sigma_m, position_sigma_m, position_sigma_m, a, a, a;
    core::Matrix6d c = core::Matrix6d::Constant(correlation);
    c.diagonal().setOnes();
    return sigma.asDiagonal() * c * sigma.asDiagonal();
  }
};

class NoisyMeasurer final {
 public:
  NoisyMeasurer(MeasurementNoise noise, std::uint64_t seed)
      : covariance_(noise.covariance()), factor_(covariance_.llt().matrixL()), rng_(seed) {}

  core::PoseSolution measure(const core::Pose& truth, bool with_covariance = true) {
    core::Vector6d z;
    for (int i = 0; i < 6; ++i) z(i) = normal_(rng_);
    const core::Vector6d e = factor_ * z;
    core::PoseSolution solution;
    solution.valid = true;
    solution.solver_id = "test";
    solution.n_leds = 5;
    solution.pose.position_m = truth.position_m + e.head<3>();
    solution.pose.roll_rad = truth.roll_rad + e(3);
    solution.pose.pitch_rad = truth.pitch_rad + e(4);
    solution.pose.yaw_rad = core::wrapAngle(truth.yaw_rad + e(5));
    if (with_covariance) solution.covariance = covariance_;
    return solution;
  }

 private:
  core::Matrix6d covariance_;
  core::Matrix6d factor_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

inline core::PoseSolution exactMeasurement(const core::Pose& pose) {
  core::PoseSolution solution;
  solution.valid = true;
  solution.solver_id = "test";
  solution.pose = pose;
  return solution;
}

inline double positionError_m(const core::Pose& a, const core::Pose& b) { return (a.position_m - b.position_m).norm(); }

// The angle of the rotation between two attitudes: no wrap, whatever the Euler angles.
inline double attitudeError_deg(const core::Pose& a, const core::Pose& b) {
  return core::radToDeg(a.quaternion().angularDistance(b.quaternion()));
}

inline double rms(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v * v;
  return values.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(values.size()));
}

}  // namespace docksight::test
