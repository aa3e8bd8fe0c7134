#include "identification_stage.hpp"

namespace docksight::core {

std::vector<LedIdentity> IdentificationStage::identify(IdentifierInput input, StageLog& log) {
  if (!identifier_) return {};
  auto timer = log.time("identify");
  input.uuv = &uuv_;
  input.camera = &camera_;
  auto identities = identifier_.instance->identify(input);
  if (!identities) {
    log.event("identifier " + identifier_.id + ": " + identities.error());
    return {};
  }
  // What a plugin returns is checked before the solver trusts it: each detection and each LED
  // named once, every index in range.
  std::vector<LedIdentity> checked;
  std::vector<bool> detection_named(input.detections->size(), false);
  std::vector<bool> led_named(uuv_.leds.size(), false);
  for (const auto& identity : identities.value()) {
    if (identity.detection_index >= detection_named.size() || identity.led_index >= led_named.size() ||
        detection_named[identity.detection_index] || led_named[identity.led_index]) {
      log.event("identifier " + identifier_.id + ": an identity names a detection or LED that does not exist or "
                "is named twice; dropped");
      continue;
    }
    detection_named[identity.detection_index] = true;
    led_named[identity.led_index] = true;
    checked.push_back(identity);
  }
  return checked;
}

void IdentificationStage::reset() {
  if (identifier_) identifier_.instance->reset();
}

}  // namespace docksight::core
