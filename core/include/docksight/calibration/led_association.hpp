#pragma once
// Which detection is which LED, for a calibration: with the true pose known, each LED the truth
// says is visible is projected through the current (believed or fitted) model and paired with
// the nearest detection inside a gate. An LED with two detections inside its gate, or a
// detection nearest to two LEDs, is left out: a wrong pairing would bias the fit more than a
// missing one costs.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "docksight/calibration/calibration_frame.hpp"
#include "docksight/camera_model.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

struct CalibrationObservation final {
  std::size_t frame_index = 0;  // into the frames the association was made from
  std::size_t led_index = 0;    // into the UUV model's LEDs
  Eigen::Vector2d pixel_px = Eigen::Vector2d::Zero();  // the detection's centroid
};

struct AssociationCounts final {
  std::size_t visible = 0;        // LEDs the truth says are visible
  std::size_t associated = 0;
  std::size_t no_detection = 0;   // nothing inside the gate
  std::size_t ambiguous = 0;      // two detections inside the gate, or one detection claimed twice
  std::size_t not_projected = 0;  // the model does not project the LED (behind the port, off the lens)
};

struct LedAssociation final {
  std::vector<CalibrationObservation> observations;
  AssociationCounts counts;
};

LedAssociation associateLeds(const std::vector<CalibrationFrame>& frames, const CameraModel& camera,
                             const UuvModel& uuv, double gate_px);

}  // namespace docksight::core
