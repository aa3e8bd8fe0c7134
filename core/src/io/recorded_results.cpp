#include "docksight/io/recorded_results.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "docksight/units.hpp"

namespace docksight::core {

namespace {

constexpr std::array<const char*, 6> kPoseColumns{"x_m", "y_m", "z_m", "roll_deg", "pitch_deg", "yaw_deg"};

}  // namespace

Result<RecordedResults> RecordedResults::fromTable(const CsvTable& table, const std::string& context) {
  const int frame_column = table.columnIndex("frame");
  const int time_column = table.columnIndex("timestamp_s");
  const int state_column = table.columnIndex("state");
  if (frame_column < 0 || time_column < 0 || state_column < 0)
    return Status::error(context + ": a results file needs the columns frame, timestamp_s and state");
  std::array<int, 6> pose_columns{};
  for (std::size_t i = 0; i < kPoseColumns.size(); ++i) {
    pose_columns[i] = table.columnIndex(kPoseColumns[i]);
    if (pose_columns[i] < 0) return Status::error(context + ": no column " + kPoseColumns[i]);
  }
  RecordedResults results;
  results.rows_.reserve(table.rows.size());
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    const std::string where = context + " row " + std::to_string(r + 2);  // the header is line 1
    const auto frame = parseCsvNumber(row[static_cast<std::size_t>(frame_column)]);
    if (!frame || *frame < 0.0 || *frame != std::floor(*frame) || *frame > 1.0e15)
      return Status::error(where + ": frame '" + row[static_cast<std::size_t>(frame_column)] +
                           "' is not a whole number");
    const auto time_s = parseCsvNumber(row[static_cast<std::size_t>(time_column)]);
    if (!time_s) return Status::error(where + ": timestamp_s is not a number");
    RecordedFrameResult result;
    result.frame = static_cast<std::uint64_t>(*frame);
    if (!results.rows_.empty() && result.frame <= results.rows_.back().frame)
      return Status::error(where + ": frame " + std::to_string(result.frame) + " does not follow frame " +
                           std::to_string(results.rows_.back().frame));
    result.timestamp_s = *time_s;
    result.state = row[static_cast<std::size_t>(state_column)];
    std::array<double, 6> values{};
    bool valid = true;
    for (std::size_t i = 0; i < values.size(); ++i) {
      // "nan" (no pose) does not parse: the row simply has no pose.
      const auto value = parseCsvNumber(row[static_cast<std::size_t>(pose_columns[i])]);
      valid = valid && value.has_value();
      values[i] = value.value_or(0.0);
    }
    if (valid) {
      Pose pose;
      pose.position_m = Eigen::Vector3d(values[0], values[1], values[2]);
      pose.roll_rad = degToRad(values[3]);
      pose.pitch_rad = degToRad(values[4]);
      pose.yaw_rad = degToRad(values[5]);
      result.pose = pose;
    }
    results.rows_.push_back(std::move(result));
  }
  return results;
}

Result<RecordedResults> RecordedResults::load(const std::string& path) {
  auto table = readCsv(path);
  if (!table) return table.status();
  return fromTable(table.value(), path);
}

const RecordedFrameResult* RecordedResults::find(std::uint64_t frame) const {
  const auto it = std::lower_bound(rows_.begin(), rows_.end(), frame,
                                   [](const RecordedFrameResult& row, std::uint64_t f) { return row.frame < f; });
  return it != rows_.end() && it->frame == frame ? &*it : nullptr;
}

}  // namespace docksight::core
