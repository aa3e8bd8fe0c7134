#pragma once
// What a pose solver or filter returns.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "docksight/pose.hpp"

namespace docksight::core {

// Covariances and 6-vectors are ordered (xi, mu, nu, roll, pitch, yaw): metres, radians.
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// One LED of the model seen at one pixel.
struct Correspondence final {
  std::size_t led_index = 0;        // into UuvModel::leds
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  double sigma_px = 1.0;            // the detection's pixel noise estimate
};

struct PoseSolution final {
  bool valid = false;
  std::string message;              // why not valid, or notes (e.g. "ambiguous P3P")
  std::string solver_id;
  Pose pose;
  std::optional<Matrix6d> covariance;
  int n_leds = 0;
  int iterations = 0;
  bool restricted_step_used = false;
  double final_cost = 0.0;          // the solver's own objective at the solution (S for watt-lsq)
  double reprojection_rms_px = 0.0;
  bool ambiguous = false;           // two or more candidates fit about equally well
  // How far off, in variance, the pixel-noise guess that `covariance` was propagated from is,
  // judged by the residuals of recent poses (the tracking flow learns it, pixel_noise_scale.hpp):
  // the frame-to-frame scatter of the centroids. `covariance` itself keeps the guess: errors
  // that move the whole pattern alike (a bias that looks like a pose change) leave no residual,
  // so the learned factor alone would overstate the accuracy. A filter, whose measurement
  // noise is the frame-to-frame part, may scale by it. 1 when nothing was learned.
  double pixel_noise_factor = 1.0;
  // Homing (one or two LEDs): only the direction to the nose LED is known.
  bool homing_only = false;
  double bearing_rad = 0.0;
  double elevation_rad = 0.0;
};

struct PoseEstimate final {
  bool valid = false;
  std::int64_t timestamp_ns = 0;
  Pose pose;
  Matrix6d covariance = Matrix6d::Identity();
  Vector6d velocity = Vector6d::Zero();  // per second
  // This update's measurement failed the filter's consistency gate and did not move the
  // estimate (a jump, an outlier): counted by the CSV writer and the tests.
  bool measurement_rejected = false;
  // The normalised innovation squared of this update's measurement against the prediction
  // (chi-square with 6 degrees of freedom when the filter is consistent); NaN when no
  // measurement was compared or the filter does not compute it.
  double innovation_nis = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace docksight::core
