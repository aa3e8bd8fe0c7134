#pragma once
// Detect: every detector on the frame (or in the tracker's windows), candidates before fusion.
#include <vector>

#include "docksight/detection.hpp"
#include "docksight/interfaces/led_detector.hpp"
#include "docksight/pipeline/pipeline.hpp"
#include "stage_log.hpp"

namespace docksight::core {

class DetectionStage final {
 public:
  explicit DetectionStage(std::vector<PluginSlot<LedDetector>>& detectors) : detectors_(detectors) {}

  // Each detector's candidates, tagged with its id when it did not say; a detector that fails
  // adds an event and the others go on. Timed as "detect.<id>".
  std::vector<Detection> detect(const DetectorInput& input, StageLog& log);

 private:
  std::vector<PluginSlot<LedDetector>>& detectors_;
};

}  // namespace docksight::core
