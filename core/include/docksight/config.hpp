#pragma once
// The configuration file (JSON): which plugin fills each role and parameter values by plugin
// id and parameter name. Loaded whole and checked before anything is applied.
//
// {
//   "source": "simulator",
//   "detectors": ["threshold", "gradient"],
//   "identifier": "geometry",         (empty: none, so nothing is identified)
//   "solver": "watt-lsq",
//   "filter": "none",
//   "outputs": ["udp"],               (optional: where each frame's result is sent; none by default)
//   "camera": "camera.json",          (optional, relative to the file)
//   "uuv": "uuv.json",                (optional, relative to the file)
//   "default_models": {"camera": "...", "uuv": "..."},
//                                     (optional: used where neither the file nor the source
//                                      supplies a model)
//   "parameters": { "threshold": { "percentile": 99.9 }, "tracker": { ... } },
//   "schedule": { ... }               (optional, the tracker's stage schedule)
// }
//
// Files are layers. resources/config/default.json holds the default pipeline, stage schedule
// and models; the console lays resources/config/console.json over it; a user's --config file
// comes next, then the command line. A key a layer has replaces the one below (roles, models,
// the schedule) or merges into it by owner and name (parameters).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <QJsonObject>

#include "docksight/parameters.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

class PluginRegistry;

// Which layer a file is. Defaults layers (the shipped files) may name owners and schedule
// stages a particular pipeline does not have (the simulator's parameters while a sequence
// plays, a detector that was left out); those are skipped. Everything a user layer names must
// exist.
enum class ConfigurationLayer { Defaults = 1, User };

struct Configuration final {
  std::string source;
  std::vector<std::string> detectors;
  std::string identifier;           // empty: none (nothing is identified, no pose)
  std::string solver;
  std::string filter;               // empty or "none": no filter
  std::vector<std::string> outputs;  // each frame's result goes to each of these; may be empty
  std::string camera_path;          // absolute after loading; empty: the source's model
  std::string uuv_path;             // absolute after loading; empty: the source's model
  std::string default_camera_path;  // where neither camera_path nor the source has one
  std::string default_uuv_path;
  // Raw values by owner (plugin id, or "tracker" / "fusion" / "pipeline") and parameter name,
  // from user layers and the command line; checked against the owners' schemas when the
  // pipeline is built.
  std::map<std::string, QJsonObject> parameters;
  // The same from defaults layers: applied below `parameters` to the owners a pipeline has.
  std::map<std::string, QJsonObject> default_parameters;
  // The tracker's stage schedule ("schedule" in the file); empty: none.
  QJsonObject schedule;
  bool schedule_from_defaults = false;  // stages for owners the pipeline lacks are dropped

  bool hasFilter() const { return !filter.empty() && filter != "none"; }
  // The parameter owners the roles name, in pipeline order: source, detectors, identifier,
  // solver, filter, outputs.
  std::vector<std::string> pluginIds() const;
};

// `json` laid over `base`: keys it has replace or merge into base's (see above). Relative paths
// are resolved against `base_directory`.
Result<Configuration> configurationFromJson(const QJsonObject& json, const std::string& context,
                                            const std::string& base_directory, Configuration base = {},
                                            ConfigurationLayer layer = ConfigurationLayer::User);
QJsonObject configurationToJson(const Configuration& configuration);
Result<Configuration> loadConfiguration(const std::string& path, Configuration base = {},
                                        ConfigurationLayer layer = ConfigurationLayer::User);
Status saveConfiguration(const std::string& path, const Configuration& configuration);

// resources/config/default.json of the resource directory in use.
std::string defaultConfigurationPath();
// The shipped defaults layers, in order: default.json, then each of `extra` (e.g. the
// console's file beside it).
Result<Configuration> loadDefaultConfiguration(const std::vector<std::string>& extra = {});

// The command-line overrides every pipeline command and the console take.
struct PipelineOverrides final {
  std::optional<std::string> config_path;
  std::optional<std::vector<std::string>> detectors;
  std::optional<std::string> identifier;
  std::optional<std::string> solver;
  std::optional<std::string> filter;
  std::optional<std::vector<std::string>> outputs;  // replaces the configuration's list
  std::optional<std::string> source;
  // Defaults layers laid over default.json before the file (the console's defaults).
  std::vector<std::string> extra_defaults;
};

// The default configuration, the file named in overrides over it, then the overrides.
Result<Configuration> resolveConfiguration(const PipelineOverrides& overrides);

// The values in force for one owner: its schema's defaults, then the defaults layers', then the
// user layers' and the command line's, each checked against `schema`.
Result<ParameterSet> ownerValues(const Configuration& configuration, const std::string& owner,
                                 const ParameterSchema& schema);

// Every plugin named exists with the right kind and every plugin parameter value passes its
// plugin's schema. Owners without a plugin schema ("tracker", "fusion", "pipeline") are checked
// by their own components when the pipeline is built.
Status validateAgainst(const Configuration& configuration, const PluginRegistry& registry);

}  // namespace docksight::core
