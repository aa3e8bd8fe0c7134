#include "rendered_measures.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace docksight::simtest {

namespace {

double pixelAt(const cv::Mat& image, int x, int y) {
  x = std::clamp(x, 0, image.cols - 1);
  y = std::clamp(y, 0, image.rows - 1);
  return image.depth() == CV_8U ? image.at<std::uint8_t>(y, x) : image.at<std::uint16_t>(y, x);
}

double mean3x3(const cv::Mat& image, double px, double py) {
  const int cx = static_cast<int>(std::lround(px));
  const int cy = static_cast<int>(std::lround(py));
  double sum = 0.0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) sum += pixelAt(image, cx + dx, cy + dy);
  return sum / 9.0;
}

struct RingStats final {
  double mean = 0.0;
  double sd = 0.0;
  int count = 0;
};

RingStats ringStats(const cv::Mat& image, const Eigen::Vector2d& ring_centre, double inner_px, double outer_px) {
  RingStats stats;
  double sum = 0.0, sum2 = 0.0;
  const int x0 = static_cast<int>(std::floor(ring_centre.x() - outer_px));
  const int x1 = static_cast<int>(std::ceil(ring_centre.x() + outer_px));
  const int y0 = static_cast<int>(std::floor(ring_centre.y() - outer_px));
  const int y1 = static_cast<int>(std::ceil(ring_centre.y() + outer_px));
  for (int y = std::max(y0, 0); y <= std::min(y1, image.rows - 1); ++y) {
    for (int x = std::max(x0, 0); x <= std::min(x1, image.cols - 1); ++x) {
      const double r = std::hypot(x - ring_centre.x(), y - ring_centre.y());
      if (r < inner_px || r > outer_px) continue;
      const double v = pixelAt(image, x, y);
      sum += v;
      sum2 += v * v;
      ++stats.count;
    }
  }
  if (stats.count > 0) {
    stats.mean = sum / stats.count;
    stats.sd = std::sqrt(std::max(sum2 / stats.count - stats.mean * stats.mean, 0.0));
  }
  return stats;
}

}  // namespace

BlobMoments blobMoments(const cv::Mat& image, const Eigen::Vector2d& centre, int half, double background) {
  const cv::Rect box = cv::Rect(static_cast<int>(std::lround(centre.x())) - half, static_cast<int>(std::lround(centre.y())) - half,
                                2 * half + 1, 2 * half + 1) &
                       cv::Rect(0, 0, image.cols, image.rows);
  BlobMoments m;
  for (int y = box.y; y < box.y + box.height; ++y)
    for (int x = box.x; x < box.x + box.width; ++x) {
      const double v = pixelAt(image, x, y) - background;
      m.total += v;
      m.centroid += v * Eigen::Vector2d(x, y);
    }
  if (!(m.total > 0.0)) return m;
  m.centroid /= m.total;
  for (int y = box.y; y < box.y + box.height; ++y)
    for (int x = box.x; x < box.x + box.width; ++x) {
      const Eigen::Vector2d d = Eigen::Vector2d(x, y) - m.centroid;
      m.covariance += (pixelAt(image, x, y) - background) * d * d.transpose();
    }
  m.covariance /= m.total;
  return m;
}

double standOut(const cv::Mat& image, const Eigen::Vector2d& pixel, const Eigen::Vector2d& ring_centre,
                double inner_px, double outer_px) {
  const RingStats ring = ringStats(image, ring_centre, inner_px, outer_px);
  if (ring.count < 10) return 0.0;
  return (mean3x3(image, pixel.x(), pixel.y()) - ring.mean) / std::max(ring.sd, 0.5);
}

double weakestLedStandOut(const core::Frame& frame) {
  if (!frame.truth) return 0.0;
  std::vector<Eigen::Vector2d> visible;
  for (const auto& led : frame.truth->leds)
    if (led.visible) visible.push_back(led.pixel);
  if (visible.empty()) return 0.0;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& p : visible) centre += p;
  centre /= static_cast<double>(visible.size());
  double spread = 0.0;
  for (const auto& p : visible) spread = std::max(spread, (p - centre).norm());
  // The ring sits clear of the cluster: beyond its extent plus a margin for the glow.
  const double inner = spread + 25.0;
  const double outer = inner + 20.0;
  double weakest = 1e300;
  for (const auto& p : visible) weakest = std::min(weakest, standOut(frame.image, p, centre, inner, outer));
  return weakest;
}

std::vector<double> exposureLadder_us() {
  std::vector<double> ladder;
  for (double e = 1.0; e <= 2.0e6; e *= std::sqrt(2.0)) ladder.push_back(std::round(e));
  return ladder;
}

double ledBlobArea(const core::Frame& frame, double threshold_fraction) {
  if (!frame.truth) return 0.0;
  const double threshold = threshold_fraction * frame.fullScale();
  cv::Mat binary;
  cv::compare(frame.image, cv::Scalar(threshold), binary, cv::CMP_GE);
  cv::Mat labels, stats, centroids;
  cv::connectedComponentsWithStats(binary, labels, stats, centroids, 8, CV_32S);
  int largest = 0;
  for (const auto& led : frame.truth->leds) {
    if (!led.visible) continue;
    const int x = static_cast<int>(std::lround(led.pixel.x()));
    const int y = static_cast<int>(std::lround(led.pixel.y()));
    if (x < 0 || y < 0 || x >= labels.cols || y >= labels.rows) continue;
    const int label = labels.at<int>(y, x);
    if (label > 0) largest = std::max(largest, stats.at<int>(label, cv::CC_STAT_AREA));
  }
  return largest;
}

bool twoLedsResolved(const core::Frame& frame, double min_stand_out, double min_dip) {
  if (!frame.truth) return false;
  std::vector<Eigen::Vector2d> visible;
  for (const auto& led : frame.truth->leds)
    if (led.visible) visible.push_back(led.pixel);
  if (visible.size() < 2) return false;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& p : visible) centre += p;
  centre /= static_cast<double>(visible.size());
  double spread = 0.0;
  for (const auto& p : visible) spread = std::max(spread, (p - centre).norm());
  const double inner = spread + 25.0;
  const double outer = inner + 20.0;
  const double background = ringStats(frame.image, centre, inner, outer).mean;
  for (std::size_t i = 0; i < visible.size(); ++i) {
    for (std::size_t j = i + 1; j < visible.size(); ++j) {
      const Eigen::Vector2d a = visible[i], b = visible[j];
      if (standOut(frame.image, a, centre, inner, outer) < min_stand_out) continue;
      if (standOut(frame.image, b, centre, inner, outer) < min_stand_out) continue;
      const double peak_a = mean3x3(frame.image, a.x(), a.y());
      const double peak_b = mean3x3(frame.image, b.x(), b.y());
      const double distance = (b - a).norm();
      if (distance < 2.0) continue;
      double valley = 1e300;
      const int steps = static_cast<int>(std::ceil(distance));
      for (int k = 1; k < steps; ++k) {
        const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / steps);
        valley = std::min(valley, mean3x3(frame.image, p.x(), p.y()));
      }
      // The dip is measured above the local background, as an eye would judge it.
      const double lower = std::min(peak_a, peak_b) - background;
      if (lower > 0.0 && valley - background <= (1.0 - min_dip) * lower) return true;
    }
  }
  return false;
}

}  // namespace docksight::simtest
