#include "docksight/calibration/calibration_parameters.hpp"

#include <cmath>
#include <set>
#include <sstream>

namespace docksight::core {

namespace {

// Numerical derivative steps: small against each parameter's plausible error, large against the
// projection's rounding (the port's Newton solve settles to 1e-15).
constexpr double kPixelStep_px = 1e-3;
constexpr double kDistortionStep = 1e-6;
constexpr double kLengthStep_m = 1e-6;

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

}  // namespace

std::vector<std::string> calibrationTermNames() { return {"focal", "principal_point", "distortion", "port"}; }

Result<CalibrationSelection> calibrationSelectionFrom(const std::string& fit_list, bool fit_leds) {
  CalibrationSelection selection;
  selection.focal = selection.principal_point = false;
  selection.leds = fit_leds;
  std::set<std::string> seen;
  std::stringstream stream(fit_list);
  std::string name;
  while (std::getline(stream, name, ',')) {
    if (name.empty()) return Status::error("--fit '" + fit_list + "': an empty name (names are separated by single commas)");
    if (!seen.insert(name).second) return Status::error("--fit '" + fit_list + "': '" + name + "' is named twice");
    if (name == "focal") selection.focal = true;
    else if (name == "principal_point") selection.principal_point = true;
    else if (name == "distortion") selection.distortion = true;
    else if (name == "port") selection.port = true;
    else
      return Status::error("--fit: unknown name '" + name + "' (known: " + joined(calibrationTermNames()) + ")");
  }
  if (seen.empty() && !fit_leds) return Status::error("--fit names nothing to fit (known: " + joined(calibrationTermNames()) + ")");
  if (!fit_list.empty() && fit_list.back() == ',')
    return Status::error("--fit '" + fit_list + "': an empty name (names are separated by single commas)");
  return selection;
}

Result<CalibrationParameters> CalibrationParameters::make(const CameraModel& camera, const UuvModel& uuv,
                                                          const CalibrationSelection& selection,
                                                          const std::vector<bool>& led_observed) {
  CalibrationParameters parameters;
  parameters.fy_over_fx_ = camera.fy_px / camera.fx_px;
  auto& list = parameters.parameters_;
  if (selection.focal) list.push_back({CalibrationParameterKind::CalibrationConstant, 0, 0, "fx_px", kPixelStep_px});
  if (selection.principal_point) {
    list.push_back({CalibrationParameterKind::P0, 0, 0, "p0_px", kPixelStep_px});
    list.push_back({CalibrationParameterKind::Q0, 0, 0, "q0_px", kPixelStep_px});
  }
  if (selection.distortion) {
    list.push_back({CalibrationParameterKind::K1, 0, 0, "k1", kDistortionStep});
    list.push_back({CalibrationParameterKind::K2, 0, 0, "k2", kDistortionStep});
  }
  if (selection.port) {
    if (!camera.refraction)
      return Status::error("--fit port: the camera has no flat port (its camera.json has no \"refraction\")");
    list.push_back({CalibrationParameterKind::PortDistance, 0, 0, "port_distance_m", kLengthStep_m});
  }
  if (selection.leds) {
    static const char* axes[] = {"x_m", "y_m", "z_m"};
    for (std::size_t l = 0; l < uuv.leds.size(); ++l) {
      if (l >= led_observed.size() || !led_observed[l]) continue;
      for (int axis = 0; axis < 3; ++axis)
        list.push_back({CalibrationParameterKind::LedAxis, l, axis, uuv.leds[l].id + "." + axes[axis], kLengthStep_m});
    }
  }
  if (list.empty()) return Status::error("nothing to fit: no camera parameter chosen and no LED observed");
  return parameters;
}

bool CalibrationParameters::hasCameraParameters() const {
  for (const auto& parameter : parameters_)
    if (parameter.kind != CalibrationParameterKind::LedAxis) return true;
  return false;
}

Eigen::VectorXd CalibrationParameters::valuesOf(const CameraModel& camera, const UuvModel& uuv) const {
  Eigen::VectorXd values(size());
  for (Eigen::Index i = 0; i < size(); ++i) {
    const CalibrationParameter& p = parameters_[static_cast<std::size_t>(i)];
    switch (p.kind) {
      case CalibrationParameterKind::CalibrationConstant: values[i] = camera.fx_px; break;
      case CalibrationParameterKind::P0: values[i] = camera.p0_px; break;
      case CalibrationParameterKind::Q0: values[i] = camera.q0_px; break;
      case CalibrationParameterKind::K1: values[i] = camera.distortion ? camera.distortion->k[0] : 0.0; break;
      case CalibrationParameterKind::K2: values[i] = camera.distortion ? camera.distortion->k[1] : 0.0; break;
      case CalibrationParameterKind::PortDistance: values[i] = camera.refraction->port_distance_m; break;
      case CalibrationParameterKind::LedAxis: values[i] = uuv.leds[p.led_index].position_m[p.axis]; break;
    }
  }
  return values;
}

void CalibrationParameters::apply(const Eigen::VectorXd& values, CameraModel& camera, UuvModel& uuv) const {
  for (Eigen::Index i = 0; i < size(); ++i) {
    const CalibrationParameter& p = parameters_[static_cast<std::size_t>(i)];
    switch (p.kind) {
      case CalibrationParameterKind::CalibrationConstant:
        camera.fx_px = values[i];
        camera.fy_px = values[i] * fy_over_fx_;
        break;
      case CalibrationParameterKind::P0: camera.p0_px = values[i]; break;
      case CalibrationParameterKind::Q0: camera.q0_px = values[i]; break;
      case CalibrationParameterKind::K1:
        if (!camera.distortion) camera.distortion = BrownDistortion{};
        camera.distortion->k[0] = values[i];
        break;
      case CalibrationParameterKind::K2:
        if (!camera.distortion) camera.distortion = BrownDistortion{};
        camera.distortion->k[1] = values[i];
        break;
      case CalibrationParameterKind::PortDistance: camera.refraction->port_distance_m = values[i]; break;
      case CalibrationParameterKind::LedAxis: uuv.leds[p.led_index].position_m[p.axis] = values[i]; break;
    }
  }
}

void CalibrationParameters::applyUncertainty(const Eigen::MatrixXd& covariance, CameraModel& camera,
                                             UuvModel& uuv) const {
  CameraUncertainty uncertainty = camera.uncertainty.value_or(CameraUncertainty{});
  Eigen::Index focal = -1, p0 = -1, q0 = -1;
  for (Eigen::Index i = 0; i < size(); ++i) {
    const CalibrationParameter& p = parameters_[static_cast<std::size_t>(i)];
    const double sigma = std::sqrt(std::max(0.0, covariance(i, i)));
    switch (p.kind) {
      case CalibrationParameterKind::CalibrationConstant:
        focal = i;
        uncertainty.fx_px = sigma;
        uncertainty.fy_px = sigma * fy_over_fx_;
        break;
      case CalibrationParameterKind::P0: p0 = i; uncertainty.p0_px = sigma; break;
      case CalibrationParameterKind::Q0: q0 = i; uncertainty.q0_px = sigma; break;
      case CalibrationParameterKind::K1: uncertainty.distortion_k[0] = sigma; break;
      case CalibrationParameterKind::K2: uncertainty.distortion_k[1] = sigma; break;
      case CalibrationParameterKind::PortDistance: uncertainty.port_distance_m = sigma; break;
      case CalibrationParameterKind::LedAxis: {
        Led& led = uuv.leds[p.led_index];
        if (!led.position_sigma_m) led.position_sigma_m = Eigen::Vector3d::Zero();
        (*led.position_sigma_m)[p.axis] = sigma;
        break;
      }
    }
  }
  if (focal >= 0 || p0 >= 0 || q0 >= 0) uncertainty.intrinsics_covariance_px2.reset();
  if (focal >= 0 && p0 >= 0 && q0 >= 0) {
    // (fx, fy, p0, q0) = J (C, p0, q0) with fx = C and fy = C times the kept aspect ratio.
    Eigen::Matrix<double, 4, 3> jacobian = Eigen::Matrix<double, 4, 3>::Zero();
    jacobian(0, 0) = 1.0;
    jacobian(1, 0) = fy_over_fx_;
    jacobian(2, 1) = 1.0;
    jacobian(3, 2) = 1.0;
    const Eigen::Index index[3] = {focal, p0, q0};
    Eigen::Matrix3d inner;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) inner(r, c) = covariance(index[r], index[c]);
    const Eigen::Matrix4d full = jacobian * inner * jacobian.transpose();
    uncertainty.intrinsics_covariance_px2 = 0.5 * (full + full.transpose());
  }
  if (!uncertainty.empty()) camera.uncertainty = uncertainty;
}

}  // namespace docksight::core
