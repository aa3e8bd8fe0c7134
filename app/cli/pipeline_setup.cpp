#include "pipeline_setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "docksight/cli_options.hpp"
#include "docksight/parameter_owners.hpp"
#include "docksight/units.hpp"

namespace docksight::cli {

void addPipelineRunOptions(QCommandLineParser& parser) {
  core::addPipelineOptions(parser);
  parser.addOption({"single-frame",
                    "Solve every frame on its own: no tracker, no stage schedule, no prior pose, no warm start "
                    "(pipeline mode single_frame)."});
  parser.addOption({"frames", "Process at most this many frames (0: all).", "n", "0"});
  parser.addOption({"set", "Sets one parameter of any owner, e.g. udp.port=47001 (repeatable).", "owner.name=value"});
  parser.addOption({"detections-out", "Write every fused detection of every frame to this CSV.", "file"});
}

core::Result<core::Configuration> runConfigurationFrom(const QCommandLineParser& parser,
                                                       const core::PluginRegistry& registry) {
  auto configuration = core::configurationFrom(parser, registry);
  if (!configuration) return configuration.status();
  for (const QString& assignment : parser.values("set"))
    if (auto s = core::applyParameterAssignment(configuration.value(), assignment); !s) return s;
  if (parser.isSet("single-frame"))
    configuration->parameters[std::string(core::kPipelineOwner)].insert("mode", "single_frame");
  return configuration;
}

PipelineSetup setUpPipeline(const QCommandLineParser& parser,
                            const std::function<void(core::Configuration&)>& adjust) {
  PipelineSetup setup;
  PipelineSession session;
  session.registry = core::loadInstalledPlugins();
  auto configuration = runConfigurationFrom(parser, *session.registry);
  if (!configuration) {
    setup.exit_code = 2;
    setup.error = configuration.error();
    return setup;
  }
  if (adjust) adjust(configuration.value());
  auto pipeline = core::Pipeline::create(*session.registry, configuration.value());
  if (!pipeline) {
    setup.exit_code = 1;
    setup.error = pipeline.error();
    return setup;
  }
  session.pipeline = std::move(pipeline).value();
  session.configuration = std::move(configuration).value();
  setup.session = std::move(session);
  return setup;
}

std::string summaryLine(const core::FrameResult& result) {
  char exposure_text[32] = "unknown";  // a video file or image folder does not know it
  if (std::isfinite(result.exposure_us)) std::snprintf(exposure_text, sizeof exposure_text, "%.0f us", result.exposure_us);
  char line[256];
  const double t_s = static_cast<double>(result.timestamp_ns) * 1e-9;
  const auto pose = result.bestPose();
  if (pose) {
    std::snprintf(line, sizeof line,
                  "t=%7.2f s  %-12s %d LEDs  range %6.2f m  bearing %6.2f  elevation %6.2f  roll %6.1f  pitch %6.1f  "
                  "yaw %6.1f deg  exposure %s",
                  t_s, core::toString(result.state).c_str(), result.identifiedLedCount(), pose->range_m(),
                  core::radToDeg(pose->bearing_rad()), core::radToDeg(pose->elevation_rad()),
                  core::radToDeg(pose->roll_rad), core::radToDeg(pose->pitch_rad), core::radToDeg(pose->yaw_rad),
                  exposure_text);
  } else {
    std::snprintf(line, sizeof line, "t=%7.2f s  %-12s %d LEDs  %zu detections  no pose  exposure %s", t_s,
                  core::toString(result.state).c_str(), result.identifiedLedCount(), result.detections.size(),
                  exposure_text);
  }
  return line;
}

core::Result<long long> frameLimit(const QCommandLineParser& parser) {
  constexpr long long kMaxFrames = 1'000'000'000'000LL;
  bool ok = false;
  const QString text = parser.value("frames").trimmed();
  const long long frames = text.toLongLong(&ok);
  if (!ok || frames < 0 || frames > kMaxFrames)
    return core::Status::error("--frames must be a whole number from 0 (all) to 10^12, not '" +
                               parser.value("frames").toStdString() + "'");
  return frames;
}

std::string inputPathOf(const PipelineSession& session) {
  const std::vector<std::string> owners = session.pipeline->parameterOwners();
  for (const core::PluginInfo* info : session.registry->ofKind(core::PluginKind::Source)) {
    if (info->hints.input_parameter.empty()) continue;
    if (std::find(owners.begin(), owners.end(), info->id) == owners.end()) continue;
    return session.pipeline->valuesOf(info->id).getString(info->hints.input_parameter, "");
  }
  return {};
}

}  // namespace docksight::cli
