// docksight-cli plugins [--json] [--plugin-dir DIR]
#include <cstdio>

#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "commands.hpp"
#include "docksight/plugin_registry.hpp"

namespace docksight::cli {

namespace {

QJsonObject schemaEntry(const core::ParameterSpec& spec) {
  QJsonObject entry{{"name", QString::fromStdString(spec.name)},
                    {"type", QString::fromStdString(core::toString(spec.type))},
                    {"default", QString::fromStdString(core::toString(spec.default_value))}};
  if (spec.min) entry.insert("min", *spec.min);
  if (spec.max) entry.insert("max", *spec.max);
  if (!spec.unit.empty()) entry.insert("unit", QString::fromStdString(spec.unit));
  if (!spec.help.empty()) entry.insert("help", QString::fromStdString(spec.help));
  if (!spec.choices.empty()) {
    QJsonArray choices;
    for (const auto& choice : spec.choices) choices.append(QString::fromStdString(choice));
    entry.insert("choices", choices);
  }
  return entry;
}

}  // namespace

int runPluginsCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription("List every loaded plugin (id, kind, version) and every rejected one with the reason.");
  parser.addHelpOption();
  parser.addOption({"json", "Print JSON instead of a table."});
  parser.addOption({"plugin-dir", "Scan this directory instead of the installed plugin directory.", "dir"});
  parser.process(arguments);

  core::PluginRegistry registry(core::PluginContext{core::defaultResourceDirectory(), {}});
  const std::string directory = parser.isSet("plugin-dir") ? parser.value("plugin-dir").toStdString()
                                                           : core::PluginRegistry::defaultPluginDirectory();
  registry.loadDirectory(directory);

  if (parser.isSet("json")) {
    QJsonArray loaded;
    for (const auto& info : registry.plugins()) {
      QJsonArray parameters;
      for (const auto& spec : info.schema) parameters.append(schemaEntry(spec));
      loaded.append(QJsonObject{{"id", QString::fromStdString(info.id)},
                                {"kind", QString::fromStdString(core::toString(info.kind))},
                                {"version", QString::fromStdString(info.version)},
                                {"api_version", info.api_version},
                                {"description", QString::fromStdString(info.description)},
                                {"path", QString::fromStdString(info.path)},
                                {"parameters", parameters},
                                {"hints", core::pluginHintsToJson(info.hints)}});
    }
    QJsonArray rejected;
    for (const auto& r : registry.rejected())
      rejected.append(QJsonObject{{"path", QString::fromStdString(r.path)}, {"reason", QString::fromStdString(r.reason)}});
    const QJsonObject document{{"plugin_directory", QString::fromStdString(directory)},
                               {"plugins", loaded},
                               {"rejected", rejected}};
    std::fputs(QJsonDocument(document).toJson(QJsonDocument::Indented).constData(), stdout);
    return 0;
  }
  std::printf("Plugin directory: %s\n", directory.c_str());
  std::printf("%-12s %-14s %-8s %s\n", "KIND", "ID", "VERSION", "DESCRIPTION");
  for (const auto& info : registry.plugins())
    std::printf("%-12s %-14s %-8s %s\n", core::toString(info.kind).c_str(), info.id.c_str(), info.version.c_str(),
                info.description.c_str());
  if (registry.plugins().empty()) std::printf("(no plugins loaded)\n");
  for (const auto& r : registry.rejected()) std::printf("rejected: %s: %s\n", r.path.c_str(), r.reason.c_str());
  return 0;
}

}  // namespace docksight::cli
