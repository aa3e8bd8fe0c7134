#pragma once
// How well a camera and UUV model reproject the associated LEDs at the true poses: the RMS pixel
// distance over every observation, per LED and per range bin (the true range of the frame).
#include <cstddef>
#include <string>
#include <vector>

#include "docksight/calibration/calibration_frame.hpp"
#include "docksight/calibration/led_association.hpp"
#include "docksight/camera_model.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

struct ResidualSummary final {
  std::size_t count = 0;
  double rms_px = 0.0;   // of the pixel distance |predicted - detected|
  double max_px = 0.0;
};

struct ResidualRangeBin final {
  double low_m = 0.0;
  double high_m = 0.0;
  ResidualSummary summary;
};

struct ResidualReport final {
  ResidualSummary overall;
  std::vector<std::pair<std::string, ResidualSummary>> by_led;  // every LED of the model, in its order
  std::vector<ResidualRangeBin> by_range;                       // bins holding observations only
};

// Over the observations marked in `kept` (all when `kept` is empty). An observation the model
// does not project counts in nothing.
ResidualReport residualReport(const std::vector<CalibrationFrame>& frames,
                              const std::vector<CalibrationObservation>& observations, const std::vector<bool>& kept,
                              const CameraModel& camera, const UuvModel& uuv, double range_bin_m = 3.0);

}  // namespace docksight::core
