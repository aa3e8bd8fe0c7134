#include "docksight/calibration/calibration_fit.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "docksight/pose/reprojection.hpp"

namespace docksight::core {

namespace {

// The fit's residuals: predicted minus detected pixel, two per kept observation.
class ReprojectionResiduals {
 public:
  ReprojectionResiduals(const std::vector<CalibrationFrame>& frames,
                        const std::vector<CalibrationObservation>& observations, const std::vector<std::size_t>& used,
                        const CameraModel& camera, const UuvModel& uuv, const CalibrationParameters& parameters)
      : frames_(frames), observations_(observations), used_(used), camera_(camera), uuv_(uuv), parameters_(parameters) {}

  bool operator()(const Eigen::VectorXd& x, Eigen::VectorXd& residuals, Eigen::MatrixXd* jacobian) const {
    CameraModel camera = camera_;
    UuvModel uuv = uuv_;
    parameters_.apply(x, camera, uuv);
    if (!residualsOf(camera, uuv, residuals)) return false;
    if (!jacobian) return true;
    const Eigen::Index n = parameters_.size();
    jacobian->setZero(residuals.size(), n);
    Eigen::VectorXd plus, minus;
    for (Eigen::Index j = 0; j < n; ++j) {
      const CalibrationParameter& p = parameters_.list()[static_cast<std::size_t>(j)];
      if (p.kind == CalibrationParameterKind::LedAxis) continue;  // below, LED by LED
      // Central differences through the whole camera model (distortion, the port's Snell ray).
      Eigen::VectorXd shifted = x;
      shifted[j] += p.difference_step;
      CameraModel camera_plus = camera_, camera_minus = camera_;
      UuvModel uuv_plus = uuv_, uuv_minus = uuv_;
      parameters_.apply(shifted, camera_plus, uuv_plus);
      shifted[j] = x[j] - p.difference_step;
      parameters_.apply(shifted, camera_minus, uuv_minus);
      if (!residualsOf(camera_plus, uuv_plus, plus) || !residualsOf(camera_minus, uuv_minus, minus)) return false;
      jacobian->col(j) = (plus - minus) / (2.0 * p.difference_step);
    }
    // An LED coordinate moves only its own observations: d pixel / d body point = d pixel / d
    // camera point times the pose's rotation.
    std::vector<Eigen::Index> led_column(uuv.leds.size(), -1);
    for (Eigen::Index j = 0; j < n; ++j) {
      const CalibrationParameter& p = parameters_.list()[static_cast<std::size_t>(j)];
      if (p.kind == CalibrationParameterKind::LedAxis && p.axis == 0) led_column[p.led_index] = j;
    }
    for (std::size_t k = 0; k < used_.size(); ++k) {
      const CalibrationObservation& o = observations_[used_[k]];
      const Eigen::Index column = led_column[o.led_index];
      if (column < 0) continue;
      const Pose& pose = frames_[o.frame_index].truth_pose;
      Eigen::Vector2d pixel;
      Matrix23d d_pixel;
      if (!projectWithJacobian(camera, pose.toCamera(uuv.leds[o.led_index].position_m), pixel, &d_pixel)) return false;
      jacobian->block<2, 3>(static_cast<Eigen::Index>(2 * k), column) = d_pixel * pose.rotation();
    }
    return true;
  }

  bool residualsOf(const CameraModel& camera, const UuvModel& uuv, Eigen::VectorXd& residuals) const {
    residuals.resize(static_cast<Eigen::Index>(2 * used_.size()));
    for (std::size_t k = 0; k < used_.size(); ++k) {
      const CalibrationObservation& o = observations_[used_[k]];
      const auto predicted =
          camera.project(frames_[o.frame_index].truth_pose.toCamera(uuv.leds[o.led_index].position_m));
      if (!predicted) return false;
      residuals.segment<2>(static_cast<Eigen::Index>(2 * k)) = *predicted - o.pixel_px;
    }
    return true;
  }

 private:
  const std::vector<CalibrationFrame>& frames_;
  const std::vector<CalibrationObservation>& observations_;
  const std::vector<std::size_t>& used_;
  const CameraModel& camera_;
  const UuvModel& uuv_;
  const CalibrationParameters& parameters_;
};

// The covariance (J^T J)^-1 s^2, or the parameter the data leave free: on the correlation
// scale (unit diagonal) an eigenvalue near zero is a direction the residuals do not see.
Result<Eigen::MatrixXd> covarianceOf(const Eigen::MatrixXd& jacobian, double residual_variance,
                                     const CalibrationParameters& parameters) {
  const Eigen::MatrixXd normal = jacobian.transpose() * jacobian;
  const Eigen::VectorXd diagonal = normal.diagonal();
  for (Eigen::Index i = 0; i < diagonal.size(); ++i)
    if (!(diagonal[i] > 0.0))
      return Status::error("'" + parameters.list()[static_cast<std::size_t>(i)].name +
                           "' does not change any residual: the sequences cannot determine it");
  const Eigen::VectorXd inverse_root = diagonal.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd correlation = inverse_root.asDiagonal() * normal * inverse_root.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(correlation);
  constexpr double kDegenerate = 1e-10;
  if (eigen.eigenvalues()[0] < kDegenerate * eigen.eigenvalues()[eigen.eigenvalues().size() - 1]) {
    Eigen::Index worst = 0;
    eigen.eigenvectors().col(0).cwiseAbs().maxCoeff(&worst);
    return Status::error("'" + parameters.list()[static_cast<std::size_t>(worst)].name +
                         "' cannot be told apart from the other fitted parameters with these sequences (more "
                         "varied poses, or fit fewer parameters)");
  }
  const Eigen::MatrixXd inverse_correlation =
      eigen.eigenvectors() * eigen.eigenvalues().cwiseInverse().asDiagonal() * eigen.eigenvectors().transpose();
  return Eigen::MatrixXd(residual_variance * inverse_root.asDiagonal() * inverse_correlation *
                         inverse_root.asDiagonal());
}

}  // namespace

Result<CalibrationFit> fitCalibration(const std::vector<CalibrationFrame>& frames,
                                      const std::vector<CalibrationObservation>& observations,
                                      const CameraModel& camera, const UuvModel& uuv,
                                      const CalibrationParameters& parameters, const CalibrationFitOptions& options) {
  CalibrationFit fit{parameters, camera, uuv, {}, {}, {}, 0.0, std::vector<bool>(observations.size(), true), 0, 0, false};
  Eigen::VectorXd x = parameters.valuesOf(camera, uuv);
  const Eigen::Index n = parameters.size();
  LeastSquaresSolution solution;
  for (int round = 0;; ++round) {
    std::vector<std::size_t> used;
    for (std::size_t i = 0; i < observations.size(); ++i)
      if (fit.kept[i]) used.push_back(i);
    const auto residual_count = static_cast<Eigen::Index>(2 * used.size());
    if (residual_count <= n)
      return Status::error(std::to_string(used.size()) + " associated LED observations (" +
                           std::to_string(residual_count) + " residuals) cannot determine " + std::to_string(n) +
                           " parameters: more frames, or fit fewer parameters");
    const ReprojectionResiduals residuals(frames, observations, used, camera, uuv, parameters);
    auto solved = solveLevenbergMarquardt(
        [&residuals](const Eigen::VectorXd& v, Eigen::VectorXd& r, Eigen::MatrixXd* j) { return residuals(v, r, j); }, x,
        options.solver);
    if (!solved) return Status::error("the fit failed: " + solved.error());
    solution = std::move(solved).value();
    x = solution.x;
    fit.iterations += solution.iterations;
    fit.residual_sigma_px = std::sqrt(solution.cost / static_cast<double>(residual_count - n));
    // The last round only fits: its observations are those the previous rounds kept.
    if (round + 1 >= options.max_rejection_rounds) break;
    // Drop what lies beyond reject_sigma and fit again; stop when nothing more does.
    const double limit = options.reject_sigma * fit.residual_sigma_px;
    std::size_t dropped = 0;
    for (std::size_t k = 0; k < used.size(); ++k) {
      const Eigen::Vector2d r = solution.residuals.segment<2>(static_cast<Eigen::Index>(2 * k));
      if (r.cwiseAbs().maxCoeff() > limit) {
        fit.kept[used[k]] = false;
        ++dropped;
      }
    }
    fit.rejected += dropped;
    if (dropped == 0) break;
  }
  fit.converged = solution.converged;
  parameters.apply(x, fit.camera, fit.uuv);
  auto covariance = covarianceOf(solution.jacobian, fit.residual_sigma_px * fit.residual_sigma_px, parameters);
  if (!covariance) return covariance.status();
  fit.covariance = covariance.value();
  fit.values = x;
  fit.sigmas = fit.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  parameters.applyUncertainty(fit.covariance, fit.camera, fit.uuv);
  if (auto problem = fit.camera.validate()) return Status::error("the fitted camera is not usable: " + *problem);
  if (auto problem = fit.uuv.validate()) return Status::error("the fitted UUV model is not usable: " + *problem);
  return fit;
}

}  // namespace docksight::core
