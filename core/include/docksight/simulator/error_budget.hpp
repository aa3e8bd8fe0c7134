#pragma once
// An error budget: how far the world the simulator renders may differ from the models the user
// believes (camera.json, uuv.json), and how far the written truth may differ from what was
// rendered. Every value is the standard deviation of a zero-mean normal draw; the draws
// themselves are made by drawTrueWorld() and the per-frame helpers in true_world.hpp.
// The file format (resources/budgets/NAME.json) is documented in the README.
#include <string>

#include <QJsonObject>

#include "docksight/status.hpp"

namespace docksight::core {

struct CameraErrorBudget final {
  double focal_fraction = 0.0;       // relative error of fx and fy together (the calibration constant C)
  double principal_point_px = 0.0;   // per axis
  double k1 = 0.0;                   // residual radial distortion (Brown k1, k2 on normalised coordinates)
  double k2 = 0.0;
  double port_distance_m = 0.0;      // lens to flat port
  double port_tilt_deg = 0.0;        // the port normal's lean from the optical axis, per direction (mu, nu)
};

struct LedErrorBudget final {
  double position_mm = 0.0;                 // survey error of each LED, per body axis
  double apparent_centre_mm_per_rad = 0.0;  // each LED's apparent-centre coefficient (uuv_model.hpp)
};

// The error of the truth itself (the barge trials' surveyed poses): one draw per true pose.
struct ReferenceTruthErrorBudget final {
  double range_fraction = 0.0;
  double bearing_deg = 0.0;
  double elevation_deg = 0.0;
  double roll_deg = 0.0;
  double pitch_deg = 0.0;
  double yaw_deg = 0.0;
};

struct ErrorBudget final {
  std::string description;  // optional free text
  CameraErrorBudget camera;
  LedErrorBudget leds;
  double camera_vibration_deg = 0.0;  // per-frame rotation of the camera, about each camera axis
  ReferenceTruthErrorBudget reference_truth;

  // True when every deviation is zero: the rendered world is the believed one.
  bool isZero() const;
};

// Every field required, each a finite number >= 0; unknown keys refused. `context` (the file
// name) begins every message, followed by the field's path: "careful.json: camera.k1: ...".
Result<ErrorBudget> errorBudgetFromJson(const QJsonObject& json, const std::string& context);
QJsonObject errorBudgetToJson(const ErrorBudget& budget);

// A shipped budget's name (none, report-2018, careful: resources/budgets/NAME.json) or a path
// to a budget file. A name is anything without '/' and without a ".json" ending.
Result<ErrorBudget> loadErrorBudget(const std::string& name_or_path);
// The directory of the shipped budgets.
std::string shippedErrorBudgetDirectory();

}  // namespace docksight::core
