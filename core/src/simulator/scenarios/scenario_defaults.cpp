#include "scenario_defaults.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "../led_emission.hpp"
#include "../random.hpp"
#include "../water_model.hpp"
#include "docksight/units.hpp"

namespace docksight::core::simulator {

SceneConditions applyOptions(SceneConditions base, const ScenarioOptions& options) {
  if (options.depth_m) base.depth_m = *options.depth_m;
  if (options.led_current_ma) base.led_current_ma = *options.led_current_ma;
  if (options.attenuation_per_m) base.attenuation_per_m = *options.attenuation_per_m;
  if (options.ambient_scale) base.ambient_scale = *options.ambient_scale;
  if (options.sun_glare) base.sun_glare = *options.sun_glare;
  if (options.flashing) base.flashing = *options.flashing;
  if (options.flash_dim_fraction) base.flash_dim_fraction = *options.flash_dim_fraction;
  if (options.clutter_structures) {
    if (*options.clutter_structures && !base.structures.enabled) base.structures = clutterStructures(base);
    base.structures.enabled = *options.clutter_structures;
  }
  base.distractors = driftingFish(options.distractor_count, options.seed, base);
  for (Distractor& light : strayLights(options.stray_light_count, options.seed, base))
    base.distractors.push_back(std::move(light));
  return base;
}

std::vector<Distractor> strayLights(int count, std::uint64_t seed, const SceneConditions& conditions) {
  std::vector<Distractor> lights;
  Xoshiro256 rng(streamSeed(seed, 0, 0x5721A7ull));
  // What one of the UUV's white LEDs sends along its axis at the scene's current: a stray
  // light is judged against it.
  const double led_cd = ledIntensity_cd(ledFlux_lm(conditions.led_current_ma) * conditions.led_flux_scale,
                                        patternExponent(degToRad(conditions.viewing_angle_deg)), 0.0);
  for (int i = 0; i < count; ++i) {
    // Every other one a reflection (of a lamp in a hull or the surface): dimmer and broader.
    const bool reflection = i % 2 == 1;
    // Between 2 and 15 m away, within the central field, each drifting its own way at up to
    // 0.4 m/s (towards or away from the camera too).
    const double range = 2.0 + 13.0 * rng.uniform();
    const double bearing = (rng.uniform() - 0.5) * 0.6;
    const double elevation = (rng.uniform() - 0.5) * 0.4;
    const Eigen::Vector3d where(range * std::cos(bearing), range * std::sin(bearing), range * std::sin(elevation));
    Eigen::Vector3d direction(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
    if (direction.norm() < 1e-6) direction = Eigen::Vector3d::UnitY();
    const Eigen::Vector3d velocity = direction.normalized() * (0.05 + 0.35 * rng.uniform());
    // A reflection: 5-30 % of an LED over a patch 4-10 cm in radius, diffuse (seen through the
    // water as any lit surface, without a glow). A lamp: a third to three times as intense as
    // an LED (log-uniform), its lens 0.5-2 cm in radius.
    if (reflection) {
      const double radius_m = 0.04 + 0.06 * rng.uniform();
      const double intensity_cd = (0.05 + 0.25 * rng.uniform()) * led_cd;
      lights.push_back(Distractor::inWater(where, radius_m, intensity_cd / (std::numbers::pi * radius_m * radius_m), velocity));
    } else {
      const double intensity_cd = std::exp(std::log(1.0 / 3.0) + std::log(9.0) * rng.uniform()) * led_cd;
      lights.push_back(Distractor::lamp(where, 0.005 + 0.015 * rng.uniform(), intensity_cd, velocity));
    }
  }
  return lights;
}

std::vector<Distractor> driftingFish(int count, std::uint64_t seed, const SceneConditions& conditions) {
  std::vector<Distractor> fish;
  Xoshiro256 rng(streamSeed(seed, 0, 0xF15Bull));
  const double radiance = kFishContrast * backgroundRadiance_nit(conditions, 0.0);
  for (int i = 0; i < count; ++i) {
    // Between 1.5 and 8 m away, within the central field, drifting sideways 0.1-0.6 m/s.
    const double range = 1.5 + 6.5 * rng.uniform();
    const double bearing = (rng.uniform() - 0.5) * 0.6;
    const double elevation = (rng.uniform() - 0.5) * 0.4;
    const Eigen::Vector3d where(range * std::cos(bearing), range * std::sin(bearing), range * std::sin(elevation));
    const double speed = (0.1 + 0.5 * rng.uniform()) * (rng.uniform() < 0.5 ? -1.0 : 1.0);
    const Eigen::Vector3d velocity(0.0, speed, 0.2 * speed * (rng.uniform() - 0.5));
    const double size = 0.04 + 0.1 * rng.uniform();
    fish.push_back(Distractor::inWater(where, size, radiance * (0.5 + rng.uniform()), velocity));
  }
  return fish;
}

BrightStructures clutterStructures(const SceneConditions& conditions) {
  BrightStructures s;
  s.enabled = true;
  // A lit dock mouth 1.5 m behind the UUV's origin, so the vehicle is seen against it, the
  // walls a metre behind that and the floor below the camera's depth.
  s.mouth_body_m = Eigen::Vector3d(-1.5, 0.0, 0.0);
  s.floor_depth_m = std::max(1.0, conditions.depth_m * 0.5);
  s.surface_height_m = std::max(0.5, conditions.depth_m);
  // Far brighter than the pool's: the docking water (c 0.8 /m) passes 5 % over 4 m, and the
  // mono CCD behind its f/8 lens collects little.
  s.interior_radiance_nit = kClutterInteriorRadiance_nit;
  s.plate_radiance_nit = 0.1 * kClutterInteriorRadiance_nit;
  s.tile_radiance_nit = 0.3 * kClutterInteriorRadiance_nit;
  return s;
}

std::optional<std::string> commonOptionsProblem(const ScenarioOptions& options) {
  auto bad = [](const std::optional<double>& value, double lo, double hi) {
    return value && !(std::isfinite(*value) && *value >= lo && *value <= hi);
  };
  if (!(std::isfinite(options.frame_rate_hz) && options.frame_rate_hz > 0.0 && options.frame_rate_hz <= 1000.0)) {
    return "frame_rate_hz must be between 0 and 1000 Hz";
  }
  if (options.frames > 10'000'000) return "frames must be at most 10000000";
  if (bad(options.depth_m, 0.0, 11000.0)) return "depth_m must be between 0 and 11000 m";
  if (bad(options.start_range_m, 0.5, 200.0)) return "start_range_m must be between 0.5 and 200 m";
  if (bad(options.end_range_m, 0.5, 200.0)) return "end_range_m must be between 0.5 and 200 m";
  if (bad(options.approach_speed_mps, 0.01, 10.0)) return "approach_speed_mps must be between 0.01 and 10 m/s";
  if (bad(options.range_m, 0.5, 200.0)) return "range_m must be between 0.5 and 200 m";
  if (bad(options.led_current_ma, 0.0, 1000.0)) return "led_current_ma must be between 0 and 1000 mA";
  if (bad(options.attenuation_per_m, 0.0, 10.0)) return "attenuation_per_m must be between 0 and 10 per metre";
  if (bad(options.ambient_scale, 0.0, 1000.0)) return "ambient_scale must be between 0 and 1000";
  if (bad(options.roll_offset_deg, -180.0, 180.0)) return "roll_offset_deg must be between -180 and 180 deg";
  if (options.distractor_count < 0 || options.distractor_count > 1000) return "distractor_count must be between 0 and 1000";
  if (options.stray_light_count < 0 || options.stray_light_count > 50) return "stray_light_count must be between 0 and 50";
  if (options.frames_per_pose < 1 || options.frames_per_pose > 1000) return "frames_per_pose must be between 1 and 1000";
  if (options.horizontal_positions < 1 || options.horizontal_positions > 10) return "horizontal_positions must be between 1 and 10";
  return std::nullopt;
}

std::int64_t timestampOf_ns(std::size_t frame_index, double frame_rate_hz) {
  return static_cast<std::int64_t>(std::llround(static_cast<double>(frame_index) * 1e9 / frame_rate_hz));
}

double ApproachTiming::progressAt(double time_s) const {
  if (!(duration_s > 0.0)) return 0.0;
  return std::clamp(time_s / duration_s, 0.0, 1.0);
}

ApproachTiming approachTiming(const ScenarioOptions& options, double start_range_m, double end_range_m,
                              double default_duration_s, bool speed_applies) {
  ApproachTiming timing;
  const double rate_hz = options.frame_rate_hz;
  if (options.frames > 0) {
    timing.frames = options.frames;
    timing.duration_s = static_cast<double>(options.frames - 1) / rate_hz;
    return timing;
  }
  timing.duration_s = speed_applies && options.approach_speed_mps
                          ? std::abs(start_range_m - end_range_m) / *options.approach_speed_mps
                          : default_duration_s;
  // Every frame time within the duration (a rounding error short of a whole period still counts);
  // the run ends on arrival.
  timing.frames = static_cast<std::size_t>(std::floor(timing.duration_s * rate_hz + 1e-6)) + 1;
  return timing;
}

double approachRange_m(double progress, double start_range_m, double end_range_m) {
  return start_range_m + (end_range_m - start_range_m) * progress;
}

double rangeScaledOscillation_m(double range_m, double per_range, double limit_m, double time_s, double period_s,
                                double phase_rad) {
  return std::min(limit_m, per_range * range_m) * std::sin(2.0 * std::numbers::pi * time_s / period_s + phase_rad);
}

}  // namespace docksight::core::simulator
