#pragma once
// What a detector reads: checks on its input and the single-channel image it works on.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "docksight/detection/colour_contrast.hpp"
#include "docksight/interfaces/led_detector.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

// How a colour (BGR) frame becomes the one channel the detectors threshold. Mono frames are
// used as they are.
enum class ChannelChoice {
  Luminance = 1,  // ITU-R BT.601 weights (0.299 R + 0.587 G + 0.114 B), as cv::cvtColor
  Blue,
  Green,
  Red,
  Brightest,      // per pixel the largest of B, G, R: keeps a coloured LED at full strength
  BlueContrast,   // how much bluer than green or red a pixel is (colour_contrast.hpp)
  GreenContrast,
  RedContrast,
  // From the UUV model's LED colours: all of one colour (not white): that colour's contrast;
  // all white, no model or a mix of colours: luminance. Resolved per frame by
  // resolveChannel(); mono frames are used as they are.
  Auto,
};

// Each choice and the name a detector's "channel" parameter gives it.
const std::vector<std::pair<std::string, ChannelChoice>>& channelChoices();

// The channel `choice` stands for on a frame with `channels` channels and this model (may
// be null): Auto resolved, anything else as it is.
ChannelChoice resolveChannel(ChannelChoice choice, int channels, const UuvModel* uuv);

// Empty when `input` can be processed, otherwise the reason it cannot (no frame, empty image,
// floating-point or other unsupported pixel type, a mask of the wrong size or type).
std::string detectorInputProblem(const DetectorInput& input);

// The largest pixel value of the frame: 2^significant_bits - 1, bounded by the pixel type.
double inputFullScale(const Frame& frame);

// The single-channel 8- or 16-bit image a detector works on, for the choices that need no
// more than the pixels (not the contrast channels, not Auto: those are DetectionChannel's).
// Mono images are returned as they are (no copy); colour images are converted into
// `buffer`, which is reused.
cv::Mat monoImage(const cv::Mat& image, ChannelChoice choice, cv::Mat& buffer);

// The single-channel image a detector thresholds, for every choice; reuses its buffers.
class DetectionChannel final {
 public:
  // `min_ring_contrast_fraction`: see ColourContrast (contrast channels only).
  cv::Mat compute(const Frame& frame, ChannelChoice choice, const UuvModel* uuv, double min_ring_contrast_fraction);
  // The channel the last compute() used (Auto resolved).
  ChannelChoice lastChannel() const { return last_; }
  const ColourContrast& contrast() const { return contrast_; }

 private:
  cv::Mat buffer_;
  ColourContrast contrast_;
  ChannelChoice last_ = ChannelChoice::Luminance;
};

}  // namespace docksight::core
