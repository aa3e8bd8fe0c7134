#pragma once
// What a recording's manifest (recording.json) says of the run that made it: the DockSight
// version, the id, kind and version of every plugin the configuration names, the configuration
// itself, and what the recorded source could do (live, exposure and gain control and their
// ranges), so that a recording can be re-processed as the run was.
#include <optional>
#include <string>

#include <QJsonObject>

#include "docksight/config.hpp"
#include "docksight/interfaces/frame_source.hpp"
#include "docksight/plugin_registry.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

QJsonObject recordingDescription(const Configuration& configuration, const PluginRegistry& registry,
                                 const SourceCapabilities& capabilities);

// recording.json's "source_capabilities" object.
QJsonObject capabilitiesToJson(const SourceCapabilities& capabilities);

// configuration.json of a recording: `configuration` without its source and the source's
// parameters, which a replay replaces with the recording itself: `process --input DIR --config
// DIR/configuration.json` (or the console's replay) re-processes DIR as it was made.
QJsonObject replayConfiguration(const Configuration& configuration);

// The source capabilities the recording in `directory` states; nullopt when the directory has
// no recording.json (a sequence that was not recorded by DockSight). A recording.json that
// cannot be read, or whose capabilities are missing or implausible, is an error naming the
// file and the field.
Result<std::optional<SourceCapabilities>> recordedCapabilities(const std::string& directory);

}  // namespace docksight::core
