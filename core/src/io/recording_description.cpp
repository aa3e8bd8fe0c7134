#include "docksight/io/recording_description.hpp"

#include <filesystem>

#include <QJsonArray>

#include "docksight/io/json_file.hpp"

namespace docksight::core {

QJsonObject capabilitiesToJson(const SourceCapabilities& capabilities) {
  QJsonObject json;
  json["live"] = capabilities.live;
  json["exposure_control"] = capabilities.exposure_control;
  json["gain_control"] = capabilities.gain_control;
  json["ground_truth"] = capabilities.ground_truth;
  json["exposure_min_us"] = capabilities.exposure_min_us;
  json["exposure_max_us"] = capabilities.exposure_max_us;
  json["gain_min_db"] = capabilities.gain_min_db;
  json["gain_max_db"] = capabilities.gain_max_db;
  json["frame_rate_hz"] = capabilities.frame_rate_hz;
  return json;
}

QJsonObject recordingDescription(const Configuration& configuration, const PluginRegistry& registry,
                                 const SourceCapabilities& capabilities) {
  QJsonObject description;
  description["docksight_version"] = DOCKSIGHT_VERSION;
  QJsonArray plugins;
  for (const std::string& id : configuration.pluginIds()) {
    QJsonObject plugin;
    plugin["id"] = QString::fromStdString(id);
    if (const PluginInfo* info = registry.findAny(id)) {
      plugin["kind"] = QString::fromStdString(toString(info->kind));
      plugin["version"] = QString::fromStdString(info->version);
      plugin["api_version"] = info->api_version;
    }
    plugins.append(plugin);
  }
  description["plugins"] = plugins;
  description["source"] = QString::fromStdString(configuration.source);
  description["source_capabilities"] = capabilitiesToJson(capabilities);
  description["configuration"] = configurationToJson(configuration);
  return description;
}

Result<std::optional<SourceCapabilities>> recordedCapabilities(const std::string& directory) {
  const std::string path = (std::filesystem::path(directory) / "recording.json").string();
  std::error_code error;
  if (!std::filesystem::exists(path, error)) {
    if (error) return Status::error(path + ": cannot open: " + error.message());
    return std::optional<SourceCapabilities>();
  }
  auto manifest = readJsonObject(path);
  if (!manifest) return manifest.status();
  if (manifest->value("format").toString() != "docksight-recording")
    return Status::error(path + ": 'format' is not \"docksight-recording\"");
  const QJsonValue object = manifest->value("source_capabilities");
  if (!object.isObject()) return Status::error(path + ": 'source_capabilities' is missing or not an object");
  JsonFields fields(object.toObject(), path + ": source_capabilities");
  SourceCapabilities capabilities;
  for (auto [key, flag] : {std::pair{"live", &capabilities.live}, {"exposure_control", &capabilities.exposure_control},
                           {"gain_control", &capabilities.gain_control}, {"ground_truth", &capabilities.ground_truth}}) {
    const QJsonValue value = fields.value(key);
    if (!value.isBool()) return fields.fieldError(key, "must be true or false");
    *flag = value.toBool();
  }
  auto number = [&fields](const char* key, double min, double max, double& out) -> Status {
    auto value = fields.requiredNumber(key, min, max);
    if (!value) return value.status();
    out = value.value();
    return Status::ok();
  };
  if (auto s = number("exposure_min_us", 0.0, 1.0e8, capabilities.exposure_min_us); !s) return s;
  if (auto s = number("exposure_max_us", 0.0, 1.0e8, capabilities.exposure_max_us); !s) return s;
  if (auto s = number("gain_min_db", -60.0, 100.0, capabilities.gain_min_db); !s) return s;
  if (auto s = number("gain_max_db", -60.0, 100.0, capabilities.gain_max_db); !s) return s;
  if (auto s = number("frame_rate_hz", 0.0, 1.0e6, capabilities.frame_rate_hz); !s) return s;
  if (capabilities.exposure_min_us > capabilities.exposure_max_us)
    return fields.fieldError("exposure_min_us", "is above exposure_max_us");
  if (capabilities.gain_min_db > capabilities.gain_max_db) return fields.fieldError("gain_min_db", "is above gain_max_db");
  return std::optional<SourceCapabilities>(capabilities);
}

QJsonObject replayConfiguration(const Configuration& configuration) {
  QJsonObject json = configurationToJson(configuration);
  json.remove("source");
  QJsonObject parameters = json.value("parameters").toObject();
  parameters.remove(QString::fromStdString(configuration.source));
  json["parameters"] = parameters;
  return json;
}

}  // namespace docksight::core
