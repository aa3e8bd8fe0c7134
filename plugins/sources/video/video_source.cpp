#include "video_source.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <system_error>
#include <thread>

#include "docksight/io/model_files.hpp"
#include "image_folder_reader.hpp"
#include "plugin_metadata.hpp"
#include "video_file_reader.hpp"

namespace docksight::plugins::video {

using core::Status;

namespace {

// Real-time pacing never waits longer than this for one frame, whatever the timestamps say,
// and a player that fell further behind picks up from now rather than rushing.
constexpr std::chrono::seconds kMaxPacingWait{1};

constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

}  // namespace

const core::ParameterBinder<VideoSettings>& videoParameterBinder() {
  using S = VideoSettings;
  static const core::ParameterBinder<S> binder(core::schemaFromMetadataJson(kMetadataJson),
                                               {{"path", &S::path},
                                                {"pixel_format", &S::pixel_format},
                                                {"frame_rate_hz", &S::frame_rate_hz},
                                                {"real_time", &S::real_time},
                                                {"loop", &S::loop},
                                                {"start_frame", &S::start_frame},
                                                {"camera_model", &S::camera_model},
                                                {"horizontal_fov_deg", &S::horizontal_fov_deg}});
  return binder;
}

VideoSource::VideoSource() : settings_(videoParameterBinder().defaults()) {}

Status VideoSource::configure(const core::ParameterSet& parameters) {
  auto next = videoParameterBinder().apply(parameters, settings_);
  if (!next) return Status::error(std::string(kPluginId) + ": " + next.error());
  if (reader_) {
    // What shapes the frames and the camera model is fixed while the input is open.
    for (auto [name, changed] : {std::pair{"path", next->path != settings_.path},
                                 {"pixel_format", next->pixel_format != settings_.pixel_format},
                                 {"frame_rate_hz", next->frame_rate_hz != settings_.frame_rate_hz},
                                 {"camera_model", next->camera_model != settings_.camera_model},
                                 {"horizontal_fov_deg", next->horizontal_fov_deg != settings_.horizontal_fov_deg}})
      if (changed) return Status::error(std::string("the video source's '") + name + "' cannot change while it is open");
  }
  const auto choice = pixelChoiceFromString(next->pixel_format);
  if (!choice) return Status::error(std::string(kPluginId) + ": unknown pixel_format '" + next->pixel_format + "'");
  settings_ = std::move(next).value();
  pixel_choice_ = *choice;
  // Open eagerly so that the camera model is known as soon as the path is.
  if (!reader_ && !settings_.path.empty()) return open();
  return Status::ok();
}

Status VideoSource::openReader() {
  const std::string& path = settings_.path;
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) return Status::error(path + ": no such file or directory");
  if (std::filesystem::is_directory(status)) {
    auto folder = ImageFolderReader::open(path, settings_.frame_rate_hz);
    if (!folder) return folder.status();
    reader_ = std::move(folder).value();
  } else {
    auto file = VideoFileReader::open(path, settings_.frame_rate_hz);
    if (!file) return file.status();
    reader_ = std::move(file).value();
  }
  return Status::ok();
}

Status VideoSource::skipToStartFrame() {
  const std::size_t known = reader_->knownFrameCount();
  if (known > 0 && settings_.start_frame >= known)
    return Status::error(settings_.path + ": start_frame " + std::to_string(settings_.start_frame) +
                         " is past the last frame (" + std::to_string(known) + " frames)");
  for (std::size_t skipped = 0; skipped < settings_.start_frame; ++skipped) {
    const Status s = reader_->skip();
    if (s.code() == core::StatusCode::EndOfStream)
      return Status::error(settings_.path + ": start_frame " + std::to_string(settings_.start_frame) +
                           " is past the last frame (" + std::to_string(skipped) + " frames)");
    if (!s) return s;
  }
  return Status::ok();
}

Status VideoSource::buildCameraModel(const cv::Mat& first_image) {
  const int width = first_image.cols, height = first_image.rows;
  const core::PixelFormat delivered = pixelFormatOf(first_image);
  if (!settings_.camera_model.empty()) {
    auto model = core::loadCameraModel(settings_.camera_model);
    if (!model) return model.status();
    if (model->width_px != width || model->height_px != height)
      return Status::error(settings_.camera_model + ": describes " + std::to_string(model->width_px) + "x" +
                           std::to_string(model->height_px) + " but " + settings_.path + " has " +
                           std::to_string(width) + "x" + std::to_string(height) + " frames");
    if (model->pixel_format != delivered)
      return Status::error(settings_.camera_model + ": states pixel_format " + core::toString(model->pixel_format) +
                           " but " + settings_.path + " delivers " + core::toString(delivered) +
                           " frames (change the file or the source's pixel_format)");
    camera_model_ = model.value();
    return Status::ok();
  }
  const double focal_px = 0.5 * width / std::tan(0.5 * settings_.horizontal_fov_deg * M_PI / 180.0);
  camera_model_ = core::CameraModel(width, height, 0.5 * (width - 1), 0.5 * (height - 1), focal_px, focal_px);
  camera_model_.pixel_format = delivered;
  if (auto problem = camera_model_.validate()) return Status::error(settings_.path + ": " + *problem);
  return Status::ok();
}

Status VideoSource::open() {
  if (reader_) return Status::ok();
  if (settings_.path.empty()) return Status::error("no video file or image folder given (parameter 'path')");
  Status s = openReader();
  if (s) s = skipToStartFrame();
  std::optional<DecodedFrame> first;
  if (s) {
    auto decoded = reader_->read();
    if (decoded.status().code() == core::StatusCode::EndOfStream && settings_.start_frame > 0)
      s = Status::error(settings_.path + ": start_frame " + std::to_string(settings_.start_frame) +
                        " is past the last frame (" + std::to_string(settings_.start_frame) + " frames)");
    else if (decoded.status().code() == core::StatusCode::EndOfStream)
      s = Status::error(settings_.path + ": holds no frames");
    else if (!decoded)
      s = decoded.status();
    else
      first = std::move(decoded).value();
  }
  if (s) {
    auto image = toFrameImage(first->image, pixel_choice_);
    if (!image) s = Status::error(first->name + ": " + image.error());
    else first->image = std::move(image).value();
  }
  if (s) s = buildCameraModel(first->image);
  if (!s) {
    reader_.reset();
    return s;
  }
  first_ = std::move(first);
  next_sequence_ = settings_.start_frame;
  loop_offset_s_ = 0.0;
  last_timestamp_s_.reset();
  return Status::ok();
}

Status VideoSource::start() {
  if (!reader_) return Status::error("the source is not open");
  running_ = true;
  last_due_.reset();
  return Status::ok();
}

Status VideoSource::stop() {
  running_ = false;
  return Status::ok();
}

void VideoSource::close() {
  running_ = false;
  first_.reset();
  reader_.reset();
}

core::Result<DecodedFrame> VideoSource::nextDecoded() {
  if (first_) {
    DecodedFrame first = std::move(*first_);
    first_.reset();
    return first;  // already converted
  }
  auto decoded = reader_->read();
  if (decoded.status().code() == core::StatusCode::EndOfStream && settings_.loop) {
    if (auto s = reader_->rewind(); !s) return s;
    decoded = reader_->read();
    if (decoded && last_timestamp_s_)
      loop_offset_s_ = *last_timestamp_s_ + 1.0 / reader_->frameRateHz() - decoded.value().time_s;
  }
  if (!decoded) return decoded.status();
  auto image = toFrameImage(decoded.value().image, pixel_choice_);
  if (!image) return Status::error(decoded.value().name + ": " + image.error());
  decoded.value().image = std::move(image).value();
  return decoded;
}

void VideoSource::pace(double timestamp_s) {
  const auto now = std::chrono::steady_clock::now();
  if (last_due_ && last_timestamp_s_) {
    const auto gap = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(std::max(timestamp_s - *last_timestamp_s_, 0.0)));
    auto due = *last_due_ + std::min<std::chrono::steady_clock::duration>(gap, kMaxPacingWait);
    if (due < now - kMaxPacingWait) due = now;
    std::this_thread::sleep_until(due);
    last_due_ = due;
  } else {
    last_due_ = now;
  }
}

core::Result<core::FramePtr> VideoSource::grab() {
  if (!reader_ || !running_) return Status::error("the source is not started");
  auto decoded = nextDecoded();
  if (!decoded) return decoded.status();
  const cv::Mat& image = decoded.value().image;
  // A video may change resolution mid-stream; the camera model describes the first frame.
  if (image.cols != camera_model_.width_px || image.rows != camera_model_.height_px ||
      pixelFormatOf(image) != camera_model_.pixel_format)
    return Status::error(decoded.value().name + ": " + describeImage(image) + ", but the first frame is " +
                         std::to_string(camera_model_.width_px) + "x" + std::to_string(camera_model_.height_px) + " " +
                         core::toString(camera_model_.pixel_format));
  auto frame = std::make_shared<core::Frame>();
  frame->image = image;
  frame->sequence = next_sequence_++;
  const double timestamp_s = loop_offset_s_ + decoded.value().time_s;
  frame->timestamp_ns = std::llround(timestamp_s * 1e9);
  frame->exposure_known = false;
  frame->camera_id = settings_.path;
  frame->significant_bits = image.depth() == CV_16U ? 16 : 8;
  if (settings_.real_time) pace(timestamp_s);
  last_timestamp_s_ = timestamp_s;
  return core::FramePtr(std::move(frame));
}

core::SourceCapabilities VideoSource::capabilities() const {
  core::SourceCapabilities capabilities;
  capabilities.live = false;
  capabilities.exposure_control = false;
  capabilities.gain_control = false;
  capabilities.ground_truth = false;
  if (reader_) capabilities.frame_rate_hz = reader_->frameRateHz();
  return capabilities;
}

Status VideoSource::setExposure(double) { return Status::error("a video or image folder cannot change its exposure"); }
Status VideoSource::setGain(double) { return Status::error("a video or image folder cannot change its gain"); }
double VideoSource::exposureUs() const { return kUnknown; }
double VideoSource::gainDb() const { return kUnknown; }

}  // namespace docksight::plugins::video
