#include "docksight/pose/camera_rig.hpp"

namespace docksight::core {

int CameraRig::indexOf(const std::string& wanted) const {
  for (std::size_t i = 0; i < cameras.size(); ++i)
    if (cameras[i].name == wanted) return static_cast<int>(i);
  return -1;
}

Pose poseInCamera(const Pose& mount, const Pose& pose_in_common) {
  const Eigen::Matrix3d to_camera = mount.rotation().transpose();
  return Pose::fromRotation(to_camera * pose_in_common.rotation(),
                            to_camera * (pose_in_common.position_m - mount.position_m));
}

Pose poseInCommon(const Pose& mount, const Pose& pose_in_camera) {
  const Eigen::Matrix3d to_common = mount.rotation();
  return Pose::fromRotation(to_common * pose_in_camera.rotation(),
                            mount.position_m + to_common * pose_in_camera.position_m);
}

}  // namespace docksight::core
