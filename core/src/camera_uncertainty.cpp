#include "docksight/camera_uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace docksight::core {

namespace {

bool isDeviation(const std::optional<double>& sigma) { return !sigma || (std::isfinite(*sigma) && *sigma >= 0.0); }

}  // namespace

bool CameraUncertainty::empty() const {
  bool any_k = false;
  for (const auto& k : distortion_k) any_k = any_k || k.has_value();
  return !fx_px && !fy_px && !p0_px && !q0_px && !any_k && !port_distance_m && !intrinsics_covariance_px2;
}

std::optional<std::string> CameraUncertainty::validate() const {
  const std::pair<const char*, const std::optional<double>*> scalars[] = {
      {"fx_px", &fx_px}, {"fy_px", &fy_px}, {"p0_px", &p0_px}, {"q0_px", &q0_px}, {"port_distance_m", &port_distance_m}};
  for (const auto& [name, sigma] : scalars)
    if (!isDeviation(*sigma)) return std::string("uncertainty ") + name + " must be a finite deviation >= 0";
  for (std::size_t i = 0; i < distortion_k.size(); ++i)
    if (!isDeviation(distortion_k[i]))
      return "uncertainty k[" + std::to_string(i) + "] must be a finite deviation >= 0";
  if (intrinsics_covariance_px2) {
    const Eigen::Matrix4d& c = *intrinsics_covariance_px2;
    if (!c.allFinite()) return "uncertainty covariance must be finite";
    for (int i = 0; i < 4; ++i) {
      if (c(i, i) < 0.0) return "uncertainty covariance has a negative variance";
      for (int j = 0; j < i; ++j) {
        // Symmetric to rounding, and no correlation beyond +-1 (a little slack for rounding).
        const double scale = std::sqrt(c(i, i) * c(j, j));
        if (std::abs(c(i, j) - c(j, i)) > 1e-9 * std::max(scale, 1e-300))
          return "uncertainty covariance must be symmetric";
        if (std::abs(c(i, j)) > scale * (1.0 + 1e-6))
          return "uncertainty covariance has a correlation beyond +-1";
      }
    }
  }
  return std::nullopt;
}

}  // namespace docksight::core
