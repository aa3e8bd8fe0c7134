#include "docksight/config.hpp"

#include <algorithm>
#include <filesystem>

#include <QJsonArray>

#include "docksight/io/json_file.hpp"
#include "docksight/parameter_owners.hpp"
#include "docksight/plugin_registry.hpp"

namespace docksight::core {

namespace fs = std::filesystem;

namespace {

std::string resolvePath(const std::string& path, const std::string& base_directory) {
  if (path.empty() || fs::path(path).is_absolute() || base_directory.empty()) return path;
  return (fs::path(base_directory) / path).lexically_normal().string();
}

// Values of `layer` merged into `into`, owner by owner and name by name.
void mergeParameters(std::map<std::string, QJsonObject>& into, const std::map<std::string, QJsonObject>& layer) {
  for (const auto& [owner, values] : layer) {
    QJsonObject& target = into[owner];
    for (auto it = values.begin(); it != values.end(); ++it) target.insert(it.key(), it.value());
  }
}

Result<std::map<std::string, QJsonObject>> parametersFrom(const JsonFields& fields) {
  std::map<std::string, QJsonObject> parameters;
  if (!fields.has("parameters")) return parameters;
  const QJsonValue value = fields.value("parameters");
  if (!value.isObject()) return fields.fieldError("parameters", "must be an object of owner: {name: value}");
  const QJsonObject owners = value.toObject();
  for (auto it = owners.begin(); it != owners.end(); ++it) {
    if (!it.value().isObject())
      return Status::error(fields.context() + ": parameters." + it.key().toStdString() + " must be an object");
    parameters[it.key().toStdString()] = it.value().toObject();
  }
  return parameters;
}

// "outputs": an array of distinct output ids, possibly empty.
Result<std::vector<std::string>> outputsFrom(const JsonFields& fields) {
  const QJsonValue value = fields.value("outputs");
  if (!value.isArray()) return fields.fieldError("outputs", "must be an array of output plugin ids (may be empty)");
  std::vector<std::string> ids;
  for (const auto& id : value.toArray()) {
    if (!id.isString() || id.toString().isEmpty()) return fields.fieldError("outputs", "must contain only ids");
    const std::string text = id.toString().toStdString();
    if (std::find(ids.begin(), ids.end(), text) != ids.end())
      return fields.fieldError("outputs", "names '" + text + "' twice");
    ids.push_back(text);
  }
  return ids;
}

Status readDefaultModels(const JsonFields& fields, const std::string& base_directory, Configuration& configuration) {
  if (!fields.has("default_models")) return Status::ok();
  const QJsonValue value = fields.value("default_models");
  if (!value.isObject()) return fields.fieldError("default_models", "must be an object {\"camera\": ..., \"uuv\": ...}");
  JsonFields models(value.toObject(), fields.context() + ": default_models");
  if (auto s = models.rejectUnknownKeys({"camera", "uuv"}); !s) return s;
  for (auto [key, target] : {std::pair{"camera", &configuration.default_camera_path},
                             {"uuv", &configuration.default_uuv_path}}) {
    auto path = models.optionalString(key, *target);
    if (!path) return path.status();
    *target = models.has(key) ? resolvePath(path.value(), base_directory) : path.value();
  }
  return Status::ok();
}

}  // namespace

std::vector<std::string> Configuration::pluginIds() const {
  std::vector<std::string> ids;
  if (!source.empty()) ids.push_back(source);
  ids.insert(ids.end(), detectors.begin(), detectors.end());
  if (!identifier.empty()) ids.push_back(identifier);
  if (!solver.empty()) ids.push_back(solver);
  if (hasFilter()) ids.push_back(filter);
  ids.insert(ids.end(), outputs.begin(), outputs.end());
  return ids;
}

Result<Configuration> configurationFromJson(const QJsonObject& json, const std::string& context,
                                            const std::string& base_directory, Configuration base,
                                            ConfigurationLayer layer) {
  JsonFields fields(json, context);
  if (auto s = fields.rejectUnknownKeys({"source", "detectors", "identifier", "solver", "filter", "camera", "uuv",
                                         "default_models", "parameters", "schedule", "outputs"});
      !s)
    return s;
  Configuration configuration = std::move(base);
  for (auto [key, target] : {std::pair{"source", &configuration.source}, {"identifier", &configuration.identifier},
                             {"solver", &configuration.solver}, {"filter", &configuration.filter}}) {
    auto value = fields.optionalString(key, *target);
    if (!value) return value.status();
    *target = value.value();
  }
  if (fields.has("source") && configuration.source.empty()) return fields.fieldError("source", "must name a source plugin");
  if (fields.has("solver") && configuration.solver.empty()) return fields.fieldError("solver", "must name a solver plugin");
  if (fields.has("filter") && configuration.filter.empty()) configuration.filter = "none";
  for (auto [key, target] : {std::pair{"camera", &configuration.camera_path}, {"uuv", &configuration.uuv_path}}) {
    if (!fields.has(key)) continue;
    auto value = fields.requiredString(key);
    if (!value) return value.status();
    *target = resolvePath(value.value(), base_directory);
  }
  if (auto s = readDefaultModels(fields, base_directory, configuration); !s) return s;
  if (fields.has("detectors")) {
    const QJsonValue detectors = fields.value("detectors");
    if (!detectors.isArray() || detectors.toArray().isEmpty())
      return fields.fieldError("detectors", "must be a non-empty array of detector ids");
    configuration.detectors.clear();
    for (const auto& id : detectors.toArray()) {
      if (!id.isString() || id.toString().isEmpty()) return fields.fieldError("detectors", "must contain only ids");
      configuration.detectors.push_back(id.toString().toStdString());
    }
  }
  if (fields.has("outputs")) {
    auto outputs = outputsFrom(fields);
    if (!outputs) return outputs.status();
    configuration.outputs = std::move(outputs).value();
  }
  auto parameters = parametersFrom(fields);
  if (!parameters) return parameters.status();
  mergeParameters(layer == ConfigurationLayer::User ? configuration.parameters : configuration.default_parameters,
                  parameters.value());
  if (fields.has("schedule")) {
    if (!fields.value("schedule").isObject()) return fields.fieldError("schedule", "must be an object");
    configuration.schedule = fields.value("schedule").toObject();
    configuration.schedule_from_defaults = layer == ConfigurationLayer::Defaults;
  }
  return configuration;
}

QJsonObject configurationToJson(const Configuration& configuration) {
  QJsonArray detectors;
  for (const auto& id : configuration.detectors) detectors.append(QString::fromStdString(id));
  // The defaults in force for the pipeline's owners are written out too, so that the file
  // alone reproduces the run; those for owners it does not have are not.
  std::vector<std::string> owners = configuration.pluginIds();
  for (std::string_view owner : kCoreParameterOwners) owners.emplace_back(owner);
  std::map<std::string, QJsonObject> values;
  for (const auto& [owner, defaults] : configuration.default_parameters)
    if (std::find(owners.begin(), owners.end(), owner) != owners.end()) values[owner] = defaults;
  mergeParameters(values, configuration.parameters);
  QJsonObject parameters;
  for (const auto& [owner, owner_values] : values) parameters.insert(QString::fromStdString(owner), owner_values);
  QJsonObject json{{"filter", QString::fromStdString(configuration.hasFilter() ? configuration.filter : "none")},
                   {"parameters", parameters}};
  if (!configuration.source.empty()) json.insert("source", QString::fromStdString(configuration.source));
  if (!configuration.detectors.empty()) json.insert("detectors", detectors);
  if (!configuration.outputs.empty()) {
    QJsonArray outputs;
    for (const auto& id : configuration.outputs) outputs.append(QString::fromStdString(id));
    json.insert("outputs", outputs);
  }
  if (!configuration.solver.empty()) json.insert("solver", QString::fromStdString(configuration.solver));
  if (!configuration.identifier.empty()) json.insert("identifier", QString::fromStdString(configuration.identifier));
  if (!configuration.camera_path.empty()) json.insert("camera", QString::fromStdString(configuration.camera_path));
  if (!configuration.uuv_path.empty()) json.insert("uuv", QString::fromStdString(configuration.uuv_path));
  QJsonObject models;
  if (!configuration.default_camera_path.empty())
    models.insert("camera", QString::fromStdString(configuration.default_camera_path));
  if (!configuration.default_uuv_path.empty()) models.insert("uuv", QString::fromStdString(configuration.default_uuv_path));
  if (!models.isEmpty()) json.insert("default_models", models);
  // An empty schedule is written as such, or the file would inherit default.json's on reload.
  json.insert("schedule", configuration.schedule.isEmpty() ? QJsonObject{{"stages", QJsonArray{}}} : configuration.schedule);
  return json;
}

Result<Configuration> loadConfiguration(const std::string& path, Configuration base, ConfigurationLayer layer) {
  auto json = readJsonObject(path);
  if (!json) return json.status();
  std::error_code error;
  const fs::path absolute = fs::absolute(path, error);
  if (error) return Status::error(path + ": cannot be located: " + error.message());
  return configurationFromJson(json.value(), path, absolute.parent_path().string(), std::move(base), layer);
}

Status saveConfiguration(const std::string& path, const Configuration& configuration) {
  return writeJsonAtomically(path, configurationToJson(configuration));
}

std::string defaultConfigurationPath() { return defaultResourceDirectory() + "/config/default.json"; }

Result<Configuration> loadDefaultConfiguration(const std::vector<std::string>& extra) {
  auto configuration = loadConfiguration(defaultConfigurationPath(), {}, ConfigurationLayer::Defaults);
  for (const auto& path : extra) {
    if (!configuration) break;
    configuration = loadConfiguration(path, std::move(configuration).value(), ConfigurationLayer::Defaults);
  }
  return configuration;
}

Result<Configuration> resolveConfiguration(const PipelineOverrides& overrides) {
  auto configuration = loadDefaultConfiguration(overrides.extra_defaults);
  if (!configuration) return Status::error("the default configuration: " + configuration.error());
  if (overrides.config_path) {
    configuration = loadConfiguration(*overrides.config_path, std::move(configuration).value());
    if (!configuration) return configuration.status();
  }
  if (overrides.source) configuration->source = *overrides.source;
  if (overrides.detectors) configuration->detectors = *overrides.detectors;
  if (overrides.identifier) configuration->identifier = *overrides.identifier;
  if (overrides.solver) configuration->solver = *overrides.solver;
  if (overrides.filter) configuration->filter = *overrides.filter;
  if (overrides.outputs) configuration->outputs = *overrides.outputs;
  return configuration;
}

Result<ParameterSet> ownerValues(const Configuration& configuration, const std::string& owner,
                                 const ParameterSchema& schema) {
  ParameterSet values = defaults(schema);
  for (const auto* layer : {&configuration.default_parameters, &configuration.parameters}) {
    const auto it = layer->find(owner);
    if (it == layer->end()) continue;
    auto parsed = parametersFromJson(schema, it->second,
                                     (layer == &configuration.parameters ? "parameters." : "default parameters.") + owner);
    if (!parsed) return parsed.status();
    values.merge(parsed.value());
  }
  return values;
}

Status validateAgainst(const Configuration& configuration, const PluginRegistry& registry) {
  const auto require = [&registry](PluginKind kind, const std::string& id) -> Status {
    if (registry.find(kind, id)) return Status::ok();
    std::string available;
    for (const auto* info : registry.ofKind(kind)) available += (available.empty() ? "" : ", ") + info->id;
    return Status::error("no " + toString(kind) + " plugin '" + id + "' (available: " +
                         (available.empty() ? "none" : available) + ")");
  };
  if (configuration.source.empty()) return Status::error("the configuration names no source");
  if (configuration.solver.empty()) return Status::error("the configuration names no solver");
  if (auto s = require(PluginKind::Source, configuration.source); !s) return s;
  for (const auto& id : configuration.detectors)
    if (auto s = require(PluginKind::Detector, id); !s) return s;
  if (!configuration.identifier.empty())
    if (auto s = require(PluginKind::Identifier, configuration.identifier); !s) return s;
  if (auto s = require(PluginKind::Solver, configuration.solver); !s) return s;
  if (configuration.hasFilter())
    if (auto s = require(PluginKind::Filter, configuration.filter); !s) return s;
  for (const auto& id : configuration.outputs)
    if (auto s = require(PluginKind::Output, id); !s) return s;
  const auto plugin = [&registry](const std::string& id) -> const PluginInfo* {
    for (const auto& info : registry.plugins())
      if (info.id == id) return &info;
    return nullptr;
  };
  for (const auto& [owner, values] : configuration.parameters) {
    if (isCoreParameterOwner(owner)) continue;
    const PluginInfo* info = plugin(owner);
    if (!info) return Status::error("parameters for '" + owner + "': no plugin or component of that name");
    auto checked = parametersFromJson(info->schema, values, "parameters." + owner);
    if (!checked) return checked.status();
  }
  // Defaults for plugins a registry lacks are skipped; those for plugins it has must still fit.
  for (const auto& [owner, values] : configuration.default_parameters) {
    const PluginInfo* info = isCoreParameterOwner(owner) ? nullptr : plugin(owner);
    if (!info) continue;
    auto checked = parametersFromJson(info->schema, values, "default parameters." + owner);
    if (!checked) return checked.status();
  }
  return Status::ok();
}

}  // namespace docksight::core
