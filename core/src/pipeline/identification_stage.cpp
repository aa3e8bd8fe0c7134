#include "identification_stage.hpp"

#include "docksight/pose/led_assignment.hpp"

namespace docksight::core {

std::vector<LedIdentity> IdentificationStage::identify(const IdentificationInput& input, StageLog& log) {
  if (input.candidates.empty()) return {};
  auto timer = log.time("identify");
  if (!identifier_) return byLayoutRule(input, log);
  IdentifierInput plugin_input = input.seen;
  plugin_input.uuv = &uuv_;
  plugin_input.camera = &camera_;
  auto identities = identifier_.instance->identify(plugin_input);
  if (!identities) {
    log.event("identifier " + identifier_.id + ": " + identities.error());
    return {};
  }
  return identities.value();
}

void IdentificationStage::reset() {
  if (identifier_) identifier_.instance->reset();
}

std::vector<LedIdentity> IdentificationStage::byLayoutRule(const IdentificationInput& input, StageLog& log) const {
  const std::vector<Detection>& detections = *input.seen.detections;
  std::vector<Detection> chosen;
  chosen.reserve(input.candidates.size());
  for (std::size_t index : input.candidates) chosen.push_back(detections[index]);
  auto assigned = assignLedsByLayout(chosen, uuv_, camera_, {}, input.seen.prior_pose);
  if (!assigned) {
    log.event("LED assignment: " + assigned.error());
    return {};
  }
  std::vector<LedIdentity> identities;
  for (const auto& c : assigned.value()) {
    for (std::size_t i = 0; i < chosen.size(); ++i) {
      if (chosen[i].centroid_px.x == c.pixel.x() && chosen[i].centroid_px.y == c.pixel.y()) {
        identities.push_back({input.candidates[i], c.led_index, 1.0});
        break;
      }
    }
  }
  if (identities.empty() && input.guess_homing_led && chosen.size() < 3) {
    std::size_t largest = 0;
    for (std::size_t i = 1; i < chosen.size(); ++i)
      if (chosen[i].area_px > chosen[largest].area_px) largest = i;
    identities.push_back({input.candidates[largest], uuv_.homingLedIndex(), 0.5});
  }
  return identities;
}

}  // namespace docksight::core
