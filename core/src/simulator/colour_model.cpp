#include "colour_model.hpp"

#include <cmath>

namespace docksight::core::simulator {

ChannelValues ledChannelShare(LedColour colour) {
  switch (colour) {
    case LedColour::White: return {0.36, 0.34, 0.30};
    case LedColour::Blue: return {0.80, 0.17, 0.03};
    case LedColour::Green: return {0.12, 0.83, 0.05};
    case LedColour::Red: return {0.02, 0.08, 0.90};
  }
  return kNeutralChannelShare;
}

double whiteBalanceGain_db(int channel) {
  return -20.0 * std::log10(kColourFilterResponse[static_cast<std::size_t>(channel)]);
}

ChannelValues channelAttenuation_per_m(const SceneConditions& conditions) {
  ChannelValues c{};
  for (int k = 0; k < kColourChannels; ++k)
    c[static_cast<std::size_t>(k)] = conditions.attenuation_per_m * conditions.water_colour.attenuation_factor_bgr[static_cast<std::size_t>(k)];
  return c;
}

}  // namespace docksight::core::simulator
