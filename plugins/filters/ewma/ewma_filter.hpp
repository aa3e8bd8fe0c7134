#pragma once
// The "ewma" pose filter, the baseline the Kalman filter is measured against: each new pose
// moves the average a fraction alpha of the way to it, the position along a straight line and
// the orientation along the shorter great arc between the quaternions (slerp), so yaw crossing
// +-180 deg is a small step, not a swing through zero. It models no motion: it lags a moving
// target by about (1 - alpha) / alpha frames, and it estimates no velocity.
#include <cstdint>
#include <optional>

#include <Eigen/Geometry>

#include "docksight/interfaces/pose_filter.hpp"
#include "docksight/parameter_binding.hpp"

namespace docksight::plugins::ewma {

// Each member is a parameter of metadata.json.
struct EwmaSettings final {
  double alpha{};
  double max_hold_s{};
};

const core::ParameterBinder<EwmaSettings>& ewmaParameterBinder();

class EwmaPoseFilter final : public core::PoseFilter {
 public:
  EwmaPoseFilter();

  core::Status setParameters(const core::ParameterSet& parameters) override;
  core::PoseEstimate update(std::int64_t timestamp_ns, const std::optional<core::PoseSolution>& measurement) override;
  void reset() override;

  const EwmaSettings& settings() const { return settings_; }

 private:
  struct Average final {
    Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    core::Pose pose;  // the two above as Euler angles
    std::optional<core::Matrix6d> covariance;
  };

  void blend(const core::PoseSolution& measurement);

  EwmaSettings settings_;
  std::optional<Average> average_;
  std::int64_t last_update_ns_ = 0;
  std::int64_t last_measured_ns_ = 0;
};

}  // namespace docksight::plugins::ewma
