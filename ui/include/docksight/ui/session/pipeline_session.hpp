#pragma once
// One running pipeline as the console holds it: the registry whose plugins it uses, the
// configuration it was built from, and the threaded runner. The registry outlives the runner
// (the plugins' code must stay loaded while their objects live).
#include <memory>
#include <string>

#include "docksight/config.hpp"
#include "docksight/pipeline/pipeline.hpp"
#include "docksight/pipeline/pipeline_runner.hpp"
#include "docksight/plugin_registry.hpp"
#include "docksight/status.hpp"

namespace docksight::ui {

// The registry on PluginRegistry::defaultPluginDirectory(), logging warnings to stderr.
std::shared_ptr<core::PluginRegistry> makeDefaultRegistry();

class PipelineSession final {
 public:
  // Builds (does not start) the pipeline the configuration describes.
  static core::Result<std::unique_ptr<PipelineSession>> create(std::shared_ptr<core::PluginRegistry> registry,
                                                               const core::Configuration& configuration);
  // Wraps a pipeline built by the caller (fakes in tests).
  static std::unique_ptr<PipelineSession> fromPipeline(std::unique_ptr<core::Pipeline> pipeline,
                                                       const core::Configuration& configuration,
                                                       std::shared_ptr<core::PluginRegistry> registry = {});
  ~PipelineSession();
  PipelineSession(const PipelineSession&) = delete;
  PipelineSession& operator=(const PipelineSession&) = delete;

  core::Status start() { return runner_->start(); }
  void stop() { runner_->stop(); }
  core::PipelineRunner& runner() { return *runner_; }
  const core::PipelineRunner& runner() const { return *runner_; }
  core::PluginRegistry* registry() const { return registry_.get(); }
  const std::shared_ptr<core::PluginRegistry>& sharedRegistry() const { return registry_; }
  const core::Configuration& configuration() const { return configuration_; }

 private:
  PipelineSession(std::shared_ptr<core::PluginRegistry> registry, std::unique_ptr<core::Pipeline> pipeline,
                  core::Configuration configuration);

  std::shared_ptr<core::PluginRegistry> registry_;  // declared first: destroyed last
  core::Configuration configuration_;
  std::unique_ptr<core::PipelineRunner> runner_;
};

}  // namespace docksight::ui
