#include "ring_scenario.hpp"

#include <cmath>
#include <numbers>

#include "../random.hpp"
#include "docksight/units.hpp"
#include "scenario_defaults.hpp"

namespace docksight::core::simulator {

RingScenario::RingScenario(const ScenarioOptions& options) : options_(options) {
  SceneConditions base;
  base.depth_m = kRingDepth_m;
  base.attenuation_per_m = kRingAttenuation_per_m;
  base.ambient_scale = kRingAmbientScale;
  base.led_current_ma = kRingLedCurrent_mA;
  base.hull_reflections = false;  // a ring of lights on a frame: no hull beside them
  conditions_ = applyOptions(base, options);
  start_range_m_ = options.start_range_m.value_or(kRingStartRange_m);
  end_range_m_ = options.end_range_m.value_or(kRingEndRange_m);
  timing_ = approachTiming(options, start_range_m_, end_range_m_, kRingDuration_s);
  Xoshiro256 rng(streamSeed(options.seed, 0, 0x121A6ull));
  const double two_pi = 2.0 * std::numbers::pi;
  phase_sway_ = two_pi * rng.uniform();
  phase_roll_ = two_pi * rng.uniform();
  phase_pitch_ = two_pi * rng.uniform();
  start_roll_rad_ = two_pi * rng.uniform();  // the ring is met at any roll
  side_sign_ = rng.uniform() < 0.5 ? -1.0 : 1.0;
}

std::optional<ScenarioSample> RingScenario::sample(std::size_t frame_index) const {
  if (frame_index >= timing_.frames) return std::nullopt;
  ScenarioSample sample;
  sample.timestamp_ns = timestampOf_ns(frame_index, options_.frame_rate_hz);
  const double t = static_cast<double>(sample.timestamp_ns) * 1e-9;
  const double progress = timing_.progressAt(t);
  const double range = approachRange_m(progress, start_range_m_, end_range_m_);
  const double sway = rangeScaledOscillation_m(range, kRingSwayPerRange, kRingSwayMax_m, t, kRingSwayPeriod_s, phase_sway_);
  const double side = side_sign_ * kRingSideFraction * range + sway;
  sample.pose.position_m = Eigen::Vector3d(range, side, kRingBelowFraction * range);
  // Nose-on is the ring facing the camera; obliquity turns it away about its vertical axis.
  const double obliquity_deg = kRingStartObliquity_deg + (kRingEndObliquity_deg - kRingStartObliquity_deg) * progress;
  sample.pose.yaw_rad = wrapAngle(std::numbers::pi + std::atan2(side, range) + side_sign_ * degToRad(obliquity_deg));
  sample.pose.pitch_rad =
      degToRad(kRingPitchAmplitude_deg) * std::sin(2.0 * std::numbers::pi * t / kRingPitchPeriod_s + phase_pitch_);
  sample.pose.roll_rad =
      wrapAngle(start_roll_rad_ + degToRad(kRingRollRate_deg_s) * t +
                degToRad(kRingRollAmplitude_deg) * std::sin(2.0 * std::numbers::pi * t / kRingRollPeriod_s + phase_roll_));
  sample.conditions = conditions_;
  return sample;
}

}  // namespace docksight::core::simulator
