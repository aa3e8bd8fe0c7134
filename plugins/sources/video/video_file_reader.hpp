#pragma once
// Frames of a video file, decoded by OpenCV's FFmpeg backend (chosen explicitly so that a file
// plays the same wherever DockSight runs, whatever other backends OpenCV was built with).
#include <memory>
#include <optional>
#include <string>

#include <opencv2/videoio.hpp>

#include "frame_reader.hpp"

namespace docksight::plugins::video {

class VideoFileReader final : public FrameReader {
 public:
  // fallback_rate_hz times the frames when the file states neither timestamps nor a rate.
  static core::Result<std::unique_ptr<VideoFileReader>> open(const std::string& path, double fallback_rate_hz);

  core::Result<DecodedFrame> read() override;
  core::Status skip() override;
  core::Status rewind() override;
  double frameRateHz() const override { return rate_hz_; }

 private:
  VideoFileReader(std::string path, double rate_hz) : path_(std::move(path)), rate_hz_(rate_hz) {}
  core::Status openCapture();
  // The frame's time: the container's, unless it states none or goes backwards (then the
  // frame index over the rate).
  double timeOf(std::size_t index);

  std::string path_;
  double rate_hz_;
  cv::VideoCapture capture_;
  std::size_t next_index_ = 0;
  std::optional<double> last_time_s_;
};

}  // namespace docksight::plugins::video
