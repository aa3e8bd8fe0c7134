#include "docksight/pipeline/pixel_noise_scale.hpp"

#include <algorithm>

namespace docksight::core {

std::optional<double> normalisedResidualSquares(const CameraModel& camera, const UuvModel& uuv,
                                                const std::vector<Correspondence>& correspondences, const Pose& pose) {
  const Eigen::Matrix3d a = pose.rotation();
  double sum = 0.0;
  for (const Correspondence& c : correspondences) {
    if (c.led_index >= uuv.leds.size() || !(c.sigma_px > 0.0)) return std::nullopt;
    const auto projected = camera.project(pose.position_m + a * uuv.leds[c.led_index].position_m);
    if (!projected) return std::nullopt;
    sum += (c.pixel - *projected).squaredNorm() / (c.sigma_px * c.sigma_px);
  }
  return sum;
}

void PixelNoiseScale::configure(std::size_t window_frames, std::size_t min_dof) {
  if (window_frames == window_frames_ && min_dof == min_dof_) return;
  window_frames_ = window_frames;
  min_dof_ = min_dof;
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
  if (window_.size() > window_frames_) {
    sum_squares_ -= window_.front().residual_squares;
    sum_dof_ -= window_.front().dof;
    window_.pop_front();
  }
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
