#pragma once
// Identify: which candidate detection is which LED of the UUV model. An identifier plugin when
// the configuration names one, else the interim layout rule (docksight/pose/led_assignment.hpp).
#include <cstddef>
#include <optional>
#include <vector>

#include "docksight/camera_model.hpp"
#include "docksight/frame_result.hpp"
#include "docksight/interfaces/led_identifier.hpp"
#include "docksight/pipeline/pipeline.hpp"
#include "docksight/uuv_model.hpp"
#include "stage_log.hpp"

namespace docksight::core {

struct IdentificationInput final {
  // What an identifier plugin sees (the stage adds the models); prior_pose: the previous pose,
  // none for a single frame.
  IdentifierInput seen;
  std::vector<std::size_t> candidates;  // detections that may be LEDs
  // With one or two candidates no layout can be fitted; while tracking a closing UUV the
  // largest is taken for the model's homing LED, worth its direction alone. A lone blob in a
  // single frame may be anything.
  bool guess_homing_led = false;
};

class IdentificationStage final {
 public:
  IdentificationStage(PluginSlot<LedIdentifier>& identifier, const UuvModel& uuv, const CameraModel& camera)
      : identifier_(identifier), uuv_(uuv), camera_(camera) {}

  // Timed as "identify" when there are candidates.
  std::vector<LedIdentity> identify(const IdentificationInput& input, StageLog& log);
  // Forget the sequence history.
  void reset();

 private:
  std::vector<LedIdentity> byLayoutRule(const IdentificationInput& input, StageLog& log) const;

  PluginSlot<LedIdentifier>& identifier_;
  const UuvModel& uuv_;
  const CameraModel& camera_;
};

}  // namespace docksight::core
