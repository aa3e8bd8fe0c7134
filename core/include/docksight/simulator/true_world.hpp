#pragma once
// The true world drawn from an error budget: the camera and UUV the simulator renders, which
// differ from the believed camera.json / uuv.json by normal draws of the budget's deviations.
// Everything is a pure function of the world seed (never of the noise seed), so one world can
// be rendered under many noise seeds, and `none` (a zero budget) gives back the believed
// models, poses and truth unchanged, bit for bit.
//
//     auto budget = loadErrorBudget("report-2018");
//     auto world = drawTrueWorld(camera, uuv, *budget, world_seed);   // render with world->camera, world->uuv
//     Pose rendered = vibratedPose(pose, *budget, world_seed, frame_index);
//     Pose written = referenceTruthPose(pose, *budget, world_seed);   // truth.csv's pose
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <QJsonObject>

#include "docksight/camera_model.hpp"
#include "docksight/pose.hpp"
#include "docksight/simulator/error_budget.hpp"
#include "docksight/status.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

// What was drawn, true minus believed.
struct TrueWorldDraw final {
  double focal_fraction = 0.0;                                 // true fx = believed fx (1 + this); fy likewise
  Eigen::Vector2d principal_point_px = Eigen::Vector2d::Zero();
  double k1 = 0.0;
  double k2 = 0.0;
  double port_distance_m = 0.0;                                // before clamping the port to >= 0
  Eigen::Vector2d port_tilt_deg = Eigen::Vector2d::Zero();     // towards +mu, +nu
  std::vector<Eigen::Vector3d> led_offsets_m;                  // per LED of the UUV model, body axes
  std::vector<double> apparent_centre_m_per_rad;               // per LED, added to the believed value
};

struct TrueWorld final {
  CameraModel camera;
  UuvModel uuv;
  TrueWorldDraw drawn;
};

// Fails when the drawn camera or UUV is not a usable model (a budget so large that the focal
// length turns negative, say), naming the problem. Port terms apply only to a believed camera
// with a flat port: a pinhole camera has no port to misplace.
Result<TrueWorld> drawTrueWorld(const CameraModel& believed_camera, const UuvModel& believed_uuv,
                                const ErrorBudget& budget, std::uint64_t world_seed);

// The pose the camera sees in frame `frame_index` when it vibrates: the true pose seen from a
// camera turned by a small random rotation (normal, camera_vibration_deg about each camera
// axis). Unchanged when the budget has no vibration.
Pose vibratedPose(const Pose& pose, const ErrorBudget& budget, std::uint64_t world_seed, std::uint64_t frame_index);

// The pose the reference truth (a surveyed pose) states for the true `pose`: range scaled by
// (1 + e), bearing, elevation, roll, pitch and yaw shifted, by one draw per world seed and
// pose, so that every frame of one pose carries the same error. Unchanged for a zero
// reference-truth budget.
Pose referenceTruthPose(const Pose& pose, const ErrorBudget& budget, std::uint64_t world_seed);

// error-budget.json: {"budget": ..., "source": ..., "world_seed": ..., "drawn": ...}.
QJsonObject trueWorldRecord(const ErrorBudget& budget, const std::string& budget_source, std::uint64_t world_seed,
                            const TrueWorld& world, const UuvModel& believed_uuv);

}  // namespace docksight::core
