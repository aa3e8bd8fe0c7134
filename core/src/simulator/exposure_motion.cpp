#include "docksight/simulator/exposure_motion.hpp"

#include <cmath>

namespace docksight::core {

Pose interpolatePose(const Pose& from, const Pose& to, double fraction) {
  const Eigen::Quaterniond start = from.quaternion();
  Eigen::Quaterniond end = to.quaternion();
  if (start.dot(end) < 0.0) end.coeffs() = -end.coeffs();  // the same attitude, the short way round
  const Eigen::AngleAxisd turn(end * start.conjugate());
  const Eigen::Quaterniond partial(Eigen::AngleAxisd(turn.angle() * fraction, turn.axis()));
  const Eigen::Vector3d position = from.position_m + fraction * (to.position_m - from.position_m);
  return Pose::fromQuaternion((partial * start).normalized(), position);
}

std::optional<Pose> exposureEndPose(const Scenario& scenario, std::size_t index, double exposure_us) {
  if (!scenario.movesBetweenSamples() || !(std::isfinite(exposure_us) && exposure_us > 0.0)) return std::nullopt;
  const std::optional<ScenarioSample> here = scenario.sample(index);
  if (!here) return std::nullopt;
  const double exposure_s = exposure_us * 1e-6;
  if (index + 1 < scenario.frameCount()) {
    if (const std::optional<ScenarioSample> next = scenario.sample(index + 1)) {
      const double period_s = static_cast<double>(next->timestamp_ns - here->timestamp_ns) * 1e-9;
      if (!(period_s > 0.0)) return std::nullopt;
      return interpolatePose(here->pose, next->pose, exposure_s / period_s);
    }
  }
  if (index == 0) return std::nullopt;
  const std::optional<ScenarioSample> previous = scenario.sample(index - 1);
  if (!previous) return std::nullopt;
  const double period_s = static_cast<double>(here->timestamp_ns - previous->timestamp_ns) * 1e-9;
  if (!(period_s > 0.0)) return std::nullopt;
  return interpolatePose(previous->pose, here->pose, 1.0 + exposure_s / period_s);
}

}  // namespace docksight::core
