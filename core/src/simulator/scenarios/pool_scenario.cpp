#include "pool_scenario.hpp"

#include <cmath>
#include <numbers>

#include "../random.hpp"
#include "docksight/units.hpp"
#include "scenario_defaults.hpp"

namespace docksight::core::simulator {

PoolScenario::PoolScenario(std::string name, const ScenarioOptions& options) : name_(std::move(name)), options_(options) {
  SceneConditions base;
  base.depth_m = kPoolDepth_m;
  base.attenuation_per_m = kPoolAttenuation_per_m;
  base.water_colour = WaterColour::greenBrownPool();
  base.ambient_scale = kPoolAmbientScale;
  base.led_current_ma = kPoolLedCurrent_mA;
  base.hull_reflections = false;  // the dock has no hull beside its LEDs; its reflections are the structures'
  base.veiling_glare = VeilingGlare{kPoolGlareFraction, kPoolGlareWidth_rad};
  base.led_flux_scale = kPoolLedFluxScale;
  base.structures.enabled = true;
  base.structures.interior_radiance_nit = kPoolInteriorRadiance_nit;
  base.structures.plate_radiance_nit = kPoolPlateRadiance_nit;
  base.structures.tile_radiance_nit = kPoolTileRadiance_nit;
  base.structures.surface_height_m = kPoolDepth_m;
  conditions_ = applyOptions(base, options);
  start_range_m_ = options.start_range_m.value_or(kPoolStartRange_m);
  end_range_m_ = options.end_range_m.value_or(kPoolEndRange_m);
  timing_ = approachTiming(options, start_range_m_, end_range_m_, kPoolDuration_s, false);
  Xoshiro256 rng(streamSeed(options.seed, 0, 0x9001));
  const double two_pi = 2.0 * std::numbers::pi;
  phase_sway_ = two_pi * rng.uniform();
  phase_heave_ = two_pi * rng.uniform();
  phase_yaw_ = two_pi * rng.uniform();
  phase_pitch_ = two_pi * rng.uniform();
  phase_roll_ = two_pi * rng.uniform();
}

std::optional<ScenarioSample> PoolScenario::sample(std::size_t frame_index) const {
  if (frame_index >= timing_.frames) return std::nullopt;
  ScenarioSample sample;
  sample.timestamp_ns = timestampOf_ns(frame_index, options_.frame_rate_hz);
  const double t = static_cast<double>(sample.timestamp_ns) * 1e-9;
  const double range = approachRange_m(timing_.progressAt(t), start_range_m_, end_range_m_);
  const double two_pi = 2.0 * std::numbers::pi;
  const double sway = rangeScaledOscillation_m(range, kPoolSwayPerRange, kPoolSwayMax_m, t, kPoolSwayPeriod_s, phase_sway_);
  const double heave =
      rangeScaledOscillation_m(range, kPoolHeavePerRange, kPoolHeaveMax_m, t, kPoolHeavePeriod_s, phase_heave_);
  sample.pose.position_m = Eigen::Vector3d(range, sway, heave);
  // Nose-on is the dock's mouth facing the camera; the vehicle's yaw, pitch and roll wobble
  // turn the dock in its view.
  const double wobble = two_pi * t / kPoolWobblePeriod_s;
  sample.pose.yaw_rad = wrapAngle(std::numbers::pi + std::atan2(sway, range) +
                                  degToRad(kPoolYawAmplitude_deg) * std::sin(wobble + phase_yaw_));
  sample.pose.pitch_rad = degToRad(kPoolPitchAmplitude_deg) * std::sin(0.8 * wobble + phase_pitch_);
  sample.pose.roll_rad = degToRad(kPoolRollAmplitude_deg) * std::sin(0.6 * wobble + phase_roll_);
  sample.conditions = conditions_;
  return sample;
}

}  // namespace docksight::core::simulator
