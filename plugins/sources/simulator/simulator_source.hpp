#pragma once
// The simulator as a FrameSource: a scenario's poses and conditions rendered by SceneRenderer,
// with the exposure and gain the host commands applied to the following frames.
#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <utility>

#include <string>

#include "docksight/interfaces/frame_source.hpp"
#include "docksight/parameter_binding.hpp"
#include "docksight/simulator/manual_pilot.hpp"
#include "docksight/simulator/error_budget.hpp"
#include "docksight/simulator/scenario.hpp"
#include "docksight/simulator/simulator.hpp"

namespace docksight::plugins::simulator {

// The scenario flown by the operator instead of generated (see ManualPilot).
inline constexpr const char* kManualScenario = "manual";
inline constexpr double kManualStartRange_m = 8.0;
// The camera and uuv_model parameters' value for the scenario's own models, and the models of a
// scenario that names none.
inline constexpr const char* kScenarioModels = "scenario";
inline constexpr const char* kDefaultCameraName = "camera-696x520";
inline constexpr const char* kDefaultUuvModel = "models/iver2-5led.json";

// Each member is a parameter of metadata.json. A negative condition keeps the scenario's own.
struct SimulatorSettings final {
  std::string scenario;
  std::int64_t seed{};
  std::int64_t frames{};
  bool loop{};
  bool real_time{};
  double frame_rate_hz{};
  double depth_m{};
  double turbidity{};
  double led_current_ma{};
  double ambient{};
  int distractors{};
  int stray_lights{};
  double start_range_m{};
  double approach_speed_mps{};
  double pilot_surge_mps{};
  double pilot_sway_mps{};
  double pilot_heave_mps{};
  double pilot_yaw_rate_dps{};
  double current_drift_mps{};
  bool sun_glare{};
  bool flashing{};
  double flash_dim_fraction{};
  bool clutter_structures{};
  bool motion_blur{};
  double prnu_fraction{};
  double dsnu_e{};
  double hot_pixel_fraction{};
  double hot_pixel_dark_current_e_per_s{};
  double edge_psf_growth{};
  std::int64_t camera_seed{};
  int exposure_latency_frames{};
  double exposure_us{};
  double gain_db{};
  std::string camera;
  std::string uuv_model;
  std::string error_budget;
  std::int64_t world_seed{};
};

const core::ParameterBinder<SimulatorSettings>& simulatorParameterBinder();

class SimulatorSource final : public core::FrameSource {
 public:
  explicit SimulatorSource(core::PluginContext context);

  core::Status configure(const core::ParameterSet& parameters) override;
  core::Status open() override;
  core::Status start() override;
  core::Status stop() override;
  void close() override;
  core::Result<core::FramePtr> grab() override;

  core::SourceCapabilities capabilities() const override;
  // The command takes effect exposure_latency_frames frames later; exposureUs() reads back the
  // last command at once (as a camera's register does), each frame carries what it was exposed
  // with.
  core::Status setExposure(double exposure_us) override;
  double exposureUs() const override { return exposure_us_; }
  core::Status setGain(double gain_db) override;
  double gainDb() const override { return gain_db_; }
  core::CameraModel cameraModel() const override { return camera_; }
  std::optional<core::UuvModel> uuvModel() const override;

 private:
  core::ScenarioOptions scenarioOptions() const;
  std::string resourcePath(const std::string& relative) const;
  // The camera and UUV models the parameters name.
  core::Result<std::pair<core::CameraModel, core::UuvModel>> loadModels() const;
  // The model files the settings name (the scenario's own for "scenario"), resource-relative.
  static std::string cameraFileOf(const SimulatorSettings& settings);
  static std::string uuvFileOf(const SimulatorSettings& settings);
  void applyInitialExposure();
  bool manual() const { return settings_.scenario == kManualScenario; }
  // Builds what the settings' scenario needs (the generated scenario, or the manual run's
  // conditions) without touching the source until it all worked. `restart_manual` puts the
  // pilot back at its start pose; otherwise only its rates and the conditions change.
  core::Status prepareScenario(bool restart_manual);
  core::Result<core::SceneConditions> manualConditions() const;
  core::PilotRates pilotRates() const;
  core::ImageEffects imageEffects() const;
  // The exposure of the frame about to be rendered: the latest command whose latency is over.
  double exposureForNextFrame();
  // Where the UUV is when the exposure of the sample just taken ends (motion blur).
  std::optional<core::Pose> exposureEndPose(double exposure_us) const;
  // The next frame's pose, conditions and timestamp, or end of stream.
  core::Result<core::ScenarioSample> nextSample(std::int64_t frame_period_ns);

  core::PluginContext context_;
  SimulatorSettings settings_;
  bool open_ = false;
  bool started_ = false;
  core::CameraModel camera_;
  core::UuvModel uuv_;
  // Set when the settings name an error budget other than none: the renderer draws a true world
  // from it, camera_ and uuv_ stay the believed models the pipeline is given.
  std::optional<core::ErrorBudget> budget_;
  std::unique_ptr<core::Scenario> scenario_;
  std::unique_ptr<core::SceneRenderer> renderer_;
  core::ManualPilot pilot_;
  core::SceneConditions manual_conditions_;
  std::optional<std::int64_t> last_timestamp_ns_;  // of the last frame delivered
  std::uint64_t manual_frames_ = 0;                // delivered since the manual run (re)started
  std::size_t next_index_ = 0;
  std::uint64_t sequence_ = 0;
  std::int64_t loop_offset_ns_ = 0;
  double exposure_us_{};          // the last command, as the camera quantised it
  double applied_exposure_us_{};  // what the frames are exposed with
  std::deque<std::pair<std::uint64_t, double>> pending_exposures_;  // (first frame, exposure)
  double gain_db_{};
  std::chrono::steady_clock::time_point next_due_;
};

}  // namespace docksight::plugins::simulator
