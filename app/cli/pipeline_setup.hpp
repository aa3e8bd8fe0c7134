#pragma once
// What the pipeline commands (process, eval) share: the option set, turning options into a
// configuration, building the pipeline, and a per-second summary line.
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <QCommandLineParser>

#include "docksight/config.hpp"
#include "docksight/frame_result.hpp"
#include "docksight/pipeline/pipeline.hpp"
#include "docksight/plugin_registry.hpp"
#include "docksight/status.hpp"

namespace docksight::cli {

// The shared pipeline options (core::addPipelineOptions), --single-frame, --frames, --set and
// --detections-out.
void addPipelineRunOptions(QCommandLineParser& parser);

// The configuration the options describe (core::configurationFrom), with --set and --single-frame.
core::Result<core::Configuration> runConfigurationFrom(const QCommandLineParser& parser,
                                                       const core::PluginRegistry& registry);

struct PipelineSession {
  core::Configuration configuration;  // what the pipeline was built from
  std::unique_ptr<core::PluginRegistry> registry;
  std::unique_ptr<core::Pipeline> pipeline;
};

// Loads the plugins, resolves the options into a configuration and builds its pipeline. The
// exit code on failure: 2 for bad options, 1 for a pipeline that cannot be built.
struct PipelineSetup {
  std::optional<PipelineSession> session;
  int exit_code = 0;
  std::string error;
};
PipelineSetup setUpPipeline(const QCommandLineParser& parser,
                            const std::function<void(core::Configuration&)>& adjust = {});

// "t=12.0 s  Tracking  5 LEDs  range 7.41 m  bearing -1.2  elevation 0.4  roll .. exposure .."
std::string summaryLine(const core::FrameResult& result);

// Frame limit from --frames (0 = all): a whole number from 0 to 10^12, or why not.
core::Result<long long> frameLimit(const QCommandLineParser& parser);

// What the session's source reads from: the path its metadata's input hint names (a sequence
// directory, a video file), empty when it reads no path.
std::string inputPathOf(const PipelineSession& session);

}  // namespace docksight::cli
