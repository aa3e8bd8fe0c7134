#include "docksight/uuv_model.hpp"

#include <cmath>
#include <set>

namespace docksight::core {

std::string toString(LedColour colour) {
  switch (colour) {
    case LedColour::White: return "white";
    case LedColour::Green: return "green";
    case LedColour::Blue: return "blue";
    case LedColour::Red: return "red";
  }
  return "unknown";
}

std::optional<LedColour> ledColourFromString(const std::string& text) {
  if (text == "white") return LedColour::White;
  if (text == "green") return LedColour::Green;
  if (text == "blue") return LedColour::Blue;
  if (text == "red") return LedColour::Red;
  return std::nullopt;
}

bool Led::isOnInFrame(long long frame_index) const {
  if (flash_code.empty()) return true;
  const auto length = static_cast<long long>(flash_code.size());
  const long long bit = ((frame_index % length) + length) % length;
  return flash_code[static_cast<std::size_t>(bit)] == '1';
}

std::optional<std::size_t> UuvModel::indexOf(const std::string& led_id) const {
  for (std::size_t i = 0; i < leds.size(); ++i)
    if (leds[i].id == led_id) return i;
  return std::nullopt;
}

std::size_t UuvModel::homingLedIndex() const {
  if (const auto named = indexOf(homing_led_id); named && !homing_led_id.empty()) return *named;
  std::size_t forward = 0;
  for (std::size_t i = 1; i < leds.size(); ++i)
    if (leds[i].position_m.x() > leds[forward].position_m.x()) forward = i;
  return forward;
}

std::optional<std::string> UuvModel::validate() const {
  if (leds.empty()) return "the model has no LEDs";
  std::set<std::string> ids;
  for (const auto& led : leds) {
    if (led.id.empty()) return "an LED has an empty id";
    if (!ids.insert(led.id).second) return "LED id '" + led.id + "' appears twice";
    if (!led.position_m.allFinite()) return "LED '" + led.id + "' has a non-finite position";
    if (!led.direction.allFinite() || std::abs(led.direction.norm() - 1.0) > 1e-6)
      return "LED '" + led.id + "' direction must be a unit vector";
    if (!(std::abs(led.apparent_centre_m_per_rad) <= kMaxApparentCentreShift_m_per_rad))
      return "LED '" + led.id + "' apparent centre shift must be finite and within +-" +
             std::to_string(kMaxApparentCentreShift_m_per_rad) + " m/rad";
    if (led.position_sigma_m && !(led.position_sigma_m->allFinite() && led.position_sigma_m->minCoeff() >= 0.0))
      return "LED '" + led.id + "' position_sigma_m must be finite deviations >= 0";
    for (char bit : led.flash_code)
      if (bit != '0' && bit != '1') return "LED '" + led.id + "' flash code must contain only 0 and 1";
  }
  if (!homing_led_id.empty() && !indexOf(homing_led_id)) return "homing_led '" + homing_led_id + "' is not one of the LEDs";
  if (!(hull.length_m >= 0.0 && std::isfinite(hull.length_m))) return "hull length must be >= 0";
  if (!(hull.radius_m >= 0.0 && std::isfinite(hull.radius_m))) return "hull radius must be >= 0";
  if (!(attitude.max_roll_deg >= 0.0 && attitude.max_roll_deg <= 180.0) ||
      !(attitude.max_pitch_deg >= 0.0 && attitude.max_pitch_deg <= 90.0) ||
      !(attitude.max_yaw_offset_deg >= 0.0 && attitude.max_yaw_offset_deg <= 180.0) ||
      !(attitude.level_sigma_deg >= 0.0 && attitude.level_sigma_deg <= 180.0))
    return "attitude window limits must lie in roll 0-180, pitch 0-90, yaw offset 0-180, level sigma 0-180 deg";
  return std::nullopt;
}

bool AttitudeWindow::limitsNothing() const {
  return max_roll_deg >= 180.0 && max_pitch_deg >= 90.0 && max_yaw_offset_deg >= 180.0 && level_sigma_deg <= 0.0;
}

}  // namespace docksight::core
