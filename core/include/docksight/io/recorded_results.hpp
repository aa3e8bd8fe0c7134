#pragma once
// A recording's results.csv read back for a replay: per frame, the tracker state and the pose
// the run that made the recording reported, to show beside what the replay computes now.
// Only the documented first columns are read (frame, timestamp_s, state, x_m, y_m, z_m,
// roll_deg, pitch_deg, yaw_deg); a row without a pose has "nan" there.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "docksight/io/csv.hpp"
#include "docksight/pose.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

struct RecordedFrameResult final {
  std::uint64_t frame = 0;
  double timestamp_s = 0.0;
  std::string state;          // as written: "Tracking", "Lost", ...
  std::optional<Pose> pose;   // none when the row's pose columns are nan
};

class RecordedResults final {
 public:
  // `table` is a results CSV; `context` (its file name) begins every message. Rows must have
  // whole, strictly increasing frame numbers (the recorder writes them in order).
  static Result<RecordedResults> fromTable(const CsvTable& table, const std::string& context);
  static Result<RecordedResults> load(const std::string& path);

  // The row of `frame`, or null when the recording has none for it.
  const RecordedFrameResult* find(std::uint64_t frame) const;
  const std::vector<RecordedFrameResult>& rows() const { return rows_; }
  std::size_t size() const { return rows_.size(); }

 private:
  std::vector<RecordedFrameResult> rows_;
};

}  // namespace docksight::core
