#pragma once
// The UUV as DockSight sees it: where its LEDs are in body axes (x forward, y starboard,
// z down, metres), their colour and flash codes, and the hull that can hide them.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace docksight::core {

// An apparent centre moving more than this per radian of viewing angle is no LED housing.
inline constexpr double kMaxApparentCentreShift_m_per_rad = 0.1;

enum class LedColour { White = 1, Green, Blue, Red };

std::string toString(LedColour colour);
std::optional<LedColour> ledColourFromString(const std::string& text);

struct Led final {
  std::string id;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  LedColour colour = LedColour::White;
  std::string flash_code;  // '0'/'1' per frame, repeating; empty means always on
  // Which way the LED points in body axes (unit); the emission pattern is centred on it.
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  // Where the light seems to come from moves with the viewing angle (the emitter seen through
  // its dome and the housing's window): seen at angle theta off the LED's axis, the light's
  // centroid lies this many metres per radian times theta from position_m, across the axis
  // towards the camera (negative: away from it). Zero: a point at position_m. Only the
  // renderer uses it; the solvers take the LED at position_m.
  double apparent_centre_m_per_rad = 0.0;
  // 1-sigma uncertainty of position_m per body axis (a survey's or a calibration's); empty:
  // unknown.
  std::optional<Eigen::Vector3d> position_sigma_m;

  bool isOnInFrame(long long frame_index) const;
};

struct Hull final {
  // A cylinder along body x, centred on the body origin, with hemispherical-ish ends
  // approximated by the cylinder's flat caps.
  double length_m = 1.6;
  double radius_m = 0.075;
};

// What the vehicle's attitude can be, seen from the camera. A vehicle that stays level and
// closes nose-on says so in its model, and identification then drops poses outside the window
// and prefers level ones: its cross of fins would otherwise look the same rolled by 90 deg. The
// defaults assume nothing, as for a docking station's ring seen from a rolling vehicle.
struct AttitudeWindow final {
  double max_roll_deg = 180.0;        // |roll| at most (180: no limit)
  double max_pitch_deg = 90.0;        // |pitch| at most (90: no limit)
  double max_yaw_offset_deg = 180.0;  // yaw at most this far from nose-on along the line of sight
  double level_sigma_deg = 0.0;       // soft preference for level: (roll or pitch / sigma)^2 (0: none)

  bool limitsNothing() const;
};

struct UuvModel final {
  std::string name;
  std::vector<Led> leds;
  Hull hull;
  AttitudeWindow attitude;
  // The LED homing steers on (report section 3.5: keep the nose LED centred) when only its
  // direction is known; empty: the most forward LED (largest body x).
  std::string homing_led_id;

  std::optional<std::size_t> indexOf(const std::string& led_id) const;
  // Index of the homing LED; 0 for a model without LEDs (which validate() refuses).
  std::size_t homingLedIndex() const;
  // Empty when the model is usable, otherwise the reason it is not.
  std::optional<std::string> validate() const;
};

}  // namespace docksight::core
