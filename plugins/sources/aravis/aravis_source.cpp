// Aravis's headers come first: glib uses identifiers Qt would otherwise treat as keywords.
#include <arv.h>

#include "aravis_source.hpp"

#include <chrono>
#include <cmath>
#include <cstring>

#include <opencv2/core.hpp>

#include "docksight/io/model_files.hpp"
#include "plugin_metadata.hpp"

namespace docksight::plugins::aravis {

using core::Status;

namespace {

// Takes ownership of a GError and turns it into a message.
std::string takeError(GError* error, const std::string& what) {
  std::string message = what;
  if (error) {
    message += ": ";
    message += error->message;
    g_error_free(error);
  }
  return message;
}

}  // namespace

AravisSource::~AravisSource() { close(); }

const core::ParameterBinder<AravisSettings>& aravisParameterBinder() {
  using S = AravisSettings;
  static const core::ParameterBinder<S> binder(core::schemaFromMetadataJson(kMetadataJson),
                                               {{"device", &S::device},
                                                {"pixel_format", &S::pixel_format},
                                                {"frame_rate_hz", &S::frame_rate_hz},
                                                {"exposure_us", &S::exposure_us},
                                                {"gain_db", &S::gain_db},
                                                {"timeout_ms", &S::timeout_ms},
                                                {"buffers", &S::buffers},
                                                {"camera_model", &S::camera_model},
                                                {"horizontal_fov_deg", &S::horizontal_fov_deg}});
  return binder;
}

AravisSource::AravisSource() : settings_(aravisParameterBinder().defaults()) {}

Status AravisSource::configure(const core::ParameterSet& parameters) {
  auto next = aravisParameterBinder().apply(parameters, settings_);
  if (!next) return Status::error(std::string(kPluginId) + ": " + next.error());
  if (camera_ && (next->device != settings_.device || next->pixel_format != settings_.pixel_format))
    return Status::error("device and pixel_format cannot change while the camera is open");
  settings_ = std::move(next).value();
  return Status::ok();
}

Status AravisSource::open() {
  if (camera_) return Status::ok();
  GError* error = nullptr;
  camera_ = arv_camera_new(settings_.device.empty() ? nullptr : settings_.device.c_str(), &error);
  if (!camera_)
    return Status::error(takeError(error, settings_.device.empty() ? std::string("no GenICam camera found")
                                                           : "cannot open camera '" + settings_.device + "'"));
  const char* id = arv_camera_get_device_id(camera_, nullptr);
  device_id_ = id ? id : settings_.device;

  const ArvPixelFormat format = settings_.pixel_format == "mono16"   ? ARV_PIXEL_FORMAT_MONO_16
                                : settings_.pixel_format == "mono12" ? ARV_PIXEL_FORMAT_MONO_12
                                                            : ARV_PIXEL_FORMAT_MONO_8;
  arv_camera_set_pixel_format(camera_, format, &error);
  if (error) {
    const std::string message = takeError(error, "camera '" + device_id_ + "' refuses pixel format " + settings_.pixel_format);
    close();
    return Status::error(message);
  }
  if (settings_.frame_rate_hz > 0.0) {
    arv_camera_set_frame_rate(camera_, settings_.frame_rate_hz, &error);
    if (error) g_clear_error(&error);  // not every camera has a frame-rate feature
  }
  gint x = 0, y = 0, width = 0, height = 0;
  arv_camera_get_region(camera_, &x, &y, &width, &height, &error);
  if (error || width < 2 || height < 2) {
    const std::string message = takeError(error, "camera '" + device_id_ + "' reports no usable image size");
    close();
    return Status::error(message);
  }

  capabilities_ = core::SourceCapabilities{};
  capabilities_.live = true;
  capabilities_.exposure_control = arv_camera_is_exposure_time_available(camera_, nullptr);
  capabilities_.gain_control = arv_camera_is_gain_available(camera_, nullptr);
  if (capabilities_.exposure_control) {
    double lo = 0.0, hi = 0.0;
    arv_camera_get_exposure_time_bounds(camera_, &lo, &hi, &error);
    if (error) g_clear_error(&error);
    else { capabilities_.exposure_min_us = std::max(lo, 0.001); capabilities_.exposure_max_us = hi; }
  }
  if (capabilities_.gain_control) {
    double lo = 0.0, hi = 0.0;
    arv_camera_get_gain_bounds(camera_, &lo, &hi, &error);
    if (error) g_clear_error(&error);
    else { capabilities_.gain_min_db = lo; capabilities_.gain_max_db = hi; }
  }
  const double rate = arv_camera_get_frame_rate(camera_, &error);
  if (error) g_clear_error(&error);
  capabilities_.frame_rate_hz = rate > 0.0 ? rate : 0.0;

  if (!settings_.camera_model.empty()) {
    auto model = core::loadCameraModel(settings_.camera_model);
    if (!model) {
      close();
      return model.status();
    }
    if (model->width_px != width || model->height_px != height) {
      close();
      return Status::error(settings_.camera_model + ": describes " + std::to_string(model->width_px) + "x" +
                           std::to_string(model->height_px) + " but the camera delivers " + std::to_string(width) + "x" +
                           std::to_string(height));
    }
    camera_model_ = model.value();
  } else {
    const double focal_px = 0.5 * width / std::tan(0.5 * settings_.horizontal_fov_deg * M_PI / 180.0);
    camera_model_ = core::CameraModel(width, height, 0.5 * (width - 1), 0.5 * (height - 1), focal_px, focal_px);
  }
  camera_model_.pixel_format = settings_.pixel_format == "mono8" ? core::PixelFormat::Mono8 : core::PixelFormat::Mono16;

  if (capabilities_.exposure_control) (void)setExposure(settings_.exposure_us);
  if (capabilities_.gain_control) (void)setGain(settings_.gain_db);
  return Status::ok();
}

Status AravisSource::start() {
  if (!camera_) return Status::error("the camera is not open");
  if (acquiring_) return Status::ok();
  GError* error = nullptr;
  stream_ = arv_camera_create_stream(camera_, nullptr, nullptr, &error);
  if (!stream_) return Status::error(takeError(error, "camera '" + device_id_ + "': cannot create a stream"));
  const guint payload = arv_camera_get_payload(camera_, &error);
  if (error) return Status::error(takeError(error, "camera '" + device_id_ + "': no payload size"));
  for (int i = 0; i < settings_.buffers; ++i) arv_stream_push_buffer(stream_, arv_buffer_new(payload, nullptr));
  arv_camera_set_acquisition_mode(camera_, ARV_ACQUISITION_MODE_CONTINUOUS, &error);
  if (error) g_clear_error(&error);
  arv_camera_start_acquisition(camera_, &error);
  if (error) {
    g_clear_object(&stream_);
    return Status::error(takeError(error, "camera '" + device_id_ + "': cannot start acquisition"));
  }
  acquiring_ = true;
  return Status::ok();
}

Status AravisSource::stop() {
  if (!acquiring_) return Status::ok();
  GError* error = nullptr;
  arv_camera_stop_acquisition(camera_, &error);
  acquiring_ = false;
  g_clear_object(&stream_);
  if (error) return Status::error(takeError(error, "camera '" + device_id_ + "': stop failed"));
  return Status::ok();
}

void AravisSource::close() {
  (void)stop();
  g_clear_object(&camera_);
}

core::Result<core::FramePtr> AravisSource::grab() {
  if (!acquiring_ || !stream_) return Status::error("the camera is not started");
  ArvBuffer* buffer = arv_stream_timeout_pop_buffer(stream_, static_cast<guint64>(settings_.timeout_ms) * 1000u);
  if (!buffer) return Status::timeout("no frame from camera '" + device_id_ + "' in " + std::to_string(settings_.timeout_ms) + " ms");
  const auto requeue = [this, buffer] { arv_stream_push_buffer(stream_, buffer); };
  if (arv_buffer_get_status(buffer) != ARV_BUFFER_STATUS_SUCCESS) {
    requeue();
    return Status::timeout("camera '" + device_id_ + "' delivered an incomplete frame");
  }
  const int width = arv_buffer_get_image_width(buffer);
  const int height = arv_buffer_get_image_height(buffer);
  const ArvPixelFormat format = arv_buffer_get_image_pixel_format(buffer);
  std::size_t size = 0;
  const void* data = arv_buffer_get_data(buffer, &size);
  int type = -1;
  int bits = 8;
  if (format == ARV_PIXEL_FORMAT_MONO_8) type = CV_8UC1;
  else if (format == ARV_PIXEL_FORMAT_MONO_16) { type = CV_16UC1; bits = 16; }
  else if (format == ARV_PIXEL_FORMAT_MONO_12) { type = CV_16UC1; bits = 12; }
  const std::size_t needed = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * (type == CV_8UC1 ? 1u : 2u);
  if (type < 0 || !data || size < needed || width < 2 || height < 2) {
    requeue();
    return Status::error("camera '" + device_id_ + "' delivered an unsupported or short image");
  }
  auto frame = std::make_shared<core::Frame>();
  frame->image = cv::Mat(height, width, type, const_cast<void*>(data)).clone();
  frame->sequence = frames_++;
  const guint64 timestamp_ns = arv_buffer_get_system_timestamp(buffer);
  frame->timestamp_ns = timestamp_ns
                            ? static_cast<std::int64_t>(timestamp_ns)
                            : std::chrono::duration_cast<std::chrono::nanoseconds>(
                                  std::chrono::steady_clock::now().time_since_epoch()).count();
  frame->exposure_us = exposure_us_;
  frame->gain_db = gain_db_;
  frame->camera_id = device_id_;
  frame->significant_bits = bits;
  requeue();
  return core::FramePtr(std::move(frame));
}

Status AravisSource::setExposure(double exposure_us) {
  if (!camera_) return Status::error("the camera is not open");
  if (!capabilities_.exposure_control) return Status::error("camera '" + device_id_ + "' has no exposure control");
  GError* error = nullptr;
  const double clamped = std::clamp(exposure_us, capabilities_.exposure_min_us, capabilities_.exposure_max_us);
  arv_camera_set_exposure_time(camera_, clamped, &error);
  if (error) return Status::error(takeError(error, "camera '" + device_id_ + "' refused exposure"));
  // Read back: cameras quantise exposure to their line time.
  const double applied = arv_camera_get_exposure_time(camera_, &error);
  if (error) return Status::error(takeError(error, "camera '" + device_id_ + "': cannot read exposure back"));
  exposure_us_ = applied;
  return Status::ok();
}

Status AravisSource::setGain(double gain_db) {
  if (!camera_) return Status::error("the camera is not open");
  if (!capabilities_.gain_control) return Status::error("camera '" + device_id_ + "' has no gain control");
  GError* error = nullptr;
  arv_camera_set_gain(camera_, std::clamp(gain_db, capabilities_.gain_min_db, capabilities_.gain_max_db), &error);
  if (error) return Status::error(takeError(error, "camera '" + device_id_ + "' refused gain"));
  const double applied = arv_camera_get_gain(camera_, &error);
  if (error) return Status::error(takeError(error, "camera '" + device_id_ + "': cannot read gain back"));
  gain_db_ = applied;
  return Status::ok();
}

}  // namespace docksight::plugins::aravis
