// Aravis's headers come first: glib uses identifiers Qt would otherwise treat as keywords.
#include <arv.h>

#include "aravis_image.hpp"

#include <cstdio>
#include <map>

#include <opencv2/imgproc.hpp>

namespace docksight::plugins::aravis {

namespace {

struct FormatInfo final {
  int mat_type;         // of the raw buffer
  int significant_bits;
  int bayer_to_bgr;     // OpenCV conversion code, -1 for mono
};

// GenICam names a Bayer mosaic by its first two pixels of the first row (BayerRG: R G / G B).
// OpenCV names it by the second and third pixels of the second row, one pixel diagonally
// further in, so the same mosaic has the other pair of letters: RG is OpenCV's BG, GB its GR.
const std::map<PixelFormatCode, FormatInfo>& formats() {
  static const std::map<PixelFormatCode, FormatInfo> table{
      {ARV_PIXEL_FORMAT_MONO_8, {CV_8UC1, 8, -1}},
      {ARV_PIXEL_FORMAT_MONO_12, {CV_16UC1, 12, -1}},
      {ARV_PIXEL_FORMAT_MONO_16, {CV_16UC1, 16, -1}},
      {ARV_PIXEL_FORMAT_BAYER_RG_8, {CV_8UC1, 8, cv::COLOR_BayerBG2BGR}},
      {ARV_PIXEL_FORMAT_BAYER_BG_8, {CV_8UC1, 8, cv::COLOR_BayerRG2BGR}},
      {ARV_PIXEL_FORMAT_BAYER_GB_8, {CV_8UC1, 8, cv::COLOR_BayerGR2BGR}},
      {ARV_PIXEL_FORMAT_BAYER_GR_8, {CV_8UC1, 8, cv::COLOR_BayerGB2BGR}},
  };
  return table;
}

std::string hexCode(PixelFormatCode format) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%08x", static_cast<unsigned>(format));
  return text;
}

}  // namespace

std::optional<PixelFormatCode> pixelFormatForChoice(const std::string& choice) {
  static const std::map<std::string, PixelFormatCode> choices{
      {"mono8", ARV_PIXEL_FORMAT_MONO_8},           {"mono12", ARV_PIXEL_FORMAT_MONO_12},
      {"mono16", ARV_PIXEL_FORMAT_MONO_16},         {"bayer_rg8", ARV_PIXEL_FORMAT_BAYER_RG_8},
      {"bayer_bg8", ARV_PIXEL_FORMAT_BAYER_BG_8},   {"bayer_gb8", ARV_PIXEL_FORMAT_BAYER_GB_8},
      {"bayer_gr8", ARV_PIXEL_FORMAT_BAYER_GR_8},
  };
  const auto it = choices.find(choice);
  if (it == choices.end()) return std::nullopt;
  return it->second;
}

bool isBayer(PixelFormatCode format) {
  const auto it = formats().find(format);
  return it != formats().end() && it->second.bayer_to_bgr >= 0;
}

core::Result<DecodedImage> decodeImage(PixelFormatCode format, int width, int height, const void* data,
                                       std::size_t size) {
  const auto it = formats().find(format);
  if (it == formats().end()) return core::Status::error("unsupported pixel format " + hexCode(format));
  const FormatInfo& info = it->second;
  // Bayer demosaicing needs a whole 2x2 cell; mono needs two pixels each way like any frame.
  if (width < 2 || height < 2 || !data)
    return core::Status::error("an image of " + std::to_string(width) + "x" + std::to_string(height) +
                               " pixels cannot be used");
  const std::size_t bytes_per_pixel = info.mat_type == CV_8UC1 ? 1u : 2u;
  const std::size_t needed = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * bytes_per_pixel;
  if (size < needed)
    return core::Status::error("the buffer holds " + std::to_string(size) + " bytes, a " + std::to_string(width) +
                               "x" + std::to_string(height) + " image needs " + std::to_string(needed));
  const cv::Mat raw(height, width, info.mat_type, const_cast<void*>(data));
  DecodedImage decoded;
  decoded.significant_bits = info.significant_bits;
  if (info.bayer_to_bgr >= 0)
    cv::cvtColor(raw, decoded.image, info.bayer_to_bgr);
  else
    decoded.image = raw.clone();
  return decoded;
}

}  // namespace docksight::plugins::aravis
