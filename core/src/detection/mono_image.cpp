#include "docksight/detection/mono_image.hpp"

#include <algorithm>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace docksight::core {

const std::vector<std::pair<std::string, ChannelChoice>>& channelChoices() {
  static const std::vector<std::pair<std::string, ChannelChoice>> choices{{"luminance", ChannelChoice::Luminance},
                                                                          {"blue", ChannelChoice::Blue},
                                                                          {"green", ChannelChoice::Green},
                                                                          {"red", ChannelChoice::Red},
                                                                          {"brightest", ChannelChoice::Brightest},
                                                                          {"blue_contrast", ChannelChoice::BlueContrast},
                                                                          {"green_contrast", ChannelChoice::GreenContrast},
                                                                          {"red_contrast", ChannelChoice::RedContrast},
                                                                          {"auto", ChannelChoice::Auto}};
  return choices;
}

ChannelChoice resolveChannel(ChannelChoice choice, int channels, const UuvModel* uuv) {
  if (choice != ChannelChoice::Auto) return choice;
  if (channels == 1 || uuv == nullptr || uuv->leds.empty()) return ChannelChoice::Luminance;
  const LedColour colour = uuv->leds.front().colour;
  const bool one_colour = std::all_of(uuv->leds.begin(), uuv->leds.end(),
                                      [&](const Led& led) { return led.colour == colour; });
  // A mix of colours has no one contrast that keeps them all; white LEDs are told by brightness.
  if (!one_colour) return ChannelChoice::Luminance;
  switch (colour) {
    case LedColour::Blue: return ChannelChoice::BlueContrast;
    case LedColour::Green: return ChannelChoice::GreenContrast;
    case LedColour::Red: return ChannelChoice::RedContrast;
    case LedColour::White: break;
  }
  return ChannelChoice::Luminance;
}

std::string detectorInputProblem(const DetectorInput& input) {
  if (input.frame == nullptr) return "no frame given to the detector";
  const cv::Mat& image = input.frame->image;
  if (image.empty()) return "the frame is empty";
  if (image.dims != 2) return "the frame is not a 2-D image";
  const int depth = image.depth();
  const int channels = image.channels();
  if (depth == CV_32F || depth == CV_64F || depth == CV_16F) {
    return "floating-point frames are not supported: convert to 8- or 16-bit unsigned";
  }
  if (depth != CV_8U && depth != CV_16U) {
    return "unsupported pixel depth (only 8- and 16-bit unsigned images are read)";
  }
  if (channels != 1 && channels != 3) {
    return "unsupported channel count " + std::to_string(channels) + " (mono or BGR only)";
  }
  if (!input.ignore_mask.empty()) {
    if (input.ignore_mask.type() != CV_8UC1) return "the ignore mask must be 8-bit single-channel";
    if (input.ignore_mask.size() != image.size()) return "the ignore mask's size differs from the frame's";
  }
  return {};
}

double inputFullScale(const Frame& frame) {
  const int type_bits = frame.image.depth() == CV_16U ? 16 : 8;
  int bits = frame.significant_bits;
  if (bits < 1 || bits > type_bits) bits = type_bits;
  return static_cast<double>((1u << bits) - 1u);
}

cv::Mat monoImage(const cv::Mat& image, ChannelChoice choice, cv::Mat& buffer) {
  if (image.channels() == 1) return image;
  switch (choice) {
    case ChannelChoice::Luminance:
      cv::cvtColor(image, buffer, cv::COLOR_BGR2GRAY);
      break;
    case ChannelChoice::Blue: cv::extractChannel(image, buffer, 0); break;
    case ChannelChoice::Green: cv::extractChannel(image, buffer, 1); break;
    case ChannelChoice::Red: cv::extractChannel(image, buffer, 2); break;
    case ChannelChoice::BlueContrast:
    case ChannelChoice::GreenContrast:
    case ChannelChoice::RedContrast:
    case ChannelChoice::Auto:
      // These need the model and the full scale: DetectionChannel computes them. Without,
      // brightness is what is left.
      cv::cvtColor(image, buffer, cv::COLOR_BGR2GRAY);
      break;
    case ChannelChoice::Brightest: {
      // One pass over the interleaved pixels instead of three planes and two max().
      buffer.create(image.size(), CV_MAKETYPE(image.depth(), 1));
      const auto maxOfThree = [&](auto tag) {
        using Pixel = decltype(tag);
        for (int y = 0; y < image.rows; ++y) {
          const Pixel* src = image.ptr<Pixel>(y);
          Pixel* dst = buffer.ptr<Pixel>(y);
          for (int x = 0; x < image.cols; ++x) {
            dst[x] = std::max({src[3 * x], src[3 * x + 1], src[3 * x + 2]});
          }
        }
      };
      if (image.depth() == CV_16U) maxOfThree(std::uint16_t{});
      else maxOfThree(std::uint8_t{});
      break;
    }
  }
  return buffer;
}

cv::Mat DetectionChannel::compute(const Frame& frame, ChannelChoice choice, const UuvModel* uuv,
                                  double min_ring_contrast_fraction) {
  const cv::Mat& image = frame.image;
  last_ = resolveChannel(choice, image.channels(), uuv);
  if (image.channels() == 1) return image;
  int colour_index = -1;
  if (last_ == ChannelChoice::BlueContrast) colour_index = 0;
  if (last_ == ChannelChoice::GreenContrast) colour_index = 1;
  if (last_ == ChannelChoice::RedContrast) colour_index = 2;
  if (colour_index < 0) return monoImage(image, last_, buffer_);
  contrast_.compute(image, colour_index, inputFullScale(frame), min_ring_contrast_fraction, buffer_);
  return buffer_;
}

}  // namespace docksight::core
