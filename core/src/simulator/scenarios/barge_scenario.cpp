#include "barge_scenario.hpp"

#include <cmath>
#include <numbers>

#include "docksight/units.hpp"
#include "scenario_defaults.hpp"

namespace docksight::core::simulator {

BargeScenario::BargeScenario(const ScenarioOptions& options) : options_(options) {
  SceneConditions base;
  base.attenuation_per_m = kBargeAttenuation_per_m;
  base.led_current_ma = kBargeLedCurrent_mA;
  base_ = applyOptions(base, options);
  const double roll = degToRad(options.roll_offset_deg.value_or(kBargeRollOffset_deg));
  std::vector<double> depths(std::begin(kBargeDepths_m), std::end(kBargeDepths_m));
  if (options.depth_m) depths = {*options.depth_m};
  for (double depth : depths) {
    for (std::size_t r = 0; r < std::size(kBargeRanges_m); ++r) {
      const double range = kBargeRanges_m[r];
      // Keep the whole hull in view: the bearing span shrinks at short range.
      const double hull_half_deg = radToDeg(std::atan2(0.85, range));
      const double span_deg = std::max(0.0, kBargeHalfField_deg - hull_half_deg - kBargeFieldMargin_deg);
      const int positions = span_deg > 0.0 ? options.horizontal_positions : 1;
      for (double vertical : {0.0, kBargeVerticalOffsets_m[r]}) {
        for (double yaw_off_deg : kBargeYawOffNoseOn_deg) {
          for (int h = 0; h < positions; ++h) {
            const double bearing_deg =
                positions > 1 ? -span_deg + 2.0 * span_deg * h / (positions - 1) : 0.0;
            const double bearing = degToRad(bearing_deg);
            PoseEntry entry;
            entry.depth_m = depth;
            entry.range_m = range;
            // The UUV is above the camera by `vertical`: negative nu.
            entry.pose.position_m = Eigen::Vector3d(range * std::cos(bearing), range * std::sin(bearing), -vertical);
            entry.pose.yaw_rad = wrapAngle(std::numbers::pi + bearing + degToRad(yaw_off_deg));
            entry.pose.roll_rad = roll;
            poses_.push_back(entry);
          }
        }
      }
    }
  }
  const std::size_t own = poses_.size() * static_cast<std::size_t>(options.frames_per_pose);
  frames_ = options.frames > 0 ? options.frames : own;
}

std::optional<ScenarioSample> BargeScenario::sample(std::size_t frame_index) const {
  if (frame_index >= frames_ || poses_.empty()) return std::nullopt;
  const std::size_t per_pose = static_cast<std::size_t>(options_.frames_per_pose);
  const PoseEntry& entry = poses_[(frame_index / per_pose) % poses_.size()];
  ScenarioSample sample;
  sample.timestamp_ns = timestampOf_ns(frame_index, options_.frame_rate_hz);
  sample.pose = entry.pose;
  sample.conditions = base_;
  sample.conditions.depth_m = entry.depth_m;
  return sample;
}

std::optional<ScenarioSample> BargeScenario::operatorReference(std::size_t frame_index) const {
  auto reference = sample(frame_index);
  if (!reference) return std::nullopt;
  const std::size_t per_pose = static_cast<std::size_t>(options_.frames_per_pose);
  const PoseEntry& entry = poses_[(frame_index / per_pose) % poses_.size()];
  // Nose-on, level, on the axis, with the mounting roll the setup has.
  reference->pose = Pose{};
  reference->pose.position_m = Eigen::Vector3d(entry.range_m, 0.0, 0.0);
  reference->pose.yaw_rad = std::numbers::pi;
  reference->pose.roll_rad = entry.pose.roll_rad;
  return reference;
}

}  // namespace docksight::core::simulator
