#include "docking_scenario.hpp"

#include <cmath>
#include <numbers>

#include "../random.hpp"
#include "docksight/units.hpp"
#include "scenario_defaults.hpp"

namespace docksight::core::simulator {

DockingScenario::DockingScenario(std::string name, const ScenarioOptions& options, double led_current_ma)
    : name_(std::move(name)), options_(options) {
  SceneConditions base;
  base.depth_m = kDockingDepth_m;
  base.attenuation_per_m = kDockingAttenuation_per_m;
  base.led_current_ma = led_current_ma;
  base.ambient_scale = kDockingAmbientScale;
  conditions_ = applyOptions(base, options);
  start_range_m_ = options.start_range_m.value_or(kDockingStartRange_m);
  end_range_m_ = options.end_range_m.value_or(kDockingEndRange_m);
  timing_ = approachTiming(options, start_range_m_, end_range_m_, kDockingDuration_s);
  roll_offset_rad_ = degToRad(options.roll_offset_deg.value_or(0.0));
  Xoshiro256 rng(streamSeed(options.seed, 0, 0xD0C));
  const double two_pi = 2.0 * std::numbers::pi;
  phase_sway_ = two_pi * rng.uniform();
  phase_heave_ = two_pi * rng.uniform();
  phase_yaw_ = two_pi * rng.uniform();
  phase_pitch_ = two_pi * rng.uniform();
}

std::optional<ScenarioSample> DockingScenario::sample(std::size_t frame_index) const {
  if (frame_index >= timing_.frames) return std::nullopt;
  ScenarioSample sample;
  sample.timestamp_ns = timestampOf_ns(frame_index, options_.frame_rate_hz);
  const double t = static_cast<double>(sample.timestamp_ns) * 1e-9;
  const double range = approachRange_m(timing_.progressAt(t), start_range_m_, end_range_m_);
  const double two_pi = 2.0 * std::numbers::pi;
  const double sway =
      rangeScaledOscillation_m(range, kDockingSwayPerRange, kDockingSwayMax_m, t, kDockingSwayPeriod_s, phase_sway_);
  const double heave =
      rangeScaledOscillation_m(range, kDockingHeavePerRange, kDockingHeaveMax_m, t, kDockingHeavePeriod_s, phase_heave_);
  sample.pose.position_m = Eigen::Vector3d(range, sway, heave);
  // Nose-on is yaw 180 deg with the UUV on the optical axis; it turns with its bearing.
  const double bearing = std::atan2(sway, range);
  sample.pose.yaw_rad = wrapAngle(std::numbers::pi + bearing +
                                  degToRad(kDockingYawAmplitude_deg) * std::sin(two_pi * t / kDockingYawPeriod_s + phase_yaw_));
  sample.pose.pitch_rad = degToRad(kDockingPitchAmplitude_deg) * std::sin(two_pi * t / kDockingYawPeriod_s + phase_pitch_);
  sample.pose.roll_rad = roll_offset_rad_;
  sample.conditions = conditions_;
  return sample;
}

}  // namespace docksight::core::simulator
