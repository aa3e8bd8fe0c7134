#include "docksight/detection/blob_colour.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace docksight::core {

namespace {

// The background ring: from this many pixels outside the disc, this many wide.
constexpr double kRingGap_px = 2.0;
constexpr double kRingWidth_px = 3.0;
// A channel this close to full scale is clipped: its ratio to the others means nothing.
constexpr double kClippedShare = 0.98;
constexpr int kMinPixels = 3;

template <typename Pixel>
std::optional<BlobColour> measure(const cv::Mat& image, const Detection& detection, double full_scale) {
  const double radius_px = std::max({2.0, std::sqrt(std::max(detection.area_px, 0.0) / std::numbers::pi),
                                     detection.halo_radius_px});
  const double outer_px = radius_px + kRingGap_px + kRingWidth_px;
  const double cx = detection.centroid_px.x;
  const double cy = detection.centroid_px.y;
  if (!std::isfinite(cx) || !std::isfinite(cy)) return std::nullopt;
  const int x0 = std::max(0, static_cast<int>(std::floor(cx - outer_px)));
  const int x1 = std::min(image.cols - 1, static_cast<int>(std::ceil(cx + outer_px)));
  const int y0 = std::max(0, static_cast<int>(std::floor(cy - outer_px)));
  const int y1 = std::min(image.rows - 1, static_cast<int>(std::ceil(cy + outer_px)));
  if (x0 > x1 || y0 > y1) return std::nullopt;
  const double clipped = kClippedShare * full_scale;
  std::array<std::vector<double>, 3> ring;
  cv::Vec3d sum(0.0, 0.0, 0.0);
  int used = 0;
  for (int y = y0; y <= y1; ++y) {
    const Pixel* row = image.ptr<Pixel>(y);
    for (int x = x0; x <= x1; ++x) {
      const double r = std::hypot(x - cx, y - cy);
      const Pixel& p = row[x];
      if (r > radius_px + kRingGap_px && r <= outer_px) {
        for (int c = 0; c < 3; ++c) ring[static_cast<std::size_t>(c)].push_back(p[c]);
      } else if (r <= radius_px) {
        if (p[0] >= clipped || p[1] >= clipped || p[2] >= clipped) continue;
        sum += cv::Vec3d(p[0], p[1], p[2]);
        ++used;
      }
    }
  }
  if (used < kMinPixels) return std::nullopt;
  cv::Vec3d background(0.0, 0.0, 0.0);
  for (int c = 0; c < 3; ++c) {
    auto& values = ring[static_cast<std::size_t>(c)];
    if (values.empty()) continue;
    const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    background[c] = *middle;
  }
  BlobColour colour;
  colour.pixels = used;
  for (int c = 0; c < 3; ++c) colour.mean_bgr[c] = std::max(0.0, sum[c] / used - background[c]);
  if (!(colour.mean_bgr[0] + colour.mean_bgr[1] + colour.mean_bgr[2] > 0.0)) return std::nullopt;
  return colour;
}

}  // namespace

std::optional<BlobColour> measureBlobColour(const cv::Mat& image, const Detection& detection, double full_scale) {
  if (!(full_scale > 0.0)) return std::nullopt;
  if (image.type() == CV_8UC3) return measure<cv::Vec3b>(image, detection, full_scale);
  if (image.type() == CV_16UC3) return measure<cv::Vec3w>(image, detection, full_scale);
  return std::nullopt;
}

}  // namespace docksight::core
