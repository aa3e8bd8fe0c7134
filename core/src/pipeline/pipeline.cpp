#include "docksight/pipeline/pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "detection_stage.hpp"
#include "docksight/detection/fusion.hpp"
#include "docksight/detection/bloom_fragments.hpp"
#include "docksight/detection/scene_scale.hpp"
#include "docksight/parameter_owners.hpp"
#include "docksight/tracking/stage_schedule.hpp"
#include "docksight/tracking/tracker.hpp"
#include "filter_stage.hpp"
#include "led_search.hpp"
#include "identification_stage.hpp"
#include "output_stage.hpp"
#include "parameter_owner_table.hpp"
#include "solver_stage.hpp"

namespace docksight::core {

namespace {

// The colours an identifier may use: of the candidates and the followed tracks' detections, on
// colour frames only.
std::vector<std::optional<BlobColour>> blobColours(const Frame& frame, const std::vector<Detection>& detections,
                                                   const std::vector<std::size_t>& candidates,
                                                   const std::vector<Track>* followed) {
  std::vector<std::optional<BlobColour>> colours;
  if (frame.image.channels() != 3) return colours;
  colours.resize(detections.size());
  const auto measure = [&](std::size_t index) {
    if (index < detections.size() && !colours[index])
      colours[index] = measureBlobColour(frame.image, detections[index], frame.fullScale());
  };
  for (std::size_t index : candidates) measure(index);
  if (followed)
    for (const Track& track : *followed)
      if (track.detection_index >= 0) measure(static_cast<std::size_t>(track.detection_index));
  return colours;
}

}  // namespace

std::string toString(ExposureMode mode) { return mode == ExposureMode::Auto ? "auto" : "manual"; }

Pipeline::Pipeline(PipelineComponents components)
    : components_(std::move(components)),
      detection_(std::make_unique<DetectionStage>(components_.detectors)),
      fusion_(std::make_unique<FusionParameters>(fusionParameterBinder().defaults())),
      tracker_(std::make_unique<Tracker>()),
      identification_(
          std::make_unique<IdentificationStage>(components_.identifier, components_.uuv, components_.camera)),
      solving_(std::make_unique<SolverStage>(components_.solver, components_.camera, components_.uuv)),
      noise_scale_(std::make_unique<PixelNoiseScale>()),
      filtering_(std::make_unique<FilterStage>(components_.filter)),
      outputs_(std::make_unique<OutputStage>(components_.outputs)),
      owners_(std::make_unique<ParameterOwnerTable>()),
      settings_(pipelineParameterBinder().defaults()) {
  if (components_.source) capabilities_ = components_.source.instance->capabilities();
}

Pipeline::~Pipeline() {
  stop();
  outputs_->close();
}

Result<std::unique_ptr<Pipeline>> Pipeline::fromComponents(PipelineComponents components,
                                                           const Configuration& configuration) {
  if (auto problem = components.camera.validate()) return Status::error("camera model: " + *problem);
  if (auto problem = components.uuv.validate()) return Status::error("UUV model: " + *problem);
  if (components.detectors.empty()) return Status::error("the pipeline needs at least one detector");
  for (const auto& detector : components.detectors)
    if (!detector) return Status::error("detector '" + detector.id + "' has no instance");
  for (const auto& output : components.outputs)
    if (!output) return Status::error("output '" + output.id + "' has no instance");
  std::unique_ptr<Pipeline> pipeline(new Pipeline(std::move(components)));
  if (auto s = pipeline->buildOwnerTable(); !s) return s;
  if (auto s = pipeline->configure(configuration); !s) return s;
  // Opened once configured, so that a receiver address that cannot work fails the build of
  // the pipeline rather than its first frame.
  if (auto s = pipeline->outputs_->open(); !s) return s;
  return pipeline;
}

// Every owner of parameters and where its values go, in the order the console lists them.
Status Pipeline::buildOwnerTable() {
  for (auto& detector : components_.detectors) {
    LedDetector* instance = detector.instance.get();
    if (auto s = owners_->add(detector.id, detector.schema,
                              [instance](const ParameterSet& values) { return instance->setParameters(values); });
        !s)
      return s;
  }
  const auto add_core = [this](std::string_view owner, ParameterSchema schema, ParameterOwnerTable::Apply apply) {
    return owners_->add(std::string(owner), std::move(schema), std::move(apply));
  };
  if (auto s = add_core(kFusionOwner, fusionParameterBinder().schema(),
                        [this](const ParameterSet& values) {
                          return fusionParameterBinder().update(values, *fusion_, std::string(kFusionOwner));
                        });
      !s)
    return s;
  if (auto s = add_core(kTrackerOwner, trackerSchema(),
                        [this](const ParameterSet& values) { return tracker_->setParameters(values); });
      !s)
    return s;
  if (auto s = add_core(kPipelineOwner, pipelineParameterBinder().schema(),
                        [this](const ParameterSet& values) -> Status {
                          auto settings = pipelineParameterBinder().apply(values, settings_);
                          if (!settings) return Status::error("pipeline: " + settings.error());
                          const bool entering_single_frame = settings->mode == PipelineMode::SingleFrame &&
                                                             settings_.mode != PipelineMode::SingleFrame;
                          settings_ = settings.value();
                          if (entering_single_frame) reset();  // no state may cross into a single frame
                          return Status::ok();
                        });
      !s)
    return s;
  if (components_.source) {
    if (auto s = owners_->add(components_.source.id, components_.source.schema,
                              [this](const ParameterSet& values) -> Status {
                                // A running source belongs to the thread that grabs from it.
                                if (started_) {
                                  pending_.source_parameters = values;
                                  return Status::ok();
                                }
                                return components_.source.instance->configure(values);
                              });
        !s)
      return s;
  }
  const auto add_plugin = [this](auto& slot) -> Status {
    if (!slot) return Status::ok();
    auto* instance = slot.instance.get();
    return owners_->add(slot.id, slot.schema,
                        [instance](const ParameterSet& values) { return instance->setParameters(values); });
  };
  if (auto s = add_plugin(components_.identifier); !s) return s;
  if (auto s = add_plugin(components_.solver); !s) return s;
  if (auto s = add_plugin(components_.filter); !s) return s;
  for (auto& output : components_.outputs) {
    PoseOutput* instance = output.instance.get();
    if (auto s = owners_->add(output.id, output.schema,
                              [instance](const ParameterSet& values) { return instance->configure(values); });
        !s)
      return s;
  }
  return Status::ok();
}

Status Pipeline::configure(const Configuration& configuration) {
  for (const auto& owner : parameterOwners()) {
    auto values = ownerValues(configuration, owner, *schemaOf(owner));
    if (!values) return values.status();
    configured_[owner] = std::move(values).value();
  }
  for (const auto& [owner, values] : configuration.parameters) {
    (void)values;
    if (!schemaOf(owner)) return Status::error("parameters for '" + owner + "': no such component in this pipeline");
  }
  auto schedule = stageScheduleFromJson(configuration.schedule, "schedule");
  if (!schedule) return schedule.status();
  auto typed = typedScheduleFor(
      std::move(schedule).value(), [this](const std::string& owner) { return schemaOf(owner); }, "schedule",
      configuration.schedule_from_defaults);
  if (!typed) return typed.status();
  if (auto s = tracker_->setSchedule(std::move(typed).value()); !s) return s;
  for (const auto& owner : parameterOwners())
    if (auto s = applyOwner(owner); !s) return s;
  return Status::ok();
}

std::vector<std::string> Pipeline::parameterOwners() const { return owners_->owners(); }

const ParameterSchema* Pipeline::schemaOf(const std::string& owner) const { return owners_->schemaOf(owner); }

ParameterSet Pipeline::valuesOf(const std::string& owner) const {
  ParameterSet values;
  if (const auto it = configured_.find(owner); it != configured_.end()) values = it->second;
  if (const auto it = scheduled_.find(owner); it != scheduled_.end()) values.merge(it->second);
  return values;
}

Status Pipeline::applyOwner(const std::string& owner) { return owners_->apply(owner, valuesOf(owner)); }

Status Pipeline::setParameter(const std::string& owner, const std::string& name, const ParameterValue& value) {
  const ParameterSchema* schema = schemaOf(owner);
  if (!schema) return Status::error("no component '" + owner + "' in this pipeline");
  const ParameterSpec* spec = findSpec(*schema, name);
  if (!spec) return Status::error(owner + ": unknown parameter '" + name + "'");
  auto checked = validateValue(*spec, value);
  if (!checked) return Status::error(owner + ": " + checked.error());
  const ParameterSet previous = configured_[owner];
  configured_[owner].set(name, checked.value());
  if (auto s = applyOwner(owner); !s) {
    configured_[owner] = previous;  // nothing half-applied
    (void)applyOwner(owner);
    return s;
  }
  return Status::ok();
}

// The tracker applies its own overrides; it never hands them out.
void Pipeline::applySchedule(const std::map<std::string, ParameterSet>& scheduled) {
  for (const auto& [owner, overrides] : scheduled) {
    if (owner == kTrackerOwner || !schemaOf(owner)) continue;
    scheduled_[owner] = overrides;
    (void)applyOwner(owner);
  }
}

Status Pipeline::start() {
  if (started_ || !components_.source) return Status::ok();
  FrameSource& source = *components_.source.instance;
  if (auto s = source.open(); !s) return Status::error("source '" + components_.source.id + "': " + s.message());
  if (auto s = source.start(); !s) {
    source.close();
    return Status::error("source '" + components_.source.id + "': " + s.message());
  }
  capabilities_ = source.capabilities();
  started_ = true;
  return Status::ok();
}

void Pipeline::stop() {
  if (!started_ || !components_.source) return;
  (void)components_.source.instance->stop();
  components_.source.instance->close();
  started_ = false;
}

Result<FrameResult> Pipeline::step() {
  if (!components_.source) return Status::error("the pipeline has no source");
  if (!started_)
    if (auto s = start(); !s) return s;
  const auto grabbed_at = std::chrono::steady_clock::now();
  auto frame = components_.source.instance->grab();
  const SourceHealth health = components_.source.instance->health();
  const std::vector<std::string> health_events = healthChangeEvents(components_.source.id, source_health_, health);
  source_health_ = health;
  const StatusCode code = frame.status().code();
  if (!frame && code != StatusCode::Timeout && code != StatusCode::Disconnected) return frame.status();
  FrameResult result = frame ? process(frame.value()) : processMissingFrame(frame.error(), frameTimeAt(grabbed_at));
  result.events.insert(result.events.begin(), health_events.begin(), health_events.end());
  if (auto s = applySourceCommands(takeSourceCommands()); !s) result.events.push_back(s.message());
  return result;
}

SourceCommands Pipeline::takeSourceCommands() {
  SourceCommands commands = pending_;
  pending_ = {};
  return commands;
}

Status Pipeline::applySourceCommands(const SourceCommands& commands) {
  if (!components_.source) return Status::ok();
  FrameSource& source = *components_.source.instance;
  if (commands.source_parameters)
    if (auto s = source.configure(*commands.source_parameters); !s)
      return Status::error("source '" + components_.source.id + "': " + s.message());
  if (commands.exposure_us && capabilities_.exposure_control)
    if (auto s = source.setExposure(*commands.exposure_us); !s) return s;
  if (commands.gain_db && capabilities_.gain_control)
    if (auto s = source.setGain(*commands.gain_db); !s) return s;
  return Status::ok();
}

void Pipeline::setIgnoreMask(const cv::Mat& mask) { ignore_mask_ = mask.empty() ? cv::Mat() : mask.clone(); }

void Pipeline::setExposureMode(ExposureMode mode) {
  exposure_mode_ = mode;
  if (mode == ExposureMode::Manual && manual_exposure_us_) pending_.exposure_us = manual_exposure_us_;
}

Status Pipeline::setManualExposure(double exposure_us) {
  if (!std::isfinite(exposure_us) || exposure_us <= 0.0) return Status::error("exposure must be a positive number of us");
  const double clamped = std::clamp(exposure_us, capabilities_.exposure_min_us, capabilities_.exposure_max_us);
  manual_exposure_us_ = clamped;
  if (exposure_mode_ == ExposureMode::Manual) pending_.exposure_us = clamped;
  return Status::ok();
}

Status Pipeline::setManualGain(double gain_db) {
  if (!std::isfinite(gain_db)) return Status::error("gain must be a finite number of dB");
  manual_gain_db_ = std::clamp(gain_db, capabilities_.gain_min_db, capabilities_.gain_max_db);
  pending_.gain_db = manual_gain_db_;
  return Status::ok();
}

void Pipeline::reset() {
  tracker_->reset();
  identification_->reset();
  filtering_->reset();
  last_pose_.reset();
  search_pose_.reset();
  noise_scale_->reset();
  next_regions_.clear();
  last_state_ = TrackerState::Initializing;
}

std::vector<std::string> Pipeline::detectorIds() const {
  std::vector<std::string> ids;
  for (const auto& detector : components_.detectors) ids.push_back(detector.id);
  return ids;
}

std::vector<std::string> Pipeline::outputIds() const {
  std::vector<std::string> ids;
  for (const auto& output : components_.outputs) ids.push_back(output.id);
  return ids;
}

std::vector<OutputCounters> Pipeline::outputCounters() const {
  std::vector<OutputCounters> counters;
  for (const auto& output : components_.outputs) counters.push_back(output.instance->counters());
  return counters;
}

TrackerState Pipeline::trackerState() const { return tracker_->state(); }

FrameResult Pipeline::process(const FramePtr& frame) {
  FrameResult result;
  // No exception leaves a frame: a plugin that throws, or memory that runs out, fails this
  // frame with the reason and the next frame starts afresh.
  try {
    if (acquire(frame, result)) {
      last_sequence_ = frame->sequence;
      last_frame_ns_ = frame->timestamp_ns;
      last_frame_processed_ = std::chrono::steady_clock::now();
      last_exposure_us_ = frame->exposure_us;
      last_exposure_known_ = frame->exposure_known;
      last_gain_db_ = frame->gain_db;
      last_image_size_ = frame->image.size();
      frame_missing_ = false;
      runStages(frame, result);
    }
  } catch (const std::exception& e) {
    result.frame_problem = std::string("processing failed: ") + e.what();
    result.events.push_back("frame " + std::to_string(result.sequence) + ": " + result.frame_problem);
  }
  // Every frame reaches the outputs, also one no stage could use, so that a receiver sees the
  // state (and that frames still come) whatever happened.
  try {
    StageLog log(result);
    outputs_->publish(result, log);
  } catch (const std::exception& e) {
    result.events.push_back("frame " + std::to_string(result.sequence) + ": output failed: " + e.what());
  }
  return result;
}

FrameResult Pipeline::processMissingFrame(const std::string& why, std::int64_t time_ns) {
  FrameResult result;
  // The tracker's clock never runs backwards, even when the caller's estimate does.
  time_ns = std::max({time_ns, last_frame_ns_, last_missing_ns_});
  last_missing_ns_ = time_ns;
  result.sequence = last_sequence_;
  result.timestamp_ns = time_ns;
  result.exposure_us = last_exposure_known_ ? last_exposure_us_ : std::numeric_limits<double>::quiet_NaN();
  result.gain_db = last_exposure_known_ ? last_gain_db_ : std::numeric_limits<double>::quiet_NaN();
  result.state = tracker_->state();
  if (!frame_missing_) result.events.push_back("no frame after frame " + std::to_string(last_sequence_) + ": " + why);
  frame_missing_ = true;
  StageLog log(result);
  result.single_frame = settings_.mode == PipelineMode::SingleFrame;
  // Nothing carries over from frame to frame in single-frame mode; otherwise the tracker learns
  // that time passed without LEDs.
  if (!result.single_frame) {
    try {
      track(nullptr, static_cast<double>(time_ns) * 1e-9, last_exposure_us_, last_exposure_known_, last_image_size_, result,
            log);
    } catch (const std::exception& e) {
      result.events.push_back(std::string("tracking without a frame failed: ") + e.what());
    }
  }
  // The receivers hear of it too: a controller must know that no pose is coming.
  try {
    outputs_->publish(result, log);
  } catch (const std::exception& e) {
    result.events.push_back(std::string("output failed: ") + e.what());
  }
  return result;
}

std::int64_t Pipeline::frameTimeAt(std::chrono::steady_clock::time_point when) const {
  if (last_frame_processed_ == std::chrono::steady_clock::time_point{})
    return std::chrono::duration_cast<std::chrono::nanoseconds>(when.time_since_epoch()).count();
  const auto elapsed = std::chrono::duration_cast<std::chrono::nanoseconds>(when - last_frame_processed_).count();
  return last_frame_ns_ + std::max<std::int64_t>(elapsed, 0);
}

void Pipeline::runStages(const FramePtr& frame, FrameResult& result) {
  StageLog log(result);
  const bool single_frame = settings_.mode == PipelineMode::SingleFrame;
  result.single_frame = single_frame;

  const DetectorInput input = detectorInputFor(*frame);
  result.regions_of_interest = input.regions_of_interest;
  result.candidates = detection_->detect(input, log);
  {
    auto timer = log.time("fusion");
    result.detections = fuseDetections(result.candidates, *fusion_, sceneScale(&components_.camera));
    if (fusion_->drop_bloom_fragments) dropBloomFragments(result.detections, frame->image, frame->fullScale());
  }
  if (single_frame) {
    identification_->reset();  // a single frame is identified on its own
  } else {
    track(frame.get(), frame->timestamp_s(), frame->exposure_us, frame->exposure_known, frame->image.size(), result, log);
  }
  IdentifierInput identification;
  identification.frame = frame.get();
  identification.detections = &result.detections;
  identification.candidates = identificationCandidates(result);
  identification.tracks = &result.tracks;
  identification.followed_tracks = single_frame ? nullptr : &followed_tracks_;
  identification.colours = blobColours(*frame, result.detections, identification.candidates,
                                       identification.followed_tracks);
  identification.prior_pose = priorPose();
  identification.sequence = !single_frame;
  result.identities = identification_->identify(std::move(identification), log);
  noise_scale_->configure(settings_.noise_scale_window_frames, settings_.noise_scale_min_dof);
  result.measurement = solving_->solve(result.detections, result.identities, priorPose(), log,
                                       single_frame ? nullptr : noise_scale_.get());
  if (!single_frame) {
    rejectThreeLedJump(frame->timestamp_s(), result);
    result.estimate = filtering_->filter(frame->timestamp_ns, result.measurement, log);
    if (result.measurement && result.measurement->valid && !result.measurement->homing_only) {
      last_pose_ = result.measurement->pose;
      if (result.measurement->n_leds >= static_cast<int>(settings_.search_min_leds) && !result.measurement->ambiguous) {
        search_pose_ = result.measurement->pose;
        search_pose_time_s_ = frame->timestamp_s();
      }
    }
  }
}

// Acquire: the frame and its stamps; false when no stage can read it (the reason is an event).
bool Pipeline::acquire(const FramePtr& frame, FrameResult& result) const {
  result.frame = frame;
  result.state = tracker_->state();
  if (!frame) {
    result.events.push_back("no frame");
    return false;
  }
  result.sequence = frame->sequence;
  result.timestamp_ns = frame->timestamp_ns;
  if (frame->exposure_known) {
    result.exposure_us = frame->exposure_us;
    result.gain_db = frame->gain_db;
  } else {
    result.exposure_us = std::numeric_limits<double>::quiet_NaN();
    result.gain_db = std::numeric_limits<double>::quiet_NaN();
  }
  std::string problem = frameProblem(*frame);
  const CameraModel& camera = components_.camera;
  if (problem.empty() && (frame->image.cols != camera.width_px || frame->image.rows != camera.height_px))
    problem = "the image is " + std::to_string(frame->image.cols) + "x" + std::to_string(frame->image.rows) +
              ", the camera model " + std::to_string(camera.width_px) + "x" + std::to_string(camera.height_px);
  if (!problem.empty()) {
    result.frame_problem = problem;
    result.events.push_back("frame " + std::to_string(frame->sequence) + " skipped: " + problem);
    return false;
  }
  return true;
}

DetectorInput Pipeline::detectorInputFor(const Frame& frame) const {
  DetectorInput input;
  input.frame = &frame;
  if (!ignore_mask_.empty() && ignore_mask_.size() == frame.image.size()) input.ignore_mask = ignore_mask_;
  input.regions_of_interest = next_regions_;
  input.camera = &components_.camera;
  input.uuv = &components_.uuv;
  return input;
}

// Track: the tracker's state, its confirmed LEDs and what it asks for next (windows, exposure,
// the stage schedule's parameters).
void Pipeline::track(const Frame* frame, double frame_time_s, double applied_exposure_us, bool exposure_known,
                     cv::Size image_size, FrameResult& result, StageLog& log) {
  TrackerOutput tracked;
  {
    auto timer = log.time("track");
    TrackerInput input;
    input.frame_time_s = frame_time_s;
    input.detections = &result.detections;
    input.applied_exposure_us = applied_exposure_us;
    input.exposure_known = exposure_known;
    input.exposure_min_us = capabilities_.exposure_min_us;
    input.exposure_max_us = capabilities_.exposure_max_us;
    input.exposure_control = capabilities_.exposure_control && exposure_mode_ == ExposureMode::Auto;
    if (last_pose_) input.range_m = last_pose_->range_m();
    input.led_count = components_.uuv.leds.size();
    input.image_size_px = image_size;
    input.scene_scale = sceneScale(&components_.camera);
    // Active search: the recent pose says where the LEDs are (the UUV moves a few pixels a
    // frame; the tracker's search radius covers that).
    if (search_pose_ && tracker_->settings().search_radius_px > 0.0 &&
        frame_time_s - search_pose_time_s_ <= settings_.search_pose_max_age_s)
      input.expected_led_px = expectedLedPixels(*search_pose_, components_.uuv, components_.camera,
                                                settings_.search_hull_margin_m, settings_.search_image_margin_px);
    input.fit_model = [this, frame, &result](const std::vector<std::size_t>& candidates) {
      return fitModel(frame, result, candidates);
    };
    tracked = tracker_->update(input);
  }
  result.state = tracked.state;
  result.tracks = tracked.tracks;
  followed_tracks_ = tracked.tracks;
  followed_tracks_.insert(followed_tracks_.end(), tracked.tentative_tracks.begin(), tracked.tentative_tracks.end());
  result.blob_area_px = tracked.blob_area_px;
  result.exposure_band_low_px = tracker_->exposureController().targetLowAreaPx();
  result.exposure_band_high_px = tracker_->exposureController().targetHighAreaPx();
  result.exposure_command_us = tracked.exposure_command_us;
  for (auto& event : tracked.events) log.event(std::move(event));
  next_regions_ = tracked.regions_of_interest;
  applySchedule(tracked.scheduled_parameters);
  if (exposure_mode_ == ExposureMode::Auto && tracked.exposure_command_us)
    pending_.exposure_us = tracked.exposure_command_us;
  if (tracked.state != TrackerState::Tracking && last_state_ == TrackerState::Tracking) {
    // Leaving Tracking: the next pose is a cold start and the identities' history is stale.
    last_pose_.reset();
    search_pose_.reset();
    identification_->reset();
  }
  // The filter coasts through Lost (its own max_coast_s ends the estimate), so that a dropout
  // shorter than that is bridged and re-joined through its gate; back in Initializing the UUV
  // is to be found again and its history is stale.
  if (tracked.state == TrackerState::Initializing && last_state_ != TrackerState::Initializing) filtering_->reset();
  last_state_ = tracked.state;
}

void Pipeline::rejectThreeLedJump(double frame_time_s, FrameResult& result) const {
  auto& measurement = result.measurement;
  if (!measurement || !measurement->valid || measurement->homing_only || measurement->n_leds != 3 || !search_pose_)
    return;
  const double age_s = std::max(0.0, frame_time_s - search_pose_time_s_);
  const double allowed_m = settings_.threeLedAllowedJump_m(search_pose_->range_m(), age_s);
  const double jump_m = (measurement->pose.position_m - search_pose_->position_m).norm();
  if (jump_m <= allowed_m) return;
  measurement->valid = false;
  std::ostringstream message;
  message << std::fixed << std::setprecision(2) << "three-LED pose " << jump_m
          << " m from the last pose of four or more LEDs (" << age_s << " s before; at most " << allowed_m
          << " m): a wrong root or identity, not used";
  measurement->message = message.str();
  result.events.push_back("frame " + std::to_string(result.sequence) + ": " + measurement->message);
}

ModelFit Pipeline::fitModel(const Frame* frame, const FrameResult& result, const std::vector<std::size_t>& candidates) {
  static const std::vector<Track> kNoTracks;
  // The attempt's events and timings are not the frame's: it runs on every searching frame and
  // is timed within "track".
  FrameResult scratch;
  StageLog log(scratch);
  IdentifierInput identification;
  identification.frame = frame;
  identification.detections = &result.detections;
  identification.candidates = candidates;
  if (frame) identification.colours = blobColours(*frame, result.detections, candidates, nullptr);
  identification.tracks = &kNoTracks;
  // A trial: it must not bias the next attempt nor touch the sequence history a decoder keeps
  // (a successful fit is identified again in Tracking).
  identification.sequence = false;
  const std::vector<LedIdentity> identities = identification_->identify(std::move(identification), log);
  ModelFit fit;
  const std::optional<PoseSolution> solution = solving_->solve(result.detections, identities, std::nullopt, log);
  if (!solution || !solution->valid || solution->homing_only) return fit;
  fit.reprojection_rms_px = solution->reprojection_rms_px;
  fit.range_m = solution->pose.range_m();
  fit.ambiguous = solution->ambiguous;  // the solver stage folds in the identities' ambiguity
  for (const auto& identity : identities) fit.detection_indices.push_back(identity.detection_index);
  return fit;
}

// Which detections may be LEDs: in Tracking mode the confirmed tracks seen this frame, and only
// in the Tracking state; for a single frame the most certain detections.
std::vector<std::size_t> Pipeline::identificationCandidates(const FrameResult& result) const {
  std::vector<std::size_t> candidates;
  if (settings_.mode == PipelineMode::SingleFrame) {
    for (std::size_t i = 0; i < result.detections.size(); ++i)
      if (result.detections[i].certainty >= settings_.single_frame_min_certainty) candidates.push_back(i);
  } else if (result.state == TrackerState::Tracking) {
    for (const auto& track : result.tracks)
      if (track.detection_index >= 0 && static_cast<std::size_t>(track.detection_index) < result.detections.size())
        candidates.push_back(static_cast<std::size_t>(track.detection_index));
  }
  return candidates;
}

std::optional<Pose> Pipeline::priorPose() const {
  if (settings_.mode == PipelineMode::SingleFrame) return std::nullopt;
  return last_pose_;
}

}  // namespace docksight::core
