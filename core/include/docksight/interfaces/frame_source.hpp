#pragma once
// A source of frames: a camera, a file, a sequence directory or the simulator.
// Lifecycle: configure -> open -> start -> grab... -> stop -> close; each step can fail with a
// message. grab() blocks until the next frame (a live source paces itself, a file does not).
#include <memory>
#include <optional>
#include <string>

#include <QtPlugin>

#include "docksight/camera_model.hpp"
#include "docksight/frame.hpp"
#include "docksight/interfaces/plugin_context.hpp"
#include "docksight/parameters.hpp"
#include "docksight/source_health.hpp"
#include "docksight/status.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

struct SourceCapabilities final {
  bool live = false;               // frames come at the camera's pace; a recording does not
  bool exposure_control = false;   // setExposure acts on later frames
  bool gain_control = false;
  bool ground_truth = false;       // frames carry GroundTruth
  double exposure_min_us = 1.0;
  double exposure_max_us = 1.0e6;
  double gain_min_db = 0.0;
  double gain_max_db = 0.0;
  double frame_rate_hz = 0.0;      // 0 when unknown
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;

  // Parameters from the plugin's schema, already validated by the host. Before open() all
  // are accepted; once open, a source may refuse the ones it cannot change live.
  virtual Status configure(const ParameterSet& parameters) = 0;
  virtual Status open() = 0;
  virtual Status start() = 0;
  virtual Status stop() = 0;
  virtual void close() = 0;

  // The next frame; Status EndOfStream at the end of a recording, Timeout when a live source
  // delivered nothing in time, Disconnected when its device stopped answering (a source that
  // reconnects by itself then keeps returning Disconnected, promptly, until it is back).
  virtual Result<FramePtr> grab() = 0;
  // Read on the thread that calls grab(), after it. Sources that keep no health need not
  // override it.
  virtual SourceHealth health() const { return {}; }

  virtual SourceCapabilities capabilities() const = 0;
  // Requests exposure/gain for later frames; the applied value (cameras quantise) is read
  // back with exposureUs()/gainDb() and stamped on each frame.
  virtual Status setExposure(double exposure_us) = 0;
  virtual double exposureUs() const = 0;
  virtual Status setGain(double gain_db) = 0;
  virtual double gainDb() const = 0;

  virtual CameraModel cameraModel() const = 0;
  // The UUV the source knows of (simulator, sequence directory), if any.
  virtual std::optional<UuvModel> uuvModel() const { return std::nullopt; }
};

class FrameSourceFactory {
 public:
  virtual ~FrameSourceFactory() = default;
  virtual std::unique_ptr<FrameSource> createSource(const PluginContext& context) = 0;
};

}  // namespace docksight::core

#define DOCKSIGHT_FRAME_SOURCE_IID "org.docksight.FrameSource/1"
Q_DECLARE_INTERFACE(docksight::core::FrameSourceFactory, DOCKSIGHT_FRAME_SOURCE_IID)
