#pragma once
// The gradient detector (ALGORITHMS section 3): Sobel |dx| + |dy| (equal weights), normalised
// box blur, threshold at a percentile of the blurred gradient, erode then dilate, 8-connected
// blobs, certainty = mean blob gradient / largest gradient value * weight.
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "docksight/detection/blob_finder.hpp"
#include "docksight/detection/led_shape.hpp"
#include "docksight/detection/mono_image.hpp"
#include "docksight/detection/percentile.hpp"
#include "docksight/detection/search_windows.hpp"
#include "docksight/interfaces/led_detector.hpp"
#include "docksight/parameter_binding.hpp"
#include "gradient_image.hpp"

namespace docksight::plugins::gradient {

// The gradient image is 8-bit: its largest value.
inline constexpr double kMaxGradient = 255.0;

// Each member is a parameter of metadata.json (name, default, range, unit and help are there).
struct GradientParameters final {
  double percentile{};
  double min_gradient_fraction{};
  int sobel_kernel_px{};
  double gradient_scale{};
  int blur_px{};
  int erode_px{};
  int dilate_px{};
  int min_area_px{};
  double max_area_fraction{};
  double weight{};
  core::ChannelChoice channel = core::ChannelChoice::Luminance;
  double core_min_contrast_fraction{};
  double min_peak_contrast{};
  double min_local_contrast{};
  core::LedShapeRules shape;
  double peak_margin_fraction{};
  int full_scan_interval_frames{};
};

// The schema of metadata.json (compiled in), each name bound to its member.
const core::ParameterBinder<GradientParameters>& gradientParameterBinder();

class GradientDetector final : public core::LedDetector {
 public:
  GradientDetector();

  core::Status setParameters(const core::ParameterSet& parameters) override;
  core::Result<std::vector<core::Detection>> detect(const core::DetectorInput& input) override;

  const GradientParameters& parameters() const { return parameters_; }
  void setKeepBlobPixels(bool keep) { keep_pixels_ = keep; }
  const std::vector<std::vector<cv::Point>>& lastBlobPixels() const { return last_pixels_; }
  std::optional<int> lastFullScanThreshold() const { return full_scan_threshold_; }
  bool lastScanWasFullFrame() const { return last_scan_full_; }
  // The channel the last frame's gradient was taken of (`auto` resolved).
  core::ChannelChoice lastChannel() const { return channel_.lastChannel(); }
  // The blurred gradient image of the last call (valid inside the processed windows).
  const cv::Mat& lastBlurredGradient() const { return blurred_; }
  // Diagnostics and benchmarks: compute the gradient image with the plain OpenCV operations.
  void setFusedGradientEnabled(bool enabled) { gradient_image_.setFusedEnabled(enabled); }

 private:
  // The gradient scale for this frame's bit depth.
  double effectiveScale(double full_scale) const;

  GradientParameters parameters_;
  bool keep_pixels_ = false;
  GradientImage gradient_image_;
  core::PercentileFinder percentile_;
  core::BlobFinder blobs_;
  core::ScanScheduler scheduler_;
  std::optional<int> full_scan_threshold_;
  bool last_scan_full_ = false;
  core::DetectionChannel channel_;
  cv::Mat blurred_;
  std::vector<core::BlobMeasurement> measurements_;
  std::vector<std::vector<cv::Point>> last_pixels_;
};

}  // namespace docksight::plugins::gradient
