#include "adaptive_noise.hpp"

#include <algorithm>
#include <cmath>

namespace docksight::plugins::kalman {

void ProcessNoiseAdapter::observe(const Innovation& innovation, const core::Matrix6d& measurement_covariance,
                                  double weight) {
  const double fade = 1.0 / memory_frames_;
  for (int b = 0; b < 2; ++b) {
    const int at = 3 * b;
    const double y_sq = weight * innovation.residual.segment<3>(at).squaredNorm();
    const double measured = measurement_covariance.block<3, 3>(at, at).trace();
    const double predicted = innovation.covariance.block<3, 3>(at, at).trace() - measured;
    Block& block = blocks_[b];
    if (!block.seeded) {
      // A fresh memory assumes the filter consistent: mean square as expected.
      block = {predicted + measured, predicted, measured, true};
    }
    block.innovation_sq += fade * (y_sq - block.innovation_sq);
    block.predicted += fade * (predicted - block.predicted);
    block.measured += fade * (measured - block.measured);
  }
}

double ProcessNoiseAdapter::Block::scale(double max_scale) const {
  if (!seeded || !(predicted > 0.0)) return 1.0;
  return std::clamp((innovation_sq - measured) / predicted, 1.0, max_scale);
}

}  // namespace docksight::plugins::kalman
