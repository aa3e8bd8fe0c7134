#include "docksight/ui/video/ignore_mask.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace docksight::ui {

void IgnoreMask::resize(int width_px, int height_px) {
  if (width_px == mask_.cols && height_px == mask_.rows) return;
  if (width_px <= 0 || height_px <= 0) {
    mask_.release();
  } else {
    mask_ = cv::Mat::zeros(height_px, width_px, CV_8UC1);
  }
  overlay_stale_ = true;
}

void IgnoreMask::paintDisc(const QPointF& centre_px, double radius_px, bool erase) {
  paintStroke(centre_px, centre_px, radius_px, erase);
}

void IgnoreMask::paintStroke(const QPointF& from_px, const QPointF& to_px, double radius_px, bool erase) {
  if (mask_.empty() || !std::isfinite(from_px.x()) || !std::isfinite(from_px.y()) || !std::isfinite(to_px.x()) ||
      !std::isfinite(to_px.y()) || !std::isfinite(radius_px))
    return;
  // Far outside the image the brush paints nothing; clamp so that OpenCV's fixed-point
  // drawing never sees absurd coordinates.
  const double limit = 4.0 * std::max(mask_.cols, mask_.rows);
  const auto clampPoint = [limit](const QPointF& p) {
    return cv::Point(static_cast<int>(std::lround(std::clamp(p.x(), -limit, limit))),
                     static_cast<int>(std::lround(std::clamp(p.y(), -limit, limit))));
  };
  const int radius = std::max(1, static_cast<int>(std::lround(std::min(radius_px, limit))));
  const cv::Scalar value(erase ? 0 : 255);
  cv::line(mask_, clampPoint(from_px), clampPoint(to_px), value, 2 * radius, cv::LINE_8);
  cv::circle(mask_, clampPoint(to_px), radius, value, cv::FILLED, cv::LINE_8);
  cv::circle(mask_, clampPoint(from_px), radius, value, cv::FILLED, cv::LINE_8);
  overlay_stale_ = true;
}

void IgnoreMask::clear() {
  if (!mask_.empty()) mask_.setTo(0);
  overlay_stale_ = true;
}

bool IgnoreMask::isEmpty() const { return mask_.empty() || cv::countNonZero(mask_) == 0; }

bool IgnoreMask::isIgnored(int x_px, int y_px) const {
  if (x_px < 0 || y_px < 0 || x_px >= mask_.cols || y_px >= mask_.rows) return false;
  return mask_.at<std::uint8_t>(y_px, x_px) != 0;
}

cv::Mat IgnoreMask::toPipelineMask() const {
  if (isEmpty()) return {};
  return mask_.clone();
}

const QImage& IgnoreMask::overlay() {
  if (!overlay_stale_) return overlay_;
  overlay_stale_ = false;
  if (mask_.empty()) {
    overlay_ = QImage();
    return overlay_;
  }
  if (overlay_.width() != mask_.cols || overlay_.height() != mask_.rows)
    overlay_ = QImage(mask_.cols, mask_.rows, QImage::Format_ARGB32_Premultiplied);
  constexpr std::uint32_t kIgnored = 0x70700000u;  // premultiplied translucent red
  for (int row = 0; row < mask_.rows; ++row) {
    const auto* in = mask_.ptr<std::uint8_t>(row);
    auto* out = reinterpret_cast<std::uint32_t*>(overlay_.scanLine(row));
    for (int col = 0; col < mask_.cols; ++col) out[col] = in[col] != 0 ? kIgnored : 0u;
  }
  return overlay_;
}

}  // namespace docksight::ui
