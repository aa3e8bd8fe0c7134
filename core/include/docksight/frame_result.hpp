#pragma once
// Everything one frame produced: the one value the console, the recorder, the CLI writers and
// the tests consume.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

#include "docksight/detection.hpp"
#include "docksight/frame.hpp"
#include "docksight/pose_solution.hpp"
#include "docksight/track.hpp"
#include "docksight/tracker_state.hpp"

namespace docksight::core {

struct LedIdentity final {
  std::size_t detection_index = 0;  // into FrameResult::detections
  std::size_t led_index = 0;        // into UuvModel::leds
  double confidence = 0.0;          // 0..1
  std::string method{};             // how it was decided, e.g. "layout", "homing guess"
  bool ambiguous = false;           // another assignment fits about as well
};

struct StageTiming final {
  std::string stage;   // "detect.threshold", "fusion", "track", "identify", "solve", "filter"
  double duration_us = 0.0;
};

struct FrameResult final {
  FramePtr frame;
  std::uint64_t sequence = 0;
  std::int64_t timestamp_ns = 0;

  std::vector<Detection> candidates;   // every detector's output before fusion
  std::vector<Detection> detections;   // fused, best first
  std::vector<cv::Rect> regions_of_interest;
  std::vector<Track> tracks;
  std::vector<LedIdentity> identities;

  TrackerState state = TrackerState::Initializing;
  // Solved on its own (pipeline mode single_frame): no tracker ran, `state` means nothing.
  bool single_frame = false;
  std::vector<std::string> events;     // state transitions and warnings, with reasons
  // Why no stage could use the frame (unreadable, or not what the camera model describes);
  // empty when the frame was processed.
  std::string frame_problem;

  std::optional<PoseSolution> measurement;  // the solver's pose for this frame
  std::optional<PoseEstimate> estimate;     // the filter's pose, when a filter runs

  // Applied to this frame; both NaN when the source does not know them (Frame::exposure_known).
  double exposure_us = 0.0;
  double gain_db = 0.0;
  std::optional<double> exposure_command_us;  // what the tracker asked for next
  std::optional<double> gain_command_db;
  double blob_area_px = 0.0;           // largest tracked blob, the exposure controller's input
  // The exposure controller's target band for that blob; both 0 when no tracker ran.
  double exposure_band_low_px = 0.0;
  double exposure_band_high_px = 0.0;

  std::vector<StageTiming> timings;

  // The best pose this frame has: the filter's when present, else the measurement's.
  std::optional<Pose> bestPose() const;
  int identifiedLedCount() const { return static_cast<int>(identities.size()); }
};

}  // namespace docksight::core
