#pragma once
// Identify: which candidate detection is which LED of the UUV model, by the identifier plugin
// the configuration names; without one, nothing is identified (and no pose solved).
#include <cstddef>
#include <vector>

#include "docksight/camera_model.hpp"
#include "docksight/frame_result.hpp"
#include "docksight/interfaces/led_identifier.hpp"
#include "docksight/pipeline/pipeline.hpp"
#include "docksight/uuv_model.hpp"
#include "stage_log.hpp"

namespace docksight::core {

class IdentificationStage final {
 public:
  IdentificationStage(PluginSlot<LedIdentifier>& identifier, const UuvModel& uuv, const CameraModel& camera)
      : identifier_(identifier), uuv_(uuv), camera_(camera) {}

  // Runs on every frame, with or without candidates (a decoder needs an LED's off frames).
  // `input`'s models are filled in here. Timed as "identify".
  std::vector<LedIdentity> identify(IdentifierInput input, StageLog& log);
  // Forget the sequence history.
  void reset();

 private:
  PluginSlot<LedIdentifier>& identifier_;
  const UuvModel& uuv_;
  const CameraModel& camera_;
};

}  // namespace docksight::core
