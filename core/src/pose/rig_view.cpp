#include "docksight/pose/rig_view.hpp"

#include <cmath>
#include <string>

#include "docksight/pose/euler_derivatives.hpp"
#include "docksight/pose/reprojection.hpp"

namespace docksight::core {

RigView viewAtOrigin(const CameraModel& camera, const PoseObservations& observations) {
  RigView view;
  view.camera = &camera;
  view.observations = &observations;
  return view;
}

std::size_t sightingCount(std::span<const RigView> views) {
  std::size_t n = 0;
  for (const RigView& view : views) n += view.observations->size();
  return n;
}

Result<Matrix6d> rigPoseInformation(std::span<const RigView> views, const Pose& pose) {
  const Eigen::Vector3d chi(pose.roll_rad, pose.pitch_rad, pose.yaw_rad);
  const EulerRotation e = eulerRotation(chi, false);
  Matrix6d information = Matrix6d::Zero();
  for (const RigView& view : views) {
    const PoseObservations& obs = *view.observations;
    const Eigen::Matrix3d to_camera = view.rotation.transpose();
    for (std::size_t i = 0; i < obs.size(); ++i) {
      const Eigen::Vector3d& x = obs.body_m[i];
      const Eigen::Vector3d c = view.toCamera(pose.position_m + e.a * x);
      Eigen::Vector2d pixel;
      Matrix23d jc;
      if (!projectWithJacobian(*view.camera, c, pixel, &jc))
        return Status::error("pose information: LED " + std::to_string(obs.led_index[i]) + " does not project");
      const Matrix23d jt = jc * to_camera;  // d pixel / d common-frame point
      Eigen::Matrix3d dc;                   // d common-frame point / d (roll, pitch, yaw)
      for (int k = 0; k < 3; ++k) dc.col(k) = e.first[k] * x;
      Matrix26d j;
      j.leftCols<3>() = jt;
      j.rightCols<3>() = jt * dc;
      const double w = 1.0 / (obs.sigma_px[i] * obs.sigma_px[i]);
      information.noalias() += w * j.transpose() * j;
    }
  }
  return information;
}

std::optional<double> rigReprojectionRms_px(std::span<const RigView> views, const Pose& pose) {
  const Eigen::Matrix3d a = pose.rotation();
  double sum = 0.0;
  std::size_t n = 0;
  for (const RigView& view : views) {
    const PoseObservations& obs = *view.observations;
    for (std::size_t i = 0; i < obs.size(); ++i, ++n) {
      Eigen::Vector2d pixel;
      if (!projectWithJacobian(*view.camera, view.toCamera(pose.position_m + a * obs.body_m[i]), pixel, nullptr))
        return std::nullopt;
      sum += (pixel - obs.pixel[i]).squaredNorm();
    }
  }
  if (n == 0) return std::nullopt;
  return std::sqrt(sum / static_cast<double>(n));
}

std::optional<double> rigChiSquare(std::span<const RigView> views, const Eigen::Matrix3d& a, const Eigen::Vector3d& t) {
  double chi_square = 0.0;
  for (const RigView& view : views) {
    const PoseObservations& obs = *view.observations;
    for (std::size_t i = 0; i < obs.size(); ++i) {
      Eigen::Vector2d pixel;
      if (!projectWithJacobian(*view.camera, view.toCamera(t + a * obs.body_m[i]), pixel, nullptr)) return std::nullopt;
      chi_square += (pixel - obs.pixel[i]).squaredNorm() / (obs.sigma_px[i] * obs.sigma_px[i]);
    }
  }
  return chi_square;
}

std::optional<double> rigParaxialRms_px(std::span<const RigView> views, const Pose& pose) {
  const Eigen::Matrix3d a = pose.rotation();
  double sum = 0.0;
  std::size_t n = 0;
  for (const RigView& view : views) {
    const PoseObservations& obs = *view.observations;
    const CameraModel& camera = *view.camera;
    for (std::size_t i = 0; i < obs.size(); ++i, ++n) {
      const Eigen::Vector3d c = view.toCamera(pose.position_m + a * obs.body_m[i]);
      if (!(c.x() > 0.0)) return std::nullopt;
      const Eigen::Vector2d misfit(camera.fx_px * (c.y() / c.x() - obs.normalised[i].x()),
                                   camera.fy_px * (c.z() / c.x() - obs.normalised[i].y()));
      sum += misfit.squaredNorm();
    }
  }
  if (n == 0) return std::nullopt;
  return std::sqrt(sum / static_cast<double>(n));
}

}  // namespace docksight::core
