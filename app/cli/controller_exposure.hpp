#pragma once
// The closed-loop exposure of `docksight-cli simulate`: the tracker of a pipeline (the default
// configuration, or the one named) runs on every rendered frame in tracking mode and its
// exposure command sets the next frame's exposure, as it would on the camera.
#include <memory>
#include <optional>
#include <string>

#include "docksight/simulator/exposure_schedule.hpp"
#include "docksight/simulator/simulation_run.hpp"
#include "docksight/status.hpp"

namespace docksight::cli {

struct ControllerExposure final {
  core::ExposureFeedback feedback;
  double initial_exposure_us = 0.0;  // the configured source's exposure before any command
};

// `config_path` empty: the default configuration. The pipeline uses the believed camera and
// UUV files, the run's own.
core::Result<ControllerExposure> controllerExposure(const std::string& config_path, const std::string& camera_path,
                                                    const std::string& uuv_path);

// Sets how a run's exposure is chosen from simulate's --exposure mode (auto, operator,
// controller, truth) unless a fixed exposure or schedule is already set: the trial operator's,
// or the tracker's controller in closed loop built on these camera and UUV files.
core::Status chooseExposureSource(core::SimulationRunOptions& options, const std::string& mode,
                                  const std::string& controller_config, const std::string& camera_path,
                                  const std::string& uuv_path);

}  // namespace docksight::cli
