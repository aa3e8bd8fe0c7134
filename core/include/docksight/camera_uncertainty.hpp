#pragma once
// How well a camera model is known: the 1-sigma standard deviations a calibration found for its
// intrinsics (camera.json's optional "uncertainty" object). A deviation left empty is unknown,
// never zero: a parameter the calibration did not fit has no stated uncertainty.
#include <array>
#include <optional>
#include <string>

#include <Eigen/Core>

namespace docksight::core {

struct CameraUncertainty final {
  std::optional<double> fx_px;
  std::optional<double> fy_px;
  std::optional<double> p0_px;
  std::optional<double> q0_px;
  // Of the Brown coefficients k1, k2, p1, p2, k3 (OpenCV's order), each on its own.
  std::array<std::optional<double>, 5> distortion_k;
  std::optional<double> port_distance_m;
  // Covariance of (fx, fy, p0, q0) in px^2 when the calibration knows their correlations (a
  // focal length fitted as one calibration constant makes fx and fy fully correlated).
  std::optional<Eigen::Matrix4d> intrinsics_covariance_px2;

  // True when nothing is known (the object would be empty).
  bool empty() const;
  // Empty when usable: every value finite and >= 0, the covariance symmetric with a
  // non-negative diagonal and correlations within [-1, 1].
  std::optional<std::string> validate() const;
};

}  // namespace docksight::core
