#include "sequence_source.hpp"

#include <algorithm>
#include <thread>

#include "docksight/io/recording_description.hpp"
#include "plugin_metadata.hpp"

namespace docksight::plugins::sequence {

using core::Status;

const core::ParameterBinder<SequenceSettings>& sequenceParameterBinder() {
  using S = SequenceSettings;
  static const core::ParameterBinder<S> binder(core::schemaFromMetadataJson(kMetadataJson),
                                               {{"path", &S::path},
                                                {"real_time", &S::real_time},
                                                {"speed", &S::speed},
                                                {"max_gap_s", &S::max_gap_s},
                                                {"loop", &S::loop},
                                                {"start_frame", &S::start_frame},
                                                {"exposure_commands", &S::exposure_commands}});
  return binder;
}

SequenceSource::SequenceSource() : settings_(sequenceParameterBinder().defaults()) {}

Status SequenceSource::configure(const core::ParameterSet& parameters) {
  auto next = sequenceParameterBinder().apply(parameters, settings_);
  if (!next) return Status::error(std::string(kPluginId) + ": " + next.error());
  if (reader_ && next->path != settings_.path)
    return Status::error("the sequence path cannot change while the source is open");
  settings_ = std::move(next).value();
  // Open eagerly so that the camera and UUV models are known as soon as the path is.
  if (!reader_ && !settings_.path.empty()) return open();
  return Status::ok();
}

Status SequenceSource::open() {
  if (reader_) return Status::ok();
  if (settings_.path.empty()) return Status::error("no sequence directory given (parameter 'path')");
  auto reader = core::SequenceReader::open(settings_.path);
  if (!reader) return reader.status();
  auto recorded = core::recordedCapabilities(settings_.path);
  if (!recorded) return recorded.status();
  recorded_ = recorded.value();
  reader_ = std::move(reader).value();
  if (reader_->frameCount() == 0) {
    reader_.reset();
    return Status::error(settings_.path + ": the sequence has no frames");
  }
  if (settings_.start_frame >= reader_->frameCount()) {
    const auto count = reader_->frameCount();
    reader_.reset();
    return Status::error(settings_.path + ": start_frame " + std::to_string(settings_.start_frame) + " is past the last frame (" +
                         std::to_string(count) + " frames)");
  }
  next_index_ = settings_.start_frame;
  return Status::ok();
}

Status SequenceSource::start() {
  if (!reader_) return Status::error("the source is not open");
  running_ = true;
  last_due_.reset();
  return Status::ok();
}

Status SequenceSource::stop() {
  running_ = false;
  return Status::ok();
}

void SequenceSource::close() {
  running_ = false;
  reader_.reset();
  recorded_.reset();
}

core::Result<core::FramePtr> SequenceSource::grab() {
  if (!reader_ || !running_) return Status::error("the source is not started");
  if (next_index_ >= reader_->frameCount()) {
    if (!settings_.loop) return Status::endOfStream();
    next_index_ = 0;
    last_due_.reset();
  }
  auto frame = reader_->read(next_index_++);
  if (!frame) return frame.status();
  if (settings_.real_time) {
    // Each frame is due its recorded gap after the last one, but never more than max_gap_s;
    // a player that fell more than a second behind picks up from now rather than rushing.
    const double t_s = frame.value()->timestamp_s();
    const auto now = std::chrono::steady_clock::now();
    if (!last_due_) {
      last_due_ = now;
    } else {
      // The schema keeps speed within 0.25..8, so the division is safe.
      const double gap_s = std::clamp((t_s - last_timestamp_s_) / settings_.speed, 0.0, settings_.max_gap_s);
      auto due = *last_due_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  std::chrono::duration<double>(gap_s));
      if (due < now - std::chrono::seconds(1)) due = now;
      std::this_thread::sleep_until(due);
      last_due_ = due;
    }
    last_timestamp_s_ = t_s;
  }
  last_exposure_us_ = frame.value()->exposure_us;
  last_gain_db_ = frame.value()->gain_db;
  return frame;
}

core::SourceCapabilities SequenceSource::capabilities() const {
  core::SourceCapabilities capabilities;
  capabilities.live = settings_.real_time;
  capabilities.exposure_control = false;
  capabilities.gain_control = false;
  capabilities.ground_truth = reader_ && reader_->hasTruth();
  if (acceptsRecordedCommands()) {
    capabilities.exposure_control = recorded_->exposure_control;
    capabilities.gain_control = recorded_->gain_control;
    capabilities.exposure_min_us = recorded_->exposure_min_us;
    capabilities.exposure_max_us = recorded_->exposure_max_us;
    capabilities.gain_min_db = recorded_->gain_min_db;
    capabilities.gain_max_db = recorded_->gain_max_db;
  }
  if (reader_ && reader_->frameCount() > 1) {
    const auto& frames = reader_->frames();
    const double span_s = frames.back().timestamp_s - frames.front().timestamp_s;
    if (span_s > 0.0) capabilities.frame_rate_hz = static_cast<double>(frames.size() - 1) / span_s;
  }
  return capabilities;
}

bool SequenceSource::acceptsRecordedCommands() const {
  return recorded_.has_value() && settings_.exposure_commands == "as_recorded";
}

// Accepted, not applied: the next frame carries the exposure the live run's command gave it.
Status SequenceSource::setExposure(double) {
  if (acceptsRecordedCommands() && recorded_->exposure_control) return Status::ok();
  return Status::error("a recorded sequence cannot change its exposure");
}

Status SequenceSource::setGain(double) {
  if (acceptsRecordedCommands() && recorded_->gain_control) return Status::ok();
  return Status::error("a recorded sequence cannot change its gain");
}

core::CameraModel SequenceSource::cameraModel() const { return reader_ ? reader_->camera() : core::CameraModel{}; }

std::optional<core::UuvModel> SequenceSource::uuvModel() const {
  if (!reader_) return std::nullopt;
  return reader_->uuv();
}

}  // namespace docksight::plugins::sequence
