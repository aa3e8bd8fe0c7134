#include "docksight/io/model_files.hpp"

#include <cmath>
#include <limits>
#include <utility>

#include <QJsonArray>

#include "docksight/io/json_file.hpp"
#include "docksight/units.hpp"

namespace docksight::core {

namespace {

constexpr int kMaxImageSide_px = 65536;

QJsonArray toArray(std::initializer_list<double> values) {
  QJsonArray array;
  for (double v : values) array.append(v);
  return array;
}

// Deviations are at most this: beyond it a value says nothing a deviation could mean.
constexpr double kMaxDeviation = 1e7;
constexpr double kMaxPositionDeviation_m = 100.0;

Result<std::optional<double>> optionalDeviation(JsonFields& fields, const char* key) {
  if (!fields.has(key)) return std::optional<double>{};
  auto sigma = fields.requiredNumber(key, 0.0, kMaxDeviation);
  if (!sigma) return sigma.status();
  return std::optional<double>(sigma.value());
}

// camera.json's "uncertainty": every key optional (absent = unknown); "k" lists the five
// coefficients' deviations with null for an unknown one.
Result<CameraUncertainty> cameraUncertaintyFromJson(const QJsonValue& value, const std::string& context) {
  if (!value.isObject()) return Status::error(context + " must be an object");
  JsonFields fields(value.toObject(), context);
  if (auto s = fields.rejectUnknownKeys({"fx_px", "fy_px", "p0_px", "q0_px", "k", "port_distance_m",
                                         "fx_fy_p0_q0_covariance_px2"});
      !s)
    return s;
  CameraUncertainty uncertainty;
  const std::pair<const char*, std::optional<double>*> scalars[] = {{"fx_px", &uncertainty.fx_px},
                                                                    {"fy_px", &uncertainty.fy_px},
                                                                    {"p0_px", &uncertainty.p0_px},
                                                                    {"q0_px", &uncertainty.q0_px},
                                                                    {"port_distance_m", &uncertainty.port_distance_m}};
  for (const auto& [key, target] : scalars) {
    auto sigma = optionalDeviation(fields, key);
    if (!sigma) return sigma.status();
    *target = sigma.value();
  }
  if (fields.has("k")) {
    const QJsonValue k = fields.value("k");
    if (!k.isArray() || k.toArray().size() != 5)
      return fields.fieldError("k", "must be an array of 5 deviations (null for an unknown one)");
    const QJsonArray array = k.toArray();
    for (qsizetype i = 0; i < 5; ++i) {
      if (array[i].isNull()) continue;
      if (!array[i].isDouble() || !(array[i].toDouble() >= 0.0 && array[i].toDouble() <= kMaxDeviation))
        return fields.fieldError("k", "element " + std::to_string(i) + " must be a deviation in [0, 1e7] or null");
      uncertainty.distortion_k[static_cast<std::size_t>(i)] = array[i].toDouble();
    }
  }
  if (fields.has("fx_fy_p0_q0_covariance_px2")) {
    const QJsonValue rows = fields.value("fx_fy_p0_q0_covariance_px2");
    const char* shape = "must be 4 rows of 4 finite numbers (px^2)";
    if (!rows.isArray() || rows.toArray().size() != 4) return fields.fieldError("fx_fy_p0_q0_covariance_px2", shape);
    Eigen::Matrix4d covariance;
    for (qsizetype r = 0; r < 4; ++r) {
      const QJsonValue row = rows.toArray()[r];
      if (!row.isArray() || row.toArray().size() != 4) return fields.fieldError("fx_fy_p0_q0_covariance_px2", shape);
      for (qsizetype c = 0; c < 4; ++c) {
        const QJsonValue element = row.toArray()[c];
        if (!element.isDouble() || !std::isfinite(element.toDouble()) || std::abs(element.toDouble()) > 1e14)
          return fields.fieldError("fx_fy_p0_q0_covariance_px2", shape);
        covariance(static_cast<int>(r), static_cast<int>(c)) = element.toDouble();
      }
    }
    uncertainty.intrinsics_covariance_px2 = covariance;
  }
  if (auto problem = uncertainty.validate()) return Status::error(context + ": " + *problem);
  return uncertainty;
}

QJsonObject cameraUncertaintyToJson(const CameraUncertainty& uncertainty) {
  QJsonObject json;
  const std::pair<const char*, const std::optional<double>*> scalars[] = {
      {"fx_px", &uncertainty.fx_px}, {"fy_px", &uncertainty.fy_px}, {"p0_px", &uncertainty.p0_px},
      {"q0_px", &uncertainty.q0_px}, {"port_distance_m", &uncertainty.port_distance_m}};
  for (const auto& [key, sigma] : scalars)
    if (*sigma) json.insert(QLatin1String(key), **sigma);
  bool any_k = false;
  QJsonArray k;
  for (const auto& sigma : uncertainty.distortion_k) {
    any_k = any_k || sigma.has_value();
    k.append(sigma ? QJsonValue(*sigma) : QJsonValue(QJsonValue::Null));
  }
  if (any_k) json.insert("k", k);
  if (uncertainty.intrinsics_covariance_px2) {
    QJsonArray rows;
    for (int r = 0; r < 4; ++r) {
      QJsonArray row;
      for (int c = 0; c < 4; ++c) row.append((*uncertainty.intrinsics_covariance_px2)(r, c));
      rows.append(row);
    }
    json.insert("fx_fy_p0_q0_covariance_px2", rows);
  }
  return json;
}

}  // namespace

Result<CameraModel> cameraModelFromJson(const QJsonObject& json, const std::string& context) {
  JsonFields fields(json, context);
  if (auto s = fields.rejectUnknownKeys({"width", "height", "principal_point_px", "focal_px", "distortion",
                                         "refraction", "pixel_format", "uncertainty"});
      !s)
    return s;
  CameraModel camera;
  auto width = fields.requiredInt("width", 2, kMaxImageSide_px);
  if (!width) return width.status();
  auto height = fields.requiredInt("height", 2, kMaxImageSide_px);
  if (!height) return height.status();
  camera.width_px = width.value();
  camera.height_px = height.value();
  auto principal = fields.numberArray("principal_point_px", 2, -kMaxImageSide_px, 2.0 * kMaxImageSide_px, true);
  if (!principal) return principal.status();
  camera.p0_px = principal.value()[0];
  camera.q0_px = principal.value()[1];

  const QJsonValue focal = fields.value("focal_px");
  if (focal.isArray()) {
    auto pair = fields.numberArray("focal_px", 2, 1e-6, 1e7, true);
    if (!pair) return pair.status();
    camera.fx_px = pair.value()[0];
    camera.fy_px = pair.value()[1];
  } else {
    auto single = fields.requiredNumber("focal_px", 1e-6, 1e7);
    if (!single) return Status::error(single.error() + " (a number, or [fx, fy])");
    camera.fx_px = camera.fy_px = single.value();
  }

  if (fields.has("distortion")) {
    if (!fields.value("distortion").isObject()) return fields.fieldError("distortion", "must be an object");
    JsonFields distortion(fields.value("distortion").toObject(), context + ": distortion");
    if (auto s = distortion.rejectUnknownKeys({"model", "k"}); !s) return s;
    auto model = distortion.requiredString("model");
    if (!model) return model.status();
    if (model.value() != "brown") return distortion.fieldError("model", "must be \"brown\"");
    auto k = distortion.numberArray("k", 5, -kMaxDistortionCoefficient, kMaxDistortionCoefficient, true);
    if (!k) return k.status();
    BrownDistortion brown;
    for (std::size_t i = 0; i < 5; ++i) brown.k[i] = k.value()[i];
    camera.distortion = brown;
  }
  if (fields.has("refraction")) {
    if (!fields.value("refraction").isObject()) return fields.fieldError("refraction", "must be an object");
    JsonFields refraction(fields.value("refraction").toObject(), context + ": refraction");
    if (auto s = refraction.rejectUnknownKeys({"water_index", "port_distance_m", "port_tilt_deg"}); !s) return s;
    auto index = refraction.requiredNumber("water_index", 1.0, 2.0);
    if (!index) return index.status();
    auto distance = refraction.requiredNumber("port_distance_m", 0.0, 1.0);
    if (!distance) return distance.status();
    auto tilt = refraction.numberArray("port_tilt_deg", 2, -kMaxPortTilt_deg, kMaxPortTilt_deg, false);
    if (!tilt) return tilt.status();
    FlatPortRefraction port{index.value(), distance.value()};
    if (!tilt.value().empty()) {
      port.tilt_mu_rad = degToRad(tilt.value()[0]);
      port.tilt_nu_rad = degToRad(tilt.value()[1]);
    }
    camera.refraction = port;
  }
  auto format = fields.optionalString("pixel_format", "mono8");
  if (!format) return format.status();
  const auto pixel_format = pixelFormatFromString(format.value());
  if (!pixel_format) return fields.fieldError("pixel_format", "must be mono8, mono16, bgr8 or bgr16");
  camera.pixel_format = *pixel_format;
  if (fields.has("uncertainty")) {
    auto uncertainty = cameraUncertaintyFromJson(fields.value("uncertainty"), context + ": uncertainty");
    if (!uncertainty) return uncertainty.status();
    camera.uncertainty = uncertainty.value();
  }
  if (auto problem = camera.validate()) return Status::error(context + ": " + *problem);
  return camera;
}

QJsonObject cameraModelToJson(const CameraModel& camera) {
  QJsonObject json;
  json.insert("width", camera.width_px);
  json.insert("height", camera.height_px);
  json.insert("principal_point_px", toArray({camera.p0_px, camera.q0_px}));
  if (camera.fx_px == camera.fy_px) json.insert("focal_px", camera.fx_px);
  else json.insert("focal_px", toArray({camera.fx_px, camera.fy_px}));
  if (camera.distortion) {
    const auto& k = camera.distortion->k;
    json.insert("distortion", QJsonObject{{"model", "brown"}, {"k", toArray({k[0], k[1], k[2], k[3], k[4]})}});
  }
  if (camera.refraction) {
    QJsonObject refraction{{"water_index", camera.refraction->water_index},
                           {"port_distance_m", camera.refraction->port_distance_m}};
    if (camera.refraction->isTilted())
      refraction.insert("port_tilt_deg",
                        toArray({radToDeg(camera.refraction->tilt_mu_rad), radToDeg(camera.refraction->tilt_nu_rad)}));
    json.insert("refraction", refraction);
  }
  json.insert("pixel_format", QString::fromStdString(toString(camera.pixel_format)));
  if (camera.uncertainty) json.insert("uncertainty", cameraUncertaintyToJson(*camera.uncertainty));
  return json;
}

Result<CameraModel> loadCameraModel(const std::string& path) {
  auto json = readJsonObject(path);
  if (!json) return json.status();
  return cameraModelFromJson(json.value(), path);
}

Status saveCameraModel(const std::string& path, const CameraModel& camera) {
  if (auto problem = camera.validate()) return Status::error(path + ": not saved: " + *problem);
  return writeJsonAtomically(path, cameraModelToJson(camera));
}

Result<UuvModel> uuvModelFromJson(const QJsonObject& json, const std::string& context) {
  JsonFields fields(json, context);
  if (auto s = fields.rejectUnknownKeys({"name", "leds", "hull", "homing_led", "attitude"}); !s) return s;
  UuvModel uuv;
  auto homing = fields.optionalString("homing_led", "");
  if (!homing) return homing.status();
  uuv.homing_led_id = homing.value();
  auto name = fields.optionalString("name", "");
  if (!name) return name.status();
  uuv.name = name.value();
  const QJsonValue leds = fields.value("leds");
  if (!leds.isArray() || leds.toArray().isEmpty()) return fields.fieldError("leds", "must be a non-empty array");
  const QJsonArray array = leds.toArray();
  for (qsizetype i = 0; i < array.size(); ++i) {
    const std::string where = context + ": leds[" + std::to_string(i) + "]";
    if (!array[i].isObject()) return Status::error(where + " must be an object");
    JsonFields led_fields(array[i].toObject(), where);
    if (auto s = led_fields.rejectUnknownKeys(
            {"id", "position_m", "colour", "flash_code", "direction", "apparent_centre_m_per_rad", "position_sigma_m"});
        !s)
      return s;
    Led led;
    auto id = led_fields.requiredString("id");
    if (!id) return id.status();
    led.id = id.value();
    if (led.id.empty()) return led_fields.fieldError("id", "must not be empty");
    if (led.id.find_first_of(", \t\n") != std::string::npos)
      return led_fields.fieldError("id", "must not contain commas or spaces (it names CSV columns)");
    auto position = led_fields.numberArray("position_m", 3, -100.0, 100.0, true);
    if (!position) return position.status();
    led.position_m = {position.value()[0], position.value()[1], position.value()[2]};
    auto colour = led_fields.optionalString("colour", "white");
    if (!colour) return colour.status();
    const auto parsed_colour = ledColourFromString(colour.value());
    if (!parsed_colour) return led_fields.fieldError("colour", "must be white, green, blue or red");
    led.colour = *parsed_colour;
    auto code = led_fields.optionalString("flash_code", "");
    if (!code) return code.status();
    led.flash_code = code.value();
    if (led.flash_code.find_first_not_of("01") != std::string::npos)
      return led_fields.fieldError("flash_code", "must contain only '0' and '1'");
    auto direction = led_fields.numberArray("direction", 3, -1e3, 1e3, false);
    if (!direction) return direction.status();
    if (!direction.value().empty()) {
      const Eigen::Vector3d d(direction.value()[0], direction.value()[1], direction.value()[2]);
      if (d.norm() < 1e-9) return led_fields.fieldError("direction", "must not be the zero vector");
      led.direction = d.normalized();
    }
    auto apparent = led_fields.optionalNumber("apparent_centre_m_per_rad", 0.0, -kMaxApparentCentreShift_m_per_rad,
                                              kMaxApparentCentreShift_m_per_rad);
    if (!apparent) return apparent.status();
    led.apparent_centre_m_per_rad = apparent.value();
    if (led_fields.has("position_sigma_m")) {
      // One deviation for every axis, or one per body axis.
      if (led_fields.value("position_sigma_m").isDouble()) {
        auto sigma = led_fields.requiredNumber("position_sigma_m", 0.0, kMaxPositionDeviation_m);
        if (!sigma) return sigma.status();
        led.position_sigma_m = Eigen::Vector3d::Constant(sigma.value());
      } else {
        auto sigma = led_fields.numberArray("position_sigma_m", 3, 0.0, kMaxPositionDeviation_m, true);
        if (!sigma) return Status::error(sigma.error() + " (a deviation in metres, or one per body axis)");
        led.position_sigma_m = Eigen::Vector3d(sigma.value()[0], sigma.value()[1], sigma.value()[2]);
      }
    }
    uuv.leds.push_back(std::move(led));
  }
  if (fields.has("hull")) {
    if (!fields.value("hull").isObject()) return fields.fieldError("hull", "must be an object");
    JsonFields hull(fields.value("hull").toObject(), context + ": hull");
    if (auto s = hull.rejectUnknownKeys({"length_m", "radius_m"}); !s) return s;
    auto length = hull.requiredNumber("length_m", 0.0, 100.0);
    if (!length) return length.status();
    auto radius = hull.requiredNumber("radius_m", 0.0, 10.0);
    if (!radius) return radius.status();
    uuv.hull = Hull{length.value(), radius.value()};
  } else {
    uuv.hull = Hull{0.0, 0.0};  // no hull: nothing is occluded
  }
  if (fields.has("attitude")) {
    if (!fields.value("attitude").isObject()) return fields.fieldError("attitude", "must be an object");
    JsonFields window(fields.value("attitude").toObject(), context + ": attitude");
    if (auto s = window.rejectUnknownKeys({"max_roll_deg", "max_pitch_deg", "max_yaw_offset_deg", "level_sigma_deg"}); !s)
      return s;
    const AttitudeWindow open;
    auto roll = window.optionalNumber("max_roll_deg", open.max_roll_deg, 0.0, 180.0);
    if (!roll) return roll.status();
    auto pitch = window.optionalNumber("max_pitch_deg", open.max_pitch_deg, 0.0, 90.0);
    if (!pitch) return pitch.status();
    auto yaw = window.optionalNumber("max_yaw_offset_deg", open.max_yaw_offset_deg, 0.0, 180.0);
    if (!yaw) return yaw.status();
    auto level = window.optionalNumber("level_sigma_deg", open.level_sigma_deg, 0.0, 180.0);
    if (!level) return level.status();
    uuv.attitude = AttitudeWindow{roll.value(), pitch.value(), yaw.value(), level.value()};
  }
  if (auto problem = uuv.validate()) return Status::error(context + ": " + *problem);
  return uuv;
}

QJsonObject uuvModelToJson(const UuvModel& uuv) {
  QJsonArray leds;
  for (const auto& led : uuv.leds) {
    QJsonObject object{{"id", QString::fromStdString(led.id)},
                       {"position_m", toArray({led.position_m.x(), led.position_m.y(), led.position_m.z()})},
                       {"colour", QString::fromStdString(toString(led.colour))}};
    if (!led.flash_code.empty()) object.insert("flash_code", QString::fromStdString(led.flash_code));
    if (!led.direction.isApprox(Eigen::Vector3d::UnitX()))
      object.insert("direction", toArray({led.direction.x(), led.direction.y(), led.direction.z()}));
    if (led.apparent_centre_m_per_rad != 0.0) object.insert("apparent_centre_m_per_rad", led.apparent_centre_m_per_rad);
    if (led.position_sigma_m) {
      const Eigen::Vector3d& sigma = *led.position_sigma_m;
      object.insert("position_sigma_m", toArray({sigma.x(), sigma.y(), sigma.z()}));
    }
    leds.append(object);
  }
  QJsonObject json{{"name", QString::fromStdString(uuv.name)},
                   {"leds", leds},
                   {"hull", QJsonObject{{"length_m", uuv.hull.length_m}, {"radius_m", uuv.hull.radius_m}}}};
  if (!uuv.homing_led_id.empty()) json.insert("homing_led", QString::fromStdString(uuv.homing_led_id));
  if (!uuv.attitude.limitsNothing())
    json.insert("attitude", QJsonObject{{"max_roll_deg", uuv.attitude.max_roll_deg},
                                        {"max_pitch_deg", uuv.attitude.max_pitch_deg},
                                        {"max_yaw_offset_deg", uuv.attitude.max_yaw_offset_deg},
                                        {"level_sigma_deg", uuv.attitude.level_sigma_deg}});
  return json;
}

Result<UuvModel> loadUuvModel(const std::string& path) {
  auto json = readJsonObject(path);
  if (!json) return json.status();
  return uuvModelFromJson(json.value(), path);
}

Status saveUuvModel(const std::string& path, const UuvModel& uuv) {
  if (auto problem = uuv.validate()) return Status::error(path + ": not saved: " + *problem);
  return writeJsonAtomically(path, uuvModelToJson(uuv));
}

}  // namespace docksight::core
