#include "gradient_detector.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "docksight/detection/certainty.hpp"
#include "docksight/detection/scene_scale.hpp"
#include "plugin_metadata.hpp"

namespace docksight::plugins::gradient {

using core::Result;
using core::Status;

const core::ParameterBinder<GradientParameters>& gradientParameterBinder() {
  using P = GradientParameters;
  using Shape = core::LedShapeRules;
  static const core::ParameterBinder<P> binder(
      core::schemaFromMetadataJson(kMetadataJson),
      {{"percentile", &P::percentile},
       {"min_gradient_fraction", &P::min_gradient_fraction},
       {"sobel_kernel_px", &P::sobel_kernel_px},
       {"gradient_scale", &P::gradient_scale},
       {"blur_px", &P::blur_px},
       {"erode_px", &P::erode_px},
       {"dilate_px", &P::dilate_px},
       {"min_area_px", &P::min_area_px},
       {"max_area_fraction", &P::max_area_fraction},
       {"weight", &P::weight},
       {"channel", core::ParameterField<P>::choice(&P::channel, core::channelChoices())},
       {"core_min_contrast_fraction", &P::core_min_contrast_fraction},
       {"min_peak_contrast", &P::min_peak_contrast},
       {"min_local_contrast", &P::min_local_contrast},
       {"halo_area_ratio", {&P::shape, &Shape::halo_area_ratio}},
       {"surface_min_area_px", {&P::shape, &Shape::surface_min_area_px}},
       {"max_elongation", {&P::shape, &Shape::max_elongation}},
       {"elongation_min_area_px", {&P::shape, &Shape::elongation_min_area_px}},
       {"peak_margin_fraction", &P::peak_margin_fraction},
       {"full_scan_interval_frames", &P::full_scan_interval_frames}});
  return binder;
}

GradientDetector::GradientDetector() : parameters_(gradientParameterBinder().defaults()) {}

Status GradientDetector::setParameters(const core::ParameterSet& parameters) {
  auto next = gradientParameterBinder().apply(parameters, parameters_);
  if (!next) return Status::error(std::string(kPluginId) + " detector: " + next.error());
  // The range is the schema's; that the Sobel kernel has a centre is not a range.
  if (next->sobel_kernel_px % 2 == 0) {
    return Status::error(std::string(kPluginId) + " detector: sobel_kernel_px must be 3, 5 or 7, not " +
                         std::to_string(next->sobel_kernel_px));
  }
  parameters_ = next.value();
  return Status::ok();
}

double GradientDetector::effectiveScale(double full_scale) const {
  // gradient_scale is stated for 8-bit frames; a deeper frame's derivatives are larger by
  // full_scale / 255 for the same scene.
  return parameters_.gradient_scale * 255.0 / full_scale;
}

Result<std::vector<core::Detection>> GradientDetector::detect(const core::DetectorInput& input) {
  last_pixels_.clear();
  if (const std::string problem = core::detectorInputProblem(input); !problem.empty()) {
    return Status::error(std::string(kPluginId) + " detector: " + problem);
  }
  const core::Frame& frame = *input.frame;
  const cv::Mat mono = channel_.compute(frame, parameters_.channel, input.uuv, parameters_.core_min_contrast_fraction);
  const double full_scale = core::inputFullScale(frame);
  const double scale = effectiveScale(full_scale);
  const cv::Size size = mono.size();
  blurred_.create(size, CV_8UC1);
  // Pixel sizes are stated at the reference camera; this camera's LEDs image larger or smaller.
  const double scene_scale = core::sceneScale(input.camera);
  // The Sobel kernel estimates a derivative and stays as set (the fused pass exists for size
  // 5 only); the blur and the morphology carry the LED's image size.
  const int kernel_px = parameters_.sobel_kernel_px;
  const int blur_px = core::scaledLength_px(parameters_.blur_px, scene_scale);

  core::BlobFinderSettings settings;
  settings.erode_px = core::scaledLength_px(parameters_.erode_px, scene_scale);
  settings.dilate_px = core::scaledLength_px(parameters_.dilate_px, scene_scale);
  settings.min_area_px = static_cast<int>(std::lround(core::scaledArea_px(parameters_.min_area_px, scene_scale)));
  settings.max_area_px = parameters_.max_area_fraction > 0.0
      ? static_cast<long long>(std::floor(parameters_.max_area_fraction * static_cast<double>(size.area())))
      : -1;
  settings.full_scale = full_scale;
  // Gradient blobs include the LED's surroundings: weigh by intensity above the blob's darkest.
  settings.weighting = core::CentroidWeighting::AboveBlobMinimum;
  settings.keep_pixels = keep_pixels_;

  measurements_.clear();
  const bool has_windows = !input.regions_of_interest.empty();
  last_scan_full_ = scheduler_.wantsFullScan(has_windows, full_scan_threshold_.has_value(),
                                             parameters_.full_scan_interval_frames);
  if (last_scan_full_) {
    const cv::Rect whole(0, 0, size.width, size.height);
    const int floor_level = static_cast<int>(std::ceil(parameters_.min_gradient_fraction * kMaxGradient));
    gradient_image_.computeBlurred(mono, whole, kernel_px, scale, blur_px, blurred_);
    const std::optional<int> level =
        percentile_.findAtLeast(blurred_, input.ignore_mask, parameters_.percentile, floor_level);
    if (!level) return std::vector<core::Detection>{};
    // A saturated gradient always counts (see the threshold detector).
    const int threshold = std::min(*level, static_cast<int>(kMaxGradient) - 1);
    full_scan_threshold_ = threshold;
    scheduler_.recordFullScan();
    blobs_.find(blurred_, threshold, mono, input.ignore_mask, whole, settings, measurements_);
  } else {
    const int threshold = *full_scan_threshold_;
    scheduler_.recordWindowScan();
    const int margin = settings.erode_px + settings.dilate_px + 2;
    for (const cv::Rect& window : core::searchWindows(input.regions_of_interest, size, margin)) {
      gradient_image_.computeBlurred(mono, window, kernel_px, scale, blur_px, blurred_);
      blobs_.find(blurred_, threshold, mono, input.ignore_mask, window, settings, measurements_);
    }
  }

  std::vector<core::Detection> detections;
  detections.reserve(measurements_.size());
  // A gradient blob encloses what its edges surround: a lit surface's outline is a ring as
  // large as the surface, so the surface rule measures the ellipse inscribed in the blob's
  // bounding box (a round LED's rim encloses the disc it outlines).
  core::LedShapeRules rules = parameters_.shape;
  rules.surface_min_area_px = 0.0;
  const double surface_area_px = core::scaledArea_px(parameters_.shape.surface_min_area_px, scene_scale);
  // The water's level, against which a blob's height is judged (the peak contrast rules).
  const double background =
      (parameters_.min_peak_contrast > -1.0 || parameters_.min_local_contrast > -1.0) && !measurements_.empty()
          ? core::sampledMedian(mono)
          : 0.0;
  for (core::BlobMeasurement& blob : measurements_) {
    if (!last_scan_full_ && !core::insideAny(input.regions_of_interest, blob.centroid_px)) continue;
    const double enclosed_px = 0.25 * CV_PI * static_cast<double>(blob.bounding_box.area());
    if (surface_area_px > 0.0 && enclosed_px > surface_area_px) continue;
    const core::LedShapeAssessment shape = core::assessLedShape(blob, input.camera, scene_scale, rules);
    if (!core::isLed(shape.shape)) continue;
    if (parameters_.peak_margin_fraction > -1.0 &&
        !core::centrallyPeaked(mono, blob, parameters_.peak_margin_fraction * full_scale))
      continue;
    if (parameters_.min_peak_contrast > -1.0 && core::centralPeakContrast(mono, blob, background) < parameters_.min_peak_contrast)
      continue;
    if (parameters_.min_local_contrast > -1.0 && core::localPeakContrast(mono, blob, background) < parameters_.min_local_contrast)
      continue;
    blob.centroid_px = shape.centroid_px;
    const double certainty = core::gradientCertainty(blob.mean_level, kMaxGradient, parameters_.weight);
    detections.push_back(core::detectionFromBlob(blob, full_scale, certainty, kPluginId));
    if (keep_pixels_) last_pixels_.push_back(std::move(blob.pixels));
  }
  return detections;
}

}  // namespace docksight::plugins::gradient
