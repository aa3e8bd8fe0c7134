#pragma once
// A calibration from sequences with truth (docksight-cli calibrate): associate the detections
// with the LEDs through the believed models, fit, associate again through the fitted models
// (which move predictions closer to the lights, so pairs the believed model missed or got
// wrong are found) and fit again from the believed values.
#include <cstddef>
#include <vector>

#include "docksight/calibration/calibration_fit.hpp"
#include "docksight/calibration/calibration_frame.hpp"
#include "docksight/calibration/calibration_parameters.hpp"
#include "docksight/calibration/led_association.hpp"
#include "docksight/calibration/residual_report.hpp"
#include "docksight/camera_model.hpp"
#include "docksight/status.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

struct CalibrationOptions final {
  CalibrationSelection selection;
  double gate_px = 12.0;  // association gate around each LED's predicted pixel
  int association_passes = 2;
  CalibrationFitOptions fit;
};

struct CalibrationResult final {
  CalibrationFit fit;                  // of the last pass
  LedAssociation association;          // the last pass's
  AssociationCounts first_association;  // through the believed models
  ResidualReport believed;             // the believed models on the last pass's kept observations
  ResidualReport fitted;               // the fitted models on the same observations
  std::vector<std::string> unobserved_leds;  // not fitted: no observation
};

// Refused with the reason: no frames, no detection associated, too few observations for the
// parameters, a parameter the data leave free.
Result<CalibrationResult> calibrate(const std::vector<CalibrationFrame>& frames, const CameraModel& camera,
                                    const UuvModel& uuv, const CalibrationOptions& options);

}  // namespace docksight::core
