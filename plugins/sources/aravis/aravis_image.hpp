#pragma once
// The pixel formats the aravis source asks cameras for, and their conversion into a Frame's
// image. Kept apart from the camera so that the conversion is tested on synthetic data.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include <opencv2/core/mat.hpp>

#include "docksight/status.hpp"

namespace docksight::plugins::aravis {

// An Aravis (GenICam PFNC) pixel format code, as ArvPixelFormat holds it.
using PixelFormatCode = std::uint32_t;

// The code for a pixel_format parameter choice ("mono8", "bayer_rg8", ...); none if unknown.
std::optional<PixelFormatCode> pixelFormatForChoice(const std::string& choice);
bool isBayer(PixelFormatCode format);

struct DecodedImage final {
  cv::Mat image;  // CV_8UC1, CV_16UC1 or CV_8UC3 (BGR, demosaiced from Bayer), owning its pixels
  int significant_bits = 8;
};

// Copies (mono) or demosaics (Bayer, to BGR) a camera buffer; an error naming the format when
// it is not one the source handles or the buffer is shorter than the image.
core::Result<DecodedImage> decodeImage(PixelFormatCode format, int width, int height, const void* data,
                                       std::size_t size);

}  // namespace docksight::plugins::aravis
