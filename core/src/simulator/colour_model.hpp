#pragma once
// The colour camera's view of light: how an LED's signal splits among the sensor's blue, green
// and red channels, the colour filters' response, and the water's colour (its attenuation and
// its veiling light per channel). Channels are in OpenCV's B, G, R order throughout. A mono
// camera uses none of this (led_emission.hpp's factors are its whole colour model).
#include <array>

#include "docksight/simulator/scene_conditions.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core::simulator {

inline constexpr int kColourChannels = 3;
using ChannelValues = std::array<double, kColourChannels>;  // B, G, R

// Share of an LED's photo-electron signal (colourSignalFactor's total) that falls in each
// channel's passband, relative to a neutral grey surface's (a third in each): a blue XP-E
// (470 nm) puts most of its light in B, the overlap of the Bayer filters giving a little G and
// R; a cool phosphor white is nearly neutral.
ChannelValues ledChannelShare(LedColour colour);
inline constexpr ChannelValues kNeutralChannelShare{1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0};
// The colour filters' quantum efficiency per channel relative to the mono sensor's: the channel
// collects that many electrons, and the camera's white balance amplifies it back (a neutral
// surface reads the same in B, G and R), so the weaker channels are the noisier.
inline constexpr ChannelValues kColourFilterResponse{0.75, 1.00, 0.80};
// The white-balance gain of channel `channel` in dB.
double whiteBalanceGain_db(int channel);
// Charge above full well that spills along the column: the colour sensor has an overflow drain
// (anti-blooming), so a grossly over-exposed LED stays a round blob.
inline constexpr double kColourBloomSpillFraction = 0.001;

// Beam attenuation per channel (per metre) for the conditions' water colour.
ChannelValues channelAttenuation_per_m(const SceneConditions& conditions);

}  // namespace docksight::core::simulator
