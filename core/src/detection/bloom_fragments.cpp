#include "docksight/detection/bloom_fragments.hpp"

#include <algorithm>
#include <cmath>

namespace docksight::core {

namespace {

// The brightest channel of the pixels x-1..x+1 of row y (a streak's column is known to a pixel).
template <typename Pixel, int Channels>
double brightestAround(const cv::Mat& image, int x, int y) {
  const auto* row = image.ptr<Pixel>(y);
  double best = 0.0;
  for (int c = std::max(0, x - 1); c <= std::min(image.cols - 1, x + 1); ++c) {
    for (int k = 0; k < Channels; ++k) best = std::max(best, static_cast<double>(row[c * Channels + k]));
  }
  return best;
}

double brightestAround(const cv::Mat& image, int x, int y) {
  switch (image.type()) {
    case CV_8UC1: return brightestAround<std::uint8_t, 1>(image, x, y);
    case CV_16UC1: return brightestAround<std::uint16_t, 1>(image, x, y);
    case CV_8UC3: return brightestAround<std::uint8_t, 3>(image, x, y);
    case CV_16UC3: return brightestAround<std::uint16_t, 3>(image, x, y);
    default: return 0.0;
  }
}

// Every row from `from` to `to` (inclusive) saturated about column x, and, where the row is
// outside the source's box, a streak no wider than the source's core: not saturated just left
// and right of the box (a lit surface behind two LEDs is saturated across, a bloom is not).
bool bloomRun(const cv::Mat& image, int x, int from, int to, const cv::Rect& source_box, double level) {
  const int step = to >= from ? 1 : -1;
  const int left = source_box.x - 2;
  const int right = source_box.x + source_box.width + 1;
  for (int y = from;; y += step) {
    if (brightestAround(image, x, y) < level) return false;
    const bool beside_the_core = y < source_box.y || y >= source_box.y + source_box.height;
    if (beside_the_core && ((left >= 1 && brightestAround(image, left, y) >= level) ||
                            (right < image.cols - 1 && brightestAround(image, right, y) >= level)))
      return false;
    if (y == to) return true;
  }
}

}  // namespace

std::size_t dropBloomFragments(std::vector<Detection>& detections, const cv::Mat& image, double full_scale) {
  if (image.empty() || !(full_scale > 0.0) || detections.size() < 2) return 0;
  const int type = image.type();
  if (type != CV_8UC1 && type != CV_16UC1 && type != CV_8UC3 && type != CV_16UC3) return 0;
  const double level = kBloomSaturatedFraction * full_scale;
  const auto inside = [&](const cv::Point2d& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && p.x >= 0.0 && p.y >= 0.0 && p.x < image.cols && p.y < image.rows;
  };
  std::vector<bool> fragment(detections.size(), false);
  for (std::size_t i = 0; i < detections.size(); ++i) {
    const Detection& d = detections[i];
    if (!(d.saturated_fraction > 0.0) || !inside(d.centroid_px)) continue;
    const int x = static_cast<int>(std::lround(d.centroid_px.x));
    const int y = static_cast<int>(std::lround(d.centroid_px.y));
    for (std::size_t j = 0; j < detections.size(); ++j) {
      const Detection& source = detections[j];
      if (j == i || fragment[j] || !(source.saturated_fraction > 0.0) || !(source.area_px > d.area_px) ||
          !inside(source.centroid_px))
        continue;
      // On the source's column: within its saturated core's width.
      const cv::Rect& box = source.bounding_box;
      if (x < box.x || x >= box.x + std::max(box.width, 1)) continue;
      const int source_y = static_cast<int>(std::lround(source.centroid_px.y));
      if (bloomRun(image, x, y, source_y, box, level)) {
        fragment[i] = true;
        break;
      }
    }
  }
  std::size_t dropped = 0;
  std::size_t out = 0;
  for (std::size_t i = 0; i < detections.size(); ++i) {
    if (fragment[i]) {
      ++dropped;
      continue;
    }
    if (out != i) detections[out] = std::move(detections[i]);
    ++out;
  }
  detections.resize(out);
  return dropped;
}

}  // namespace docksight::core
