#include "threshold_detector.hpp"

#include <algorithm>
#include <cmath>

#include "plugin_metadata.hpp"

namespace docksight::plugins::threshold {

using core::Result;
using core::Status;

const core::ParameterBinder<ThresholdParameters>& thresholdParameterBinder() {
  using P = ThresholdParameters;
  using Rules = core::ThresholdCertaintyRules;
  static const core::ParameterBinder<P> binder(
      core::schemaFromMetadataJson(kMetadataJson),
      {{"percentile", &P::percentile},
       {"min_level_fraction", &P::min_level_fraction},
       {"erode_px", &P::erode_px},
       {"dilate_px", &P::dilate_px},
       {"min_area_px", &P::min_area_px},
       {"max_area_fraction", &P::max_area_fraction},
       {"bright_fraction", {&P::certainty, &Rules::bright_fraction}},
       {"bright_min_area_px", {&P::certainty, &Rules::bright_min_area_px}},
       {"medium_fraction", {&P::certainty, &Rules::medium_fraction}},
       {"medium_min_area_px", {&P::certainty, &Rules::medium_min_area_px}},
       {"full_area_px", {&P::certainty, &Rules::full_area_px}},
       {"channel", core::ParameterField<P>::choice(&P::channel, core::channelChoices())},
       {"full_scan_interval_frames", &P::full_scan_interval_frames}});
  return binder;
}

ThresholdDetector::ThresholdDetector() : parameters_(thresholdParameterBinder().defaults()) {}

Status ThresholdDetector::setParameters(const core::ParameterSet& parameters) {
  return thresholdParameterBinder().update(parameters, parameters_, std::string(kPluginId) + " detector");
}

Result<std::vector<core::Detection>> ThresholdDetector::detect(const core::DetectorInput& input) {
  last_pixels_.clear();
  if (const std::string problem = core::detectorInputProblem(input); !problem.empty()) {
    return Status::error(std::string(kPluginId) + " detector: " + problem);
  }
  const core::Frame& frame = *input.frame;
  const cv::Mat mono = core::monoImage(frame.image, parameters_.channel, mono_buffer_);
  const double full_scale = core::inputFullScale(frame);
  const cv::Size size = mono.size();

  core::BlobFinderSettings settings;
  settings.erode_px = parameters_.erode_px;
  settings.dilate_px = parameters_.dilate_px;
  settings.min_area_px = parameters_.min_area_px;
  settings.max_area_px = parameters_.max_area_fraction > 0.0
      ? static_cast<long long>(std::floor(parameters_.max_area_fraction * static_cast<double>(size.area())))
      : -1;
  settings.full_scale = full_scale;
  settings.weighting = core::CentroidWeighting::AboveThreshold;
  settings.keep_pixels = keep_pixels_;

  measurements_.clear();
  const bool has_windows = !input.regions_of_interest.empty();
  last_scan_full_ = scheduler_.wantsFullScan(has_windows, full_scan_threshold_.has_value(),
                                             parameters_.full_scan_interval_frames);
  int threshold = 0;
  if (last_scan_full_) {
    const std::optional<int> level = percentile_.find(mono, input.ignore_mask, parameters_.percentile);
    if (!level) return std::vector<core::Detection>{};  // every pixel is masked out
    const int floor_level = static_cast<int>(std::ceil(parameters_.min_level_fraction * full_scale));
    // Saturated pixels always count: when more than the top fraction is saturated the
    // percentile is full scale itself, and "above full scale" would find nothing.
    threshold = std::min(std::max(*level, floor_level), static_cast<int>(full_scale) - 1);
    full_scan_threshold_ = threshold;
    scheduler_.recordFullScan();
    settings.weight_level = threshold;
    blobs_.find(mono, threshold, mono, input.ignore_mask, cv::Rect(0, 0, size.width, size.height),
                settings, measurements_);
  } else {
    threshold = *full_scan_threshold_;
    scheduler_.recordWindowScan();
    settings.weight_level = threshold;
    // Grown by the erode/dilate reach so that a blob inside a window is found exactly as a
    // full-frame scan would find it.
    const int margin = parameters_.erode_px + parameters_.dilate_px + 2;
    for (const cv::Rect& window : core::searchWindows(input.regions_of_interest, size, margin)) {
      blobs_.find(mono, threshold, mono, input.ignore_mask, window, settings, measurements_);
    }
  }

  std::vector<core::Detection> detections;
  detections.reserve(measurements_.size());
  for (core::BlobMeasurement& blob : measurements_) {
    if (!last_scan_full_ && !core::insideAny(input.regions_of_interest, blob.centroid_px)) continue;
    const double certainty = core::thresholdCertainty(blob.mean_intensity, blob.area_px, full_scale,
                                                      parameters_.certainty);
    detections.push_back(core::detectionFromBlob(blob, full_scale, certainty, kPluginId));
    if (keep_pixels_) last_pixels_.push_back(std::move(blob.pixels));
  }
  return detections;
}

}  // namespace docksight::plugins::threshold
