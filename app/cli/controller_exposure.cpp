#include "controller_exposure.hpp"

#include <filesystem>

#include "docksight/config.hpp"
#include "docksight/parameter_owners.hpp"
#include "docksight/pipeline/pipeline.hpp"
#include "docksight/plugin_registry.hpp"
#include "docksight/simulator/scenario.hpp"

namespace docksight::cli {

namespace {

// Members go in reverse order: the pipeline before the registry that holds its plugins' code.
struct ControllerLoop final {
  std::unique_ptr<core::PluginRegistry> registry;
  std::unique_ptr<core::Pipeline> pipeline;
};

}  // namespace

core::Result<ControllerExposure> controllerExposure(const std::string& config_path, const std::string& camera_path,
                                                    const std::string& uuv_path) {
  core::PipelineOverrides overrides;
  if (!config_path.empty()) overrides.config_path = config_path;
  overrides.outputs = std::vector<std::string>{};  // nothing leaves the controller's pipeline
  auto configuration = core::resolveConfiguration(overrides);
  if (!configuration) return configuration.status();
  configuration->camera_path = std::filesystem::absolute(camera_path).string();
  configuration->uuv_path = std::filesystem::absolute(uuv_path).string();
  configuration->parameters[std::string(core::kPipelineOwner)].insert("mode", "tracking");
  auto loop = std::make_shared<ControllerLoop>();
  loop->registry = core::loadInstalledPlugins();
  auto pipeline = core::Pipeline::create(*loop->registry, configuration.value());
  if (!pipeline) return core::Status::error("the exposure controller's pipeline: " + pipeline.error());
  if (!pipeline.value()->sourceCapabilities().exposure_control)
    return core::Status::error("the exposure controller's pipeline: its source (" + configuration->source +
                               ") takes no exposure commands, so its tracker sends none");
  ControllerExposure controller;
  controller.initial_exposure_us =
      pipeline.value()->valuesOf(pipeline.value()->sourceId()).getDouble("exposure_us", 10000.0);
  loop->pipeline = std::move(pipeline).value();
  controller.feedback = [loop](const core::Frame& frame) -> std::optional<double> {
    loop->pipeline->process(std::make_shared<const core::Frame>(frame));
    return loop->pipeline->takeSourceCommands().exposure_us;
  };
  return controller;
}

core::Status chooseExposureSource(core::SimulationRunOptions& options, const std::string& mode,
                                  const std::string& controller_config, const std::string& camera_path,
                                  const std::string& uuv_path) {
  // A scenario whose camera sets its own exposure (pool) takes it by default.
  if (!options.exposure_us && !options.exposure_schedule && mode == "auto") {
    core::ScenarioOptions probe = options.scenario_options;
    probe.frames = 1;
    if (auto scenario = core::makeScenario(options.scenario, probe); scenario)
      options.exposure_us = scenario.value()->cameraExposure_us();
  }
  const bool fixed = options.exposure_us || options.exposure_schedule;
  const bool has_operator = core::scenarioHasOperator(options.scenario);
  options.operator_exposure = !fixed && (mode == "operator" || (mode == "auto" && has_operator));
  const bool closed_loop = !fixed && (mode == "controller" || (mode == "auto" && !has_operator));
  if (!closed_loop) return core::Status::ok();
  auto controller = controllerExposure(controller_config, camera_path, uuv_path);
  if (!controller) return controller.status();
  options.exposure_feedback = std::move(controller->feedback);
  options.initial_exposure_us = controller->initial_exposure_us;
  return core::Status::ok();
}

}  // namespace docksight::cli
