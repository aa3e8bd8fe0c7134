#include "docksight/io/results_csv.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "docksight/units.hpp"

namespace docksight::core {

std::vector<std::string> ResultsCsvWriter::columns() {
  return {"frame", "timestamp_s", "state", "n_leds", "x_m", "y_m", "z_m", "range_m", "bearing_deg", "elevation_deg",
          "roll_deg", "pitch_deg", "yaw_deg", "exposure_us",
          // Appended columns.
          "blob_area_px", "exposure_cmd_us", "gain_db", "n_detections", "n_tracks", "pose_valid", "homing_only",
          "ambiguous", "solver_iterations", "restricted_step", "reprojection_rms_px", "range_sd_m", "latency_us"};
}

Result<std::unique_ptr<ResultsCsvWriter>> ResultsCsvWriter::create(const std::string& path) {
  auto csv = CsvWriter::create(path, columns());
  if (!csv) return csv.status();
  std::unique_ptr<ResultsCsvWriter> writer(new ResultsCsvWriter());
  writer->csv_ = std::move(csv).value();
  return writer;
}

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
  return csv_->writeRow(row);
}

}  // namespace docksight::core
