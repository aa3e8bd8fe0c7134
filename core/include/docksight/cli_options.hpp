#pragma once
// The options every pipeline command of docksight-cli and the console share:
// --config FILE --detectors ID[,ID] --identifier ID --solver ID --filter ID|none --source ID,
// --output ID (repeatable; replaces the configuration's outputs, "none" for none),
// and the source shortcuts: --input PATH (the source whose metadata hints it is opened from a
// path of that kind, e.g. a sequence directory) and --scenario NAME, --seed N (the parameters
// of those names of a source whose hints list them). Defined once here so that every command
// spells and checks them the same way; which plugin takes a shortcut is read from the
// registry, never written here.
#include <optional>
#include <string>
#include <vector>

#include <QCommandLineParser>

#include "docksight/config.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

class PluginRegistry;

void addPipelineOptions(QCommandLineParser& parser);
// After parser.process()/parse(): the overrides given, or why they are malformed.
Result<PipelineOverrides> pipelineOverridesFrom(const QCommandLineParser& parser);
// The configuration the options describe: the defaults (default.json, then `extra_defaults`),
// the file, the role overrides, then the source shortcuts. `file_when_none` is the file used
// when --config is not given (the console's last configuration).
Result<Configuration> configurationFrom(const QCommandLineParser& parser, const PluginRegistry& registry,
                                        const std::vector<std::string>& extra_defaults = {},
                                        const std::optional<std::string>& file_when_none = std::nullopt);

// One "owner.name=value" assignment (the --set option of the console and docksight-cli) into
// the configuration's parameters: true/false become booleans, whole numbers integers, other
// numbers doubles, anything else a string; the owner's schema checks it later.
Status applyParameterAssignment(Configuration& configuration, const QString& assignment);

// The source plugin that opens `path` (a directory or a file, by its input hint); `requested`
// (from --source), when given, must be one of them.
Result<std::string> sourceForInput(const PluginRegistry& registry, const std::string& path,
                                   const std::optional<std::string>& requested);

}  // namespace docksight::core
