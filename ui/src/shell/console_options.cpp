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
}

std::string consoleDefaultsPath() { return core::defaultResourceDirectory() + "/config/console.json"; }

core::Result<core::Configuration> consoleDefaultConfiguration() {
  return core::loadDefaultConfiguration({consoleDefaultsPath()});
}

core::Result<ConsoleOptions> consoleOptionsFrom(const QCommandLineParser& parser, const core::PluginRegistry& registry) {
  auto configuration = core::configurationFrom(parser, registry, {consoleDefaultsPath()});
  if (!configuration) return configuration.status();
  ConsoleOptions options;
  options.configuration = std::move(configuration).value();
  auto& config = options.configuration;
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
