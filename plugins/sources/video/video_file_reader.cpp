#include "video_file_reader.hpp"

#include <cmath>

#include <opencv2/core.hpp>

namespace docksight::plugins::video {

using core::Status;

namespace {

// Beyond this a stated rate is taken for garbage in the container rather than a camera's.
constexpr double kMaxPlausibleRateHz = 100000.0;

}  // namespace

core::Result<std::unique_ptr<VideoFileReader>> VideoFileReader::open(const std::string& path, double fallback_rate_hz) {
  std::unique_ptr<VideoFileReader> reader(new VideoFileReader(path, fallback_rate_hz));
  if (auto s = reader->openCapture(); !s) return s;
  const double stated_hz = reader->capture_.get(cv::CAP_PROP_FPS);
  if (std::isfinite(stated_hz) && stated_hz > 0.0 && stated_hz <= kMaxPlausibleRateHz) reader->rate_hz_ = stated_hz;
  return reader;
}

Status VideoFileReader::openCapture() {
  capture_.release();
  next_index_ = 0;
  last_time_s_.reset();
  try {
    if (!capture_.open(path_, cv::CAP_FFMPEG))
      return Status::error(path_ + ": not a video file OpenCV's FFmpeg backend can open");
  } catch (const cv::Exception& e) {
    return Status::error(path_ + ": cannot be opened as a video: " + e.what());
  }
  return Status::ok();
}

double VideoFileReader::timeOf(std::size_t index) {
  const double container_s = capture_.get(cv::CAP_PROP_POS_MSEC) * 1e-3;
  double time_s;
  if (std::isfinite(container_s) && container_s >= 0.0 && (!last_time_s_ || container_s > *last_time_s_))
    time_s = container_s;
  else
    time_s = last_time_s_ ? *last_time_s_ + 1.0 / rate_hz_ : static_cast<double>(index) / rate_hz_;
  last_time_s_ = time_s;
  return time_s;
}

core::Result<DecodedFrame> VideoFileReader::read() {
  DecodedFrame frame;
  frame.index = next_index_;
  frame.name = path_ + " frame " + std::to_string(frame.index);
  try {
    if (!capture_.read(frame.image) || frame.image.empty()) return Status::endOfStream();
  } catch (const cv::Exception& e) {
    return Status::error(frame.name + ": cannot be decoded: " + e.what());
  }
  ++next_index_;
  frame.time_s = timeOf(frame.index);
  return frame;
}

Status VideoFileReader::skip() {
  try {
    if (!capture_.grab()) return Status::endOfStream();
  } catch (const cv::Exception& e) {
    return Status::error(path_ + " frame " + std::to_string(next_index_) + ": cannot be decoded: " + e.what());
  }
  (void)timeOf(next_index_++);
  return Status::ok();
}

// Reopening rather than seeking: FFmpeg's seek lands on a key frame, not always frame 0's.
Status VideoFileReader::rewind() { return openCapture(); }

}  // namespace docksight::plugins::video
