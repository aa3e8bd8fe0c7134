#pragma once
// The pixel noise the detections really have, learned from the poses' own residuals.
//
// The solvers weight each LED by a noise guess from its blob's size (correspondencesFor), and
// their covariance is that guess propagated. The guess sets the relative weights well but its
// scale can be far off: on clean frames a centroid is good to a few hundredths of a pixel, on
// real footage (a calibration's residual error, halos) to much worse. A pose of n >= 4 LEDs
// leaves 2n - 6 degrees of freedom in its residuals; pooled over recent frames, the normalised
// residual sum over those degrees of freedom is the factor by which the guessed variances are
// off (the a-posteriori variance factor of a least-squares adjustment). Each pose carries it
// (PoseSolution::pixel_noise_factor) for a filter's measurement noise, whatever the camera and
// scene. The covariance is not scaled by it: an error that moves every LED alike, as a pose
// change would, leaves no residual, and on the simulated docking approach the residuals alone
// put the pose ten times (in variance) more accurate than it is against truth.
#include <cstddef>
#include <deque>
#include <optional>
#include <vector>

#include "docksight/camera_model.hpp"
#include "docksight/pose.hpp"
#include "docksight/pose_solution.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

// Sum over the correspondences of |measured - projected|^2 / sigma^2 at `pose`; empty when an
// LED does not project or a correspondence names no model LED.
std::optional<double> normalisedResidualSquares(const CameraModel& camera, const UuvModel& uuv,
                                                const std::vector<Correspondence>& correspondences, const Pose& pose);

class PixelNoiseScale final {
 public:
  // Pools the last `window_frames` frames; the factor is 1 (the guess) until they hold at least
  // `min_dof` degrees of freedom.
  void configure(std::size_t window_frames, std::size_t min_dof);
  // One pose's normalised residual sum and its degrees of freedom (2n - 6).
  void add(double residual_squares, std::size_t dof);
  // The variance factor: pooled residual squares over pooled degrees of freedom, within
  // [kMinFactor, kMaxFactor]; 1 without enough evidence or when pooling is off (window 0).
  double varianceFactor() const;
  void reset();

  // A centroid is never trusted below a hundredth of the guess's standard deviation, nor
  // distrusted above a hundred times it: bounds on the factor that only a broken pipeline reaches.
  static constexpr double kMinFactor = 1e-4;
  static constexpr double kMaxFactor = 1e4;

 private:
  void dropBeyondWindow();

  struct Entry {
    double residual_squares;
    std::size_t dof;
  };
  std::deque<Entry> window_;
  std::size_t window_frames_ = 0;
  std::size_t min_dof_ = 0;
  double sum_squares_ = 0.0;
  std::size_t sum_dof_ = 0;
};

}  // namespace docksight::core
