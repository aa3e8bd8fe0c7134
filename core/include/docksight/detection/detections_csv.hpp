#pragma once
// --detections-out FILE.csv: one row per fused detection per frame, for inspecting, labelling
// and comparing detections outside DockSight. Columns:
//   frame, x_px, y_px, area_px, peak, certainty, detectors, led_id
// `detectors` joins detector ids with '+'; `led_id` is empty when the detection is not
// identified.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "docksight/detection.hpp"
#include "docksight/frame_result.hpp"
#include "docksight/io/csv.hpp"
#include "docksight/status.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

class DetectionsCsvWriter final {
 public:
  static std::vector<std::string> columnNames();
  static Result<std::unique_ptr<DetectionsCsvWriter>> create(const std::string& path,
                                                             OutputMode mode = OutputMode::WholeAtEnd);

  // The fused detections of `result`; led ids from its identities looked up in `uuv`.
  Status write(const FrameResult& result, const UuvModel& uuv);
  // `led_ids` is parallel to `detections` or empty.
  Status write(std::uint64_t frame, const std::vector<Detection>& detections,
               const std::vector<std::string>& led_ids);
  Status flush();
  std::uint64_t bytesFlushed() const { return csv_->bytesFlushed(); }
  // The file appears, whole, at its name (see CsvWriter).
  Status finish();

 private:
  explicit DetectionsCsvWriter(std::unique_ptr<CsvWriter> csv) : csv_(std::move(csv)) {}
  std::unique_ptr<CsvWriter> csv_;
};

}  // namespace docksight::core
