#pragma once
// Synthetic detection lists and a driver that plays frames through a Tracker over frame time,
// applying its exposure commands the way a camera would.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

#include "docksight/detection.hpp"
#include "docksight/tracking/tracker.hpp"

namespace docksight::test {

inline core::Detection syntheticLed(cv::Point2d centre_px, double certainty = 0.8, double area_px = 50.0) {
  core::Detection detection;
  detection.centroid_px = centre_px;
  detection.area_px = area_px;
  detection.certainty = certainty;
  detection.mean_intensity = 255.0 * certainty;
  detection.peak_intensity = 255.0 * certainty;
  const int side = std::max(1, static_cast<int>(std::lround(std::sqrt(area_px))));
  detection.bounding_box = cv::Rect(static_cast<int>(centre_px.x) - side / 2, static_cast<int>(centre_px.y) - side / 2,
                                    side, side);
  detection.detectors = {"threshold"};
  return detection;
}

inline std::vector<core::Detection> syntheticLeds(const std::vector<cv::Point2d>& centres, double certainty = 0.8,
                                                  double area_px = 50.0) {
  std::vector<core::Detection> detections;
  for (const auto& centre : centres) detections.push_back(syntheticLed(centre, certainty, area_px));
  return detections;
}

// Four LEDs in a cross about (300, 200), like a UUV's fins seen nose-on.
inline std::vector<cv::Point2d> crossPattern(cv::Point2d centre = {300.0, 200.0}, double half_span_px = 15.0) {
  return {centre + cv::Point2d(0.0, -half_span_px), centre + cv::Point2d(half_span_px, 0.0),
          centre + cv::Point2d(0.0, half_span_px), centre + cv::Point2d(-half_span_px, 0.0)};
}

class TrackerDriver final {
 public:
  core::Tracker tracker;
  double time_s = 0.0;
  double frame_interval_s = 0.1;
  double exposure_us = 1000.0;      // what the "camera" applies
  double exposure_min_us = 1.0;
  double exposure_max_us = 1.0e7;   // above the start exposure: room to go up
  bool exposure_control = true;     // false: a recording
  bool exposure_known = true;       // false: a video file, exposure_us means nothing
  std::size_t led_count = 5;
  double scene_scale = 1.0;         // the camera's focal length over the reference camera's
  std::vector<cv::Point2d> expected_led_px;  // where "the pose" puts the LEDs (active search)
  std::function<core::ModelFit(const std::vector<std::size_t>&)> fit_model;  // model-vouched acquisition
  std::vector<std::string> events;  // all events so far
  std::vector<double> commands_us;  // every command emitted

  TrackerDriver() { (void)tracker.setSchedule(core::StageSchedule{}); }

  core::TrackerOutput step(const std::vector<core::Detection>& detections) {
    core::TrackerInput input;
    input.frame_time_s = time_s;
    input.detections = &detections;
    input.applied_exposure_us = exposure_us;
    input.exposure_min_us = exposure_min_us;
    input.exposure_max_us = exposure_max_us;
    input.exposure_control = exposure_control;
    input.exposure_known = exposure_known;
    input.led_count = led_count;
    input.scene_scale = scene_scale;
    input.image_size_px = cv::Size(696, 520);
    input.expected_led_px = expected_led_px;
    input.fit_model = fit_model;
    core::TrackerOutput output = tracker.update(input);
    events.insert(events.end(), output.events.begin(), output.events.end());
    if (output.exposure_command_us) {
      commands_us.push_back(*output.exposure_command_us);
      if (exposure_control) exposure_us = *output.exposure_command_us;
    }
    time_s += frame_interval_s;
    return output;
  }

  // Empty frames until Acquiring; false if it never gets there.
  bool runToAcquiring(int max_frames = 1000) {
    for (int i = 0; i < max_frames; ++i) {
      if (step({}).state == core::TrackerState::Acquiring) return true;
    }
    return false;
  }

  // Then stationary LEDs until Tracking.
  bool runToTracking(const std::vector<cv::Point2d>& centres, double certainty = 0.8, int max_frames = 1000) {
    if (tracker.state() == core::TrackerState::Initializing && !runToAcquiring(max_frames)) return false;
    for (int i = 0; i < max_frames; ++i) {
      if (step(syntheticLeds(centres, certainty)).state == core::TrackerState::Tracking) return true;
    }
    return false;
  }

  bool sawEvent(const std::string& text) const {
    for (const auto& event : events) {
      if (event.find(text) != std::string::npos) return true;
    }
    return false;
  }
};

inline core::ParameterSet parameters(std::initializer_list<std::pair<const char*, core::ParameterValue>> values) {
  core::ParameterSet set;
  for (const auto& [name, value] : values) set.set(name, value);
  return set;
}

}  // namespace docksight::test
