#pragma once
// A GenICam camera through Aravis 0.8. All calls happen on the thread that calls grab()
// (the pipeline's acquisition thread), so no locking is needed around the camera.
#include <cstdint>
#include <optional>
#include <string>

#include "docksight/interfaces/frame_source.hpp"
#include "docksight/parameter_binding.hpp"

typedef struct _ArvCamera ArvCamera;
typedef struct _ArvStream ArvStream;

namespace docksight::plugins::aravis {

// Each member is a parameter of metadata.json.
struct AravisSettings final {
  std::string device;
  std::string pixel_format;
  double frame_rate_hz{};
  double exposure_us{};  // at start
  double gain_db{};      // at start
  int timeout_ms{};
  int buffers{};
  std::string camera_model;
  double horizontal_fov_deg{};
};

const core::ParameterBinder<AravisSettings>& aravisParameterBinder();

class AravisSource final : public core::FrameSource {
 public:
  AravisSource();
  ~AravisSource() override;
  AravisSource(const AravisSource&) = delete;
  AravisSource& operator=(const AravisSource&) = delete;

  core::Status configure(const core::ParameterSet& parameters) override;
  core::Status open() override;
  core::Status start() override;
  core::Status stop() override;
  void close() override;
  core::Result<core::FramePtr> grab() override;
  core::SourceCapabilities capabilities() const override { return capabilities_; }
  core::Status setExposure(double exposure_us) override;
  double exposureUs() const override { return exposure_us_; }
  core::Status setGain(double gain_db) override;
  double gainDb() const override { return gain_db_; }
  core::CameraModel cameraModel() const override { return camera_model_; }

 private:
  AravisSettings settings_;

  ArvCamera* camera_ = nullptr;
  ArvStream* stream_ = nullptr;
  bool acquiring_ = false;
  core::SourceCapabilities capabilities_;
  core::CameraModel camera_model_;
  double exposure_us_ = 0.0;
  double gain_db_ = 0.0;
  std::uint64_t frames_ = 0;
  std::string device_id_;
};

}  // namespace docksight::plugins::aravis
