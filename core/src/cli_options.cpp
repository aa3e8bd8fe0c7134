#include "docksight/cli_options.hpp"

#include <algorithm>
#include <filesystem>

#include <cmath>

#include <QJsonValue>
#include <QRegularExpression>

#include "docksight/plugin_registry.hpp"

namespace docksight::core {

namespace {

// The source options that set a parameter of the same name on sources whose hints list it.
constexpr const char* kSourceShortcuts[] = {"scenario", "seed"};

bool isPluginId(const QString& text) {
  if (text.isEmpty()) return false;
  for (const QChar c : text)
    if (!(c.isLower() || c.isDigit() || c == QLatin1Char('-') || c == QLatin1Char('_'))) return false;
  return true;
}

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ", ") + item;
  return text.empty() ? "none" : text;
}

// The option's text as the JSON value the parameter's type reads.
Result<QJsonValue> shortcutValue(const ParameterSpec& spec, const QString& text, const std::string& option) {
  switch (spec.type) {
    case ParameterType::Int: {
      bool ok = false;
      const qlonglong value = text.toLongLong(&ok);
      if (!ok) return Status::error(option + " '" + text.toStdString() + "' must be a whole number");
      return QJsonValue(value);
    }
    case ParameterType::Double: {
      bool ok = false;
      const double value = text.toDouble(&ok);
      if (!ok) return Status::error(option + " '" + text.toStdString() + "' must be a number");
      return QJsonValue(value);
    }
    case ParameterType::Bool:
      if (text == QLatin1String("true") || text == QLatin1String("false")) return QJsonValue(text == QLatin1String("true"));
      return Status::error(option + " '" + text.toStdString() + "' must be true or false");
    case ParameterType::String:
    case ParameterType::Choice: return QJsonValue(text);
  }
  return Status::error(option + ": the parameter has an unknown type");
}

}  // namespace

void addPipelineOptions(QCommandLineParser& parser) {
  parser.addOption({"config", "Configuration file (JSON): plugins per role and parameters.", "file"});
  parser.addOption({"source", "Frame source plugin id (default: the configuration's).", "id"});
  parser.addOption({"detectors", "Detector plugin ids, comma separated (docksight-cli plugins lists them).", "ids"});
  parser.addOption({"identifier", "LED identifier plugin id.", "id"});
  parser.addOption({"solver", "Pose solver plugin id.", "id"});
  parser.addOption({"filter", "Pose filter plugin id, or none.", "id"});
  parser.addOption({"output",
                    "Pose output plugin id; repeat for several (replaces the configuration's outputs; none: no output).",
                    "id"});
  parser.addOption({"input", "A recording to play (e.g. a sequence directory): selects the source that opens it.", "path"});
  parser.addOption({"scenario", "Scenario of a source that has scenarios (a simulated one).", "name"});
  parser.addOption({"seed", "Random seed of a source that has one (a simulated one).", "n"});
}

Result<PipelineOverrides> pipelineOverridesFrom(const QCommandLineParser& parser) {
  PipelineOverrides overrides;
  if (parser.isSet("config")) overrides.config_path = parser.value("config").toStdString();
  const auto single = [&parser](const char* name, std::optional<std::string>& target) -> Status {
    if (!parser.isSet(name)) return Status::ok();
    const QString value = parser.value(name);
    if (!isPluginId(value))
      return Status::error(std::string("--") + name + " '" + value.toStdString() +
                           "' is not a plugin id (lower-case letters, digits, '-' and '_')");
    target = value.toStdString();
    return Status::ok();
  };
  for (auto [name, target] : {std::pair{"source", &overrides.source}, {"identifier", &overrides.identifier},
                              {"solver", &overrides.solver}, {"filter", &overrides.filter}})
    if (auto s = single(name, *target); !s) return s;
  if (parser.isSet("detectors")) {
    std::vector<std::string> ids;
    for (const QString& id : parser.value("detectors").split(QLatin1Char(','))) {
      if (!isPluginId(id))
        return Status::error("--detectors '" + parser.value("detectors").toStdString() +
                             "' must be plugin ids separated by commas");
      if (std::find(ids.begin(), ids.end(), id.toStdString()) != ids.end())
        return Status::error("--detectors names '" + id.toStdString() + "' twice");
      ids.push_back(id.toStdString());
    }
    overrides.detectors = ids;
  }
  if (parser.isSet("output")) {
    std::vector<std::string> ids;
    const QStringList values = parser.values("output");
    for (const QString& id : values) {
      if (id == QLatin1String("none") && values.size() == 1) break;
      if (!isPluginId(id) || id == QLatin1String("none"))
        return Status::error("--output '" + id.toStdString() +
                             "' is not an output plugin id (or none alone for no output)");
      if (std::find(ids.begin(), ids.end(), id.toStdString()) != ids.end())
        return Status::error("--output names '" + id.toStdString() + "' twice");
      ids.push_back(id.toStdString());
    }
    overrides.outputs = ids;
  }
  return overrides;
}

Status applyParameterAssignment(Configuration& configuration, const QString& assignment) {
  static const QRegularExpression pattern(QStringLiteral("^([a-z0-9_-]+)\\.([a-z0-9_]+)=(.*)$"));
  const auto match = pattern.match(assignment);
  if (!match.hasMatch())
    return Status::error("--set '" + assignment.toStdString() +
                         "' must read owner.name=value (e.g. simulator.frame_rate_hz=25)");
  const QString owner = match.captured(1);
  const QString name = match.captured(2);
  const QString text = match.captured(3);
  QJsonValue value;
  bool is_number = false;
  const double number = text.toDouble(&is_number);
  if (text == QLatin1String("true") || text == QLatin1String("false")) {
    value = text == QLatin1String("true");
  } else if (is_number && std::isfinite(number)) {
    // Whole numbers stay integers so that int parameters accept them.
    bool is_integer = false;
    const qlonglong integer = text.toLongLong(&is_integer);
    value = is_integer ? QJsonValue(integer) : QJsonValue(number);
  } else {
    value = text;
  }
  configuration.parameters[owner.toStdString()].insert(name, value);
  return Status::ok();
}

Result<std::string> sourceForInput(const PluginRegistry& registry, const std::string& path,
                                   const std::optional<std::string>& requested) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error && error != std::errc::no_such_file_or_directory)
    return Status::error("--input " + path + ": cannot be read: " + error.message());
  if (!std::filesystem::exists(status)) return Status::error("--input " + path + ": no such file or directory");
  const bool is_directory = std::filesystem::is_directory(status);
  std::vector<std::string> takers;     // every source opened from a path
  std::vector<std::string> specific;   // those for a directory holding a file this one holds
  std::vector<std::string> general;    // those that open this kind of path, whatever it holds
  std::vector<std::string> needs;      // "ID (a directory holding FILE)", for the message
  for (const PluginInfo* info : registry.ofKind(PluginKind::Source)) {
    const PluginHints& hints = info->hints;
    if (hints.input_parameter.empty()) continue;
    takers.push_back(info->id);
    const bool kind_fits = hints.input_kind == "any" || (hints.input_kind == "directory") == is_directory;
    if (!kind_fits) continue;
    if (hints.input_contains.empty()) {
      general.push_back(info->id);
      continue;
    }
    needs.push_back(info->id + " (a directory holding " + hints.input_contains + ")");
    std::error_code held_error;
    if (is_directory && std::filesystem::exists(std::filesystem::path(path) / hints.input_contains, held_error))
      specific.push_back(info->id);
  }
  // A directory holding the file a source asks for is that source's (a sequence directory is
  // also a folder of images, but it is meant for the source that reads its frames.csv).
  const std::vector<std::string>& fitting = specific.empty() ? general : specific;
  if (requested) {
    if (std::find(takers.begin(), takers.end(), *requested) == takers.end())
      return Status::error("--input cannot be combined with --source " + *requested +
                           ", which is not opened from a path (sources that are: " + joined(takers) + ")");
    return *requested;
  }
  if (fitting.size() == 1) return fitting.front();
  if (fitting.empty())
    return Status::error("--input " + path + ": no source opens a " + (is_directory ? "directory" : "file") +
                         (needs.empty() ? std::string() : " like this one (" + joined(needs) + ")") +
                         " (sources opened from a path: " + joined(takers) + ")");
  return Status::error("--input " + path + ": several sources open it (" + joined(fitting) + "); choose one with --source");
}

Result<Configuration> configurationFrom(const QCommandLineParser& parser, const PluginRegistry& registry,
                                        const std::vector<std::string>& extra_defaults,
                                        const std::optional<std::string>& file_when_none) {
  auto overrides = pipelineOverridesFrom(parser);
  if (!overrides) return overrides.status();
  overrides->extra_defaults = extra_defaults;
  if (!overrides->config_path && file_when_none) overrides->config_path = file_when_none;
  std::string input_source;
  if (parser.isSet("input")) {
    auto source = sourceForInput(registry, parser.value("input").toStdString(), overrides->source);
    if (!source) return source.status();
    input_source = source.value();
    overrides->source = input_source;
  }
  auto configuration = resolveConfiguration(overrides.value());
  if (!configuration) return configuration.status();
  if (!input_source.empty()) {
    const PluginInfo* info = registry.find(PluginKind::Source, input_source);
    configuration->parameters[input_source].insert(QString::fromStdString(info->hints.input_parameter),
                                                   parser.value("input"));
  }
  const PluginInfo* source = registry.find(PluginKind::Source, configuration->source);
  for (const char* shortcut : kSourceShortcuts) {
    if (!parser.isSet(shortcut)) continue;
    const std::string option = std::string("--") + shortcut;
    const bool takes = source && std::find(source->hints.command_line.begin(), source->hints.command_line.end(),
                                           shortcut) != source->hints.command_line.end();
    if (!takes) {
      std::vector<std::string> takers;
      for (const PluginInfo* info : registry.ofKind(PluginKind::Source)) {
        const auto& names = info->hints.command_line;
        if (std::find(names.begin(), names.end(), shortcut) != names.end()) takers.push_back(info->id);
      }
      return Status::error(option + " applies to sources that take it (" + joined(takers) + "), not to '" +
                           configuration->source + "'");
    }
    const ParameterSpec* spec = findSpec(source->schema, shortcut);
    if (!spec) return Status::error(option + ": source '" + source->id + "' has no such parameter");
    auto value = shortcutValue(*spec, parser.value(shortcut), option);
    if (!value) return value.status();
    configuration->parameters[source->id].insert(QString::fromLatin1(shortcut), value.value());
  }
  return configuration;
}

}  // namespace docksight::core
