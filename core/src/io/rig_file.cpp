#include "docksight/io/rig_file.hpp"

#include <cmath>
#include <set>

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>

#include "docksight/io/json_file.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/units.hpp"

namespace docksight::core {

namespace {

// A mount further than this from the common origin is not on one vehicle or arm.
constexpr double kMaxMountOffset_m = 100.0;

Result<RigCamera> rigCameraFromJson(const QJsonObject& json, const std::string& where,
                                    const std::string& base_directory) {
  JsonFields fields(json, where);
  if (auto s = fields.rejectUnknownKeys({"name", "camera", "position_m", "attitude_deg"}); !s) return s;
  RigCamera camera;
  auto name = fields.requiredString("name");
  if (!name) return name.status();
  if (!isValidRigCameraName(name.value()))
    return fields.fieldError("name", "must be non-empty and only letters, digits, '-' or '_' (it names a directory)");
  camera.name = name.value();
  auto file = fields.requiredString("camera");
  if (!file) return file.status();
  if (file.value().empty()) return fields.fieldError("camera", "must name a camera.json file");
  camera.camera_file = file.value();
  auto position = fields.numberArray("position_m", 3, -kMaxMountOffset_m, kMaxMountOffset_m, true);
  if (!position) return position.status();
  camera.mount.position_m = {position.value()[0], position.value()[1], position.value()[2]};
  auto attitude = fields.numberArray("attitude_deg", 3, -180.0, 180.0, true);
  if (!attitude) return Status::error(attitude.error() + " ([roll, pitch, yaw] in degrees)");
  if (std::abs(attitude.value()[1]) > 90.0)
    return fields.fieldError("attitude_deg", "pitch (the second value) must be within [-90, 90] degrees");
  camera.mount.roll_rad = degToRad(attitude.value()[0]);
  camera.mount.pitch_rad = degToRad(attitude.value()[1]);
  camera.mount.yaw_rad = degToRad(attitude.value()[2]);
  const QString path = QString::fromStdString(camera.camera_file);
  const QString resolved = QFileInfo(path).isAbsolute() ? path : QDir(QString::fromStdString(base_directory)).filePath(path);
  camera.camera_path = resolved.toStdString();
  auto model = loadCameraModel(camera.camera_path);
  if (!model) return Status::error(where + ": camera: " + model.error());
  camera.camera = std::move(model.value());
  return camera;
}

}  // namespace

bool isValidRigCameraName(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
    if (!ok) return false;
  }
  return true;
}

Result<CameraRig> cameraRigFromJson(const QJsonObject& json, const std::string& context,
                                    const std::string& base_directory) {
  JsonFields fields(json, context);
  if (auto s = fields.rejectUnknownKeys({"name", "cameras"}); !s) return s;
  CameraRig rig;
  auto name = fields.optionalString("name", "");
  if (!name) return name.status();
  rig.name = name.value();
  const QJsonValue cameras = fields.value("cameras");
  if (!cameras.isArray() || cameras.toArray().isEmpty())
    return fields.fieldError("cameras", "must be a non-empty array of cameras");
  const QJsonArray array = cameras.toArray();
  std::set<std::string> names;
  for (qsizetype i = 0; i < array.size(); ++i) {
    const std::string where = context + ": cameras[" + std::to_string(i) + "]";
    if (!array[i].isObject()) return Status::error(where + " must be an object");
    auto camera = rigCameraFromJson(array[i].toObject(), where, base_directory);
    if (!camera) return camera.status();
    if (!names.insert(camera.value().name).second)
      return Status::error(where + ": name: '" + camera.value().name + "' is used by an earlier camera");
    rig.cameras.push_back(std::move(camera.value()));
  }
  return rig;
}

Result<CameraRig> loadCameraRig(const std::string& path) {
  auto json = readJsonObject(path);
  if (!json) return json.status();
  return cameraRigFromJson(json.value(), path, QFileInfo(QString::fromStdString(path)).absolutePath().toStdString());
}

QJsonObject cameraRigToJson(const CameraRig& rig) {
  QJsonArray cameras;
  for (const RigCamera& camera : rig.cameras) {
    const Pose& m = camera.mount;
    cameras.append(QJsonObject{
        {"name", QString::fromStdString(camera.name)},
        {"camera", QString::fromStdString(camera.camera_file)},
        {"position_m", QJsonArray{m.position_m.x(), m.position_m.y(), m.position_m.z()}},
        {"attitude_deg", QJsonArray{radToDeg(m.roll_rad), radToDeg(m.pitch_rad), radToDeg(m.yaw_rad)}}});
  }
  QJsonObject json{{"cameras", cameras}};
  if (!rig.name.empty()) json.insert("name", QString::fromStdString(rig.name));
  return json;
}

}  // namespace docksight::core
