#include "measurement_model.hpp"

#include <cmath>

#include <Eigen/Cholesky>

#include "euler_covariance.hpp"

namespace docksight::plugins::kalman {

namespace {

core::Matrix6d fallbackCovariance(const MeasurementNoiseOptions& options) {
  core::Vector6d variances;
  const double p = options.position_sigma_m * options.position_sigma_m;
  const double a = options.angle_sigma_rad * options.angle_sigma_rad;
  variances << p, p, p, a, a, a;
  return variances.asDiagonal();
}

// The solver's covariance in rotation-error form, when it is finite and positive definite
// (a solver may report a singular one for a barely observable pose).
std::optional<core::Matrix6d> solverCovariance(const core::PoseSolution& solution, const MeasurementNoiseOptions& options) {
  if (!options.use_solver_covariance || !solution.covariance || !solution.covariance->allFinite()) return std::nullopt;
  const double learned = options.use_learned_pixel_noise ? solution.pixel_noise_factor : 1.0;
  if (!(learned > 0.0) || !std::isfinite(learned)) return std::nullopt;
  core::Matrix6d converted =
      options.covariance_scale * learned * eulerToRotationErrorCovariance(*solution.covariance, solution.pose);
  converted = 0.5 * (converted + converted.transpose());
  if (Eigen::LLT<core::Matrix6d>(converted).info() != Eigen::Success) return std::nullopt;
  return converted;
}

}  // namespace

std::optional<PoseMeasurement> poseMeasurementOf(const core::PoseSolution& solution,
                                                 const MeasurementNoiseOptions& options) {
  if (!solution.valid || solution.homing_only || !solution.pose.isFinite()) return std::nullopt;
  PoseMeasurement measurement;
  measurement.position_m = solution.pose.position_m;
  measurement.orientation = solution.pose.quaternion();
  measurement.covariance = solverCovariance(solution, options).value_or(fallbackCovariance(options));
  measurement.ambiguous = solution.ambiguous;
  return measurement;
}

}  // namespace docksight::plugins::kalman
