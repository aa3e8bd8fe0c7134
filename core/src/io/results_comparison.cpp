#include "docksight/io/results_comparison.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace docksight::core {

namespace {

// Frame number -> row index; every row needs a whole, unique frame number.
Result<std::map<std::uint64_t, std::size_t>> rowsByFrame(const CsvTable& table, const std::string& name) {
  const int column = table.columnIndex("frame");
  if (column < 0) return Status::error(name + ": no 'frame' column; not a results CSV");
  std::map<std::uint64_t, std::size_t> rows;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto value = parseCsvNumber(table.rows[r][static_cast<std::size_t>(column)]);
    if (!value || *value < 0.0 || std::floor(*value) != *value || *value > 1.0e15)
      return Status::error(name + ": row " + std::to_string(r + 1) + ": 'frame' is not a whole number");
    if (!rows.emplace(static_cast<std::uint64_t>(*value), r).second)
      return Status::error(name + ": frame " + shortNumber(*value) + " has two rows");
  }
  return rows;
}

// Both "nan", or both numbers within `tolerance`, or the same text.
bool sameValue(const std::string& a, const std::string& b, double tolerance, std::optional<double>& abs_difference) {
  abs_difference.reset();
  if (a == b) return true;
  const auto x = parseCsvNumber(a);
  const auto y = parseCsvNumber(b);
  if (x && y) {
    abs_difference = std::fabs(*x - *y);
    return *abs_difference <= tolerance;
  }
  return false;
}

double wrappedDegrees(double difference_deg) {
  double wrapped = std::fmod(difference_deg + 180.0, 360.0);
  if (wrapped < 0.0) wrapped += 360.0;
  return std::fabs(wrapped - 180.0);
}

struct PoseColumns final {
  int x = -1, y = -1, z = -1, roll = -1, pitch = -1, yaw = -1;
  static std::optional<PoseColumns> of(const CsvTable& table) {
    PoseColumns c{table.columnIndex("x_m"),      table.columnIndex("y_m"),        table.columnIndex("z_m"),
                  table.columnIndex("roll_deg"), table.columnIndex("pitch_deg"), table.columnIndex("yaw_deg")};
    for (int index : {c.x, c.y, c.z, c.roll, c.pitch, c.yaw})
      if (index < 0) return std::nullopt;
    return c;
  }
  // The row's pose, when every one of its fields is a number.
  std::optional<std::array<double, 6>> poseOf(const std::vector<std::string>& row) const {
    std::array<double, 6> pose{};
    const int columns[6] = {x, y, z, roll, pitch, yaw};
    for (int i = 0; i < 6; ++i) {
      const auto value = parseCsvNumber(row[static_cast<std::size_t>(columns[i])]);
      if (!value) return std::nullopt;
      pose[static_cast<std::size_t>(i)] = *value;
    }
    return pose;
  }
};

}  // namespace

bool ResultsComparison::identical() const {
  return frames_only_in_a.empty() && frames_only_in_b.empty() && columns_only_in_a.empty() &&
         columns_only_in_b.empty() && differing_columns.empty();
}

Result<ResultsComparison> compareResults(const CsvTable& a, const CsvTable& b, const ComparisonOptions& options,
                                         const std::string& name_a, const std::string& name_b) {
  if (!(options.tolerance >= 0.0)) return Status::error("the comparison tolerance must be 0 or more");
  auto rows_a = rowsByFrame(a, name_a);
  if (!rows_a) return rows_a.status();
  auto rows_b = rowsByFrame(b, name_b);
  if (!rows_b) return rows_b.status();

  ResultsComparison comparison;
  comparison.frames_a = a.rows.size();
  comparison.frames_b = b.rows.size();
  std::vector<std::pair<std::size_t, std::size_t>> common;  // row in a, row in b, by frame
  std::vector<std::uint64_t> common_frames;
  for (const auto& [frame, row] : rows_a.value()) {
    const auto it = rows_b->find(frame);
    if (it == rows_b->end()) {
      comparison.frames_only_in_a.push_back(frame);
    } else {
      common.emplace_back(row, it->second);
      common_frames.push_back(frame);
    }
  }
  for (const auto& [frame, row] : rows_b.value())
    if (!rows_a->count(frame)) comparison.frames_only_in_b.push_back(frame);
  comparison.frames_common = common.size();

  const auto ignored = [&options](const std::string& column) {
    return std::find(options.ignored_columns.begin(), options.ignored_columns.end(), column) !=
           options.ignored_columns.end();
  };
  for (std::size_t i = 0; i < a.columns.size(); ++i) {
    const std::string& column = a.columns[i];
    if (ignored(column)) continue;
    const int j = b.columnIndex(column);
    if (j < 0) {
      comparison.columns_only_in_a.push_back(column);
      continue;
    }
    ++comparison.columns_compared;
    ColumnDifference difference{column, 0, std::nullopt, 0};
    for (std::size_t k = 0; k < common.size(); ++k) {
      const std::string& value_a = a.rows[common[k].first][i];
      const std::string& value_b = b.rows[common[k].second][static_cast<std::size_t>(j)];
      std::optional<double> abs_difference;
      if (sameValue(value_a, value_b, options.tolerance, abs_difference)) continue;
      if (difference.rows_differing++ == 0) difference.first_frame = common_frames[k];
      if (abs_difference)
        difference.max_abs_difference = std::max(difference.max_abs_difference.value_or(0.0), *abs_difference);
    }
    if (difference.rows_differing > 0) comparison.differing_columns.push_back(std::move(difference));
  }
  for (const std::string& column : b.columns)
    if (!ignored(column) && a.columnIndex(column) < 0) comparison.columns_only_in_b.push_back(column);

  const int state_a = a.columnIndex("state");
  const int state_b = b.columnIndex("state");
  if (state_a >= 0 && state_b >= 0)
    for (std::size_t k = 0; k < common.size(); ++k) {
      const std::string& sa = a.rows[common[k].first][static_cast<std::size_t>(state_a)];
      const std::string& sb = b.rows[common[k].second][static_cast<std::size_t>(state_b)];
      if (sa != sb) comparison.state_disagreements.push_back({common_frames[k], sa, sb});
    }

  const auto pose_a = PoseColumns::of(a);
  const auto pose_b = PoseColumns::of(b);
  if (pose_a && pose_b) {
    PoseDifference pose;
    double sum_m = 0.0;
    for (std::size_t k = 0; k < common.size(); ++k) {
      const auto pa = pose_a->poseOf(a.rows[common[k].first]);
      const auto pb = pose_b->poseOf(b.rows[common[k].second]);
      if (pa && !pb) ++pose.frames_valid_only_in_a;
      if (pb && !pa) ++pose.frames_valid_only_in_b;
      if (!pa || !pb) continue;
      ++pose.frames_both_valid;
      const double dx = (*pa)[0] - (*pb)[0], dy = (*pa)[1] - (*pb)[1], dz = (*pa)[2] - (*pb)[2];
      const double distance_m = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double range_m = std::sqrt((*pa)[0] * (*pa)[0] + (*pa)[1] * (*pa)[1] + (*pa)[2] * (*pa)[2]);
      sum_m += distance_m;
      if (distance_m > pose.max_position_m || pose.frames_both_valid == 1) {
        pose.max_position_m = distance_m;
        pose.max_position_frame = common_frames[k];
      }
      if (range_m > 0.0) pose.max_position_pct_range = std::max(pose.max_position_pct_range, 100.0 * distance_m / range_m);
      for (std::size_t angle = 3; angle < 6; ++angle)
        pose.max_attitude_deg = std::max(pose.max_attitude_deg, wrappedDegrees((*pa)[angle] - (*pb)[angle]));
    }
    if (pose.frames_both_valid > 0) pose.mean_position_m = sum_m / static_cast<double>(pose.frames_both_valid);
    comparison.pose = pose;
  }
  return comparison;
}

}  // namespace docksight::core
