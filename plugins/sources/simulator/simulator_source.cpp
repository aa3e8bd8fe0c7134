#include "simulator_source.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <thread>

#include "docksight/io/model_files.hpp"
#include "docksight/simulator/exposure_motion.hpp"
#include "docksight/simulator/true_world.hpp"
#include "plugin_metadata.hpp"

namespace docksight::plugins::simulator {

using core::Result;
using core::Status;

namespace {

// Exposure and gain limits of the simulated camera (SceneRenderer's), and their steps.
constexpr double kExposureStep_us = 1.0;
constexpr double kMaxGain_db = 24.0;
constexpr double kGainStep_db = 0.1;

std::optional<double> overrideOf(double value) {
  if (value < 0.0) return std::nullopt;  // -1: the scenario's own value
  return value;
}

}  // namespace

const core::ParameterBinder<SimulatorSettings>& simulatorParameterBinder() {
  using S = SimulatorSettings;
  static const core::ParameterBinder<S> binder(core::schemaFromMetadataJson(kMetadataJson),
                                               {{"scenario", &S::scenario},
                                                {"seed", &S::seed},
                                                {"frames", &S::frames},
                                                {"loop", &S::loop},
                                                {"real_time", &S::real_time},
                                                {"frame_rate_hz", &S::frame_rate_hz},
                                                {"depth_m", &S::depth_m},
                                                {"turbidity", &S::turbidity},
                                                {"led_current_ma", &S::led_current_ma},
                                                {"ambient", &S::ambient},
                                                {"distractors", &S::distractors},
                                                {"stray_lights", &S::stray_lights},
                                                {"start_range_m", &S::start_range_m},
                                                {"approach_speed_mps", &S::approach_speed_mps},
                                                {"pilot_surge_mps", &S::pilot_surge_mps},
                                                {"pilot_sway_mps", &S::pilot_sway_mps},
                                                {"pilot_heave_mps", &S::pilot_heave_mps},
                                                {"pilot_yaw_rate_dps", &S::pilot_yaw_rate_dps},
                                                {"current_drift_mps", &S::current_drift_mps},
                                                {"sun_glare", &S::sun_glare},
                                                {"flashing", &S::flashing},
                                                {"flash_dim_fraction", &S::flash_dim_fraction},
                                                {"clutter_structures", &S::clutter_structures},
                                                {"motion_blur", &S::motion_blur},
                                                {"prnu_fraction", &S::prnu_fraction},
                                                {"dsnu_e", &S::dsnu_e},
                                                {"hot_pixel_fraction", &S::hot_pixel_fraction},
                                                {"hot_pixel_dark_current_e_per_s", &S::hot_pixel_dark_current_e_per_s},
                                                {"edge_psf_growth", &S::edge_psf_growth},
                                                {"camera_seed", &S::camera_seed},
                                                {"exposure_latency_frames", &S::exposure_latency_frames},
                                                {"exposure_us", &S::exposure_us},
                                                {"gain_db", &S::gain_db},
                                                {"camera", &S::camera},
                                                {"uuv_model", &S::uuv_model},
                                                {"error_budget", &S::error_budget},
                                                {"world_seed", &S::world_seed}});
  return binder;
}

SimulatorSource::SimulatorSource(core::PluginContext context)
    : context_(std::move(context)), settings_(simulatorParameterBinder().defaults()) {
  applyInitialExposure();
}

void SimulatorSource::applyInitialExposure() {
  exposure_us_ = std::clamp(std::round(settings_.exposure_us), core::SceneRenderer::kMinExposure_us,
                            core::SceneRenderer::kMaxExposure_us);
  gain_db_ = std::clamp(settings_.gain_db, 0.0, kMaxGain_db);
  applied_exposure_us_ = exposure_us_;
  pending_exposures_.clear();
}

core::ImageEffects SimulatorSource::imageEffects() const {
  core::ImageEffects effects;
  effects.motion_blur = settings_.motion_blur;
  effects.prnu_fraction = settings_.prnu_fraction;
  effects.dsnu_e = settings_.dsnu_e;
  effects.hot_pixel_fraction = settings_.hot_pixel_fraction;
  effects.hot_pixel_dark_current_e_per_s = settings_.hot_pixel_dark_current_e_per_s;
  effects.edge_psf_growth = settings_.edge_psf_growth;
  effects.camera_seed = static_cast<std::uint64_t>(settings_.camera_seed);
  return effects;
}

core::ScenarioOptions SimulatorSource::scenarioOptions() const {
  core::ScenarioOptions options;
  options.seed = static_cast<std::uint64_t>(settings_.seed);
  options.frames = static_cast<std::size_t>(settings_.frames);
  options.frame_rate_hz = settings_.frame_rate_hz;
  options.depth_m = overrideOf(settings_.depth_m);
  options.attenuation_per_m = overrideOf(settings_.turbidity);
  options.led_current_ma = overrideOf(settings_.led_current_ma);
  options.ambient_scale = overrideOf(settings_.ambient);
  options.distractor_count = settings_.distractors;
  options.stray_light_count = settings_.stray_lights;
  options.start_range_m = overrideOf(settings_.start_range_m);
  options.approach_speed_mps = overrideOf(settings_.approach_speed_mps);
  if (settings_.sun_glare) options.sun_glare = true;
  if (settings_.flashing) options.flashing = true;
  options.flash_dim_fraction = settings_.flash_dim_fraction;
  if (settings_.clutter_structures) options.clutter_structures = true;
  return options;
}

std::string SimulatorSource::resourcePath(const std::string& relative) const {
  const std::filesystem::path path(relative);
  if (path.is_absolute()) return relative;
  return (std::filesystem::path(context_.resource_dir) / path).string();
}

std::string SimulatorSource::cameraFileOf(const SimulatorSettings& settings) {
  if (settings.camera != kScenarioModels) return "models/" + settings.camera + ".json";
  if (const auto own = core::scenarioModels(settings.scenario)) return own->camera;
  return std::string("models/") + kDefaultCameraName + ".json";
}

std::string SimulatorSource::uuvFileOf(const SimulatorSettings& settings) {
  if (settings.uuv_model != kScenarioModels) return settings.uuv_model;
  if (const auto own = core::scenarioModels(settings.scenario)) return own->uuv;
  return kDefaultUuvModel;
}

core::Result<std::pair<core::CameraModel, core::UuvModel>> SimulatorSource::loadModels() const {
  const std::string& camera_name = settings_.camera;
  if (camera_name.find('/') != std::string::npos || camera_name.find("..") != std::string::npos)
    return Status::error("simulator: camera must name a model in the resources' models folder, got '" + camera_name + "'");
  auto camera = core::loadCameraModel(resourcePath(cameraFileOf(settings_)));
  if (!camera) return Status::error("simulator: " + camera.error());
  auto uuv = core::loadUuvModel(resourcePath(uuvFileOf(settings_)));
  if (!uuv) return Status::error("simulator: " + uuv.error());
  return std::pair{camera.value(), uuv.value()};
}

Status SimulatorSource::configure(const core::ParameterSet& parameters) {
  auto next = simulatorParameterBinder().apply(parameters, settings_);
  if (!next) return Status::error(std::string(kPluginId) + ": " + next.error());
  if (open_) {
    if (cameraFileOf(next.value()) != cameraFileOf(settings_))
      return Status::error(std::string(kPluginId) + ": 'camera' cannot change while the source is open (scenario '" +
                           next->scenario + "' renders with " + cameraFileOf(next.value()) + ", the open source with " +
                           cameraFileOf(settings_) + ")");
    if (uuvFileOf(next.value()) != uuvFileOf(settings_))
      return Status::error(std::string(kPluginId) + ": 'uuv_model' cannot change while the source is open (scenario '" +
                           next->scenario + "' renders with " + uuvFileOf(next.value()) + ", the open source with " +
                           uuvFileOf(settings_) + ")");
    if (next->error_budget != settings_.error_budget || next->world_seed != settings_.world_seed)
      return Status::error(std::string(kPluginId) + ": 'error_budget' and 'world_seed' cannot change while the source is open");
  }
  const SimulatorSettings previous = settings_;
  settings_ = std::move(next).value();
  if (!open_) {
    // The models are known as soon as their parameters are: the host reads the camera model
    // before it opens the source.
    auto models = loadModels();
    if (!models) {
      settings_ = previous;
      return models.status();
    }
    camera_ = models->first;
    uuv_ = models->second;
    applyInitialExposure();
    return Status::ok();
  }
  // Live: the conditions change from the next frame; a new generated scenario starts at its
  // beginning; the manual run keeps the UUV where the operator flew it unless its start range
  // or the scenario changed.
  const bool restart_manual = settings_.scenario != previous.scenario || settings_.start_range_m != previous.start_range_m;
  if (Status effects = renderer_->setImageEffects(imageEffects()); !effects) {
    settings_ = previous;
    return effects;
  }
  if (auto prepared = prepareScenario(restart_manual); !prepared) {
    settings_ = previous;
    (void)renderer_->setImageEffects(imageEffects());  // the previous effects, valid before
    return prepared;
  }
  if (settings_.scenario != previous.scenario) next_index_ = 0;
  return Status::ok();
}

core::PilotRates SimulatorSource::pilotRates() const {
  return core::PilotRates{.surge_mps = settings_.pilot_surge_mps,
                          .sway_mps = settings_.pilot_sway_mps,
                          .heave_mps = settings_.pilot_heave_mps,
                          .yaw_rate_dps = settings_.pilot_yaw_rate_dps};
}

core::Result<core::SceneConditions> SimulatorSource::manualConditions() const {
  // The docking scenario's water, light and LEDs with the options over them; its first sample
  // carries them (and the drifting fish the options ask for).
  core::ScenarioOptions options = scenarioOptions();
  options.frames = 1;
  options.start_range_m.reset();
  auto docking = core::makeScenario("docking", options);
  if (!docking) return Status::error(std::string(kPluginId) + ": manual: " + docking.error());
  const auto first = docking.value()->sample(0);
  if (!first) return Status::error(std::string(kPluginId) + ": manual: the docking scenario has no conditions");
  return first->conditions;
}

Status SimulatorSource::prepareScenario(bool restart_manual) {
  if (manual()) {
    const double start_range_m = settings_.start_range_m < 0.0 ? kManualStartRange_m : settings_.start_range_m;
    if (auto why = core::ManualPilot::problemOf(pilot_.limits(), start_range_m))
      return Status::error(std::string(kPluginId) + ": manual: " + *why);
    auto conditions = manualConditions();
    if (!conditions) return conditions.status();
    manual_conditions_ = std::move(conditions).value();
    if (restart_manual) {
      pilot_.restart(start_range_m);
      manual_frames_ = 0;
    }
    pilot_.setRates(pilotRates());
    pilot_.setCurrentDrift(settings_.current_drift_mps);
    scenario_.reset();
    return Status::ok();
  }
  auto scenario = core::makeScenario(settings_.scenario, scenarioOptions());
  if (!scenario) return Status::error(std::string(kPluginId) + ": " + scenario.error());
  scenario_ = std::move(scenario).value();
  return Status::ok();
}

Status SimulatorSource::open() {
  if (open_) return Status::ok();
  auto models = loadModels();
  if (!models) return models.status();
  const auto& [camera, uuv] = models.value();
  const std::string camera_name = cameraFileOf(settings_);
  // What is rendered: the believed models, or a true world drawn around them from the budget.
  core::TrueWorld world{camera, uuv, {}};
  std::optional<core::ErrorBudget> budget;
  if (settings_.error_budget != "none") {
    auto loaded = core::loadErrorBudget(settings_.error_budget);
    if (!loaded) return Status::error("simulator: error_budget: " + loaded.error());
    if (auto why = camera.validate()) return Status::error("simulator: camera model: " + *why);
    if (auto why = uuv.validate()) return Status::error("simulator: UUV model: " + *why);
    auto drawn = core::drawTrueWorld(camera, uuv, loaded.value(), static_cast<std::uint64_t>(settings_.world_seed));
    if (!drawn) return Status::error("simulator: error_budget " + settings_.error_budget + ": " + drawn.error());
    world = std::move(drawn).value();
    budget = std::move(loaded).value();
  }
  std::unique_ptr<core::SceneRenderer> renderer;
  try {
    renderer = std::make_unique<core::SceneRenderer>(world.camera, world.uuv);
  } catch (const std::exception& e) {  // e.g. no memory for a camera this large
    return Status::error(std::string("simulator: cannot set up the renderer: ") + e.what());
  }
  if (auto why = renderer->problem()) return Status::error("simulator: " + *why);
  if (Status effects = renderer->setImageEffects(imageEffects()); !effects) return effects;
  if (auto prepared = prepareScenario(true); !prepared) return prepared;
  camera_ = camera;
  uuv_ = uuv;
  renderer_ = std::move(renderer);
  budget_ = std::move(budget);
  next_index_ = 0;
  sequence_ = 0;
  loop_offset_ns_ = 0;
  applied_exposure_us_ = exposure_us_;  // the camera starts with the last setting
  pending_exposures_.clear();
  open_ = true;
  last_timestamp_ns_.reset();
  if (manual())
    context_.info("simulator: scenario manual from " + std::to_string(pilot_.startRange()) + " m, camera " + camera_name);
  else
    context_.info("simulator: scenario " + scenario_->name() + ", " + std::to_string(scenario_->frameCount()) +
                  " frames, camera " + camera_name);
  return Status::ok();
}

Status SimulatorSource::start() {
  if (!open_) return Status::error("simulator: start() before open()");
  started_ = true;
  next_due_ = std::chrono::steady_clock::now();
  return Status::ok();
}

Status SimulatorSource::stop() {
  started_ = false;
  return Status::ok();
}

void SimulatorSource::close() {
  started_ = false;
  open_ = false;
  scenario_.reset();
  renderer_.reset();
}

Result<core::FramePtr> SimulatorSource::grab() {
  if (!open_ || !started_) return Status::error("simulator: grab() needs open() and start() first");
  const double frame_rate_hz = settings_.frame_rate_hz;
  const auto frame_period_ns = static_cast<std::int64_t>(std::llround(1e9 / frame_rate_hz));
  auto sample = nextSample(frame_period_ns);
  if (!sample) return sample.status();
  core::RenderRequest request;
  const std::uint64_t world_seed = static_cast<std::uint64_t>(settings_.world_seed);
  request.pose = budget_ ? core::vibratedPose(sample->pose, *budget_, world_seed, sequence_) : sample->pose;
  request.conditions = sample->conditions;
  request.exposure_us = exposureForNextFrame();
  request.gain_db = gain_db_;
  request.seed = static_cast<std::uint64_t>(settings_.seed);
  request.frame_index = sequence_;
  request.timestamp_ns = sample->timestamp_ns;
  if (settings_.motion_blur) request.end_pose = exposureEndPose(request.exposure_us);

  if (settings_.real_time) {
    // A camera delivers a frame per frame period, or per exposure when that is longer.
    std::this_thread::sleep_until(next_due_);
    const double period_s = std::max(1.0 / frame_rate_hz, request.exposure_us * 1e-6);
    next_due_ = std::max(next_due_, std::chrono::steady_clock::now() - std::chrono::seconds(1)) +
                std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(period_s));
  }
  Result<core::Frame> frame = Status::error("simulator: no frame");
  try {
    frame = renderer_->render(request);
  } catch (const std::exception& e) {  // e.g. no memory for the frame
    return Status::error("simulator: frame " + std::to_string(sequence_) + " cannot be rendered: " + e.what());
  }
  if (!frame) return frame.status();
  if (budget_ && frame->truth) {
    // The truth is the scenario's pose: a vibrating camera's turn is an error of the tracker's
    // view, and the simulator needs no surveyed reference (the budget's reference_truth part).
    auto truth = std::make_shared<core::GroundTruth>(*frame->truth);
    truth->pose = sample->pose;
    frame->truth = std::move(truth);
  }
  frame->camera_id = kPluginId;
  last_timestamp_ns_ = request.timestamp_ns;
  ++sequence_;
  return core::FramePtr(std::make_shared<const core::Frame>(std::move(frame).value()));
}

Result<core::ScenarioSample> SimulatorSource::nextSample(std::int64_t frame_period_ns) {
  if (manual()) {
    if (settings_.frames > 0 && manual_frames_ >= static_cast<std::uint64_t>(settings_.frames)) return Status::endOfStream();
    // One frame period of flight between frames, by frame time: the same rates give the same
    // run however fast the frames are rendered. The run's first frame shows the start pose.
    if (manual_frames_ > 0) pilot_.advance(static_cast<double>(frame_period_ns) * 1e-9);
    core::ScenarioSample sample;
    sample.pose = pilot_.pose();
    sample.conditions = manual_conditions_;
    sample.timestamp_ns = last_timestamp_ns_ ? *last_timestamp_ns_ + frame_period_ns : 0;
    ++manual_frames_;
    return sample;
  }
  if (!scenario_) return Status::error("simulator: no scenario");
  if (next_index_ >= scenario_->frameCount()) {
    if (!settings_.loop || scenario_->frameCount() == 0) return Status::endOfStream();
    loop_offset_ns_ += static_cast<std::int64_t>(scenario_->frameCount()) * frame_period_ns;
    next_index_ = 0;
  }
  auto sample = scenario_->sample(next_index_);
  if (!sample) return Status::endOfStream();
  sample->timestamp_ns += loop_offset_ns_;
  ++next_index_;
  return std::move(sample).value();
}

double SimulatorSource::exposureForNextFrame() {
  while (!pending_exposures_.empty() && pending_exposures_.front().first <= sequence_) {
    applied_exposure_us_ = pending_exposures_.front().second;
    pending_exposures_.pop_front();
  }
  return applied_exposure_us_;
}

std::optional<core::Pose> SimulatorSource::exposureEndPose(double exposure_us) const {
  if (manual()) {
    // The operator's rates hold during the exposure: fly a copy of the pilot ahead.
    core::ManualPilot ahead = pilot_;
    ahead.advance(exposure_us * 1e-6);
    return ahead.pose();
  }
  if (!scenario_ || next_index_ == 0) return std::nullopt;
  return core::exposureEndPose(*scenario_, next_index_ - 1, exposure_us);
}

core::SourceCapabilities SimulatorSource::capabilities() const {
  core::SourceCapabilities caps;
  caps.live = settings_.real_time;
  caps.exposure_control = true;
  caps.gain_control = true;
  caps.ground_truth = true;
  caps.exposure_min_us = core::SceneRenderer::kMinExposure_us;
  caps.exposure_max_us = core::SceneRenderer::kMaxExposure_us;
  caps.gain_min_db = 0.0;
  caps.gain_max_db = kMaxGain_db;
  caps.frame_rate_hz = settings_.frame_rate_hz;
  return caps;
}

Status SimulatorSource::setExposure(double exposure_us) {
  if (!std::isfinite(exposure_us)) return Status::error("simulator: exposure must be a finite number of microseconds");
  // Like a camera: clamp to the limits and quantise to the exposure step; read back the result.
  exposure_us_ = std::clamp(std::round(exposure_us / kExposureStep_us) * kExposureStep_us,
                            core::SceneRenderer::kMinExposure_us, core::SceneRenderer::kMaxExposure_us);
  // A camera applies a new exposure to a frame whose integration has not begun: the next
  // frame, or one or two later when the command waits for frames already under way.
  const std::uint64_t first_frame = sequence_ + static_cast<std::uint64_t>(settings_.exposure_latency_frames);
  // A later command for the same frame replaces the earlier one (also when the latency was just
  // shortened: the newest command wins).
  while (!pending_exposures_.empty() && pending_exposures_.back().first >= first_frame) pending_exposures_.pop_back();
  pending_exposures_.emplace_back(first_frame, exposure_us_);
  return Status::ok();
}

Status SimulatorSource::setGain(double gain_db) {
  if (!std::isfinite(gain_db)) return Status::error("simulator: gain must be a finite number of dB");
  gain_db_ = std::clamp(std::round(gain_db / kGainStep_db) * kGainStep_db, 0.0, kMaxGain_db);
  return Status::ok();
}

std::optional<core::UuvModel> SimulatorSource::uuvModel() const {
  if (uuv_.leds.empty()) return std::nullopt;  // no model loaded yet
  return uuv_;
}

}  // namespace docksight::plugins::simulator
