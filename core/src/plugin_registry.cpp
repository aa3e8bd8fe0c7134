#include "docksight/plugin_registry.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include <QJsonArray>
#include <QJsonObject>
#include <QPluginLoader>

namespace docksight::core {

namespace fs = std::filesystem;

namespace {

bool isPluginIdText(const std::string& text) {
  if (text.empty() || !(std::islower(static_cast<unsigned char>(text[0])) || std::isdigit(static_cast<unsigned char>(text[0]))))
    return false;
  for (char c : text)
    if (!(std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '_'))
      return false;
  return true;
}

// MAJOR.MINOR.PATCH, each a run of digits.
bool isVersionText(const std::string& text) {
  int parts = 0;
  std::size_t digits = 0;
  for (char c : text) {
    if (std::isdigit(static_cast<unsigned char>(c))) {
      ++digits;
    } else if (c == '.' && digits > 0) {
      ++parts;
      digits = 0;
    } else {
      return false;
    }
  }
  return parts == 2 && digits > 0;
}

bool isColourText(const QString& text) {
  if (text.size() != 7 || text[0] != QLatin1Char('#')) return false;
  for (qsizetype i = 1; i < text.size(); ++i)
    if (!std::isxdigit(static_cast<unsigned char>(text[i].toLatin1()))) return false;
  return true;
}

// A parameter the hints refer to must exist with a type that fits.
Status requireParameter(const ParameterSchema& schema, const std::string& name, std::initializer_list<ParameterType> types,
                        const std::string& what) {
  const ParameterSpec* spec = findSpec(schema, name);
  if (!spec) return Status::error(what + " names '" + name + "', which is not one of the plugin's parameters");
  for (ParameterType type : types)
    if (spec->type == type) return Status::ok();
  return Status::error(what + " names '" + name + "', a " + toString(spec->type) + " parameter");
}

Result<PluginHints> hintsFromJson(const QJsonValue& json, PluginKind kind, const ParameterSchema& schema) {
  PluginHints hints;
  if (json.isUndefined()) return hints;
  if (!json.isObject()) return Status::error("must be an object");
  const QJsonObject object = json.toObject();
  const bool source = kind == PluginKind::Source;
  for (auto it = object.begin(); it != object.end(); ++it) {
    const QString key = it.key();
    const QJsonValue value = it.value();
    const std::string field = "'" + key.toStdString() + "'";
    const bool source_only = key == QLatin1String("live") || key == QLatin1String("input") ||
                             key == QLatin1String("command_line") || key == QLatin1String("menu_choices");
    if (source_only && !source) return Status::error(field + " applies to source plugins only");
    if (key == QLatin1String("label")) {
      if (!value.isString() || value.toString().isEmpty()) return Status::error(field + " must be a non-empty string");
      hints.label = value.toString().toStdString();
    } else if (key == QLatin1String("colour")) {
      if (kind != PluginKind::Detector) return Status::error(field + " applies to detector plugins only");
      if (!value.isString() || !isColourText(value.toString())) return Status::error(field + " must be \"#rrggbb\"");
      hints.colour = value.toString().toStdString();
    } else if (key == QLatin1String("live")) {
      if (!value.isBool()) return Status::error(field + " must be true or false");
      hints.live = value.toBool();
    } else if (key == QLatin1String("input")) {
      const QJsonObject input = value.toObject();
      const QString input_kind = input.value(QLatin1String("kind")).toString();
      const QJsonValue contains = input.value(QLatin1String("contains"));
      const qsizetype expected_size = contains.isUndefined() ? 2 : 3;
      if (!value.isObject() || input.size() != expected_size || !input.value(QLatin1String("parameter")).isString() ||
          (input_kind != QLatin1String("directory") && input_kind != QLatin1String("file") &&
           input_kind != QLatin1String("any")))
        return Status::error(field + " must be {\"parameter\": NAME, \"kind\": \"directory\", \"file\" or \"any\"} "
                             "with an optional \"contains\": FILE for directories");
      if (!contains.isUndefined()) {
        const QString name = contains.toString();
        if (input_kind != QLatin1String("directory"))
          return Status::error(field + ": 'contains' applies to \"kind\": \"directory\" only");
        if (!contains.isString() || name.isEmpty() || name == QLatin1String(".") || name == QLatin1String("..") ||
            name.contains(QLatin1Char('/')) || name.contains(QLatin1Char('\\')))
          return Status::error(field + ": 'contains' must be the name of a file (no directory part)");
        hints.input_contains = name.toStdString();
      }
      hints.input_parameter = input.value(QLatin1String("parameter")).toString().toStdString();
      hints.input_kind = input_kind.toStdString();
      if (auto s = requireParameter(schema, hints.input_parameter, {ParameterType::String}, field); !s) return s;
    } else if (key == QLatin1String("command_line")) {
      if (!value.isArray()) return Status::error(field + " must be an array of parameter names");
      for (const auto& name : value.toArray()) {
        if (!name.isString()) return Status::error(field + " must be an array of parameter names");
        hints.command_line.push_back(name.toString().toStdString());
        if (auto s = requireParameter(schema, hints.command_line.back(),
                                      {ParameterType::Bool, ParameterType::Int, ParameterType::Double,
                                       ParameterType::String, ParameterType::Choice},
                                      field);
            !s)
          return s;
      }
    } else if (key == QLatin1String("menu_choices")) {
      if (!value.isString()) return Status::error(field + " must name a choice parameter");
      hints.menu_choices = value.toString().toStdString();
      if (auto s = requireParameter(schema, hints.menu_choices, {ParameterType::Choice}, field); !s) return s;
    } else {
      return Status::error("unknown key " + field + " (label, colour, live, input, command_line, menu_choices)");
    }
  }
  return hints;
}

}  // namespace

std::string toString(PluginKind kind) {
  switch (kind) {
    case PluginKind::Source: return "source";
    case PluginKind::Detector: return "detector";
    case PluginKind::Identifier: return "identifier";
    case PluginKind::Solver: return "solver";
    case PluginKind::Filter: return "filter";
    case PluginKind::Output: return "output";
  }
  return "unknown";
}

std::optional<PluginKind> pluginKindFromString(const std::string& text) {
  for (auto kind : {PluginKind::Source, PluginKind::Detector, PluginKind::Identifier, PluginKind::Solver,
                    PluginKind::Filter, PluginKind::Output})
    if (toString(kind) == text) return kind;
  return std::nullopt;
}

std::string interfaceIdFor(PluginKind kind) {
  switch (kind) {
    case PluginKind::Source: return DOCKSIGHT_FRAME_SOURCE_IID;
    case PluginKind::Detector: return DOCKSIGHT_LED_DETECTOR_IID;
    case PluginKind::Identifier: return DOCKSIGHT_LED_IDENTIFIER_IID;
    case PluginKind::Solver: return DOCKSIGHT_POSE_SOLVER_IID;
    case PluginKind::Filter: return DOCKSIGHT_POSE_FILTER_IID;
    case PluginKind::Output: return DOCKSIGHT_POSE_OUTPUT_IID;
  }
  return {};
}

Result<PluginInfo> pluginInfoFromMetadata(const QJsonObject& qt_metadata, const std::string& path) {
  if (qt_metadata.isEmpty()) return Status::error("not a Qt plugin (no plugin metadata)");
  const QJsonValue meta_value = qt_metadata.value(QLatin1String("MetaData"));
  if (!meta_value.isObject() || meta_value.toObject().isEmpty())
    return Status::error("the plugin has no DockSight metadata (Q_PLUGIN_METADATA without FILE)");
  const QJsonObject meta = meta_value.toObject();
  static const QStringList known{"id", "kind", "version", "api_version", "description", "parameters", "hints"};
  for (auto it = meta.begin(); it != meta.end(); ++it)
    if (!known.contains(it.key())) return Status::error("metadata has unknown key '" + it.key().toStdString() + "'");

  PluginInfo info;
  info.path = path;
  info.id = meta.value(QLatin1String("id")).toString().toStdString();
  if (!isPluginIdText(info.id))
    return Status::error("metadata 'id' must be lower-case letters, digits, '-' or '_' (got '" + info.id + "')");
  const auto kind = pluginKindFromString(meta.value(QLatin1String("kind")).toString().toStdString());
  if (!kind) return Status::error("metadata 'kind' must be source, detector, identifier, solver, filter or output");
  info.kind = *kind;
  info.version = meta.value(QLatin1String("version")).toString().toStdString();
  if (!isVersionText(info.version))
    return Status::error("metadata 'version' must be MAJOR.MINOR.PATCH (got '" + info.version + "')");
  const QJsonValue api = meta.value(QLatin1String("api_version"));
  if (!api.isDouble()) return Status::error("metadata 'api_version' must be a number");
  info.api_version = api.toInt();
  if (info.api_version != kPluginApiVersion)
    return Status::error("built for plugin API version " + std::to_string(info.api_version) + ", this host provides " +
                         std::to_string(kPluginApiVersion));
  const std::string iid = qt_metadata.value(QLatin1String("IID")).toString().toStdString();
  if (iid != interfaceIdFor(info.kind))
    return Status::error("declares interface '" + iid + "', a " + toString(info.kind) + " plugin must declare '" +
                         interfaceIdFor(info.kind) + "'");
  info.description = meta.value(QLatin1String("description")).toString().toStdString();
  if (info.description.empty()) return Status::error("metadata 'description' is missing");
  auto schema = schemaFromJson(meta.value(QLatin1String("parameters")));
  if (!schema) return Status::error("metadata " + schema.error());
  info.schema = std::move(schema).value();
  auto hints = hintsFromJson(meta.value(QLatin1String("hints")), info.kind, info.schema);
  if (!hints) return Status::error("metadata 'hints': " + hints.error());
  info.hints = std::move(hints).value();
  return info;
}

QJsonObject pluginHintsToJson(const PluginHints& hints) {
  QJsonObject json;
  if (!hints.label.empty()) json.insert("label", QString::fromStdString(hints.label));
  if (!hints.colour.empty()) json.insert("colour", QString::fromStdString(hints.colour));
  if (hints.live) json.insert("live", true);
  if (!hints.input_parameter.empty()) {
    QJsonObject input{{"parameter", QString::fromStdString(hints.input_parameter)},
                      {"kind", QString::fromStdString(hints.input_kind)}};
    if (!hints.input_contains.empty()) input.insert("contains", QString::fromStdString(hints.input_contains));
    json.insert("input", input);
  }
  if (!hints.command_line.empty()) {
    QJsonArray names;
    for (const auto& name : hints.command_line) names.append(QString::fromStdString(name));
    json.insert("command_line", names);
  }
  if (!hints.menu_choices.empty()) json.insert("menu_choices", QString::fromStdString(hints.menu_choices));
  return json;
}

PluginRegistry::PluginRegistry(PluginContext context) : context_(std::move(context)) {}

PluginRegistry::~PluginRegistry() = default;

namespace {

fs::path executableDirectory() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) return exe.parent_path();
  const fs::path working = fs::current_path(error);
  return error ? fs::path(".") : working;
}

}  // namespace

std::string PluginRegistry::defaultPluginDirectory() {
  return (executableDirectory().parent_path() / DOCKSIGHT_PLUGIN_SUBDIR).lexically_normal().string();
}

std::unique_ptr<PluginRegistry> loadInstalledPlugins() {
  PluginContext context;
  context.resource_dir = defaultResourceDirectory();
  context.log = [](LogLevel level, const std::string& message) {
    if (level >= LogLevel::Warning) std::fprintf(stderr, "%s\n", message.c_str());
  };
  auto registry = std::make_unique<PluginRegistry>(context);
  registry->loadDirectory(PluginRegistry::defaultPluginDirectory());
  for (const auto& rejected : registry->rejected())
    std::fprintf(stderr, "warning: plugin %s rejected: %s\n", rejected.path.c_str(), rejected.reason.c_str());
  return registry;
}

std::string defaultResourceDirectory() {
  const fs::path installed = executableDirectory().parent_path() / "share" / "docksight";
  std::error_code error;
  if (fs::is_directory(installed, error)) return installed.string();
  return DOCKSIGHT_SOURCE_RESOURCE_DIR;
}

void PluginRegistry::loadDirectory(const std::string& directory) {
  // Absolute, so that Qt's loader does not search its library paths for a relative name.
  std::error_code error;
  const fs::path absolute = fs::absolute(directory, error);
  if (error) {
    rejected_.push_back({directory, "plugin directory cannot be used: " + error.message()});
    return;
  }
  const bool is_directory = fs::is_directory(absolute, error);
  if (error || !is_directory) {
    rejected_.push_back({directory, error ? "plugin directory cannot be read: " + error.message()
                                          : std::string("plugin directory does not exist")});
    return;
  }
  std::vector<fs::path> candidates;
  fs::directory_iterator entry(absolute, error);
  for (; !error && entry != fs::directory_iterator(); entry.increment(error)) {
    if (entry->path().extension() != ".so") continue;
    std::error_code entry_error;
    const bool regular = entry->is_regular_file(entry_error);
    if (entry_error) {
      rejected_.push_back({entry->path().string(), "cannot be read: " + entry_error.message()});
      continue;
    }
    if (regular) candidates.push_back(entry->path());
  }
  if (error) rejected_.push_back({directory, "plugin directory cannot be listed: " + error.message()});
  std::sort(candidates.begin(), candidates.end());
  for (const auto& path : candidates) {
    auto loader = std::make_unique<QPluginLoader>(QString::fromStdString(path.string()));
    auto info = pluginInfoFromMetadata(loader->metaData(), path.string());
    if (!info) {
      rejected_.push_back({path.string(), info.error()});
      continue;
    }
    if (const PluginInfo* existing = find(info->kind, info->id)) {
      rejected_.push_back({path.string(), "duplicate " + toString(info->kind) + " id '" + info->id +
                                              "', already provided by " + existing->path});
      continue;
    }
    plugins_.push_back(std::move(info).value());
    loaders_.push_back(std::move(loader));
  }
}

const PluginInfo* PluginRegistry::find(PluginKind kind, const std::string& id) const {
  for (const auto& info : plugins_)
    if (info.kind == kind && info.id == id) return &info;
  return nullptr;
}

const PluginInfo* PluginRegistry::findAny(const std::string& id) const {
  for (const auto& info : plugins_)
    if (info.id == id) return &info;
  return nullptr;
}

std::vector<const PluginInfo*> PluginRegistry::ofKind(PluginKind kind) const {
  std::vector<const PluginInfo*> result;
  for (const auto& info : plugins_)
    if (info.kind == kind) result.push_back(&info);
  return result;
}

template <typename Factory>
Result<Factory*> PluginRegistry::factory(PluginKind kind, const std::string& id) {
  for (std::size_t i = 0; i < plugins_.size(); ++i) {
    if (plugins_[i].kind != kind || plugins_[i].id != id) continue;
    QObject* instance = loaders_[i]->instance();
    if (!instance)
      return Status::error(toString(kind) + " plugin '" + id + "' failed to load: " +
                           loaders_[i]->errorString().toStdString());
    auto* typed = qobject_cast<Factory*>(instance);
    if (!typed) return Status::error(toString(kind) + " plugin '" + id + "' does not implement its interface");
    return typed;
  }
  return Status::error("no " + toString(kind) + " plugin '" + id + "'");
}

namespace {

template <typename T>
Result<std::unique_ptr<T>> checked(std::unique_ptr<T> instance, const std::string& what) {
  if (!instance) return Status::error(what + ": the factory returned no instance");
  return instance;
}

}  // namespace

Result<std::unique_ptr<FrameSource>> PluginRegistry::createSource(const std::string& id) {
  auto f = factory<FrameSourceFactory>(PluginKind::Source, id);
  if (!f) return f.status();
  return checked(f.value()->createSource(context_), "source '" + id + "'");
}

Result<std::unique_ptr<LedDetector>> PluginRegistry::createDetector(const std::string& id) {
  auto f = factory<LedDetectorFactory>(PluginKind::Detector, id);
  if (!f) return f.status();
  return checked(f.value()->createDetector(context_), "detector '" + id + "'");
}

Result<std::unique_ptr<LedIdentifier>> PluginRegistry::createIdentifier(const std::string& id) {
  auto f = factory<LedIdentifierFactory>(PluginKind::Identifier, id);
  if (!f) return f.status();
  return checked(f.value()->createIdentifier(context_), "identifier '" + id + "'");
}

Result<std::unique_ptr<PoseSolver>> PluginRegistry::createSolver(const std::string& id) {
  auto f = factory<PoseSolverFactory>(PluginKind::Solver, id);
  if (!f) return f.status();
  return checked(f.value()->createSolver(context_), "solver '" + id + "'");
}

Result<std::unique_ptr<PoseFilter>> PluginRegistry::createFilter(const std::string& id) {
  auto f = factory<PoseFilterFactory>(PluginKind::Filter, id);
  if (!f) return f.status();
  return checked(f.value()->createFilter(context_), "filter '" + id + "'");
}

Result<std::unique_ptr<PoseOutput>> PluginRegistry::createOutput(const std::string& id) {
  auto f = factory<PoseOutputFactory>(PluginKind::Output, id);
  if (!f) return f.status();
  return checked(f.value()->createOutput(context_), "output '" + id + "'");
}

}  // namespace docksight::core
