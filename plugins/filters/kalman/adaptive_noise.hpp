#pragma once
// Adaptive process noise by covariance matching with a fading memory (Mehra's covariance
// matching; the "adaptive fading factor" form of Xia et al., 1994). For a consistent filter the
// innovations of each observed block, position and attitude, have mean square
//   E|y|^2 = tr(H P- H^T) + tr(R)           (prediction part + measurement part).
// When the recent mean square is larger, the prediction was too sure of itself, most often
// because the target accelerated or turned more than the process noise allows: that block's
// process noise is scaled by (E|y|^2 - tr R) / tr(H P- H^T), at least 1, at most a maximum.
// The blocks are kept apart because their units differ and a sway manoeuvre says nothing
// about the attitude.
#include <array>

#include "constant_velocity_model.hpp"

namespace docksight::plugins::kalman {

class ProcessNoiseAdapter final {
 public:
  ProcessNoiseAdapter() = default;
  ProcessNoiseAdapter(int memory_frames, double max_scale) : memory_frames_(memory_frames), max_scale_(max_scale) {}

  // One compared pose. `weight` (0..1] shrinks the residual first: a rejected pose enters as
  // if at the gate, so that one outlier moves the noise no more than any accepted pose could.
  void observe(const Innovation& innovation, const core::Matrix6d& measurement_covariance, double weight = 1.0);
  void clear() { blocks_ = {}; }

  double positionScale() const { return blocks_[0].scale(max_scale_); }
  double attitudeScale() const { return blocks_[1].scale(max_scale_); }

 private:
  struct Block final {
    double innovation_sq = 0.0;  // fading means of |y|^2, tr(H P- H^T) and tr(R)
    double predicted = 0.0;
    double measured = 0.0;
    bool seeded = false;
    double scale(double max_scale) const;
  };

  std::array<Block, 2> blocks_{};
  int memory_frames_ = 20;
  double max_scale_ = 1.0;
};

}  // namespace docksight::plugins::kalman
