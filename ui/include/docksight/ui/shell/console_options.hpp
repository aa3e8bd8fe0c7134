#pragma once
// The console's command line: the pipeline options every DockSight command shares (--config,
// --source, --detectors, --identifier, --solver, --filter, --input PATH for a recording,
// --scenario and --seed for a source that has them), --set OWNER.NAME=VALUE for any parameter, and the
// unattended-run options --screenshot FILE, --quit-after-s N and --summary, --reset-layout
// (forget the saved layout, view presets and last session before starting) and --settings FILE
// (remember them in that INI file rather than the user's settings).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QCommandLineParser>

#include "docksight/config.hpp"
#include "docksight/plugin_registry.hpp"
#include "docksight/status.hpp"
#include "docksight/ui/shell/console_settings.hpp"

namespace docksight::ui {

struct ConsoleOptions final {
  core::Configuration configuration;
  std::optional<std::string> screenshot_path;
  std::optional<double> quit_after_s;
  bool summary = false;
  bool reset_layout = false;
  // What of the remembered session was used, and why a part of it was not.
  bool used_remembered_configuration = false;
  bool used_remembered_source = false;
  std::vector<std::string> warnings;
};

void addConsoleOptions(QCommandLineParser& parser);
// The settings --settings names, else the user's.
std::shared_ptr<ConsoleSettings> consoleSettingsFrom(const QCommandLineParser& parser);
// `remembered`: the last session's configuration file, used when the command line gives no
// --config, and its source (with that source's parameters), used when the command line names
// no source (--source, --input, --scenario, --seed). A remembered file that no longer loads is
// skipped with a warning; so is a remembered source the registry lacks.
core::Result<ConsoleOptions> consoleOptionsFrom(const QCommandLineParser& parser, const core::PluginRegistry& registry,
                                                const RememberedSession& remembered = {});

// resources/config/console.json: what the console lays over the default configuration so that
// a new user sees the system working (the simulator in real time and looping, the band
// exposure controller on the dimmest tracked LED). The file's and the command line's values win.
std::string consoleDefaultsPath();
// The default configuration with the console's defaults over it.
core::Result<core::Configuration> consoleDefaultConfiguration();

// --set "owner.name=value" is core::applyParameterAssignment (docksight/cli_options.hpp),
// shared with docksight-cli.

}  // namespace docksight::ui
