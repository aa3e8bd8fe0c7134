#include "threshold_detector.hpp"

#include <algorithm>
#include <cmath>

#include "docksight/detection/scene_scale.hpp"
#include "plugin_metadata.hpp"

namespace docksight::plugins::threshold {

using core::Result;
using core::Status;

const core::ParameterBinder<ThresholdParameters>& thresholdParameterBinder() {
  using P = ThresholdParameters;
  using Rules = core::ThresholdCertaintyRules;
  using Shape = core::LedShapeRules;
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
       {"core_min_contrast_fraction", &P::core_min_contrast_fraction},
       {"min_peak_contrast", &P::min_peak_contrast},
       {"min_local_contrast", &P::min_local_contrast},
       {"halo_area_ratio", {&P::shape, &Shape::halo_area_ratio}},
       {"surface_min_area_px", {&P::shape, &Shape::surface_min_area_px}},
       {"max_elongation", {&P::shape, &Shape::max_elongation}},
       {"elongation_min_area_px", {&P::shape, &Shape::elongation_min_area_px}},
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
  const cv::Mat mono = channel_.compute(frame, parameters_.channel, input.uuv, parameters_.core_min_contrast_fraction);
  const double full_scale = core::inputFullScale(frame);
  const cv::Size size = mono.size();
  // Pixel sizes are stated at the reference camera; this camera's LEDs image larger or smaller.
  const double scale = core::sceneScale(input.camera);

  core::BlobFinderSettings settings;
  settings.erode_px = core::scaledLength_px(parameters_.erode_px, scale);
  settings.dilate_px = core::scaledLength_px(parameters_.dilate_px, scale);
  settings.min_area_px = static_cast<int>(std::lround(core::scaledArea_px(parameters_.min_area_px, scale)));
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
    const int margin = settings.erode_px + settings.dilate_px + 2;
    for (const cv::Rect& window : core::searchWindows(input.regions_of_interest, size, margin)) {
      blobs_.find(mono, threshold, mono, input.ignore_mask, window, settings, measurements_);
    }
  }

  core::ThresholdCertaintyRules rules = parameters_.certainty;
  rules.bright_min_area_px = core::scaledArea_px(rules.bright_min_area_px, scale);
  rules.medium_min_area_px = core::scaledArea_px(rules.medium_min_area_px, scale);
  rules.full_area_px = core::scaledArea_px(rules.full_area_px, scale);
  // The glow around a core is followed out to half the threshold, at most as far as a blob
  // may reach before it counts as a surface.
  const int max_glow_px = static_cast<int>(std::ceil(std::sqrt(core::scaledArea_px(parameters_.shape.surface_min_area_px, scale))));
  std::vector<core::Detection> detections;
  detections.reserve(measurements_.size());
  // The water's level, against which a blob's height is judged (the peak contrast rules).
  const double background =
      (parameters_.min_peak_contrast > -1.0 || parameters_.min_local_contrast > -1.0) && !measurements_.empty()
          ? core::sampledMedian(mono)
          : 0.0;
  for (core::BlobMeasurement& blob : measurements_) {
    if (!last_scan_full_ && !core::insideAny(input.regions_of_interest, blob.centroid_px)) continue;
    const core::LedShapeAssessment shape = core::assessLedShape(blob, input.camera, scale, parameters_.shape);
    if (!core::isLed(shape.shape)) continue;
    blob.centroid_px = shape.centroid_px;
    const double halo_radius_px =
        blob.saturated_fraction > 0.0 ? core::glowRadius_px(mono, blob.centroid_px, 0.5 * threshold, max_glow_px) : 0.0;
    // A saturated core's surroundings lie beyond its glow.
    if (parameters_.min_peak_contrast > -1.0 &&
        core::centralPeakContrast(mono, blob, background, halo_radius_px + 2.0) < parameters_.min_peak_contrast)
      continue;
    if (parameters_.min_local_contrast > -1.0 &&
        core::localPeakContrast(mono, blob, background, halo_radius_px + 2.0) < parameters_.min_local_contrast)
      continue;
    const double certainty = core::thresholdCertainty(blob.mean_intensity, blob.area_px, full_scale, rules);
    detections.push_back(core::detectionFromBlob(blob, full_scale, certainty, kPluginId));
    detections.back().halo_radius_px = halo_radius_px;
    if (keep_pixels_) last_pixels_.push_back(std::move(blob.pixels));
  }
  return detections;
}

}  // namespace docksight::plugins::threshold
