#include "gradient_detector.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "docksight/detection/certainty.hpp"
#include "plugin_metadata.hpp"

namespace docksight::plugins::gradient {

using core::Result;
using core::Status;

const core::ParameterBinder<GradientParameters>& gradientParameterBinder() {
  using P = GradientParameters;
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
  const cv::Mat mono = core::monoImage(frame.image, parameters_.channel, mono_buffer_);
  const double full_scale = core::inputFullScale(frame);
  const double scale = effectiveScale(full_scale);
  const cv::Size size = mono.size();
  blurred_.create(size, CV_8UC1);

  core::BlobFinderSettings settings;
  settings.erode_px = parameters_.erode_px;
  settings.dilate_px = parameters_.dilate_px;
  settings.min_area_px = parameters_.min_area_px;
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
    gradient_image_.computeBlurred(mono, whole, parameters_.sobel_kernel_px, scale, parameters_.blur_px, blurred_);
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
    const int margin = parameters_.erode_px + parameters_.dilate_px + 2;
    for (const cv::Rect& window : core::searchWindows(input.regions_of_interest, size, margin)) {
      gradient_image_.computeBlurred(mono, window, parameters_.sobel_kernel_px, scale, parameters_.blur_px,
                                     blurred_);
      blobs_.find(blurred_, threshold, mono, input.ignore_mask, window, settings, measurements_);
    }
  }

  std::vector<core::Detection> detections;
  detections.reserve(measurements_.size());
  for (core::BlobMeasurement& blob : measurements_) {
    if (!last_scan_full_ && !core::insideAny(input.regions_of_interest, blob.centroid_px)) continue;
    const double certainty = core::gradientCertainty(blob.mean_level, kMaxGradient, parameters_.weight);
    detections.push_back(core::detectionFromBlob(blob, full_scale, certainty, kPluginId));
    if (keep_pixels_) last_pixels_.push_back(std::move(blob.pixels));
  }
  return detections;
}

}  // namespace docksight::plugins::gradient
