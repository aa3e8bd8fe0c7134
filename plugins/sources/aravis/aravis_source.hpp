#pragma once
// A GenICam camera through Aravis 0.8. All calls happen on the thread that calls grab()
// (the pipeline's acquisition thread), so no locking is needed around the camera; only the
// device's control-lost signal arrives on Aravis's own thread, and sets an atomic flag.
//
// Camera loss: a camera whose control channel is lost, or that neither delivers a frame within
// timeout_ms nor answers a register read, is disconnected. grab() then returns Disconnected
// promptly (within the longer of timeout_ms and reconnect_interval_ms), reopening the same
// device every reconnect_interval_ms; once it is back, the pixel format, frame rate, packet
// size, exposure and gain in force are applied again and frames resume, their sequence
// numbers carrying on.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <thread>

#include "exposure_timeline.hpp"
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
  int reconnect_interval_ms{};
  int packet_size_bytes{};  // 0: negotiated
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
  core::SourceHealth health() const override { return health_; }
  core::SourceCapabilities capabilities() const override { return capabilities_; }
  core::Status setExposure(double exposure_us) override;
  double exposureUs() const override { return exposure_us_; }
  core::Status setGain(double gain_db) override;
  double gainDb() const override { return gain_db_; }
  core::CameraModel cameraModel() const override { return camera_model_; }

 private:
  using Clock = std::chrono::steady_clock;

  // Opens the device and applies the settings, `exposure_us` and `gain_db`; the image size
  // is returned through width/height.
  core::Status openDevice(double exposure_us, double gain_db, int& width, int& height);
  core::Status negotiatePacketSize();
  core::Status startStream();
  void releaseDevice();  // stream and camera, here and now
  void retireDevice();   // the same for a device that stopped answering, on retiring_
  void waitForRetiredDevice();
  void disconnectControlLost();
  void foldStreamStatistics();  // the stream's counts into earlier_underruns_, before it goes
  core::Status markDisconnected(const std::string& reason);
  core::Status tryReconnect();
  core::Status disconnectedStatus() const;
  bool cameraAnswers(std::string& why);
  void addStreamStatistics();
  static void onControlLost(void* device, void* self);

  AravisSettings settings_;

  ArvCamera* camera_ = nullptr;
  ArvStream* stream_ = nullptr;
  unsigned long control_lost_handler_ = 0;
  std::atomic<bool> control_lost_{false};
  bool opened_ = false;      // open() succeeded and close() was not called
  bool acquiring_ = false;   // start() was called and stop() was not
  bool connected_ = false;   // the device answers (false while reconnecting)
  Clock::time_point next_reconnect_{};
  core::SourceCapabilities capabilities_;
  core::CameraModel camera_model_;
  double exposure_us_ = 0.0;  // applied, or requested while disconnected: applied on reconnection
  ExposureTimeline exposure_timeline_;  // the exposure each delivered frame was taken at
  double gain_db_ = 0.0;
  std::uint64_t frames_ = 0;
  std::string device_id_;
  core::SourceHealth health_;
  // The stream's own counts from the streams before the current one (a reconnection starts a
  // new stream, whose statistics start at zero).
  std::uint64_t earlier_underruns_ = 0;
  // Releases the lost device (Aravis's retries take seconds on a dead link).
  std::thread retiring_;
  std::atomic<bool> retired_done_{true};
};

}  // namespace docksight::plugins::aravis
