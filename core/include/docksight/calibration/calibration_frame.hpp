#pragma once
// What a calibration keeps of one frame of a sequence with truth: the true pose, which LEDs the
// truth says are visible, and where the detectors found lights. The pixels come from the
// detectors, never from truth.csv's LED columns (those are the true model's projection).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "docksight/frame_result.hpp"
#include "docksight/pose.hpp"

namespace docksight::core {

struct CalibrationFrame final {
  std::size_t sequence_index = 0;  // which input sequence (the order the command was given them)
  std::uint64_t frame = 0;         // the frame number in that sequence
  Pose truth_pose;
  std::vector<bool> led_visible;   // by the truth, in the UUV model's LED order
  std::vector<Eigen::Vector2d> detections_px;
};

// The frame's calibration data: its truth and the fused detections at least as certain as
// `min_certainty`. Empty when the result has no frame or the frame no truth.
std::optional<CalibrationFrame> calibrationFrameFrom(const FrameResult& result, std::size_t sequence_index,
                                                     double min_certainty);

}  // namespace docksight::core
