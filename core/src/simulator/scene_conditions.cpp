#include "docksight/simulator/scene_conditions.hpp"

#include <cmath>
#include <utility>

#include "docksight/uuv_model.hpp"
#include "led_emission.hpp"

namespace docksight::core {

Distractor Distractor::inImage(const Eigen::Vector2d& position_px, double radius_px, double radiance_nit,
                               const Eigen::Vector2d& velocity_px_per_s) {
  Distractor distractor;
  distractor.space = DistractorSpace::Image;
  distractor.position_px = position_px;
  distractor.velocity_px_per_s = velocity_px_per_s;
  distractor.radius_px = radius_px;
  distractor.radiance_nit = radiance_nit;
  return distractor;
}

Distractor Distractor::lamp(const Eigen::Vector3d& position_m, double radius_m, double intensity_cd,
                            const Eigen::Vector3d& velocity_m_per_s) {
  Distractor distractor = inWater(position_m, radius_m, 0.0, velocity_m_per_s);
  distractor.intensity_cd = intensity_cd;
  return distractor;
}

Distractor Distractor::inWater(const Eigen::Vector3d& position_m, double radius_m, double radiance_nit,
                               const Eigen::Vector3d& velocity_m_per_s) {
  Distractor distractor;
  distractor.space = DistractorSpace::World;
  distractor.position_m = position_m;
  distractor.velocity_m_per_s = velocity_m_per_s;
  distractor.radius_m = radius_m;
  distractor.radiance_nit = radiance_nit;
  return distractor;
}

namespace {
bool finiteIn(double value, double lo, double hi) { return std::isfinite(value) && value >= lo && value <= hi; }
}  // namespace

std::optional<std::string> BrightStructures::validate() const {
  if (!mouth_body_m.allFinite()) return std::string("mouth_body_m must be finite");
  if (!finiteIn(mouth_radius_m, 0.01, 20.0)) return std::string("mouth_radius_m must be between 0.01 and 20 m");
  if (!finiteIn(plate_radius_m, mouth_radius_m, 40.0)) return std::string("plate_radius_m must be between mouth_radius_m and 40 m");
  if (!finiteIn(funnel_depth_m, 0.01, 50.0)) return std::string("funnel_depth_m must be between 0.01 and 50 m");
  if (!finiteIn(back_radius_m, 0.0, mouth_radius_m)) return std::string("back_radius_m must be between 0 and mouth_radius_m");
  for (const auto& [name, value] : {std::pair{"interior_radiance_nit", interior_radiance_nit},
                                    std::pair{"plate_radiance_nit", plate_radiance_nit},
                                    std::pair{"tile_radiance_nit", tile_radiance_nit}}) {
    if (!finiteIn(value, 0.0, 1e7)) return std::string(name) + " must be between 0 and 1e7 nit";
  }
  if (!finiteIn(rim_shading, 0.0, 1.0)) return std::string("rim_shading must be between 0 and 1");
  if (!finiteIn(wall_distance_m, funnel_depth_m, 1000.0)) return std::string("wall_distance_m must be between funnel_depth_m and 1000 m");
  if (!finiteIn(floor_depth_m, 0.0, 1000.0)) return std::string("floor_depth_m must be between 0 and 1000 m");
  if (!finiteIn(side_wall_m, 0.0, 1000.0)) return std::string("side_wall_m must be between 0 and 1000 m");
  if (!finiteIn(surface_height_m, 0.0, 1000.0)) return std::string("surface_height_m must be between 0 and 1000 m");
  if (!finiteIn(tile_size_m, 0.01, 10.0)) return std::string("tile_size_m must be between 0.01 and 10 m");
  if (!finiteIn(grout_width_m, 0.0, 0.5 * tile_size_m)) return std::string("grout_width_m must be between 0 and half tile_size_m");
  if (!finiteIn(grout_shading, 0.0, 1.0)) return std::string("grout_shading must be between 0 and 1");
  if (!finiteIn(tile_variation, 0.0, 0.5)) return std::string("tile_variation must be between 0 and 0.5");
  if (!finiteIn(reflection_radius_m, 0.001, 1.0)) return std::string("reflection_radius_m must be between 0.001 and 1 m");
  if (!finiteIn(reflection_fraction, 0.0, 1.0)) return std::string("reflection_fraction must be between 0 and 1");
  return std::nullopt;
}

std::optional<std::string> SceneConditions::validate(std::size_t led_count) const {
  if (!finiteIn(depth_m, 0.0, 11000.0)) return "depth_m must be between 0 and 11000 m";
  if (!finiteIn(attenuation_per_m, 0.0, 10.0)) return "attenuation_per_m (turbidity) must be between 0 and 10 per metre";
  if (!finiteIn(diffuse_attenuation_per_m, 0.0, 10.0)) return "diffuse_attenuation_per_m must be between 0 and 10 per metre";
  if (!finiteIn(ambient_scale, 0.0, 1000.0)) return "ambient_scale must be between 0 and 1000";
  if (!sun_glare_position.allFinite()) return "sun_glare_position must be finite";
  const double max_current = simulator::kMaxCurrent_mA;
  if (!finiteIn(led_current_ma, 0.0, max_current)) return "led_current_ma must be between 0 and 1000 mA";
  if (!led_current_ma_per_led.empty()) {
    if (led_current_ma_per_led.size() != led_count) return "led_current_ma_per_led must have one value per LED";
    for (double current : led_current_ma_per_led) {
      if (!finiteIn(current, 0.0, max_current)) return "every LED current must be between 0 and 1000 mA";
    }
  }
  if (!led_enabled.empty() && led_enabled.size() != led_count) return "led_enabled must have one value per LED";
  if (!finiteIn(viewing_angle_deg, 10.0, 170.0)) return "viewing_angle_deg must be between 10 and 170 deg";
  if (!finiteIn(led_flux_scale, 1.0, 1000.0)) return "led_flux_scale must be between 1 and 1000";
  if (!finiteIn(flash_dim_fraction, 0.0, 1.0)) return "flash_dim_fraction must be between 0 and 1";
  if (bit_depth != 8 && bit_depth != 12 && bit_depth != 16) return "bit_depth must be 8, 12 or 16";
  for (std::size_t k = 0; k < 3; ++k) {
    if (!finiteIn(water_colour.attenuation_factor_bgr[k], 0.0, 20.0))
      return "water_colour.attenuation_factor_bgr must be between 0 and 20";
    if (!finiteIn(water_colour.veil_colour_bgr[k], 0.0, 10.0)) return "water_colour.veil_colour_bgr must be between 0 and 10";
  }
  if (!finiteIn(veiling_glare.fraction, 0.0, 0.5)) return "veiling_glare.fraction must be between 0 and 0.5";
  if (!finiteIn(veiling_glare.width_rad, 0.0005, 0.2)) return "veiling_glare.width_rad must be between 0.0005 and 0.2 rad";
  if (structures.enabled)
    if (auto why = structures.validate()) return "structures: " + *why;
  for (std::size_t i = 0; i < distractors.size(); ++i) {
    const Distractor& d = distractors[i];
    const std::string which = "distractor " + std::to_string(i) + ": ";
    if (!finiteIn(d.radiance_nit, 0.0, 1e9)) return which + "radiance_nit must be between 0 and 1e9";
    if (!finiteIn(d.intensity_cd, 0.0, 1e6)) return which + "intensity_cd must be between 0 and 1e6";
    if (d.intensity_cd > 0.0 && d.space != DistractorSpace::World) return which + "a lamp (intensity_cd) must be in the water";
    if (d.space == DistractorSpace::Image) {
      if (!d.position_px.allFinite() || !d.velocity_px_per_s.allFinite()) return which + "position/velocity must be finite";
      if (!finiteIn(d.radius_px, 0.1, 1e4)) return which + "radius_px must be between 0.1 and 10000";
    } else {
      if (!d.position_m.allFinite() || !d.velocity_m_per_s.allFinite()) return which + "position/velocity must be finite";
      if (!finiteIn(d.radius_m, 1e-4, 100.0)) return which + "radius_m must be between 0.0001 and 100 m";
    }
  }
  return std::nullopt;
}

double SceneConditions::currentOf_ma(std::size_t index) const {
  if (index < led_current_ma_per_led.size()) return led_current_ma_per_led[index];
  return led_current_ma;
}

double SceneConditions::flashShareOf(const Led& led, long long frame_index) const {
  if (!flashing || led.isOnInFrame(frame_index)) return 1.0;
  return flash_dim_fraction;
}

bool SceneConditions::enabledOf(std::size_t index) const {
  if (!leds_enabled) return false;
  if (index < led_enabled.size()) return led_enabled[index];
  return true;
}

}  // namespace docksight::core
