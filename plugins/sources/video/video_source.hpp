#pragma once
// Plays a video file or a folder of PNG/TIFF frames as a frame source. Neither stores the
// exposure or gain a frame was taken with: frames say so (Frame::exposure_known false) and the
// source offers no exposure control.
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "docksight/interfaces/frame_source.hpp"
#include "docksight/parameter_binding.hpp"
#include "frame_reader.hpp"
#include "pixel_conversion.hpp"

namespace docksight::plugins::video {

// Each member is a parameter of metadata.json.
struct VideoSettings final {
  std::string path;
  std::string pixel_format;
  double frame_rate_hz{};
  bool real_time{};
  bool loop{};
  std::size_t start_frame{};
  std::string camera_model;
  double horizontal_fov_deg{};
};

const core::ParameterBinder<VideoSettings>& videoParameterBinder();

class VideoSource final : public core::FrameSource {
 public:
  VideoSource();

  core::Status configure(const core::ParameterSet& parameters) override;
  core::Status open() override;
  core::Status start() override;
  core::Status stop() override;
  void close() override;
  core::Result<core::FramePtr> grab() override;
  core::SourceCapabilities capabilities() const override;
  core::Status setExposure(double exposure_us) override;
  double exposureUs() const override;
  core::Status setGain(double gain_db) override;
  double gainDb() const override;
  core::CameraModel cameraModel() const override { return camera_model_; }

 private:
  core::Status openReader();
  core::Status skipToStartFrame();
  core::Status buildCameraModel(const cv::Mat& first_image);
  // The next decoded frame in play order, starting again at the first when looping.
  core::Result<DecodedFrame> nextDecoded();
  void pace(double timestamp_s);

  VideoSettings settings_;
  PixelChoice pixel_choice_ = PixelChoice::Keep;
  std::unique_ptr<FrameReader> reader_;
  core::CameraModel camera_model_;
  // The first frame, decoded and converted at open() to learn the frame size and type.
  std::optional<DecodedFrame> first_;
  bool running_ = false;
  std::uint64_t next_sequence_ = 0;
  // Added to the input's times after each loop so that timestamps keep increasing.
  double loop_offset_s_ = 0.0;
  std::optional<double> last_timestamp_s_;
  std::optional<std::chrono::steady_clock::time_point> last_due_;
};

}  // namespace docksight::plugins::video
