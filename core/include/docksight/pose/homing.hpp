#pragma once
// Homing (report section 3.5): with fewer than three identified LEDs only the direction to one
// LED is known. The solution carries its bearing and elevation (homing_only = true) and no
// pose: valid stays false so that no consumer mistakes it for a 6-DOF pose.
#include <string>

#include "docksight/camera_model.hpp"
#include "docksight/pose/pose_observations.hpp"
#include "docksight/pose_solution.hpp"
#include "docksight/status.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

// Direction to `preferred_led_id` (empty: the model's homing LED) when it is among the
// observations, else to the first one.
// Error when there is no observation at all.
Result<PoseSolution> solveHoming(const CameraModel& camera, const UuvModel& uuv, const PoseObservations& observations,
                                 const std::string& preferred_led_id, const std::string& solver_id);

}  // namespace docksight::core
