#pragma once
// Runs a scenario through the renderer into a sequence directory (camera.json, uuv.json,
// frames/, frames.csv, truth.csv): the work behind `docksight-cli simulate`.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "docksight/camera_model.hpp"
#include "docksight/simulator/scenario.hpp"
#include "docksight/simulator/simulator.hpp"
#include "docksight/status.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

struct SimulationRunOptions final {
  std::string scenario = "docking";
  ScenarioOptions scenario_options;
  std::string out_directory;
  // Fixed exposure for every frame; unset: each frame gets SceneRenderer::autoExposure_us
  // (the brightest LED's peak near full scale), as an operator would have set it.
  std::optional<double> exposure_us;
  double gain_db = 0.0;
  // Write into a directory that holds other files (never into an existing sequence).
  bool into_non_empty_directory = false;
  // Motion blur, fixed-pattern noise, hot pixels, edge blur (all off: the ideal camera). With
  // motion blur each frame's exposure ends at the pose interpolated toward the next sample
  // (exposureEndPose).
  ImageEffects image_effects;
};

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
