#pragma once
// The intensity-threshold detector (ALGORITHMS section 2): threshold at an intensity
// percentile, binarise, erode then dilate, 8-connected blobs, intensity-weighted centroids,
// certainty by the report's four rules.
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "docksight/detection/blob_finder.hpp"
#include "docksight/detection/certainty.hpp"
#include "docksight/detection/led_shape.hpp"
#include "docksight/detection/mono_image.hpp"
#include "docksight/detection/percentile.hpp"
#include "docksight/detection/search_windows.hpp"
#include "docksight/interfaces/led_detector.hpp"
#include "docksight/parameter_binding.hpp"

namespace docksight::plugins::threshold {

// Each member is a parameter of metadata.json (name, default, range, unit and help are there).
struct ThresholdParameters final {
  double percentile{};
  double min_level_fraction{};
  int erode_px{};
  int dilate_px{};
  int min_area_px{};
  double max_area_fraction{};
  core::ThresholdCertaintyRules certainty;
  core::ChannelChoice channel = core::ChannelChoice::Luminance;
  double core_min_contrast_fraction{};
  double min_peak_contrast{};
  double min_local_contrast{};
  core::LedShapeRules shape;
  int full_scan_interval_frames{};
};

// The schema of metadata.json (compiled in), each name bound to its member.
const core::ParameterBinder<ThresholdParameters>& thresholdParameterBinder();

class ThresholdDetector final : public core::LedDetector {
 public:
  ThresholdDetector();

  core::Status setParameters(const core::ParameterSet& parameters) override;
  core::Result<std::vector<core::Detection>> detect(const core::DetectorInput& input) override;

  const ThresholdParameters& parameters() const { return parameters_; }
  // Diagnostics: keep each detection's pixels (in detection order) from the next detect().
  void setKeepBlobPixels(bool keep) { keep_pixels_ = keep; }
  const std::vector<std::vector<cv::Point>>& lastBlobPixels() const { return last_pixels_; }
  // The threshold the last full-frame scan used (window scans reuse it); empty before one.
  std::optional<int> lastFullScanThreshold() const { return full_scan_threshold_; }
  bool lastScanWasFullFrame() const { return last_scan_full_; }
  // The channel the last frame was thresholded in (`auto` resolved).
  core::ChannelChoice lastChannel() const { return channel_.lastChannel(); }

 private:
  ThresholdParameters parameters_;
  bool keep_pixels_ = false;
  core::PercentileFinder percentile_;
  core::BlobFinder blobs_;
  core::ScanScheduler scheduler_;
  std::optional<int> full_scan_threshold_;
  bool last_scan_full_ = false;
  core::DetectionChannel channel_;
  std::vector<core::BlobMeasurement> measurements_;
  std::vector<std::vector<cv::Point>> last_pixels_;
};

}  // namespace docksight::plugins::threshold
