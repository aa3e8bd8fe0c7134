#include "docksight/ui/session/pipeline_session.hpp"

namespace docksight::ui {

std::shared_ptr<core::PluginRegistry> makeDefaultRegistry() { return core::loadInstalledPlugins(); }

PipelineSession::PipelineSession(std::shared_ptr<core::PluginRegistry> registry,
                                 std::unique_ptr<core::Pipeline> pipeline, core::Configuration configuration)
    : registry_(std::move(registry)),
      configuration_(std::move(configuration)),
      runner_(std::make_unique<core::PipelineRunner>(std::move(pipeline))) {}

PipelineSession::~PipelineSession() {
  if (runner_) runner_->stop();
  runner_.reset();
}

core::Result<std::unique_ptr<PipelineSession>> PipelineSession::create(std::shared_ptr<core::PluginRegistry> registry,
                                                                       const core::Configuration& configuration) {
  if (!registry) return core::Status::error("no plugin registry");
  auto pipeline = core::Pipeline::create(*registry, configuration);
  if (!pipeline) return pipeline.status();
  return std::unique_ptr<PipelineSession>(
      new PipelineSession(std::move(registry), std::move(pipeline).value(), configuration));
}

std::unique_ptr<PipelineSession> PipelineSession::fromPipeline(std::unique_ptr<core::Pipeline> pipeline,
                                                               const core::Configuration& configuration,
                                                               std::shared_ptr<core::PluginRegistry> registry) {
  return std::unique_ptr<PipelineSession>(
      new PipelineSession(std::move(registry), std::move(pipeline), configuration));
}

}  // namespace docksight::ui
