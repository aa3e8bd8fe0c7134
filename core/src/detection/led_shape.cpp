#include "docksight/detection/led_shape.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "docksight/detection/scene_scale.hpp"

namespace docksight::core {

namespace {

// A pixel is a square, not a point: its own spread (1/12 px^2 per axis) keeps a one-pixel-wide
// line's width from being zero.
constexpr double kPixelSpread_px2 = 1.0 / 12.0;

// d(normalised) / d(pixel) at `pixel`, scaled by the focal length so that an undistorted
// pinhole camera gives the identity. Empty where the camera cannot undistort.
std::optional<Eigen::Matrix2d> undistortionJacobian(const CameraModel& camera, const cv::Point2d& pixel) {
  constexpr double kStep_px = 0.5;
  const Eigen::Vector2d p(pixel.x, pixel.y);
  Eigen::Matrix2d jacobian;
  for (int axis = 0; axis < 2; ++axis) {
    Eigen::Vector2d step = Eigen::Vector2d::Zero();
    step[axis] = kStep_px;
    const auto plus = camera.normalised(p + step);
    const auto minus = camera.normalised(p - step);
    if (!plus || !minus) return std::nullopt;
    jacobian.col(axis) = (*plus - *minus) / (2.0 * kStep_px);
  }
  jacobian.row(0) *= camera.fx_px;
  jacobian.row(1) *= camera.fy_px;
  if (!jacobian.allFinite()) return std::nullopt;
  return jacobian;
}

}  // namespace

bool isLed(LedShape shape) { return shape == LedShape::Spot || shape == LedShape::Halo; }

double undistortedElongation(const BlobMeasurement& blob, const CameraModel* camera) {
  Eigen::Matrix2d spread;
  spread << blob.moment_xx_px2 + kPixelSpread_px2, blob.moment_xy_px2, blob.moment_xy_px2,
      blob.moment_yy_px2 + kPixelSpread_px2;
  if (camera != nullptr) {
    if (const auto jacobian = undistortionJacobian(*camera, blob.centroid_px)) {
      spread = *jacobian * spread * jacobian->transpose();
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(spread, Eigen::EigenvaluesOnly);
  const double smallest = solver.eigenvalues()[0], largest = solver.eigenvalues()[1];
  if (!(smallest > 0.0) || !std::isfinite(largest)) return 1.0;
  return std::sqrt(largest / smallest);
}

LedShapeAssessment assessLedShape(const BlobMeasurement& blob, const CameraModel* camera, double scale,
                                  const LedShapeRules& rules) {
  LedShapeAssessment result;
  result.centroid_px = blob.centroid_px;
  const double area = blob.area_px;
  const double saturated_area = blob.saturated_fraction * area;
  const bool has_core = saturated_area >= 1.0;
  const bool halo = has_core && rules.halo_area_ratio > 0.0 && area >= rules.halo_area_ratio * saturated_area;
  if (halo) {
    result.shape = LedShape::Halo;
    result.centroid_px = blob.saturated_centroid_px;
  }
  if (rules.surface_min_area_px > 0.0 && area > scaledArea_px(rules.surface_min_area_px, scale) && !halo) {
    result.shape = LedShape::Surface;
    return result;
  }
  if (rules.max_elongation > 0.0 && area >= scaledArea_px(rules.elongation_min_area_px, scale)) {
    result.elongation = undistortedElongation(blob, camera);
    if (result.elongation > rules.max_elongation) result.shape = LedShape::Line;
  }
  return result;
}

namespace {

struct PeakSample final {
  double centre = 0.0;
  double brightest_around = 0.0;  // of the points sampled inside the image (-infinity when none is)
  // The median of eight points twice as far out (the level the blob sits on), when asked for;
  // the brightest around when none of them is inside the image.
  double local_background = 0.0;
};

// The blob's centre and the brightest of eight points around it just outside the blob (half its
// bounding box's larger side plus 2 px, or `min_reach_px`), each read as a 3 x 3 mean clipped to
// the image; `off_column`: of the six off the blob's column only. `local_background`: the eight
// points twice as far out too (only the local rule needs them: the others skip their reads).
std::optional<PeakSample> samplePeak(const cv::Mat& channel, const BlobMeasurement& blob, double min_reach_px,
                                     bool off_column, bool local_background = false) {
  const bool sixteen = channel.depth() == CV_16U;
  // A 3 x 3 mean, clipped to the image; empty outside it.
  const auto mean3 = [&](double fx, double fy) -> std::optional<double> {
    const int cx = static_cast<int>(std::lround(fx)), cy = static_cast<int>(std::lround(fy));
    if (cx < 0 || cy < 0 || cx >= channel.cols || cy >= channel.rows) return std::nullopt;
    double sum = 0.0;
    int count = 0;
    for (int y = std::max(0, cy - 1); y <= std::min(channel.rows - 1, cy + 1); ++y) {
      for (int x = std::max(0, cx - 1); x <= std::min(channel.cols - 1, cx + 1); ++x) {
        sum += sixteen ? channel.at<std::uint16_t>(y, x) : channel.at<std::uint8_t>(y, x);
        ++count;
      }
    }
    return sum / count;
  };
  const auto centre = mean3(blob.centroid_px.x, blob.centroid_px.y);
  if (!centre) return std::nullopt;
  PeakSample sample{*centre, -std::numeric_limits<double>::infinity()};
  const double reach_px = std::max(min_reach_px, 0.5 * std::max(blob.bounding_box.width, blob.bounding_box.height) + 2.0);
  std::array<double, 8> far{};
  std::size_t far_count = 0;
  for (int k = 0; k < 8; ++k) {
    const double angle = k * CV_PI / 4.0;
    const double dx = std::cos(angle), dy = std::sin(angle);
    if (local_background)
      if (const auto level = mean3(blob.centroid_px.x + 2.0 * reach_px * dx, blob.centroid_px.y + 2.0 * reach_px * dy))
        far[far_count++] = *level;
    if (off_column && (k == 2 || k == 6)) continue;  // straight below and above
    const auto around = mean3(blob.centroid_px.x + reach_px * dx, blob.centroid_px.y + reach_px * dy);
    if (around) sample.brightest_around = std::max(sample.brightest_around, *around);
  }
  if (far_count > 0) {
    const auto middle = far.begin() + static_cast<std::ptrdiff_t>(far_count / 2);
    std::nth_element(far.begin(), middle, far.begin() + static_cast<std::ptrdiff_t>(far_count));
    sample.local_background = *middle;
  } else {
    sample.local_background = sample.brightest_around;
  }
  return sample;
}

}  // namespace

bool centrallyPeaked(const cv::Mat& channel, const BlobMeasurement& blob, double margin) {
  const auto sample = samplePeak(channel, blob, 0.0, false);
  return sample && sample->centre > sample->brightest_around + margin;
}

double centralPeakContrast(const cv::Mat& channel, const BlobMeasurement& blob, double background,
                           double min_reach_px) {
  // A CCD drains a saturated core's charge up and down its column: the streak is no surface.
  const auto sample = samplePeak(channel, blob, min_reach_px, true);
  if (!sample || !(sample->centre > background)) return -1.0;
  if (!std::isfinite(sample->brightest_around)) return 1.0;  // nothing around inside the image
  return std::max(-1.0, (sample->centre - sample->brightest_around) / (sample->centre - background));
}

double localPeakContrast(const cv::Mat& channel, const BlobMeasurement& blob, double background,
                         double min_reach_px) {
  const auto sample = samplePeak(channel, blob, min_reach_px, true, true);
  if (!sample) return -1.0;
  if (!std::isfinite(sample->brightest_around)) return 1.0;  // nothing around inside the image
  if (!(sample->centre > sample->local_background)) return -1.0;
  const double height = sample->centre - sample->local_background;
  // On the water (or a glow lower than the blob's own height) the frame-level rule judges it.
  if (!(sample->local_background - background > height)) return 1.0;
  return std::max(-1.0, (sample->centre - sample->brightest_around) / height);
}

double sampledMedian(const cv::Mat& channel) {
  if (channel.empty() || channel.channels() != 1) return 0.0;
  const bool sixteen = channel.depth() == CV_16U;
  const int shift = sixteen ? 6 : 0;
  std::vector<int> histogram(static_cast<std::size_t>(sixteen ? 1024 : 256), 0);
  long long count = 0;
  for (int y = 0; y < channel.rows; y += 4) {
    for (int x = 0; x < channel.cols; x += 4) {
      const int value = sixteen ? channel.at<std::uint16_t>(y, x) : channel.at<std::uint8_t>(y, x);
      ++histogram[static_cast<std::size_t>(value >> shift)];
      ++count;
    }
  }
  long long below = 0;
  for (std::size_t level = 0; level < histogram.size(); ++level) {
    below += histogram[level];
    if (2 * below >= count) return static_cast<double>(static_cast<int>(level) << shift);
  }
  return 0.0;
}

double glowRadius_px(const cv::Mat& channel, const cv::Point2d& centre, double level, int max_radius_px) {
  const int cx = static_cast<int>(std::lround(centre.x)), cy = static_cast<int>(std::lround(centre.y));
  if (channel.empty() || cx < 0 || cy < 0 || cx >= channel.cols || cy >= channel.rows) return 0.0;
  const bool sixteen = channel.depth() == CV_16U;
  const auto value = [&](int x, int y) -> double {
    return sixteen ? channel.at<std::uint16_t>(y, x) : channel.at<std::uint8_t>(y, x);
  };
  if (value(cx, cy) < level) return 0.0;
  static constexpr int kDirections[8][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
  double sum = 0.0;
  for (const auto& d : kDirections) {
    const double step = (d[0] != 0 && d[1] != 0) ? std::sqrt(2.0) : 1.0;
    int k = 1;
    for (; k <= max_radius_px; ++k) {
      const int x = cx + k * d[0], y = cy + k * d[1];
      if (x < 0 || y < 0 || x >= channel.cols || y >= channel.rows || value(x, y) < level) break;
    }
    sum += (k - 0.5) * step;
  }
  return sum / 8.0;
}

}  // namespace docksight::core
