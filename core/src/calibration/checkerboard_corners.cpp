#include "docksight/calibration/checkerboard_corners.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace docksight::core {

namespace {

// The refinement window is this share of the smallest corner spacing (half-width): wide enough
// for the blurred edges, narrow enough never to reach the next corner.
constexpr double kWindowShareOfSpacing = 0.35;
constexpr int kMinWindowHalf_px = 3;
constexpr int kMaxWindowHalf_px = 15;

double smallestSpacing_px(const std::vector<cv::Point2f>& corners, const CheckerboardPattern& pattern) {
  double smallest = std::numeric_limits<double>::infinity();
  for (int r = 0; r < pattern.rows; ++r)
    for (int c = 0; c < pattern.columns; ++c) {
      const cv::Point2f here = corners[static_cast<std::size_t>(r * pattern.columns + c)];
      if (c + 1 < pattern.columns)
        smallest = std::min(smallest, cv::norm(corners[static_cast<std::size_t>(r * pattern.columns + c + 1)] - here));
      if (r + 1 < pattern.rows)
        smallest = std::min(smallest, cv::norm(corners[static_cast<std::size_t>((r + 1) * pattern.columns + c)] - here));
    }
  return smallest;
}

}  // namespace

Result<std::optional<std::vector<Eigen::Vector2d>>> findCheckerboardCorners(const cv::Mat& image, int significant_bits,
                                                                            const CheckerboardPattern& pattern) {
  if (auto why = pattern.validate()) return Status::error(*why);
  if (image.empty()) return Status::error("the image is empty");
  if (significant_bits < 1 || significant_bits > 16)
    return Status::error("significant bits must be 1 to 16, got " + std::to_string(significant_bits));
  // Intensities on a 0..1 scale at full depth (for the refinement) and an 8-bit copy (for the finder).
  cv::Mat grey;
  switch (image.type()) {
    case CV_8UC1: grey = image; break;
    case CV_16UC1: grey = image; break;
    case CV_8UC3: cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY); break;
    default: return Status::error("the image is neither mono8, mono16 nor bgr8");
  }
  const double full_scale = grey.depth() == CV_8U ? 255.0 : static_cast<double>((1u << significant_bits) - 1u);
  cv::Mat unit;
  grey.convertTo(unit, CV_32F, 1.0 / full_scale);
  cv::Mat eight_bit;
  if (grey.depth() == CV_8U) eight_bit = grey;
  else unit.convertTo(eight_bit, CV_8U, 255.0);

  std::vector<cv::Point2f> corners;
  const bool found = cv::findChessboardCorners(
      eight_bit, cv::Size(pattern.columns, pattern.rows), corners,
      cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK);
  if (!found || corners.size() != static_cast<std::size_t>(pattern.cornerCount()))
    return std::optional<std::vector<Eigen::Vector2d>>();

  const int half = std::clamp(static_cast<int>(std::lround(kWindowShareOfSpacing * smallestSpacing_px(corners, pattern))),
                              kMinWindowHalf_px, kMaxWindowHalf_px);
  cv::cornerSubPix(unit, corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4));
  std::vector<Eigen::Vector2d> pixels;
  pixels.reserve(corners.size());
  for (const cv::Point2f& corner : corners) {
    if (!std::isfinite(corner.x) || !std::isfinite(corner.y)) return std::optional<std::vector<Eigen::Vector2d>>();
    pixels.emplace_back(corner.x, corner.y);
  }
  return std::optional<std::vector<Eigen::Vector2d>>(std::move(pixels));
}

}  // namespace docksight::core
