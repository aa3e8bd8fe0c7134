#pragma once
// What a calibration fits, and how the camera and UUV models map to the parameter vector.
//
//   focal            the calibration constant C: fx and fy scaled together (their believed ratio,
//                    the pixel aspect, is kept), one parameter, reported as fx_px
//   principal_point  p0, q0 in pixels
//   distortion       Brown k1, k2 (p1, p2, k3 stay as believed)
//   port             the flat port's distance from the lens (only for a camera with refraction)
//   LEDs             each observed LED's three body coordinates in metres
//
// With the poses taken from truth there is no free gauge: the body frame and the camera frame
// are both fixed by the true poses, so a common shift or scaling of the LED layout changes the
// pixels and is fitted like any other parameter (see README, calibrate, for what is weakly
// observable).
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "docksight/camera_model.hpp"
#include "docksight/status.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

struct CalibrationSelection final {
  bool focal = true;
  bool principal_point = true;
  bool distortion = false;
  bool port = false;
  bool leds = false;
};

// The --fit names, in the order they are documented.
std::vector<std::string> calibrationTermNames();
// "focal,principal_point,..." (comma-separated, each name once, at least one) and whether LED
// positions are fitted too; an unknown or repeated name is refused with the known ones.
Result<CalibrationSelection> calibrationSelectionFrom(const std::string& fit_list, bool fit_leds);

enum class CalibrationParameterKind { CalibrationConstant = 1, P0, Q0, K1, K2, PortDistance, LedAxis };

struct CalibrationParameter final {
  CalibrationParameterKind kind = CalibrationParameterKind::CalibrationConstant;
  std::size_t led_index = 0;  // LedAxis only
  int axis = 0;               // LedAxis only: 0 x, 1 y, 2 z (body axes)
  std::string name;           // "fx_px", "p0_px", "k1", "port_distance_m", "nose.x_m", ...
  double difference_step = 0.0;  // for the numerical derivative, in the parameter's unit
};

class CalibrationParameters final {
 public:
  // The parameters `selection` frees for this camera and UUV; LED coordinates only of the LEDs
  // marked in `led_observed` (an LED never seen cannot be fitted and keeps its position).
  // Refused: `port` for a camera without refraction.
  static Result<CalibrationParameters> make(const CameraModel& camera, const UuvModel& uuv,
                                            const CalibrationSelection& selection,
                                            const std::vector<bool>& led_observed);

  const std::vector<CalibrationParameter>& list() const { return parameters_; }
  Eigen::Index size() const { return static_cast<Eigen::Index>(parameters_.size()); }
  bool hasCameraParameters() const;

  Eigen::VectorXd valuesOf(const CameraModel& camera, const UuvModel& uuv) const;
  // Sets the parameters' values in copies of the believed models; fy follows fx at the believed
  // aspect ratio; distortion k1, k2 create a Brown model when the camera had none.
  void apply(const Eigen::VectorXd& values, CameraModel& camera, UuvModel& uuv) const;
  // Writes the 1-sigma deviations of the fitted parameters (from their covariance) into the
  // models: camera.uncertainty for the camera's (the (fx, fy, p0, q0) covariance when focal and
  // principal point were both fitted), position_sigma_m of each fitted LED. Deviations the
  // models already carried for parameters not fitted are kept; a covariance that involved
  // refitted values is dropped.
  void applyUncertainty(const Eigen::MatrixXd& covariance, CameraModel& camera, UuvModel& uuv) const;

 private:
  std::vector<CalibrationParameter> parameters_;
  double fy_over_fx_ = 1.0;
};

}  // namespace docksight::core
