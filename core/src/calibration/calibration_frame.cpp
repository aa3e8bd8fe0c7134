#include "docksight/calibration/calibration_frame.hpp"

namespace docksight::core {

std::optional<CalibrationFrame> calibrationFrameFrom(const FrameResult& result, std::size_t sequence_index,
                                                     double min_certainty) {
  if (!result.frame || !result.frame->truth) return std::nullopt;
  const GroundTruth& truth = *result.frame->truth;
  CalibrationFrame frame;
  frame.sequence_index = sequence_index;
  frame.frame = result.frame->sequence;
  frame.truth_pose = truth.pose;
  frame.led_visible.reserve(truth.leds.size());
  for (const auto& led : truth.leds) frame.led_visible.push_back(led.visible);
  for (const auto& detection : result.detections)
    if (detection.certainty >= min_certainty)
      frame.detections_px.emplace_back(detection.centroid_px.x, detection.centroid_px.y);
  return frame;
}

}  // namespace docksight::core
