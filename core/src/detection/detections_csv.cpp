#include "docksight/detection/detections_csv.hpp"

namespace docksight::core {

std::vector<std::string> DetectionsCsvWriter::columnNames() {
  return {"frame", "x_px", "y_px", "area_px", "peak", "certainty", "detectors", "led_id"};
}

Result<std::unique_ptr<DetectionsCsvWriter>> DetectionsCsvWriter::create(const std::string& path, OutputMode mode) {
  auto csv = CsvWriter::create(path, columnNames(), mode);
  if (!csv) return Status::error("detections CSV: " + csv.error());
  return std::unique_ptr<DetectionsCsvWriter>(new DetectionsCsvWriter(std::move(csv.value())));
}

Status DetectionsCsvWriter::write(const FrameResult& result, const UuvModel& uuv) {
  std::vector<std::string> led_ids(result.detections.size());
  for (const LedIdentity& identity : result.identities) {
    if (identity.detection_index < led_ids.size() && identity.led_index < uuv.leds.size()) {
      led_ids[identity.detection_index] = uuv.leds[identity.led_index].id;
    }
  }
  return write(result.sequence, result.detections, led_ids);
}

Status DetectionsCsvWriter::write(std::uint64_t frame, const std::vector<Detection>& detections,
                                  const std::vector<std::string>& led_ids) {
  if (!led_ids.empty() && led_ids.size() != detections.size()) {
    return Status::error("detections CSV: " + std::to_string(led_ids.size()) + " LED ids for " +
                         std::to_string(detections.size()) + " detections");
  }
  for (std::size_t i = 0; i < detections.size(); ++i) {
    const Detection& detection = detections[i];
    std::string detectors;
    for (const std::string& id : detection.detectors) {
      if (!detectors.empty()) detectors += '+';
      detectors += id;
    }
    Status status = csv_->writeRow({std::to_string(frame), formatNumber(detection.centroid_px.x, 3),
                                    formatNumber(detection.centroid_px.y, 3),
                                    formatNumber(detection.area_px, 0),
                                    formatNumber(detection.peak_intensity, 0),
                                    formatNumber(detection.certainty, 4), detectors,
                                    led_ids.empty() ? std::string{} : led_ids[i]});
    if (!status) return Status::error("detections CSV: " + status.message());
  }
  return Status::ok();
}

Status DetectionsCsvWriter::flush() { return csv_->flush(); }

Status DetectionsCsvWriter::finish() { return csv_->finish(); }

}  // namespace docksight::core
