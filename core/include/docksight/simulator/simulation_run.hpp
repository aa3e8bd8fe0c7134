#pragma once
// Runs a scenario through the renderer into a sequence directory (camera.json, uuv.json,
// frames/, frames.csv, truth.csv): the work behind `docksight-cli simulate`. With an error
// budget it renders a drawn true world and writes the models the user believes.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "docksight/camera_model.hpp"
#include "docksight/pose.hpp"
#include "docksight/simulator/exposure_schedule.hpp"
#include "docksight/simulator/error_budget.hpp"
#include "docksight/simulator/lens_cover.hpp"
#include "docksight/simulator/scenario.hpp"
#include "docksight/simulator/simulator.hpp"
#include "docksight/status.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

struct SimulationRunOptions final {
  std::string scenario = "docking";
  ScenarioOptions scenario_options;
  std::string out_directory;
  // Each frame's exposure, by the first of these that is set:
  //  - a fixed exposure for every frame;
  std::optional<double> exposure_us;
  //  - an operator's schedule;
  std::optional<ExposureSchedule> exposure_schedule;
  //  - the trial operator's: for each test setting, the exposure that suits the scenario's
  //    operator reference (a nominal view of the setting, not the frame's own pose), held over
  //    all the setting's poses; refused for a scenario without an operator;
  bool operator_exposure = false;
  //  - closed loop: every rendered frame goes to the feedback (a tracker's exposure controller),
  //    whose answer applies from the next frame on, starting at `initial_exposure_us`;
  ExposureFeedback exposure_feedback;
  double initial_exposure_us = 10000.0;
  //    at each new pose of a scenario that holds poses, this many frames are rendered for the
  //    feedback alone before the first written one (the exposure settles, as a trial's operator
  //    waits for it before recording the pose);
  int settle_frames = 0;
  //  - none of these: SceneRenderer::autoExposure_us of the true pose (the brightest LED's peak
  //    near full scale), an oracle no camera has; for comparisons only.
  double gain_db = 0.0;
  // Write into a directory that holds other files (never into an existing sequence).
  bool into_non_empty_directory = false;
  // Render a true world drawn from this budget (true_world.hpp) while camera.json and uuv.json
  // keep the given, believed models; the directory also gets truth-camera.json, truth-uuv.json
  // and error-budget.json. Unset: the given models are rendered and nothing more is written.
  std::optional<ErrorBudget> error_budget;
  std::string error_budget_source;  // the name or path it came from, for error-budget.json
  std::uint64_t world_seed = 1;     // the true world's draw; independent of the noise seed
  // Motion blur, fixed-pattern noise, hot pixels, edge blur (all off: the ideal camera). With
  // motion blur each frame's exposure ends at the pose interpolated toward the next sample
  // (exposureEndPose).
  ImageEffects image_effects;
  // A camera of a rig (simulate --rig): the camera's pose in the scenario's frame, which is
  // then the rig's common frame. Every true pose is carried into this camera's axes before it
  // is rendered and written to truth.csv. Unset: the scenario's frame is the camera's.
  std::optional<Pose> camera_mount;
  // The pixel noise stream (RenderRequest::seed); unset: scenario_options.seed. The cameras of
  // a rig share the scenario's seed (the same motion) and differ in their noise.
  std::optional<std::uint64_t> noise_seed;
  // Moments the lens is covered (lens_cover.hpp): those frames are rendered dark, with no LED
  // visible in their truth; the scenario's motion and the exposure control go on as ever.
  std::vector<CoverInterval> lens_covered;
};

// The files a run with an error budget writes beside the sequence.
inline constexpr const char* kTruthCameraFile = "truth-camera.json";
inline constexpr const char* kTruthUuvFile = "truth-uuv.json";
inline constexpr const char* kErrorBudgetRecordFile = "error-budget.json";

struct SimulationRunSummary final {
  std::size_t frames_written = 0;
  std::string directory;
  bool stopped = false;  // `progress` asked to stop before the last frame
};

// Renders every sample of the scenario and writes it. `progress` (optional) is called after
// each frame with (frames done, frames total) and returns false to stop there: the frames
// written so far are a complete sequence.
Result<SimulationRunSummary> runSimulation(
    const SimulationRunOptions& options, const CameraModel& camera, const UuvModel& uuv,
    const std::function<bool(std::size_t, std::size_t)>& progress = {});

}  // namespace docksight::core
