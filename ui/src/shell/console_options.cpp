#include "docksight/ui/shell/console_options.hpp"

#include <cmath>

#include <QJsonValue>

#include "docksight/cli_options.hpp"

namespace docksight::ui {

void addConsoleOptions(QCommandLineParser& parser) {
  core::addPipelineOptions(parser);
  parser.addOption({"set", "Sets one plugin parameter, e.g. simulator.frame_rate_hz=25 (repeatable).",
                    "owner.name=value"});
  parser.addOption({"screenshot", "Saves the whole window to this PNG (at --quit-after-s, or on exit).", "file"});
  parser.addOption({"quit-after-s", "Quits after this many seconds of wall time.", "seconds"});
  parser.addOption({"summary", "Prints a line of tracker state and pose to stdout every second."});
  parser.addOption({"settings",
                    "Keeps the remembered layout, view presets and last session in this INI file instead of "
                    "the user's settings (DockSight/docksight).",
                    "file"});
  parser.addOption({"reset-layout",
                    "Forgets the saved window layout, view presets, last source and last configuration, "
                    "and starts with the default layout."});
}

std::shared_ptr<ConsoleSettings> consoleSettingsFrom(const QCommandLineParser& parser) {
  if (parser.isSet("settings") && !parser.value("settings").isEmpty())
    return ConsoleSettings::openFile(parser.value("settings").toStdString());
  return ConsoleSettings::openDefault();
}

std::string consoleDefaultsPath() { return core::defaultResourceDirectory() + "/config/console.json"; }

core::Result<core::Configuration> consoleDefaultConfiguration() {
  return core::loadDefaultConfiguration({consoleDefaultsPath()});
}

core::Result<ConsoleOptions> consoleOptionsFrom(const QCommandLineParser& parser, const core::PluginRegistry& registry,
                                                const RememberedSession& remembered) {
  ConsoleOptions options;
  options.reset_layout = parser.isSet("reset-layout");
  // --reset-layout forgets the remembered session too.
  const RememberedSession memory = options.reset_layout ? RememberedSession{} : remembered;
  std::optional<std::string> remembered_file;
  if (!parser.isSet("config") && memory.configuration_path) remembered_file = memory.configuration_path;
  auto configuration = core::configurationFrom(parser, registry, {consoleDefaultsPath()}, remembered_file);
  if (!configuration && remembered_file) {
    options.warnings.push_back("the last configuration is not used: " + configuration.error());
    configuration = core::configurationFrom(parser, registry, {consoleDefaultsPath()});
  } else if (remembered_file) {
    options.used_remembered_configuration = true;
  }
  if (!configuration) return configuration.status();
  options.configuration = std::move(configuration).value();
  auto& config = options.configuration;
  const bool names_source = parser.isSet("source") || parser.isSet("input") || parser.isSet("scenario") ||
                            parser.isSet("seed");
  if (!names_source && memory.source) {
    if (registry.find(core::PluginKind::Source, *memory.source) == nullptr) {
      options.warnings.push_back("the last source '" + *memory.source + "' is not available");
    } else {
      config.source = *memory.source;
      QJsonObject& values = config.parameters[*memory.source];
      for (auto it = memory.source_parameters.begin(); it != memory.source_parameters.end(); ++it)
        values.insert(it.key(), it.value());
      options.used_remembered_source = true;
    }
  }
  for (const QString& assignment : parser.values("set"))
    if (auto s = core::applyParameterAssignment(config, assignment); !s) return s;
  if (parser.isSet("screenshot")) {
    const QString path = parser.value("screenshot");
    if (path.isEmpty()) return core::Status::error("--screenshot needs a file name");
    options.screenshot_path = path.toStdString();
  }
  if (parser.isSet("quit-after-s")) {
    bool ok = false;
    const double seconds = parser.value("quit-after-s").toDouble(&ok);
    if (!ok || !std::isfinite(seconds) || seconds < 0.0)
      return core::Status::error("--quit-after-s must be a number of seconds >= 0");
    options.quit_after_s = seconds;
  }
  options.summary = parser.isSet("summary");
  return options;
}

}  // namespace docksight::ui
