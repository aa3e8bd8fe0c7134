#include "docksight/simulator/error_budget.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <utility>
#include <vector>

#include "docksight/io/json_file.hpp"
#include "docksight/plugin_registry.hpp"

namespace docksight::core {

namespace fs = std::filesystem;

namespace {

// One group of deviations ("camera", "leds", ...) or the top level: every key known, every
// deviation present, finite and >= 0. Messages name the field by its dotted path.
class DeviationFields final {
 public:
  DeviationFields(const QJsonObject& object, std::string context, std::string prefix)
      : object_(object), context_(std::move(context)), prefix_(std::move(prefix)) {}

  Status error(const QString& key, const std::string& reason) const {
    return Status::error(context_ + ": " + prefix_ + key.toStdString() + ": " + reason);
  }

  Status onlyKeys(std::initializer_list<const char*> known) const {
    for (auto it = object_.begin(); it != object_.end(); ++it) {
      bool found = false;
      for (const char* name : known) found = found || it.key() == QLatin1String(name);
      if (!found) {
        std::string list;
        for (const char* name : known) list += (list.empty() ? "" : ", ") + std::string(name);
        return error(it.key(), "unknown key (expected " + list + ")");
      }
    }
    return Status::ok();
  }

  Status deviation(const char* key, double& out) const {
    const QJsonValue value = object_.value(QLatin1String(key));
    if (value.isUndefined()) return error(key, "is missing (every deviation is required; 0 for none)");
    if (!value.isDouble()) return error(key, "must be a number");
    const double number = value.toDouble();
    if (!std::isfinite(number)) return error(key, "must be finite");
    if (!(number >= 0.0)) return error(key, "must be >= 0, got " + shortNumber(number));
    out = number;
    return Status::ok();
  }

  Result<QJsonObject> group(const char* key) const {
    const QJsonValue value = object_.value(QLatin1String(key));
    if (value.isUndefined()) return error(key, "is missing");
    if (!value.isObject()) return error(key, "must be an object");
    return value.toObject();
  }

 private:
  QJsonObject object_;
  std::string context_;
  std::string prefix_;
};

Status readDeviations(const DeviationFields& fields, std::initializer_list<std::pair<const char*, double*>> entries) {
  for (const auto& [key, target] : entries)
    if (Status s = fields.deviation(key, *target); !s) return s;
  return Status::ok();
}

bool looksLikeName(const std::string& text) {
  return !text.empty() && text.find('/') == std::string::npos &&
         !(text.size() >= 5 && text.compare(text.size() - 5, 5, ".json") == 0);
}

std::vector<std::string> shippedNames() {
  std::vector<std::string> names;
  std::error_code error;
  for (fs::directory_iterator it(shippedErrorBudgetDirectory(), error), end; !error && it != end; it.increment(error))
    if (it->path().extension() == ".json") names.push_back(it->path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

bool ErrorBudget::isZero() const {
  return camera.focal_fraction == 0.0 && camera.principal_point_px == 0.0 &&
         camera.k1 == 0.0 && camera.k2 == 0.0 && camera.port_distance_m == 0.0 && camera.port_tilt_deg == 0.0 &&
         leds.position_mm == 0.0 && leds.apparent_centre_mm_per_rad == 0.0 && camera_vibration_deg == 0.0 &&
         reference_truth.range_fraction == 0.0 && reference_truth.bearing_deg == 0.0 &&
         reference_truth.elevation_deg == 0.0 && reference_truth.roll_deg == 0.0 &&
         reference_truth.pitch_deg == 0.0 && reference_truth.yaw_deg == 0.0;
}

Result<ErrorBudget> errorBudgetFromJson(const QJsonObject& json, const std::string& context) {
  ErrorBudget budget;
  const DeviationFields top(json, context, "");
  if (Status s = top.onlyKeys({"description", "camera", "leds", "camera_vibration_deg", "reference_truth"}); !s) return s;
  if (json.contains("description")) {
    if (!json.value("description").isString()) return top.error("description", "must be a string");
    budget.description = json.value("description").toString().toStdString();
  }

  auto camera = top.group("camera");
  if (!camera) return camera.status();
  const DeviationFields camera_fields(camera.value(), context, "camera.");
  if (Status s = camera_fields.onlyKeys({"focal_fraction", "principal_point_px", "k1", "k2", "port_distance_m",
                                         "port_tilt_deg"});
      !s)
    return s;
  if (Status s = readDeviations(camera_fields, {{"focal_fraction", &budget.camera.focal_fraction},
                                                {"principal_point_px", &budget.camera.principal_point_px},
                                                {"k1", &budget.camera.k1},
                                                {"k2", &budget.camera.k2},
                                                {"port_distance_m", &budget.camera.port_distance_m},
                                                {"port_tilt_deg", &budget.camera.port_tilt_deg}});
      !s)
    return s;

  auto leds = top.group("leds");
  if (!leds) return leds.status();
  const DeviationFields led_fields(leds.value(), context, "leds.");
  if (Status s = led_fields.onlyKeys({"position_mm", "apparent_centre_mm_per_rad"}); !s) return s;
  if (Status s = readDeviations(led_fields, {{"position_mm", &budget.leds.position_mm},
                                             {"apparent_centre_mm_per_rad", &budget.leds.apparent_centre_mm_per_rad}});
      !s)
    return s;

  if (Status s = top.deviation("camera_vibration_deg", budget.camera_vibration_deg); !s) return s;

  auto reference = top.group("reference_truth");
  if (!reference) return reference.status();
  const DeviationFields reference_fields(reference.value(), context, "reference_truth.");
  if (Status s = reference_fields.onlyKeys(
          {"range_fraction", "bearing_deg", "elevation_deg", "roll_deg", "pitch_deg", "yaw_deg"});
      !s)
    return s;
  if (Status s = readDeviations(reference_fields, {{"range_fraction", &budget.reference_truth.range_fraction},
                                                   {"bearing_deg", &budget.reference_truth.bearing_deg},
                                                   {"elevation_deg", &budget.reference_truth.elevation_deg},
                                                   {"roll_deg", &budget.reference_truth.roll_deg},
                                                   {"pitch_deg", &budget.reference_truth.pitch_deg},
                                                   {"yaw_deg", &budget.reference_truth.yaw_deg}});
      !s)
    return s;
  return budget;
}

QJsonObject errorBudgetToJson(const ErrorBudget& budget) {
  QJsonObject json;
  if (!budget.description.empty()) json.insert("description", QString::fromStdString(budget.description));
  json.insert("camera", QJsonObject{{"focal_fraction", budget.camera.focal_fraction},
                                    {"principal_point_px", budget.camera.principal_point_px},
                                    {"k1", budget.camera.k1},
                                    {"k2", budget.camera.k2},
                                    {"port_distance_m", budget.camera.port_distance_m},
                                    {"port_tilt_deg", budget.camera.port_tilt_deg}});
  json.insert("leds", QJsonObject{{"position_mm", budget.leds.position_mm},
                                  {"apparent_centre_mm_per_rad", budget.leds.apparent_centre_mm_per_rad}});
  json.insert("camera_vibration_deg", budget.camera_vibration_deg);
  json.insert("reference_truth", QJsonObject{{"range_fraction", budget.reference_truth.range_fraction},
                                             {"bearing_deg", budget.reference_truth.bearing_deg},
                                             {"elevation_deg", budget.reference_truth.elevation_deg},
                                             {"roll_deg", budget.reference_truth.roll_deg},
                                             {"pitch_deg", budget.reference_truth.pitch_deg},
                                             {"yaw_deg", budget.reference_truth.yaw_deg}});
  return json;
}

std::string shippedErrorBudgetDirectory() { return defaultResourceDirectory() + "/budgets"; }

Result<ErrorBudget> loadErrorBudget(const std::string& name_or_path) {
  std::string path = name_or_path;
  if (looksLikeName(name_or_path)) {
    path = shippedErrorBudgetDirectory() + "/" + name_or_path + ".json";
    std::error_code error;
    if (!fs::is_regular_file(path, error)) {
      std::string names;
      for (const auto& name : shippedNames()) names += (names.empty() ? "" : ", ") + name;
      return Status::error("error budget '" + name_or_path + "': no shipped budget of that name (shipped: " +
                           (names.empty() ? "none found in " + shippedErrorBudgetDirectory() : names) +
                           "); give a file path (with '/' or ending in .json) for your own");
    }
  }
  auto json = readJsonObject(path);
  if (!json) return json.status();
  return errorBudgetFromJson(json.value(), path);
}

}  // namespace docksight::core
