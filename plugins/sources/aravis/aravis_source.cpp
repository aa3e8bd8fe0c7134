// Aravis's headers come first: glib uses identifiers Qt would otherwise treat as keywords.
#include <arv.h>

#include "aravis_source.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

#include <opencv2/core.hpp>

#include "aravis_image.hpp"
#include "docksight/io/model_files.hpp"
#include "plugin_metadata.hpp"

namespace docksight::plugins::aravis {

using core::Status;

namespace {

// Takes ownership of a GError and turns it into a message that ends with Aravis's own.
std::string takeError(GError* error, const std::string& what) {
  std::string message = what;
  if (error) {
    message += ": ";
    message += error->message;
    g_error_free(error);
  }
  return message;
}

std::int64_t steadyNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// GigE Vision and USB3 Vision both start their bootstrap registers at address 0 (the version
// of the standard the device follows): a read there works on every device that still answers.
constexpr guint64 kBootstrapVersionRegister = 0x0;

}  // namespace

AravisSource::~AravisSource() {
  close();
  waitForRetiredDevice();
}

const core::ParameterBinder<AravisSettings>& aravisParameterBinder() {
  using S = AravisSettings;
  static const core::ParameterBinder<S> binder(core::schemaFromMetadataJson(kMetadataJson),
                                               {{"device", &S::device},
                                                {"pixel_format", &S::pixel_format},
                                                {"frame_rate_hz", &S::frame_rate_hz},
                                                {"exposure_us", &S::exposure_us},
                                                {"gain_db", &S::gain_db},
                                                {"timeout_ms", &S::timeout_ms},
                                                {"reconnect_interval_ms", &S::reconnect_interval_ms},
                                                {"packet_size_bytes", &S::packet_size_bytes},
                                                {"buffers", &S::buffers},
                                                {"camera_model", &S::camera_model},
                                                {"horizontal_fov_deg", &S::horizontal_fov_deg}});
  return binder;
}

AravisSource::AravisSource() : settings_(aravisParameterBinder().defaults()) {}

Status AravisSource::configure(const core::ParameterSet& parameters) {
  auto next = aravisParameterBinder().apply(parameters, settings_);
  if (!next) return Status::error(std::string(kPluginId) + ": " + next.error());
  if (opened_ && (next->device != settings_.device || next->pixel_format != settings_.pixel_format ||
                  next->packet_size_bytes != settings_.packet_size_bytes))
    return Status::error("device, pixel_format and packet_size_bytes cannot change while the camera is open");
  settings_ = std::move(next).value();
  return Status::ok();
}

void AravisSource::onControlLost(void* /*device*/, void* self) {
  // On Aravis's heartbeat thread: only the flag; grab() acts on it.
  static_cast<AravisSource*>(self)->control_lost_.store(true);
}

Status AravisSource::openDevice(double exposure_us, double gain_db, int& width, int& height) {
  // Reopening after a loss names the device found the first time, not "the first camera".
  const std::string name = !settings_.device.empty() ? settings_.device : device_id_;
  GError* error = nullptr;
  camera_ = arv_camera_new(name.empty() ? nullptr : name.c_str(), &error);
  if (!camera_)
    return Status::error(takeError(error, name.empty() ? std::string("no GenICam camera found")
                                                       : "cannot open camera '" + name + "'"));
  if (error) g_clear_error(&error);
  const char* id = arv_camera_get_device_id(camera_, &error);
  if (error) g_clear_error(&error);
  device_id_ = id ? id : name;
  control_lost_ = false;
  control_lost_handler_ =
      g_signal_connect(arv_camera_get_device(camera_), "control-lost", G_CALLBACK(&AravisSource::onControlLost), this);

  const auto fail = [this](const std::string& message) {
    releaseDevice();
    return Status::error(message);
  };
  const auto format = pixelFormatForChoice(settings_.pixel_format);
  if (!format) return fail("pixel_format '" + settings_.pixel_format + "' is not one the source knows");
  arv_camera_set_pixel_format(camera_, static_cast<ArvPixelFormat>(*format), &error);
  if (error) return fail(takeError(error, "camera '" + device_id_ + "' refuses pixel format " + settings_.pixel_format));
  if (settings_.frame_rate_hz > 0.0) {
    arv_camera_set_frame_rate(camera_, settings_.frame_rate_hz, &error);
    if (error) g_clear_error(&error);  // not every camera has a frame-rate feature
  }
  if (auto s = negotiatePacketSize(); !s) return fail(s.message());
  gint x = 0, y = 0;
  arv_camera_get_region(camera_, &x, &y, &width, &height, &error);
  if (error || width < 2 || height < 2)
    return fail(takeError(error, "camera '" + device_id_ + "' reports no usable image size"));

  capabilities_ = core::SourceCapabilities{};
  capabilities_.live = true;
  capabilities_.exposure_control = arv_camera_is_exposure_time_available(camera_, &error);
  if (error) g_clear_error(&error);
  capabilities_.gain_control = arv_camera_is_gain_available(camera_, &error);
  if (error) g_clear_error(&error);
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

  connected_ = true;  // setExposure/setGain talk to the camera from here on
  if (capabilities_.exposure_control)
    if (auto s = setExposure(exposure_us); !s) return fail(s.message());
  if (capabilities_.gain_control)
    if (auto s = setGain(gain_db); !s) return fail(s.message());
  return Status::ok();
}

// GigE Vision only: the largest packet the path to the camera carries (fewer packets per
// frame, fewer to lose), or the operator's fixed size.
Status AravisSource::negotiatePacketSize() {
  if (!arv_camera_is_gv_device(camera_)) return Status::ok();
  GError* error = nullptr;
  if (settings_.packet_size_bytes > 0) {
    arv_camera_gv_set_packet_size(camera_, settings_.packet_size_bytes, &error);
    if (error)
      return Status::error(takeError(error, "camera '" + device_id_ + "' refuses packet_size_bytes " +
                                                std::to_string(settings_.packet_size_bytes)));
  } else {
    (void)arv_camera_gv_auto_packet_size(camera_, &error);
    // The camera's own size still streams: worth a note, not a failure.
    if (error) health_.last_error = takeError(error, "camera '" + device_id_ + "': packet size negotiation failed");
  }
  return Status::ok();
}

Status AravisSource::open() {
  if (opened_) return Status::ok();
  int width = 0, height = 0;
  exposure_us_ = settings_.exposure_us;
  gain_db_ = settings_.gain_db;
  health_ = core::SourceHealth{};
  health_.reported = true;
  earlier_underruns_ = 0;
  if (auto s = openDevice(settings_.exposure_us, settings_.gain_db, width, height); !s) return s;

  if (!settings_.camera_model.empty()) {
    auto model = core::loadCameraModel(settings_.camera_model);
    if (!model) {
      releaseDevice();
      return model.status();
    }
    if (model->width_px != width || model->height_px != height) {
      releaseDevice();
      return Status::error(settings_.camera_model + ": describes " + std::to_string(model->width_px) + "x" +
                           std::to_string(model->height_px) + " but the camera delivers " + std::to_string(width) + "x" +
                           std::to_string(height));
    }
    camera_model_ = model.value();
  } else {
    const double focal_px = 0.5 * width / std::tan(0.5 * settings_.horizontal_fov_deg * M_PI / 180.0);
    camera_model_ = core::CameraModel(width, height, 0.5 * (width - 1), 0.5 * (height - 1), focal_px, focal_px);
  }
  const PixelFormatCode format = *pixelFormatForChoice(settings_.pixel_format);
  camera_model_.pixel_format = isBayer(format)                     ? core::PixelFormat::Bgr8
                               : settings_.pixel_format == "mono8" ? core::PixelFormat::Mono8
                                                                   : core::PixelFormat::Mono16;
  opened_ = true;
  return Status::ok();
}

Status AravisSource::startStream() {
  GError* error = nullptr;
  stream_ = arv_camera_create_stream(camera_, nullptr, nullptr, &error);
  if (!stream_) return Status::error(takeError(error, "camera '" + device_id_ + "': cannot create a stream"));
  if (error) g_clear_error(&error);
  const guint payload = arv_camera_get_payload(camera_, &error);
  if (error) {
    g_clear_object(&stream_);
    return Status::error(takeError(error, "camera '" + device_id_ + "': no payload size"));
  }
  for (int i = 0; i < settings_.buffers; ++i) arv_stream_push_buffer(stream_, arv_buffer_new(payload, nullptr));
  arv_camera_set_acquisition_mode(camera_, ARV_ACQUISITION_MODE_CONTINUOUS, &error);
  if (error) g_clear_error(&error);  // some cameras have only continuous acquisition
  arv_camera_start_acquisition(camera_, &error);
  if (error) {
    g_clear_object(&stream_);
    return Status::error(takeError(error, "camera '" + device_id_ + "': cannot start acquisition"));
  }
  const double rate_hz = capabilities_.frame_rate_hz;
  exposure_timeline_.reset(exposure_us_, rate_hz > 0.0 ? static_cast<std::int64_t>(1e9 / rate_hz) : 0);
  return Status::ok();
}

Status AravisSource::start() {
  if (!opened_) return Status::error("the camera is not open");
  if (acquiring_) return Status::ok();
  if (connected_)
    if (auto s = startStream(); !s) return s;
  acquiring_ = true;  // while disconnected, the reconnection starts the stream
  return Status::ok();
}

void AravisSource::foldStreamStatistics() {
  if (!stream_) return;
  guint64 completed = 0, failures = 0, underruns = 0;
  arv_stream_get_statistics(stream_, &completed, &failures, &underruns);
  earlier_underruns_ += underruns;
  health_.dropped = earlier_underruns_;
}

Status AravisSource::stop() {
  if (!acquiring_) return Status::ok();
  acquiring_ = false;
  if (!stream_) return Status::ok();
  GError* error = nullptr;
  if (connected_) arv_camera_stop_acquisition(camera_, &error);
  foldStreamStatistics();
  g_clear_object(&stream_);
  if (error) return Status::error(takeError(error, "camera '" + device_id_ + "': stop failed"));
  return Status::ok();
}

void AravisSource::disconnectControlLost() {
  if (camera_ && control_lost_handler_) g_signal_handler_disconnect(arv_camera_get_device(camera_), control_lost_handler_);
  control_lost_handler_ = 0;
}

void AravisSource::releaseDevice() {
  foldStreamStatistics();
  g_clear_object(&stream_);
  disconnectControlLost();
  g_clear_object(&camera_);
  connected_ = false;
}

// Releasing a device that no longer answers costs Aravis's retries (leaving control, stopping
// the stream: seconds). It is done on a thread of its own, so that grab() reports the loss
// promptly; nothing else refers to the objects handed over.
void AravisSource::retireDevice() {
  foldStreamStatistics();
  disconnectControlLost();
  waitForRetiredDevice();
  ArvStream* stream = std::exchange(stream_, nullptr);
  ArvCamera* camera = std::exchange(camera_, nullptr);
  connected_ = false;
  retired_done_ = false;
  retiring_ = std::thread([this, stream, camera] {
    if (stream) g_object_unref(stream);
    if (camera) g_object_unref(camera);
    retired_done_ = true;
  });
}

void AravisSource::waitForRetiredDevice() {
  if (retiring_.joinable()) retiring_.join();
}

void AravisSource::close() {
  (void)stop();
  releaseDevice();
  opened_ = false;
}

void AravisSource::addStreamStatistics() {
  if (!stream_) return;
  guint64 completed = 0, failures = 0, underruns = 0;
  arv_stream_get_statistics(stream_, &completed, &failures, &underruns);
  // Underruns: frames the camera sent while no buffer was queued, lost before grab() saw them.
  health_.dropped = earlier_underruns_ + underruns;
}

bool AravisSource::cameraAnswers(std::string& why) {
  if (control_lost_) {
    why = "control of camera '" + device_id_ + "' was lost (no heartbeat answer)";
    return false;
  }
  guint32 value = 0;
  GError* error = nullptr;
  if (!arv_device_read_register(arv_camera_get_device(camera_), kBootstrapVersionRegister, &value, &error)) {
    why = takeError(error, "camera '" + device_id_ + "' does not answer");
    return false;
  }
  if (error) g_clear_error(&error);
  return true;
}

Status AravisSource::disconnectedStatus() const {
  return Status::disconnected("camera '" + device_id_ + "' is disconnected (" + health_.last_error +
                              "); reopening it every " + std::to_string(settings_.reconnect_interval_ms) + " ms");
}

Status AravisSource::markDisconnected(const std::string& reason) {
  retireDevice();
  health_.connected = false;
  health_.last_error = reason;
  next_reconnect_ = Clock::now() + std::chrono::milliseconds(settings_.reconnect_interval_ms);
  return disconnectedStatus();
}

// While disconnected, grab() waits for the next attempt (at most timeout_ms, so that a caller
// hears of the disconnection promptly and can stop) and then reopens the device as it was.
Status AravisSource::tryReconnect() {
  const auto now = Clock::now();
  if (now < next_reconnect_) {
    std::this_thread::sleep_until(std::min(next_reconnect_, now + std::chrono::milliseconds(settings_.timeout_ms)));
    if (Clock::now() < next_reconnect_) return disconnectedStatus();
  }
  next_reconnect_ = Clock::now() + std::chrono::milliseconds(settings_.reconnect_interval_ms);
  // The lost device is let go of before its successor is opened (the old session must not
  // talk to a camera that came back).
  if (!retired_done_) return disconnectedStatus();
  waitForRetiredDevice();
  int width = 0, height = 0;
  Status opened = openDevice(exposure_us_, gain_db_, width, height);
  if (opened && (width != camera_model_.width_px || height != camera_model_.height_px)) {
    opened = Status::error("camera '" + device_id_ + "' came back with " + std::to_string(width) + "x" +
                           std::to_string(height) + " pixels instead of " + std::to_string(camera_model_.width_px) +
                           "x" + std::to_string(camera_model_.height_px));
  }
  if (opened) opened = startStream();
  if (!opened) {
    releaseDevice();
    health_.last_error = opened.message();
    return disconnectedStatus();
  }
  health_.connected = true;
  ++health_.reconnects;
  return Status::ok();
}

core::Result<core::FramePtr> AravisSource::grab() {
  if (!opened_ || !acquiring_) return Status::error("the camera is not started");
  if (!connected_)
    if (auto s = tryReconnect(); !s) return s;
  if (control_lost_) return markDisconnected("control of camera '" + device_id_ + "' was lost (no heartbeat answer)");

  const auto deadline = Clock::now() + std::chrono::milliseconds(settings_.timeout_ms);
  while (true) {
    const auto remaining_us = std::chrono::duration_cast<std::chrono::microseconds>(deadline - Clock::now()).count();
    if (remaining_us <= 0) break;
    ArvBuffer* buffer = arv_stream_timeout_pop_buffer(stream_, static_cast<guint64>(remaining_us));
    if (!buffer) break;
    const ArvBufferStatus status = arv_buffer_get_status(buffer);
    if (status != ARV_BUFFER_STATUS_SUCCESS) {
      // Damaged on the way (missing packets, wrong size, ...): counted, never delivered.
      ++health_.incomplete;
      health_.last_error = "camera '" + device_id_ + "' delivered an incomplete frame (buffer status " +
                           std::to_string(static_cast<int>(status)) + ")";
      arv_stream_push_buffer(stream_, buffer);
      continue;
    }
    std::size_t size = 0;
    const void* data = arv_buffer_get_data(buffer, &size);
    auto decoded = decodeImage(arv_buffer_get_image_pixel_format(buffer), arv_buffer_get_image_width(buffer),
                               arv_buffer_get_image_height(buffer), data, size);
    const guint64 system_ns = arv_buffer_get_system_timestamp(buffer);
    arv_stream_push_buffer(stream_, buffer);
    if (!decoded) {
      ++health_.incomplete;
      health_.last_error = "camera '" + device_id_ + "': " + decoded.error();
      continue;
    }
    auto frame = std::make_shared<core::Frame>();
    frame->image = std::move(decoded->image);
    frame->significant_bits = decoded->significant_bits;
    frame->sequence = frames_++;
    frame->timestamp_ns = system_ns ? static_cast<std::int64_t>(system_ns) : steadyNowNs();
    // Aravis stamps a frame with the host's wall clock when its first packet arrives.
    frame->exposure_us = exposure_timeline_.exposureForFrame(
        system_ns ? static_cast<std::int64_t>(system_ns) : g_get_real_time() * 1000);
    frame->gain_db = gain_db_;
    frame->camera_id = device_id_;
    ++health_.frames;
    addStreamStatistics();
    return core::FramePtr(std::move(frame));
  }
  // Nothing in time: a slow camera (Timeout) or a lost one (Disconnected)?
  ++health_.timeouts;
  addStreamStatistics();
  std::string why;
  if (!cameraAnswers(why)) return markDisconnected(why);
  health_.last_error = "no frame from camera '" + device_id_ + "' in " + std::to_string(settings_.timeout_ms) + " ms";
  return Status::timeout(health_.last_error);
}

Status AravisSource::setExposure(double exposure_us) {
  if (!opened_ && !camera_) return Status::error("the camera is not open");
  if (!capabilities_.exposure_control) return Status::error("camera '" + device_id_ + "' has no exposure control");
  const double clamped = std::clamp(exposure_us, capabilities_.exposure_min_us, capabilities_.exposure_max_us);
  if (!connected_) {
    exposure_us_ = clamped;  // applied when the camera is back
    return Status::ok();
  }
  GError* error = nullptr;
  const std::int64_t written_ns = g_get_real_time() * 1000;  // the clock of the frames' arrival
  arv_camera_set_exposure_time(camera_, clamped, &error);
  if (error) return Status::error(takeError(error, "camera '" + device_id_ + "' refused exposure"));
  // Read back: cameras quantise exposure to their line time.
  const double applied = arv_camera_get_exposure_time(camera_, &error);
  if (error) return Status::error(takeError(error, "camera '" + device_id_ + "': cannot read exposure back"));
  exposure_us_ = applied;
  exposure_timeline_.noteChange(written_ns, applied);
  return Status::ok();
}

Status AravisSource::setGain(double gain_db) {
  if (!opened_ && !camera_) return Status::error("the camera is not open");
  if (!capabilities_.gain_control) return Status::error("camera '" + device_id_ + "' has no gain control");
  const double clamped = std::clamp(gain_db, capabilities_.gain_min_db, capabilities_.gain_max_db);
  if (!connected_) {
    gain_db_ = clamped;  // applied when the camera is back
    return Status::ok();
  }
  GError* error = nullptr;
  arv_camera_set_gain(camera_, clamped, &error);
  if (error) return Status::error(takeError(error, "camera '" + device_id_ + "' refused gain"));
  const double applied = arv_camera_get_gain(camera_, &error);
  if (error) return Status::error(takeError(error, "camera '" + device_id_ + "': cannot read gain back"));
  gain_db_ = applied;
  return Status::ok();
}

}  // namespace docksight::plugins::aravis
