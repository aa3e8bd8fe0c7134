#include "pixel_conversion.hpp"

#include <opencv2/imgproc.hpp>

namespace docksight::plugins::video {

using core::Status;

namespace {

// 65535 / 257 = 255: full scale stays full scale.
constexpr double k16To8Scale = 1.0 / 257.0;

std::string typeName(int type) {
  switch (type) {
    case CV_8UC1: return "mono8";
    case CV_16UC1: return "mono16";
    case CV_8UC3: return "bgr8";
    case CV_16UC3: return "bgr16";
    default: return cv::typeToString(type);
  }
}

}  // namespace

std::optional<PixelChoice> pixelChoiceFromString(const std::string& text) {
  if (text == "keep") return PixelChoice::Keep;
  if (text == "mono") return PixelChoice::Mono;
  if (text == "mono8") return PixelChoice::Mono8;
  if (text == "bgr8") return PixelChoice::Bgr8;
  return std::nullopt;
}

std::string describeImage(const cv::Mat& image) {
  return std::to_string(image.cols) + "x" + std::to_string(image.rows) + " " + typeName(image.type());
}

core::PixelFormat pixelFormatOf(const cv::Mat& frame_image) {
  switch (frame_image.type()) {
    case CV_16UC1: return core::PixelFormat::Mono16;
    case CV_8UC3: return core::PixelFormat::Bgr8;
    default: return core::PixelFormat::Mono8;
  }
}

core::Result<cv::Mat> toFrameImage(const cv::Mat& decoded, PixelChoice choice) {
  if (decoded.empty()) return Status::error("the image is empty");
  if (decoded.depth() != CV_8U && decoded.depth() != CV_16U)
    return Status::error(typeName(decoded.type()) + " samples are not supported (8- or 16-bit integers only)");
  // Alpha carries no light: grey+alpha becomes grey, BGRA becomes BGR.
  cv::Mat image;
  switch (decoded.channels()) {
    case 1:
    case 3: image = decoded; break;
    case 2: cv::extractChannel(decoded, image, 0); break;
    case 4: cv::cvtColor(decoded, image, cv::COLOR_BGRA2BGR); break;
    default: return Status::error(std::to_string(decoded.channels()) + " channels are not supported");
  }
  const bool colour = image.channels() == 3;
  const bool wide = image.depth() == CV_16U;
  cv::Mat out;
  switch (choice) {
    case PixelChoice::Keep:
      if (colour && wide)
        return Status::error("16-bit colour is not a frame type DockSight processes; choose pixel_format mono "
                             "(16-bit grey) or bgr8");
      out = image;
      break;
    case PixelChoice::Mono:
      if (colour) cv::cvtColor(image, out, cv::COLOR_BGR2GRAY);
      else out = image;
      break;
    case PixelChoice::Mono8: {
      cv::Mat grey;
      if (colour) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
      else grey = image;
      if (wide) grey.convertTo(out, CV_8U, k16To8Scale);
      else out = grey;
      break;
    }
    case PixelChoice::Bgr8: {
      cv::Mat narrow;
      if (wide) image.convertTo(narrow, CV_8U, k16To8Scale);
      else narrow = image;
      if (!colour) cv::cvtColor(narrow, out, cv::COLOR_GRAY2BGR);
      else out = narrow;
      break;
    }
  }
  // A frame owns its pixels: decoders may reuse their buffer for the next frame.
  if (out.data == decoded.data) out = out.clone();
  return out;
}

}  // namespace docksight::plugins::video
