#pragma once
// One camera's identified LEDs placed in the rig's common frame: the measurement model of the
// multi-camera solver's refinement and covariance. A common-frame point c lies at camera point
// R^T (c - position_m), R the mount's rotation (camera axes to common axes). A single camera is
// the view at the origin (R = I, position 0), where the common frame is the camera's.
#include <optional>
#include <span>

#include <Eigen/Core>

#include "docksight/camera_model.hpp"
#include "docksight/pose.hpp"
#include "docksight/pose/pose_observations.hpp"
#include "docksight/pose_solution.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

struct RigView final {
  const CameraModel* camera = nullptr;
  const PoseObservations* observations = nullptr;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // camera axes to common axes
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();    // the camera's origin in the common frame

  Eigen::Vector3d toCamera(const Eigen::Vector3d& common_point_m) const {
    return rotation.transpose() * (common_point_m - position_m);
  }
};

// The view of a lone camera: its own frame is the common frame.
RigView viewAtOrigin(const CameraModel& camera, const PoseObservations& observations);

// Fisher information of the common-frame pose over every view's LEDs (J = d pixel / d (xi, mu,
// nu, roll, pitch, yaw), weights 1 / sigma^2). Error when an LED does not project.
Result<Matrix6d> rigPoseInformation(std::span<const RigView> views, const Pose& pose);

// RMS pixel misfit over every view's LEDs through the full camera models; empty when an LED
// does not project or there is none.
std::optional<double> rigReprojectionRms_px(std::span<const RigView> views, const Pose& pose);
// Sum over every view's LEDs of |measured - reprojected|^2 / sigma^2 at rotation `a` and
// position `t` (full camera model); empty when an LED does not project.
std::optional<double> rigChiSquare(std::span<const RigView> views, const Eigen::Matrix3d& a, const Eigen::Vector3d& t);

// The same in the paraxial model the (P, Q) least squares fits (C times the (P, Q) misfit).
std::optional<double> rigParaxialRms_px(std::span<const RigView> views, const Pose& pose);

// Sightings over all views.
std::size_t sightingCount(std::span<const RigView> views);

}  // namespace docksight::core
