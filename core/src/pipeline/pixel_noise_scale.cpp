#include "docksight/pipeline/pixel_noise_scale.hpp"

#include <algorithm>

#include "docksight/pose/pose_observations.hpp"
#include "docksight/pose/rig_view.hpp"

namespace docksight::core {

std::optional<double> normalisedResidualSquares(const CameraModel& camera, const UuvModel& uuv,
                                                const std::vector<Correspondence>& correspondences, const Pose& pose) {
  // The refinement's own chi-square (rig_view.hpp) over these LEDs at this pose.
  PoseObservations observations;
  for (const Correspondence& c : correspondences) {
    if (c.led_index >= uuv.leds.size() || !(c.sigma_px > 0.0)) return std::nullopt;
    observations.led_index.push_back(c.led_index);
    observations.body_m.push_back(uuv.leds[c.led_index].position_m);
    observations.pixel.push_back(c.pixel);
    observations.sigma_px.push_back(c.sigma_px);
  }
  const RigView view = viewAtOrigin(camera, observations);
  return rigChiSquare({&view, 1}, pose.rotation(), pose.position_m);
}

void PixelNoiseScale::configure(std::size_t window_frames, std::size_t min_dof) {
  if (window_frames == window_frames_ && min_dof == min_dof_) return;
  window_frames_ = window_frames;
  min_dof_ = min_dof;
  dropBeyondWindow();
}

void PixelNoiseScale::dropBeyondWindow() {
  while (window_.size() > window_frames_) {
    sum_squares_ -= window_.front().residual_squares;
    sum_dof_ -= window_.front().dof;
    window_.pop_front();
  }
}

void PixelNoiseScale::add(double residual_squares, std::size_t dof) {
  if (window_frames_ == 0 || dof == 0 || !(residual_squares >= 0.0)) return;
  window_.push_back({residual_squares, dof});
  sum_squares_ += residual_squares;
  sum_dof_ += dof;
  dropBeyondWindow();
}

double PixelNoiseScale::varianceFactor() const {
  if (window_frames_ == 0 || sum_dof_ == 0 || sum_dof_ < min_dof_) return 1.0;
  // Removing entries one at a time can leave a rounding residue below zero.
  const double factor = std::max(sum_squares_, 0.0) / static_cast<double>(sum_dof_);
  return std::clamp(factor, kMinFactor, kMaxFactor);
}

void PixelNoiseScale::reset() {
  window_.clear();
  sum_squares_ = 0.0;
  sum_dof_ = 0;
}

}  // namespace docksight::core
