#include "docksight/tracking/band_exposure_controller.hpp"

#include <algorithm>
#include <cmath>

namespace docksight::core {

namespace {
// Steps smaller than this in ln(exposure) say nothing reliable about the slope.
constexpr double kMinLogStepForSlope = 0.02;
// Sanity bounds on the learned elasticity d ln(area) / d ln(exposure) (a spot just above the
// threshold grows fast, a flat-topped one slowly).
constexpr double kMinElasticity = 0.05;
constexpr double kMaxElasticity = 20.0;
}  // namespace

BandExposureController::BandExposureController(BandExposureSettings settings) : settings_(settings) {}

void BandExposureController::reset() {
  active_ = false;
  elasticity_ = 0.0;
  last_area_px_.reset();
  last_track_id_.reset();
  previous_track_id_.reset();
  last_log_exposure_.reset();
  last_direction_ = 0;
  last_command_time_s_ = 0.0;
  grew_at_log_exposure_.reset();
  grew_area_px_ = 0.0;
}

std::optional<double> BandExposureController::update(const ExposureMeasurement& measurement,
                                                     const ExposureLimits& limits) {
  const double applied = measurement.applied_exposure_us;
  const double area = measurement.blob_area_px;
  if (!measurement.has_blob || !std::isfinite(applied) || applied <= 0.0 || !std::isfinite(area) || area < 0.0) {
    return std::nullopt;
  }
  const double log_exposure = std::log(applied);
  const double area_scale = std::max(area, 1.0);
  if (measurement.blob_track_id != last_track_id_) {
    // Another LED: its area is no response to the last exposure step (learn no slope from the
    // jump), and holding back a reversal made for the old LED would only keep the new one out
    // of the band. Not so for a return to the LED watched just before: the reversal hold made
    // for it still stands, or two LEDs handed back and forth would drive the exposure up and
    // down on alternate frames.
    if (last_track_id_) {
      last_area_px_.reset();
      last_log_exposure_.reset();
      if (measurement.blob_track_id != previous_track_id_) last_direction_ = 0;
    }
    previous_track_id_ = last_track_id_;
    // Growth is judged on the new LED's own area from here; where the exposure last helped stays.
    grew_area_px_ = area;
    last_track_id_ = measurement.blob_track_id;
  }

  // The plant is learned in log-log form, the blob's relative growth per relative exposure
  // change: a slope learned on a big glow then still applies to a small spot.
  if (last_area_px_ && last_log_exposure_ && std::abs(log_exposure - *last_log_exposure_) > kMinLogStepForSlope) {
    const double observed =
        (std::log(area_scale) - std::log(std::max(*last_area_px_, 1.0))) / (log_exposure - *last_log_exposure_);
    if (std::isfinite(observed) && observed > 0.0) {
      elasticity_ = elasticity_ > 0.0 ? elasticity_ + settings_.slope_learning * (observed - elasticity_) : observed;
    }
  }
  last_area_px_ = area;
  last_log_exposure_ = log_exposure;
  // Growth is judged against a tenth more area than last time it grew (pixel noise aside).
  if (!grew_at_log_exposure_ || area > 1.1 * grew_area_px_ || log_exposure < *grew_at_log_exposure_) {
    grew_at_log_exposure_ = log_exposure;
    grew_area_px_ = area;
  }
  const double guess = 1.0 / std::max(settings_.prior_log_contrast, 1e-3);
  const double elasticity = std::clamp(elasticity_ > 0.0 ? elasticity_ : guess, kMinElasticity, kMaxElasticity);
  const double slope = elasticity * area_scale;  // d area / d ln(exposure) here

  const double low = settings_.low_area_px;
  const double high = settings_.high_area_px;
  const double centre = 0.5 * (low + high);
  const double tolerance = settings_.centre_tolerance_fraction * (high - low);
  // Act before the blob leaves the band (an approach grows it every frame), stop at the centre:
  // the gap between the two is the hysteresis that keeps the controller from hunting.
  const double trigger = settings_.trigger_margin_fraction * (high - low);
  if (!active_ && (area < low + trigger || area > high - trigger)) active_ = true;
  if (active_ && std::abs(area - centre) <= tolerance) active_ = false;

  double step = 0.0;  // in ln(exposure)
  if (active_) {
    // Near the band a model learned far from it may overshoot into a reversal: half-size steps
    // (in log terms) there, full steps to bring a far-off blob back quickly.
    const bool near_band = area >= 0.5 * low && area <= 2.0 * high;
    const double limit = std::log(std::max(settings_.max_step_ratio, 1.0)) * (near_band ? 0.5 : 1.0);
    step = std::clamp(settings_.gain * (centre - area) / slope, -limit, limit);
  } else if (measurement.saturated_fraction > settings_.max_saturated_fraction && area >= centre) {
    step = -std::log(std::max(settings_.nudge_ratio, 1.0));
  } else if (measurement.peak_fraction < settings_.min_peak_fraction && area <= centre) {
    step = std::log(std::max(settings_.nudge_ratio, 1.0));
  }
  // A saturated blob has all the light it needs: a small one is a fragment of an overexposed
  // glow (the detector's threshold rides up to full scale), and raising the exposure would only
  // shrink it further.
  if (step > 0.0 && measurement.saturated_fraction > settings_.max_saturated_fraction)
    step = -std::log(std::max(settings_.nudge_ratio, 1.0));
  if (step > 0.0 && grew_at_log_exposure_) {
    const double headroom = *grew_at_log_exposure_ + std::log(std::max(settings_.max_unanswered_raise_ratio, 1.0)) -
                            log_exposure;
    step = std::min(step, std::max(headroom, 0.0));
  }
  if (step == 0.0) return std::nullopt;

  const int direction = step > 0.0 ? 1 : -1;
  if (last_direction_ != 0 && direction != last_direction_ &&
      measurement.frame_time_s - last_command_time_s_ < settings_.reverse_hold_s) {
    return std::nullopt;
  }
  const auto command = limitedCommand(applied * std::exp(step), applied, limits);
  if (command) {
    last_direction_ = direction;
    last_command_time_s_ = measurement.frame_time_s;
  }
  return command;
}

}  // namespace docksight::core
