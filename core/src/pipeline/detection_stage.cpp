#include "detection_stage.hpp"

namespace docksight::core {

std::vector<Detection> DetectionStage::detect(const DetectorInput& input, StageLog& log) {
  std::vector<Detection> candidates;
  for (auto& detector : detectors_) {
    auto timer = log.time("detect." + detector.id);
    auto found = detector.instance->detect(input);
    if (!found) {
      log.event("detector " + detector.id + ": " + found.error());
      continue;
    }
    for (auto& candidate : found.value()) {
      if (candidate.detectors.empty()) candidate.detectors.push_back(detector.id);
      candidates.push_back(std::move(candidate));
    }
  }
  return candidates;
}

}  // namespace docksight::core
