#include "docksight/ui/panels/log_scale.hpp"

#include <algorithm>
#include <cmath>

namespace docksight::ui {

LogScale::LogScale(double min_value, double max_value, int steps) {
  if (std::isfinite(min_value) && std::isfinite(max_value) && min_value > 0.0 && max_value > min_value) {
    min_ = min_value;
    max_ = max_value;
  }
  if (steps >= 1) steps_ = steps;
}

int LogScale::toStep(double value) const {
  if (!std::isfinite(value) || value <= min_) return 0;
  if (value >= max_) return steps_;
  const double fraction = std::log(value / min_) / std::log(max_ / min_);
  return std::clamp(static_cast<int>(std::lround(fraction * steps_)), 0, steps_);
}

double LogScale::fromStep(int step) const {
  const double fraction = static_cast<double>(std::clamp(step, 0, steps_)) / steps_;
  return std::clamp(min_ * std::pow(max_ / min_, fraction), min_, max_);
}

}  // namespace docksight::ui
