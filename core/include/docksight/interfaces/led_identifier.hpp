#pragma once
// Decides which detection is which LED of the UUV model.
#include <memory>
#include <optional>
#include <vector>

#include <QtPlugin>

#include "docksight/camera_model.hpp"
#include "docksight/detection.hpp"
#include "docksight/detection/blob_colour.hpp"
#include "docksight/frame.hpp"
#include "docksight/frame_result.hpp"
#include "docksight/interfaces/plugin_context.hpp"
#include "docksight/parameters.hpp"
#include "docksight/pose.hpp"
#include "docksight/status.hpp"
#include "docksight/track.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

struct IdentifierInput final {
  const Frame* frame = nullptr;
  const std::vector<Detection>* detections = nullptr;  // the frame's fused detections, best first
  // The detections that may be LEDs, best first: the tracker's confirmed LEDs seen this frame
  // while tracking, the certain ones for a frame on its own. Empty on frames with none: an
  // identifier is called on every frame, so that a decoder sees an LED's off frames too.
  std::vector<std::size_t> candidates;
  const std::vector<Track>* tracks = nullptr;          // confirmed tracks point into detections
  // Every track the tracker follows this frame, confirmed or tentative, seen (detection_index
  // into detections) or missed (-1), in every tracker state: a decoder builds each LED's on/off
  // and brightness history from these, from its first sighting on. Null when no tracker runs.
  const std::vector<Track>* followed_tracks = nullptr;
  // On colour frames, per detection (same indices) its colour, measured for the candidates and
  // the followed tracks' detections (empty elsewhere); an empty vector on mono frames.
  std::vector<std::optional<BlobColour>> colours;
  const UuvModel* uuv = nullptr;
  const CameraModel* camera = nullptr;
  std::optional<Pose> prior_pose;                      // previous or predicted pose
  // The frames follow one another (the tracker runs); false for a frame identified on its own,
  // or for a trial fit of some detections (the tracker's model fit in Acquiring): such a call
  // must leave the identifier's sequence history as it was.
  bool sequence = true;
};

class LedIdentifier {
 public:
  virtual ~LedIdentifier() = default;
  virtual Status setParameters(const ParameterSet& parameters) = 0;
  // Which candidates are which model LEDs, each with how it was decided (LedIdentity::method),
  // its confidence and whether another assignment fits as well.
  virtual Result<std::vector<LedIdentity>> identify(const IdentifierInput& input) = 0;
  // Forget the sequence history (after Lost, or when the source changes).
  virtual void reset() = 0;
};

class LedIdentifierFactory {
 public:
  virtual ~LedIdentifierFactory() = default;
  virtual std::unique_ptr<LedIdentifier> createIdentifier(const PluginContext& context) = 0;
};

}  // namespace docksight::core

#define DOCKSIGHT_LED_IDENTIFIER_IID "org.docksight.LedIdentifier/2"
Q_DECLARE_INTERFACE(docksight::core::LedIdentifierFactory, DOCKSIGHT_LED_IDENTIFIER_IID)
