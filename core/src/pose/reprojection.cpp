#include "docksight/pose/reprojection.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "docksight/pose/rig_view.hpp"

namespace docksight::core {

bool isPinhole(const CameraModel& camera) { return !camera.distortion && !camera.refraction; }

bool projectWithJacobian(const CameraModel& camera, const Eigen::Vector3d& c, Eigen::Vector2d& pixel,
                         Matrix23d* jacobian) {
  if (!c.allFinite() || !(c.x() > 0.0)) return false;
  if (isPinhole(camera)) {
    const double inv = 1.0 / c.x();
    const double u = c.y() * inv, v = c.z() * inv;
    pixel = {camera.p0_px + camera.fx_px * u, camera.q0_px + camera.fy_px * v};
    if (jacobian != nullptr) {
      *jacobian << -camera.fx_px * u * inv, camera.fx_px * inv, 0.0,
                   -camera.fy_px * v * inv, 0.0, camera.fy_px * inv;
    }
    return true;
  }
  const auto projected = camera.project(c);
  if (!projected) return false;
  pixel = *projected;
  if (jacobian != nullptr) {
    // Relative step: central differences are then accurate to ~1e-10 of the derivative.
    const double h = 1e-6 * c.norm();
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d plus = c, minus = c;
      plus[k] += h;
      minus[k] -= h;
      const auto p_plus = camera.project(plus);
      const auto p_minus = camera.project(minus);
      if (!p_plus || !p_minus) return false;
      jacobian->col(k) = (*p_plus - *p_minus) / (2.0 * h);
    }
  }
  return true;
}

Result<Matrix6d> poseInformation(const CameraModel& camera, const PoseObservations& obs, const Pose& pose) {
  const RigView view = viewAtOrigin(camera, obs);
  return rigPoseInformation({&view, 1}, pose);
}

Result<Matrix6d> covarianceFromInformation(const Matrix6d& information) {
  if (!information.allFinite()) return Status::error("pose covariance: information is not finite");
  Eigen::SelfAdjointEigenSolver<Matrix6d> eig(information);
  const auto& values = eig.eigenvalues();
  // Rank test relative to the largest eigenvalue (the units mix metres and radians, but the
  // pose's observable directions differ from it by far less than this).
  constexpr double kRankTolerance = 1e-14;
  if (!(values[5] > 0.0) || values[0] <= kRankTolerance * values[5])
    return Status::error("pose covariance: the information matrix is singular; the pose is not observable");
  return Matrix6d(eig.eigenvectors() * values.cwiseInverse().asDiagonal() * eig.eigenvectors().transpose());
}

std::optional<double> reprojectionRms_px(const CameraModel& camera, const PoseObservations& obs, const Pose& pose) {
  const RigView view = viewAtOrigin(camera, obs);
  return rigReprojectionRms_px({&view, 1}, pose);
}

std::optional<double> paraxialRms_px(const CameraModel& camera, const PoseObservations& obs, const Pose& pose) {
  const RigView view = viewAtOrigin(camera, obs);
  return rigParaxialRms_px({&view, 1}, pose);
}

}  // namespace docksight::core
