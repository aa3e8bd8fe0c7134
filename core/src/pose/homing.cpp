#include "docksight/pose/homing.hpp"

#include <algorithm>
#include <cmath>

namespace docksight::core {

Result<PoseSolution> solveHoming(const CameraModel& camera, const UuvModel& uuv, const PoseObservations& obs,
                                 const std::string& preferred_led_id, const std::string& solver_id) {
  if (obs.size() == 0) return Status::error(solver_id + ": no identified LED, not even for homing");
  const std::optional<std::size_t> preferred =
      preferred_led_id.empty() ? std::optional<std::size_t>(uuv.homingLedIndex()) : uuv.indexOf(preferred_led_id);
  std::size_t chosen = 0;
  for (std::size_t i = 0; i < obs.size(); ++i)
    if (preferred && obs.led_index[i] == *preferred) chosen = i;
  const auto ray = camera.unproject(obs.pixel[chosen]);
  if (!ray) return Status::error(solver_id + ": the homing LED's pixel cannot be unprojected");
  const Eigen::Vector3d d = ray->direction.normalized();
  PoseSolution solution;
  solution.solver_id = solver_id;
  solution.valid = false;
  solution.homing_only = true;
  solution.n_leds = static_cast<int>(obs.size());
  solution.bearing_rad = std::atan2(d.y(), d.x());
  solution.elevation_rad = std::asin(std::clamp(d.z(), -1.0, 1.0));
  const std::string led = obs.led_index[chosen] < uuv.leds.size() ? uuv.leds[obs.led_index[chosen]].id : "?";
  solution.message = "homing only: " + std::to_string(obs.size()) + " LED(s) identified, bearing and elevation to '" +
                     led + "'";
  return solution;
}

}  // namespace docksight::core
