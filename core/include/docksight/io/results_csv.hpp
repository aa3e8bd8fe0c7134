#pragma once
// The results CSV, one row per frame. The first columns are the documented interface
// (frame, timestamp_s, state, n_leds, x_m, y_m, z_m, range_m, bearing_deg, elevation_deg,
// roll_deg, pitch_deg, yaw_deg, exposure_us); more follow and new ones are only ever appended.
// Values a frame does not have (no pose) are written as "nan".
#include <memory>
#include <string>
#include <vector>

#include "docksight/frame_result.hpp"
#include "docksight/io/csv.hpp"
#include "docksight/status.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

class ResultsCsvWriter final {
 public:
  // `uuv` names the per-LED columns.
  static Result<std::unique_ptr<ResultsCsvWriter>> create(const std::string& path, const UuvModel& uuv,
                                                          OutputMode mode = OutputMode::WholeAtEnd);
  Status write(const FrameResult& result);
  Status flush() { return csv_->flush(); }
  std::uint64_t bytesFlushed() const { return csv_->bytesFlushed(); }
  // The file appears, whole, at its name (see CsvWriter).
  Status finish() { return csv_->finish(); }
  static std::vector<std::string> columns(const UuvModel& uuv);

 private:
  ResultsCsvWriter() = default;
  std::unique_ptr<CsvWriter> csv_;
  std::size_t led_count_ = 0;
};

}  // namespace docksight::core
