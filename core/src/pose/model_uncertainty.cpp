#include "docksight/pose/model_uncertainty.hpp"

#include <array>
#include <functional>

#include <Eigen/Cholesky>

#include "docksight/pose/euler_derivatives.hpp"
#include "docksight/pose/reprojection.hpp"

namespace docksight::core {

namespace {

// Every LED's pixel at `pose` through `camera`, stacked (p0, q0, p1, q1, ...); false when one
// does not project.
bool stackedPixels(const CameraModel& camera, const UuvModel& uuv, const std::vector<Correspondence>& seen,
                   const Pose& pose, Eigen::VectorXd& pixels) {
  const Eigen::Matrix3d a = pose.rotation();
  pixels.resize(static_cast<Eigen::Index>(2 * seen.size()));
  for (std::size_t i = 0; i < seen.size(); ++i) {
    Eigen::Vector2d pixel;
    if (!projectWithJacobian(camera, pose.position_m + a * uuv.leds[seen[i].led_index].position_m, pixel, nullptr))
      return false;
    pixels.segment<2>(static_cast<Eigen::Index>(2 * i)) = pixel;
  }
  return true;
}

// d stacked pixels / d one camera parameter, by central differences of size `step`.
template <typename Perturb>
bool cameraColumn(const CameraModel& camera, const UuvModel& uuv, const std::vector<Correspondence>& seen,
                  const Pose& pose, double step, Perturb perturb, Eigen::VectorXd& column) {
  CameraModel plus = camera, minus = camera;
  perturb(plus, step);
  perturb(minus, -step);
  Eigen::VectorXd pixels_plus, pixels_minus;
  if (!stackedPixels(plus, uuv, seen, pose, pixels_plus) || !stackedPixels(minus, uuv, seen, pose, pixels_minus))
    return false;
  column = (pixels_plus - pixels_minus) / (2.0 * step);
  return true;
}

}  // namespace

bool hasModelUncertainty(const CameraModel& camera, const UuvModel& uuv) {
  if (camera.uncertainty && !camera.uncertainty->empty()) return true;
  for (const Led& led : uuv.leds)
    if (led.position_sigma_m) return true;
  return false;
}

Result<Matrix6d> modelPoseCovariance(const CameraModel& camera, const UuvModel& uuv,
                                     const std::vector<Correspondence>& seen, const Pose& pose) {
  Matrix6d covariance = Matrix6d::Zero();
  if (!hasModelUncertainty(camera, uuv) || seen.empty()) return covariance;
  for (const Correspondence& c : seen)
    if (c.led_index >= uuv.leds.size()) return Status::error("model covariance: unknown LED " + std::to_string(c.led_index));

  // Weighted pose Jacobian, one 2 x 6 block per LED: J_i / sigma_i.
  const auto n = static_cast<Eigen::Index>(2 * seen.size());
  Eigen::MatrixXd weighted_j(n, 6);
  std::vector<Matrix23d> point_jacobians(seen.size());
  const Eigen::Vector3d chi(pose.roll_rad, pose.pitch_rad, pose.yaw_rad);
  const EulerRotation rotation = eulerRotation(chi, false);
  for (std::size_t i = 0; i < seen.size(); ++i) {
    const Eigen::Vector3d& x = uuv.leds[seen[i].led_index].position_m;
    Eigen::Vector2d pixel;
    if (!projectWithJacobian(camera, pose.position_m + rotation.a * x, pixel, &point_jacobians[i]))
      return Status::error("model covariance: LED " + std::to_string(seen[i].led_index) + " does not project");
    Eigen::Matrix3d d_point;
    for (int k = 0; k < 3; ++k) d_point.col(k) = rotation.first[k] * x;
    Matrix26d j;
    j.leftCols<3>() = point_jacobians[i];
    j.rightCols<3>() = point_jacobians[i] * d_point;
    weighted_j.middleRows<2>(static_cast<Eigen::Index>(2 * i)) = j / seen[i].sigma_px;
  }
  const Matrix6d information = weighted_j.transpose() * weighted_j;
  const Eigen::LDLT<Matrix6d> h(information);
  if (h.info() != Eigen::Success || !(h.vectorD().minCoeff() > 0.0))
    return Status::error("model covariance: the pose is not observable from these LEDs");
  // Pose response to a residual change b: H^-1 J^T W b, W = diag(1 / sigma^2).
  const auto response = [&](const Eigen::MatrixXd& b) -> Eigen::MatrixXd {
    Eigen::MatrixXd weighted_b = b;
    for (std::size_t i = 0; i < seen.size(); ++i)
      weighted_b.middleRows<2>(static_cast<Eigen::Index>(2 * i)) /= seen[i].sigma_px;
    return h.solve(weighted_j.transpose() * weighted_b);
  };

  // The camera: the stated intrinsics' covariance (or their deviations), the Brown
  // coefficients and the port distance, each moving every LED's pixel.
  if (camera.uncertainty) {
    const CameraUncertainty& u = *camera.uncertainty;
    const auto column = [&](auto perturb, double step, Eigen::VectorXd& out) {
      return cameraColumn(camera, uuv, seen, pose, step, perturb, out);
    };
    using Perturbation = std::function<void(CameraModel&, double)>;
    const std::array<Perturbation, 4> intrinsic_perturbations = {
        [](CameraModel& m, double d) { m.fx_px += d; }, [](CameraModel& m, double d) { m.fy_px += d; },
        [](CameraModel& m, double d) { m.p0_px += d; }, [](CameraModel& m, double d) { m.q0_px += d; }};
    const std::array<double, 4> intrinsic_steps = {1e-3 * camera.fx_px, 1e-3 * camera.fy_px, 0.1, 0.1};
    Eigen::MatrixXd intrinsics(n, 4);
    Eigen::VectorXd col;
    for (std::size_t k = 0; k < 4; ++k) {
      if (!column(intrinsic_perturbations[k], intrinsic_steps[k], col))
        return Status::error("model covariance: an LED stops projecting when the camera is perturbed");
      intrinsics.col(static_cast<Eigen::Index>(k)) = col;
    }
    Eigen::Matrix4d intrinsics_covariance = Eigen::Matrix4d::Zero();
    if (u.intrinsics_covariance_px2) {
      intrinsics_covariance = *u.intrinsics_covariance_px2;
    } else {
      const std::optional<double> sigmas[] = {u.fx_px, u.fy_px, u.p0_px, u.q0_px};
      for (int k = 0; k < 4; ++k)
        if (sigmas[k]) intrinsics_covariance(k, k) = *sigmas[k] * *sigmas[k];
    }
    const Eigen::MatrixXd g = response(intrinsics);
    covariance += g * intrinsics_covariance * g.transpose();
    for (int k = 0; k < 5; ++k) {
      if (!u.distortion_k[static_cast<std::size_t>(k)]) continue;
      const double sigma = *u.distortion_k[static_cast<std::size_t>(k)];
      const auto perturb = [k](CameraModel& m, double d) {
        if (!m.distortion) m.distortion = BrownDistortion{};
        m.distortion->k[static_cast<std::size_t>(k)] += d;
      };
      if (!column(perturb, 1e-4, col)) return Status::error("model covariance: an LED stops projecting under distortion");
      const Eigen::VectorXd g_k = response(col);
      covariance += sigma * sigma * g_k * g_k.transpose();
    }
    if (u.port_distance_m && camera.refraction) {
      const double sigma = *u.port_distance_m;
      const auto perturb = [](CameraModel& m, double d) { m.refraction->port_distance_m += d; };
      if (!column(perturb, 1e-4, col)) return Status::error("model covariance: an LED stops projecting at another port");
      const Eigen::VectorXd g_port = response(col);
      covariance += sigma * sigma * g_port * g_port.transpose();
    }
  }

  // Each LED's surveyed position moves its own pixel only: d pixel / d X = J_point A.
  for (std::size_t i = 0; i < seen.size(); ++i) {
    const auto& sigma = uuv.leds[seen[i].led_index].position_sigma_m;
    if (!sigma) continue;
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, 3);
    b.middleRows<2>(static_cast<Eigen::Index>(2 * i)) = point_jacobians[i] * rotation.a;
    const Eigen::MatrixXd g = response(b);
    covariance += g * sigma->cwiseProduct(*sigma).asDiagonal() * g.transpose();
  }
  if (!covariance.allFinite()) return Status::error("model covariance: not finite");
  return Matrix6d(0.5 * (covariance + covariance.transpose()));
}

}  // namespace docksight::core
