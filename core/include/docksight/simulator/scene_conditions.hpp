#pragma once
// The water, light and sensor conditions the simulator renders under. Everything physical is in
// SI units (or the unit in the field's name). The defaults describe the report's barge trials at
// 20 m depth with the LEDs at 100 mA; scenarios start from these and change what they need.
//
// A test that wants a particular scene builds one of these, changes a few fields and renders:
//
//     SceneConditions conditions;            // 20 m depth, harbour water, 100 mA
//     conditions.depth_m = 5.0;
//     conditions.distractors.push_back(Distractor::inImage({200.0, 150.0}, 6.0, 40.0));
//     conditions.led_enabled = {true, false, true, true, true};   // hide the second LED
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace docksight::core {

struct Led;

// Where a distractor is defined: directly in the image, or as a body in the water (camera axes)
// that is projected, attenuated and blurred like the LEDs.
enum class DistractorSpace { Image = 1, World };

// A bright blob that is not an LED: a fish or jellyfish lit by ambient light or the LEDs, a
// reflection. Its brightness is a radiance so that it scales with exposure and gain exactly as
// the scene does (the tracker's Initializing state relies on that to shorten exposure until
// it disappears).
struct Distractor final {
  DistractorSpace space = DistractorSpace::Image;
  // Image space: centre and velocity at scenario time 0 (position = p + v t).
  Eigen::Vector2d position_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity_px_per_s = Eigen::Vector2d::Zero();
  double radius_px = 5.0;              // 1/e radius of the blob's Gaussian profile
  // World space: centre and velocity in camera axes (xi, mu, nu) at scenario time 0.
  Eigen::Vector3d position_m = Eigen::Vector3d(5.0, 0.0, 0.0);
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();
  double radius_m = 0.1;
  // Peak radiance of the blob in cd/m^2 (nit), before attenuation by the water in front of it.
  // SceneRenderer::backgroundRadiance_nit() gives the water's own radiance for comparison.
  double radiance_nit = 10.0;
  // World space only: > 0 makes it a lamp of this luminous intensity (cd) towards the camera,
  // drawn as an LED is (sharp core over radius_m, the lens's scatter, the water's forward-scatter
  // glow) instead of a diffuse blob; radiance_nit is then unused.
  double intensity_cd = 0.0;

  static Distractor inImage(const Eigen::Vector2d& position_px, double radius_px, double radiance_nit,
                            const Eigen::Vector2d& velocity_px_per_s = Eigen::Vector2d::Zero());
  static Distractor inWater(const Eigen::Vector3d& position_m, double radius_m, double radiance_nit,
                            const Eigen::Vector3d& velocity_m_per_s = Eigen::Vector3d::Zero());
  static Distractor lamp(const Eigen::Vector3d& position_m, double radius_m, double intensity_cd,
                         const Eigen::Vector3d& velocity_m_per_s = Eigen::Vector3d::Zero());
};

// The water's colour as a colour camera sees it (a mono camera ignores it); B, G, R order.
struct WaterColour final {
  // Each channel's beam attenuation relative to attenuation_per_m. The default is coastal water
  // (blue and red dimmed more than green, red most: the mono model's LED colour factors).
  std::array<double, 3> attenuation_factor_bgr{1.3, 0.9, 2.5};
  // Colour of the ambient light and of the veil the water scatters into every line of sight
  // (1, 1, 1: neutral).
  std::array<double, 3> veil_colour_bgr{0.85, 1.0, 0.7};

  static WaterColour coastal() { return {}; }
  // A green-brown pool (algae, tannins): red and blue attenuated more than green.
  static WaterColour greenBrownPool() { return {{1.9, 1.0, 1.6}, {0.5, 1.0, 0.75}}; }
  // Clear ocean water: red absorbed most, blue least.
  static WaterColour clearOcean() { return {{0.8, 1.0, 4.0}, {1.0, 0.8, 0.35}}; }
};

// The wide glow the lens and the port spread around a bright point source (veiling glare),
// beside the water's forward-scatter glow: a share of the LED's direct light in a Moffat
// profile (1 + d^2 / w^2)^-2 of angular width w. Zero fraction: none (the default).
struct VeilingGlare final {
  double fraction = 0.0;        // 0 .. 0.5 of the direct light
  double width_rad = 0.008;     // Moffat width w, 0.0005 .. 0.2 rad
};

// Bright extended structures behind the LEDs (dock_structures.hpp), in the UUV's body axes:
// a lit white dock interior (a funnel opening towards +x inside the LED ring), the painted face
// plate around its mouth, reflections of the LEDs on the interior, and a tiled pool wall behind
// and floor below seen through the water's veil. Off by default.
struct BrightStructures final {
  bool enabled = false;
  // Where the dock's mouth is centred, in body axes; the funnel opens towards +x.
  Eigen::Vector3d mouth_body_m = Eigen::Vector3d::Zero();
  double mouth_radius_m = 0.42;          // the interior's sharp rim
  double plate_radius_m = 0.66;          // outer edge of the face plate carrying the LEDs
  double funnel_depth_m = 0.8;           // mouth to the back plate
  double back_radius_m = 0.28;           // the funnel's radius at the back plate
  double interior_radiance_nit = 1200.0; // the lit white interior at its brightest (the back)
  double rim_shading = 0.7;              // interior radiance at the rim relative to the back
  double plate_radiance_nit = 110.0;     // the face plate (grey paint lit by the pool's light)
  double wall_distance_m = 1.0;          // tiled wall behind the mouth (along -x)
  double floor_depth_m = 1.8;            // tiled floor below the mouth (along +z)
  double side_wall_m = 4.0;              // tiled side walls at +-this along y
  double surface_height_m = 1.5;         // the water's surface above the mouth (walls end there)
  double tile_radiance_nit = 380.0;      // lit white tiles
  double tile_size_m = 0.15;
  double grout_width_m = 0.008;
  double grout_shading = 0.45;           // grout radiance relative to the tiles
  double tile_variation = 0.08;          // RMS spread of the tiles' brightness
  // Each LED's reflection on the interior next to it: a soft spot of this radius carrying this
  // share of the LED's light that falls on it.
  double reflection_radius_m = 0.05;
  double reflection_fraction = 0.03;

  std::optional<std::string> validate() const;
};

struct SceneConditions final {
  // --- water -------------------------------------------------------------------------------
  double depth_m = 20.0;                     // camera depth below the surface
  // Beam attenuation coefficient c (absorption + scattering) for white light, per metre.
  // This is the "turbidity" knob: larger is murkier. Coloured LEDs scale it per colour.
  double attenuation_per_m = 0.10;
  // Diffuse attenuation K_d of daylight with depth, per metre (how fast ambient light fades).
  double diffuse_attenuation_per_m = 0.45;
  WaterColour water_colour;                  // per channel, for a colour camera

  // --- ambient light -----------------------------------------------------------------------
  double ambient_scale = 1.0;                // 1: an overcast autumn day; 0: night
  bool sun_glare = false;                    // the sun's disc seen through the surface
  Eigen::Vector2d sun_glare_position = Eigen::Vector2d(0.2, 0.08);  // fraction of width, height

  // --- LEDs --------------------------------------------------------------------------------
  double led_current_ma = 100.0;             // drive current of every LED, 0 (off) .. 1000
  std::vector<double> led_current_ma_per_led;  // empty, or one per UUV LED (overrides the above)
  bool leds_enabled = true;                  // master switch: false hides every LED
  std::vector<bool> led_enabled;             // empty, or one per UUV LED
  bool flashing = false;                     // LEDs follow their flash_code bit per frame
  // How a flashing LED shows a '0' bit: 0 switches it off (on/off keying); a fraction 0..1 of
  // its light dims it instead (bright/dim keying), so that every LED stays visible.
  double flash_dim_fraction = 0.0;
  double viewing_angle_deg = 120.0;          // full angle at half intensity (XP-E: 115-130)
  // Each light's flux relative to one XP-E behind the UUV's potted housing (a dock's lights are
  // multi-emitter modules behind clear windows); 1 .. 1000.
  double led_flux_scale = 1.0;

  // --- other light sources -----------------------------------------------------------------
  std::vector<Distractor> distractors;
  bool hull_reflections = true;              // LED light reflected by the hull at short range
  VeilingGlare veiling_glare;                // the lens's and port's wide glow around LEDs
  BrightStructures structures;               // lit dock interior, tiled pool walls (off)

  // --- sensor ------------------------------------------------------------------------------
  int bit_depth = 8;                         // 8, 12 or 16 significant bits
  bool analogue_interlaced = false;          // the report's noisy interlaced backup camera
  bool noise = true;                         // false: the expected image, no random noise

  // Empty when usable, otherwise the first problem found.
  std::optional<std::string> validate(std::size_t led_count) const;
  // Current and enable state of LED `index` (resolving the per-LED lists).
  double currentOf_ma(std::size_t index) const;
  bool enabledOf(std::size_t index) const;
  // The share of LED `led`'s light emitted in frame `frame_index`: 1, or under flashing its
  // code bit's (1 for '1', flash_dim_fraction for '0').
  double flashShareOf(const Led& led, long long frame_index) const;
};

}  // namespace docksight::core
