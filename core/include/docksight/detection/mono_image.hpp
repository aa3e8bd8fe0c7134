#pragma once
// What a detector reads: checks on its input and the single-channel image it works on.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "docksight/interfaces/led_detector.hpp"

namespace docksight::core {

// How a colour (BGR) frame becomes the one channel the detectors threshold. Mono frames are
// used as they are.
enum class ChannelChoice {
  Luminance = 1,  // ITU-R BT.601 weights (0.299 R + 0.587 G + 0.114 B), as cv::cvtColor
  Blue,
  Green,
  Red,
  Brightest,      // per pixel the largest of B, G, R: keeps a coloured LED at full strength
};

// Each choice and the name a detector's "channel" parameter gives it.
const std::vector<std::pair<std::string, ChannelChoice>>& channelChoices();

// Empty when `input` can be processed, otherwise the reason it cannot (no frame, empty image,
// floating-point or other unsupported pixel type, a mask of the wrong size or type).
std::string detectorInputProblem(const DetectorInput& input);

// The largest pixel value of the frame: 2^significant_bits - 1, bounded by the pixel type.
double inputFullScale(const Frame& frame);

// The single-channel 8- or 16-bit image a detector works on. Mono images are returned as
// they are (no copy); colour images are converted into `buffer`, which is reused.
cv::Mat monoImage(const cv::Mat& image, ChannelChoice choice, cv::Mat& buffer);

}  // namespace docksight::core
