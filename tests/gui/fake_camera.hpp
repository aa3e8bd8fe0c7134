#pragma once
// A live FrameSource for the console's tests: 320 x 240 mono8 frames of a noisy dark background
// with bright round spots at fixed places, paced at a frame rate, exposure and gain under
// control and recorded so a test can see what reached the camera.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "docksight/interfaces/frame_source.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/pipeline/pipeline.hpp"
#include "docksight/plugin_registry.hpp"
#include "shipped_configuration.hpp"

namespace docksight::tests {

class FakeCamera final : public core::FrameSource {
 public:
  struct Log {
    std::mutex mutex;
    std::vector<double> exposures_us;
    std::vector<double> gains_db;
    int grabs = 0;
    // The grab with this number (0: the first) times out, or fails for good; -1: none does.
    int time_out_at = -1;
    int time_outs = 1;  // consecutive attempts from time_out_at that time out
    int fail_at = -1;
  };

  FakeCamera(std::shared_ptr<Log> log, std::vector<cv::Point> spots, double frame_rate_hz)
      : log_(std::move(log)), spots_(std::move(spots)), period_(1.0 / frame_rate_hz) {}

  core::Status configure(const core::ParameterSet&) override { return core::Status::ok(); }
  core::Status open() override { return core::Status::ok(); }
  core::Status start() override {
    next_ = std::chrono::steady_clock::now();
    return core::Status::ok();
  }
  core::Status stop() override { return core::Status::ok(); }
  void close() override {}

  core::Result<core::FramePtr> grab() override {
    next_ += std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(period_));
    std::this_thread::sleep_until(next_);
    {
      std::lock_guard lock(log_->mutex);
      const int attempt = attempts_++;
      if (log_->time_out_at >= 0 && attempt >= log_->time_out_at && attempt < log_->time_out_at + log_->time_outs)
        return core::Status::timeout("fake camera: no frame in time");
      if (attempt == log_->fail_at) return core::Status::error("fake camera: the cable was pulled");
    }
    auto frame = std::make_shared<core::Frame>();
    frame->image = cv::Mat(kHeight, kWidth, CV_8UC1);
    cv::randu(frame->image, cv::Scalar(5), cv::Scalar(25));
    for (const auto& spot : spots_) {
      // A peaked spot, so the percentile threshold falls inside it.
      for (int r = 7; r >= 1; --r) cv::circle(frame->image, spot, r, cv::Scalar(255 - 12 * r), cv::FILLED);
    }
    frame->sequence = sequence_++;
    frame->timestamp_ns = static_cast<std::int64_t>(frame->sequence * period_ * 1e9);
    frame->exposure_us = exposure_us_;
    frame->gain_db = gain_db_;
    frame->camera_id = "fake";
    {
      std::lock_guard lock(log_->mutex);
      ++log_->grabs;
    }
    return core::FramePtr(std::move(frame));
  }

  core::SourceCapabilities capabilities() const override {
    core::SourceCapabilities c;
    c.live = true;
    c.exposure_control = true;
    c.gain_control = true;
    c.exposure_min_us = 10.0;
    c.exposure_max_us = 1.0e6;
    c.gain_min_db = 0.0;
    c.gain_max_db = 24.0;
    c.frame_rate_hz = 1.0 / period_;
    return c;
  }
  core::Status setExposure(double exposure_us) override {
    exposure_us_ = exposure_us;
    std::lock_guard lock(log_->mutex);
    log_->exposures_us.push_back(exposure_us);
    return core::Status::ok();
  }
  double exposureUs() const override { return exposure_us_; }
  core::Status setGain(double gain_db) override {
    gain_db_ = gain_db;
    std::lock_guard lock(log_->mutex);
    log_->gains_db.push_back(gain_db);
    return core::Status::ok();
  }
  double gainDb() const override { return gain_db_; }
  core::CameraModel cameraModel() const override { return core::CameraModel(kWidth, kHeight, 160.0, 120.0, 400.0, 400.0); }

  static constexpr int kWidth = 320;
  static constexpr int kHeight = 240;

 private:
  std::shared_ptr<Log> log_;
  int attempts_ = 0;
  std::vector<cv::Point> spots_;
  double period_ = 0.04;
  std::chrono::steady_clock::time_point next_;
  std::uint64_t sequence_ = 0;
  double exposure_us_ = 5000.0;
  double gain_db_ = 0.0;
};

// A pipeline on `camera` (a fake source named "fake") with the real threshold and gradient
// detector plugins (from the build's plugin directory) and no solver.
inline core::Result<std::unique_ptr<core::Pipeline>> detectorPipeline(core::PluginRegistry& registry,
                                                                     std::unique_ptr<core::FrameSource> camera) {
  core::PipelineComponents components;
  components.camera = camera->cameraModel();
  components.source = {"fake", std::move(camera), {}};
  for (const std::string id : {"threshold", "gradient"}) {
    auto detector = registry.createDetector(id);
    if (!detector) return detector.status();
    const auto* info = registry.find(core::PluginKind::Detector, id);
    components.detectors.push_back({id, std::move(detector).value(), info->schema});
  }
  auto uuv = core::loadUuvModel(std::string(DOCKSIGHT_RESOURCE_DIR) + "/models/iver2-5led.json");
  if (!uuv) return uuv.status();
  components.uuv = uuv.value();
  core::Configuration configuration = fixtures::shippedConfiguration();
  configuration.source = "fake";
  configuration.solver.clear();
  return core::Pipeline::fromComponents(std::move(components), configuration);
}

// The detector pipeline on the fake camera.
inline core::Result<std::unique_ptr<core::Pipeline>> fakeCameraPipeline(core::PluginRegistry& registry,
                                                                       std::shared_ptr<FakeCamera::Log> log,
                                                                       std::vector<cv::Point> spots,
                                                                       double frame_rate_hz) {
  return detectorPipeline(registry, std::make_unique<FakeCamera>(std::move(log), std::move(spots), frame_rate_hz));
}

}  // namespace docksight::tests
