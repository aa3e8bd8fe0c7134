#include "docksight/pose/pose_refinement.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "docksight/pose/reprojection.hpp"
#include "docksight/pose/rig_view.hpp"

namespace docksight::core {

namespace {

// Normal equations of the weighted residuals at (rotation, position), with the Jacobian in
// the increment (dt, w): d camera point / d w = -[A X]x for A <- exp([w]x) A.
struct NormalEquations final {
  Matrix6d jtj = Matrix6d::Zero();
  Vector6d jtr = Vector6d::Zero();
  double chi_square = 0.0;
};

bool normalEquations(std::span<const RigView> views, const Eigen::Matrix3d& a, const Eigen::Vector3d& t,
                     NormalEquations& eq) {
  eq = NormalEquations{};
  for (const RigView& view : views) {
    const PoseObservations& obs = *view.observations;
    const Eigen::Matrix3d to_camera = view.rotation.transpose();
    for (std::size_t i = 0; i < obs.size(); ++i) {
      const Eigen::Vector3d ax = a * obs.body_m[i];
      Eigen::Vector2d pixel;
      Matrix23d jc;
      if (!projectWithJacobian(*view.camera, view.toCamera(t + ax), pixel, &jc)) return false;
      const Matrix23d jt = jc * to_camera;  // d pixel / d common-frame point
      Eigen::Matrix3d skew;
      skew << 0.0, -ax.z(), ax.y(), ax.z(), 0.0, -ax.x(), -ax.y(), ax.x(), 0.0;
      const double inv_sigma = 1.0 / obs.sigma_px[i];
      Matrix26d j;
      j.leftCols<3>() = jt * inv_sigma;
      j.rightCols<3>() = -jt * skew * inv_sigma;
      const Eigen::Vector2d r = (pixel - obs.pixel[i]) * inv_sigma;
      eq.jtj.noalias() += j.transpose() * j;
      eq.jtr.noalias() += j.transpose() * r;
      eq.chi_square += r.squaredNorm();
    }
  }
  return true;
}

Eigen::Matrix3d exponential(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-300) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

}  // namespace

RefinementResult refinePose(const CameraModel& camera, const PoseObservations& obs, const Pose& start,
                            const RefinementOptions& options) {
  const RigView view = viewAtOrigin(camera, obs);
  return refineRigPose({&view, 1}, start, options);
}

RefinementResult refineRigPose(std::span<const RigView> views, const Pose& start, const RefinementOptions& options) {
  RefinementResult result;
  result.pose = start;
  if (sightingCount(views) < 3) {
    result.message = "refinement: at least 3 LEDs are needed";
    return result;
  }
  if (!start.isFinite()) {
    result.message = "refinement: the starting pose is not finite";
    return result;
  }
  Eigen::Matrix3d a = start.rotation();
  Eigen::Vector3d t = start.position_m;
  NormalEquations eq;
  if (!normalEquations(views, a, t, eq)) {
    result.message = "refinement: an LED does not project at the starting pose";
    return result;
  }
  double damping = 0.0;  // Gauss-Newton until a step fails
  for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
    result.iterations = iteration;
    bool accepted = false;
    Vector6d delta = Vector6d::Zero();
    constexpr int kMaxDampingTries = 12;
    for (int attempt = 0; attempt < kMaxDampingTries && !accepted; ++attempt) {
      Matrix6d lhs = eq.jtj;
      lhs.diagonal() += damping * eq.jtj.diagonal();
      const Eigen::LDLT<Matrix6d> ldlt(lhs);
      if (ldlt.info() != Eigen::Success) {
        damping = std::max(1e-6, damping * 10.0);
        continue;
      }
      delta = -ldlt.solve(eq.jtr);
      const Eigen::Matrix3d a_new = exponential(delta.tail<3>()) * a;
      const Eigen::Vector3d t_new = t + delta.head<3>();
      const std::optional<double> chi_new = delta.allFinite() ? rigChiSquare(views, a_new, t_new) : std::nullopt;
      if (chi_new && *chi_new <= eq.chi_square) {
        accepted = true;
        a = a_new;
        t = t_new;
        damping = damping * 0.1 < 1e-9 ? 0.0 : damping * 0.1;
      } else {
        damping = std::max(1e-6, damping * 10.0);
      }
    }
    const double range = std::max(t.norm(), 1e-9);
    const double step = delta.head<3>().norm() / range + delta.tail<3>().norm();
    if (!accepted) {
      // No damping lowers the cost: a minimum to rounding.
      result.converged = true;
      break;
    }
    if (!normalEquations(views, a, t, eq)) {
      result.message = "refinement: an LED stopped projecting";
      return result;
    }
    if (step < options.step_tolerance) {
      result.converged = true;
      break;
    }
  }
  // Re-orthonormalise against drift from repeated products before extracting the angles.
  const Eigen::Quaterniond q(a);
  result.pose = Pose::fromQuaternion(q, t);
  result.chi_square = eq.chi_square;
  if (const auto rms = rigReprojectionRms_px(views, result.pose)) result.rms_px = *rms;
  if (!result.converged) result.message = "refinement: no convergence in " + std::to_string(options.max_iterations) + " iterations";
  if (!options.estimate_covariance) return result;
  auto information = rigPoseInformation(views, result.pose);
  if (information) {
    auto covariance = covarianceFromInformation(information.value());
    if (covariance) result.covariance = covariance.value();
    else if (result.message.empty()) result.message = covariance.error();
  }
  return result;
}

}  // namespace docksight::core
