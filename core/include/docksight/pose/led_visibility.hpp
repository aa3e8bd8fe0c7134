#pragma once
// Which model LEDs a pose predicts the camera can see: in front of the camera, inside the
// image and with a line of sight that clears the hull (the capped cylinder of UuvModel::hull,
// the geometry the simulator's occlusion uses). Near the hull's silhouette or the image border
// the answer is left open, since an LED just behind the edge still shows part of its glow.
#include <optional>

#include <Eigen/Core>

#include "docksight/camera_model.hpp"
#include "docksight/pose.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

enum class LedVisibility {
  Visible = 1,  // clearly seen: a detection is expected
  Hidden,       // clearly not seen: no detection may be taken for it
  Uncertain,    // within the margins: either is plausible
};

struct PredictedLed final {
  LedVisibility visibility = LedVisibility::Hidden;
  std::optional<Eigen::Vector2d> pixel;  // empty when the LED does not project
};

// Where the camera (the origin of camera axes) lies in the UUV's body axes, for predictLed.
Eigen::Vector3d cameraInBody_m(const Pose& pose);

// `margin_m`: the line of sight passing within this distance of the hull surface gives
// Uncertain; `image_margin_px` the same for the image border.
PredictedLed predictLed(const Pose& pose, const Led& led, const Hull& hull, const CameraModel& camera,
                        const Eigen::Vector3d& camera_in_body_m, double margin_m, double image_margin_px);
// The same with the pose as its rotation A and position, for a caller that predicts every LED
// of one pose and so builds A once rather than from the Euler angles per LED.
PredictedLed predictLed(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& position_m, const Led& led,
                        const Hull& hull, const CameraModel& camera, const Eigen::Vector3d& camera_in_body_m,
                        double margin_m, double image_margin_px);

// True when the body-axis segment from `start` to `end` passes inside the capped cylinder
// along body x of the given radius and half-length.
bool segmentMeetsCylinder(const Eigen::Vector3d& start, const Eigen::Vector3d& end, double radius_m,
                          double half_length_m);

}  // namespace docksight::core
