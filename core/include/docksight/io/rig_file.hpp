#pragma once
// rig.json: the cameras of a multi-camera rig, each with its camera.json (a path relative to
// the rig file) and its mount pose in the common frame (format in the README, "rig.json").
#include <string>

#include <QJsonObject>

#include "docksight/pose/camera_rig.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

// `base_directory` is where relative camera paths start (the rig file's directory).
Result<CameraRig> cameraRigFromJson(const QJsonObject& json, const std::string& context,
                                    const std::string& base_directory);
Result<CameraRig> loadCameraRig(const std::string& path);
// The rig as a rig.json object, each camera's path as `camera_file` says.
QJsonObject cameraRigToJson(const CameraRig& rig);

// A camera name that can name a directory and a CSV column: letters, digits, '-' and '_'.
bool isValidRigCameraName(const std::string& name);

}  // namespace docksight::core
