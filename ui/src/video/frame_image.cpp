#include "docksight/ui/video/frame_image.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace docksight::ui {

DisplayLevels fullRangeLevels(const core::Frame& frame) {
  return {0.0, frame.fullScale()};
}

DisplayLevels stretchedLevels(const cv::Mat& image, double low_fraction, double high_fraction) {
  if (image.empty() || (image.depth() != CV_8U && image.depth() != CV_16U)) return {0.0, 255.0};
  cv::Mat mono = image;
  if (image.channels() == 3) cv::cvtColor(image, mono, cv::COLOR_BGR2GRAY);
  const int bins = image.depth() == CV_8U ? 256 : 65536;
  std::vector<std::uint64_t> histogram(static_cast<std::size_t>(bins), 0);
  for (int row = 0; row < mono.rows; ++row) {
    if (mono.depth() == CV_8U) {
      const auto* pixel = mono.ptr<std::uint8_t>(row);
      for (int col = 0; col < mono.cols; ++col) ++histogram[pixel[col]];
    } else {
      const auto* pixel = mono.ptr<std::uint16_t>(row);
      for (int col = 0; col < mono.cols; ++col) ++histogram[pixel[col]];
    }
  }
  const double total = static_cast<double>(mono.total());
  const auto valueAt = [&](double fraction) {
    const double wanted = std::clamp(fraction, 0.0, 1.0) * total;
    double seen = 0.0;
    for (int value = 0; value < bins; ++value) {
      seen += static_cast<double>(histogram[static_cast<std::size_t>(value)]);
      if (seen >= wanted) return static_cast<double>(value);
    }
    return static_cast<double>(bins - 1);
  };
  DisplayLevels levels{valueAt(low_fraction), valueAt(high_fraction)};
  if (levels.white <= levels.black) levels.white = levels.black + 1.0;
  return levels;
}

void FrameImage::buildTable(int depth, const DisplayLevels& levels) {
  if (depth == table_depth_ && levels == table_levels_) return;
  const std::size_t size = depth == CV_16U ? 65536 : 256;
  table_.resize(size);
  const double span = std::max(levels.white - levels.black, 1e-9);
  for (std::size_t value = 0; value < size; ++value) {
    const double scaled = (static_cast<double>(value) - levels.black) / span * 255.0;
    const auto grey = static_cast<std::uint32_t>(std::lround(std::clamp(scaled, 0.0, 255.0)));
    table_[value] = 0xff000000u | (grey << 16) | (grey << 8) | grey;
  }
  table_depth_ = depth;
  table_levels_ = levels;
}

const QImage& FrameImage::convert(const cv::Mat& image, const DisplayLevels& levels) {
  const bool supported = !image.empty() && ((image.type() == CV_8UC1) || (image.type() == CV_16UC1) ||
                                            (image.type() == CV_8UC3));
  if (!supported) {
    image_ = QImage();
    return image_;
  }
  if (image_.width() != image.cols || image_.height() != image.rows || image_.format() != QImage::Format_RGB32)
    image_ = QImage(image.cols, image.rows, QImage::Format_RGB32);
  buildTable(image.depth(), levels);
  const std::uint32_t* table = table_.data();
  for (int row = 0; row < image.rows; ++row) {
    auto* out = reinterpret_cast<std::uint32_t*>(image_.scanLine(row));
    if (image.type() == CV_8UC1) {
      const auto* in = image.ptr<std::uint8_t>(row);
      for (int col = 0; col < image.cols; ++col) out[col] = table[in[col]];
    } else if (image.type() == CV_16UC1) {
      const auto* in = image.ptr<std::uint16_t>(row);
      for (int col = 0; col < image.cols; ++col) out[col] = table[in[col]];
    } else {
      // BGR: the levels act on each channel alike.
      const auto* in = image.ptr<std::uint8_t>(row);
      for (int col = 0; col < image.cols; ++col) {
        const std::uint32_t b = table[in[3 * col]] & 0xffu;
        const std::uint32_t g = table[in[3 * col + 1]] & 0xffu;
        const std::uint32_t r = table[in[3 * col + 2]] & 0xffu;
        out[col] = 0xff000000u | (r << 16) | (g << 8) | b;
      }
    }
  }
  return image_;
}

}  // namespace docksight::ui
