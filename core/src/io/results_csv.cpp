#include "docksight/io/results_csv.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "docksight/units.hpp"

namespace docksight::core {

std::vector<std::string> ResultsCsvWriter::columns(const UuvModel& uuv) {
  std::vector<std::string> names{
      "frame", "timestamp_s", "state", "n_leds", "x_m", "y_m", "z_m", "range_m", "bearing_deg", "elevation_deg",
      "roll_deg", "pitch_deg", "yaw_deg", "exposure_us",
      // Appended columns.
      "blob_area_px", "exposure_cmd_us", "gain_db", "n_detections", "n_tracks", "pose_valid", "homing_only",
      "ambiguous", "solver_iterations", "restricted_step", "reprojection_rms_px", "range_sd_m", "latency_us",
      // Identification: how, how sure, whether another assignment fits as well; then where
      // each model LED was identified.
      "id_method", "id_confidence", "id_ambiguous"};
  for (const auto& led : uuv.leds) {
    names.push_back(led.id + "_u_px");
    names.push_back(led.id + "_v_px");
  }
  // The filter's output and the solver's pose side by side: the pose columns above hold the
  // best of the two, so without these a filtered run could not be compared with its input.
  for (const char* name : {"filt_valid", "filt_x_m", "filt_y_m", "filt_z_m", "filt_roll_deg", "filt_pitch_deg",
                           "filt_yaw_deg", "filt_rejected", "filt_nis", "meas_x_m", "meas_y_m", "meas_z_m",
                           "meas_roll_deg", "meas_pitch_deg", "meas_yaw_deg"})
    names.emplace_back(name);
  return names;
}

Result<std::unique_ptr<ResultsCsvWriter>> ResultsCsvWriter::create(const std::string& path, const UuvModel& uuv,
                                                                   OutputMode mode) {
  auto csv = CsvWriter::create(path, columns(uuv), mode);
  if (!csv) return csv.status();
  std::unique_ptr<ResultsCsvWriter> writer(new ResultsCsvWriter());
  writer->csv_ = std::move(csv).value();
  writer->led_count_ = uuv.leds.size();
  return writer;
}

namespace {

// The frame's identification in three fields: the methods used (joined with '+', in order of
// first use), the least confidence, and whether any identity is ambiguous; empty, nan and 0
// without identities.
std::vector<std::string> identificationFields(const std::vector<LedIdentity>& identities) {
  std::string methods;
  double confidence = std::numeric_limits<double>::quiet_NaN();
  bool ambiguous = false;
  for (const auto& identity : identities) {
    const std::string method = identity.method.empty() ? std::string("unnamed") : identity.method;
    const std::string field = method.find_first_of(",\n\r") == std::string::npos ? method : std::string("invalid");
    if (("+" + methods + "+").find("+" + field + "+") == std::string::npos) methods += (methods.empty() ? "" : "+") + field;
    confidence = std::isnan(confidence) ? identity.confidence : std::min(confidence, identity.confidence);
    ambiguous = ambiguous || identity.ambiguous;
  }
  return {methods, formatNumber(confidence, 3), ambiguous ? "1" : "0"};
}

// A pose as six fields (position m, angles deg), all nan without one.
std::vector<std::string> poseFields(const std::optional<Pose>& pose) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::string> fields;
  for (int axis = 0; axis < 3; ++axis) fields.push_back(formatNumber(pose ? pose->position_m[axis] : kNan, 4));
  for (double angle : {pose ? pose->roll_rad : kNan, pose ? pose->pitch_rad : kNan, pose ? pose->yaw_rad : kNan})
    fields.push_back(formatNumber(radToDeg(angle), 3));
  return fields;
}

}  // namespace

Status ResultsCsvWriter::write(const FrameResult& result) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  const auto number = [](double value, int decimals) { return formatNumber(value, decimals); };
  const std::optional<Pose> pose = result.bestPose();
  const PoseSolution* m = result.measurement ? &*result.measurement : nullptr;
  double bearing = kNan, elevation = kNan;
  if (pose) {
    bearing = radToDeg(pose->bearing_rad());
    elevation = radToDeg(pose->elevation_rad());
  } else if (m && m->homing_only) {
    bearing = radToDeg(m->bearing_rad);
    elevation = radToDeg(m->elevation_rad);
  }
  double range_sd = kNan;
  if (result.estimate && result.estimate->valid && pose) {
    const Eigen::Vector3d direction = pose->position_m.normalized();
    range_sd = std::sqrt(std::max(0.0, direction.dot(result.estimate->covariance.topLeftCorner<3, 3>() * direction)));
  } else if (m && m->covariance && pose) {
    const Eigen::Vector3d direction = pose->position_m.normalized();
    range_sd = std::sqrt(std::max(0.0, direction.dot(m->covariance->topLeftCorner<3, 3>() * direction)));
  }
  double latency_us = 0.0;
  for (const auto& timing : result.timings) latency_us += timing.duration_us;
  std::vector<std::string> row{
      std::to_string(result.sequence),
      number(static_cast<double>(result.timestamp_ns) * 1e-9, 6),
      result.single_frame ? std::string("single_frame") : toString(result.state),
      std::to_string(result.identifiedLedCount()),
      number(pose ? pose->position_m.x() : kNan, 4),
      number(pose ? pose->position_m.y() : kNan, 4),
      number(pose ? pose->position_m.z() : kNan, 4),
      number(pose ? pose->range_m() : kNan, 4),
      number(bearing, 4),
      number(elevation, 4),
      number(pose ? radToDeg(pose->roll_rad) : kNan, 3),
      number(pose ? radToDeg(pose->pitch_rad) : kNan, 3),
      number(pose ? radToDeg(pose->yaw_rad) : kNan, 3),
      number(result.exposure_us, 2),
      number(result.blob_area_px, 1),
      number(result.exposure_command_us ? *result.exposure_command_us : kNan, 2),
      number(result.gain_db, 2),
      std::to_string(result.detections.size()),
      std::to_string(result.tracks.size()),
      (m && m->valid) ? "1" : "0",
      (m && m->homing_only) ? "1" : "0",
      (m && m->ambiguous) ? "1" : "0",
      std::to_string(m ? m->iterations : 0),
      (m && m->restricted_step_used) ? "1" : "0",
      number(m ? m->reprojection_rms_px : kNan, 3),
      number(range_sd, 4),
      number(latency_us, 1)};
  for (auto& field : identificationFields(result.identities)) row.push_back(std::move(field));
  std::vector<std::string> led_pixels(2 * led_count_, "nan");
  std::vector<bool> led_written(led_count_, false);
  for (const auto& identity : result.identities) {
    if (identity.led_index >= led_count_ || identity.detection_index >= result.detections.size()) continue;
    // A rig's fused frame may name an LED once per camera that saw it: the first one is written.
    if (led_written[identity.led_index]) continue;
    led_written[identity.led_index] = true;
    const Detection& detection = result.detections[identity.detection_index];
    led_pixels[2 * identity.led_index] = number(detection.centroid_px.x, 3);
    led_pixels[2 * identity.led_index + 1] = number(detection.centroid_px.y, 3);
  }
  for (auto& field : led_pixels) row.push_back(std::move(field));
  const bool filtered = result.estimate && result.estimate->valid;
  row.push_back(filtered ? "1" : "0");
  for (auto& field : poseFields(filtered ? std::optional<Pose>(result.estimate->pose) : std::nullopt))
    row.push_back(std::move(field));
  row.push_back(result.estimate && result.estimate->measurement_rejected ? "1" : "0");
  row.push_back(number(result.estimate ? result.estimate->innovation_nis : kNan, 3));
  const bool measured = m && m->valid && !m->homing_only;
  for (auto& field : poseFields(measured ? std::optional<Pose>(m->pose) : std::nullopt)) row.push_back(std::move(field));
  return csv_->writeRow(row);
}

}  // namespace docksight::core
