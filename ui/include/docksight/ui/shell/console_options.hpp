#pragma once
// The console's command line: the pipeline options every DockSight command shares (--config,
// --source, --detectors, --identifier, --solver, --filter, --input PATH for a recording,
// --scenario and --seed for a source that has them), --set OWNER.NAME=VALUE for any parameter, and the
// unattended-run options --screenshot FILE, --quit-after-s N and --summary.
#include <optional>
#include <string>

#include <QCommandLineParser>

#include "docksight/config.hpp"
#include "docksight/plugin_registry.hpp"
#include "docksight/status.hpp"

namespace docksight::ui {

struct ConsoleOptions final {
  core::Configuration configuration;
  std::optional<std::string> screenshot_path;
  std::optional<double> quit_after_s;
  bool summary = false;
};

void addConsoleOptions(QCommandLineParser& parser);
core::Result<ConsoleOptions> consoleOptionsFrom(const QCommandLineParser& parser, const core::PluginRegistry& registry);

// resources/config/console.json: what the console lays over the default configuration so that
// a new user sees the system working (the simulator in real time and looping, the band
// exposure controller on the dimmest tracked LED). The file's and the command line's values win.
std::string consoleDefaultsPath();
// The default configuration with the console's defaults over it.
core::Result<core::Configuration> consoleDefaultConfiguration();

// --set "owner.name=value" is core::applyParameterAssignment (docksight/cli_options.hpp),
// shared with docksight-cli.

}  // namespace docksight::ui
