#include "docksight/simulator/manual_pilot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "docksight/units.hpp"

namespace docksight::core {

double noseOnYaw_rad() { return std::numbers::pi; }

ManualPilot::ManualPilot(ManualPilotLimits limits, double start_range_m) : limits_(limits) { restart(start_range_m); }

std::optional<std::string> ManualPilot::problemOf(const ManualPilotLimits& limits, double start_range_m) {
  if (!(std::isfinite(limits.contact_range_m) && limits.contact_range_m > 0.0))
    return "the contact range must be a positive number of metres";
  if (!(std::isfinite(limits.max_range_m) && limits.max_range_m > limits.contact_range_m))
    return "the maximum range must be beyond the contact range";
  if (!(std::isfinite(limits.max_off_axis_ratio) && limits.max_off_axis_ratio > 0.0))
    return "the off-axis ratio must be positive";
  if (!std::isfinite(start_range_m)) return "the start range must be a finite number of metres";
  return std::nullopt;
}

void ManualPilot::restart(double start_range_m) {
  start_range_m_ = std::isfinite(start_range_m) ? std::clamp(start_range_m, limits_.contact_range_m, limits_.max_range_m)
                                                : limits_.max_range_m;
  pose_ = Pose{};
  pose_.position_m = Eigen::Vector3d(start_range_m_, 0.0, 0.0);
  pose_.yaw_rad = noseOnYaw_rad();
  at_contact_ = start_range_m_ <= limits_.contact_range_m;
}

void ManualPilot::advance(double dt_s) {
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) return;
  // The body velocity is turned into camera axes at the middle of the step's yaw change, so a
  // steady turn while moving follows its arc to second order rather than cutting its chord.
  const double yaw_change = degToRad(rates_.yaw_rate_dps) * dt_s;
  Pose middle = pose_;
  middle.yaw_rad = pose_.yaw_rad + 0.5 * yaw_change;
  const Eigen::Vector3d body_velocity(rates_.surge_mps, rates_.sway_mps, rates_.heave_mps);
  const Eigen::Vector3d velocity = middle.rotation() * body_velocity + Eigen::Vector3d(0.0, current_drift_mps_, 0.0);
  if (velocity.allFinite() && std::isfinite(yaw_change)) {
    pose_.position_m += velocity * dt_s;
    pose_.yaw_rad = wrapAngle(pose_.yaw_rad + yaw_change);
  }
  clampToLimits();
}

void ManualPilot::clampToLimits() {
  Eigen::Vector3d& p = pose_.position_m;
  at_contact_ = p.x() <= limits_.contact_range_m;
  p.x() = std::clamp(p.x(), limits_.contact_range_m, limits_.max_range_m);
  const double off_axis_m = limits_.max_off_axis_ratio * p.x();
  p.y() = std::clamp(p.y(), -off_axis_m, off_axis_m);
  p.z() = std::clamp(p.z(), -off_axis_m, off_axis_m);
}

}  // namespace docksight::core
