#pragma once
// Several cameras with their mount poses in one common frame (the docking arm's or the
// vehicle's), ALGORITHMS section 8. A mount is written as a Pose of the camera in the common
// frame: the camera's origin at mount.position_m and camera axes (xi forward, mu right, nu
// down) mapped to common axes by mount.rotation() = Rz(yaw) Ry(pitch) Rx(roll), the project's
// Euler convention. A camera with a zero attitude looks along the common frame's first axis.
#include <string>
#include <vector>

#include "docksight/camera_model.hpp"
#include "docksight/pose.hpp"

namespace docksight::core {

struct RigCamera final {
  std::string name;         // unique in the rig; names the camera's sequence directory
  std::string camera_file;  // the camera.json path as the rig file writes it (relative to the rig file)
  std::string camera_path;  // the same, resolved: where it was read from
  CameraModel camera;
  Pose mount;
};

struct CameraRig final {
  std::string name;
  std::vector<RigCamera> cameras;

  // Index of the camera with this name; -1 when there is none.
  int indexOf(const std::string& name) const;
};

// The UUV pose seen from a mounted camera, from its pose in the common frame, and back.
Pose poseInCamera(const Pose& mount, const Pose& pose_in_common);
Pose poseInCommon(const Pose& mount, const Pose& pose_in_camera);

}  // namespace docksight::core
