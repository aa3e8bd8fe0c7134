#pragma once
// Finds DockSight plugins, checks their metadata before instantiating anything, and creates
// instances through their factories. A bad plugin is listed with the reason and skipped.
#include <memory>
#include <string>
#include <vector>

#include "docksight/interfaces/frame_source.hpp"
#include "docksight/interfaces/led_detector.hpp"
#include "docksight/interfaces/led_identifier.hpp"
#include "docksight/interfaces/plugin_context.hpp"
#include "docksight/interfaces/pose_filter.hpp"
#include "docksight/interfaces/pose_output.hpp"
#include "docksight/interfaces/pose_solver.hpp"
#include "docksight/parameters.hpp"
#include "docksight/status.hpp"

class QPluginLoader;
class QJsonObject;

namespace docksight::core {

enum class PluginKind { Source = 1, Detector, Identifier, Solver, Filter, Output };

std::string toString(PluginKind kind);
std::optional<PluginKind> pluginKindFromString(const std::string& text);
// The Qt interface id a plugin of this kind must declare.
std::string interfaceIdFor(PluginKind kind);

// What a host needs to know of a plugin to present it, from the metadata's "hints" object, so
// that the console and the command line never name a plugin id:
//   "label": "Simulator"                       any kind: the name menus show (default: the id)
//   "colour": "#40ff40"                        detector: the overlay colour of its detections
//   "live": true                               source: frames come at a device's pace (a camera,
//                                              the simulator) rather than from files
//   "input": {"parameter": "path", "kind": "directory"}
//                                              source: opened from a path of that kind ("directory",
//                                              "file" or "any" for both): --input PATH and File >
//                                              Open set it
//   "input": {"parameter": "path", "kind": "directory", "contains": "frames.csv"}
//                                              source: opens only directories holding that file;
//                                              for such a directory --input prefers it to the
//                                              sources that name no file
//   "command_line": ["scenario", "seed"]       source: parameters with a command-line option of
//                                              the same name (--scenario, --seed)
//   "menu_choices": "scenario"                 source: the Source menu offers each choice of this
//                                              choice parameter
struct PluginHints final {
  std::string label;
  std::string colour;  // "#rrggbb"; empty: the host's own
  bool live = false;
  std::string input_parameter;  // empty: not opened from a path
  std::string input_kind;       // "directory", "file" or "any"
  std::string input_contains;   // directory inputs: a file the directory must hold; empty: none
  std::vector<std::string> command_line;
  std::string menu_choices;
};

struct PluginInfo final {
  std::string id;
  PluginKind kind = PluginKind::Source;
  std::string version;
  int api_version = 0;
  std::string description;
  ParameterSchema schema;
  PluginHints hints;
  std::string path;

  // hints.label, or the id.
  std::string label() const { return hints.label.empty() ? id : hints.label; }
};

struct RejectedPlugin final {
  std::string path;
  std::string reason;
};

// The hints as the metadata spells them (only those given).
QJsonObject pluginHintsToJson(const PluginHints& hints);

// Checks a plugin's Qt metadata (the object QPluginLoader::metaData() returns: IID and
// MetaData) and returns what it declares, or why it is unusable.
Result<PluginInfo> pluginInfoFromMetadata(const QJsonObject& qt_metadata, const std::string& path);

class PluginRegistry final {
 public:
  explicit PluginRegistry(PluginContext context);
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  // <directory of the running executable>/../lib/docksight/plugins: fixed at build time,
  // never the working directory.
  static std::string defaultPluginDirectory();

  // Scans one directory (not recursively) for shared libraries and registers the good ones.
  void loadDirectory(const std::string& directory);

  const std::vector<PluginInfo>& plugins() const { return plugins_; }
  const std::vector<RejectedPlugin>& rejected() const { return rejected_; }
  const PluginInfo* find(PluginKind kind, const std::string& id) const;
  // The plugin of any kind with this id (ids are unique per kind; parameter owners across kinds).
  const PluginInfo* findAny(const std::string& id) const;
  std::vector<const PluginInfo*> ofKind(PluginKind kind) const;
  const PluginContext& context() const { return context_; }

  Result<std::unique_ptr<FrameSource>> createSource(const std::string& id);
  Result<std::unique_ptr<LedDetector>> createDetector(const std::string& id);
  Result<std::unique_ptr<LedIdentifier>> createIdentifier(const std::string& id);
  Result<std::unique_ptr<PoseSolver>> createSolver(const std::string& id);
  Result<std::unique_ptr<PoseFilter>> createFilter(const std::string& id);
  Result<std::unique_ptr<PoseOutput>> createOutput(const std::string& id);

 private:
  template <typename Factory>
  Result<Factory*> factory(PluginKind kind, const std::string& id);

  PluginContext context_;
  std::vector<PluginInfo> plugins_;
  std::vector<std::unique_ptr<QPluginLoader>> loaders_;  // parallel to plugins_
  std::vector<RejectedPlugin> rejected_;
};

// The registry of the installed plugin directory, with the default resource directory; the
// plugins' warnings and every rejected plugin are reported on stderr.
std::unique_ptr<PluginRegistry> loadInstalledPlugins();

// Where shared resources (models, default configuration) live: share/docksight beside the
// install, else the source tree's resources/ for a build-tree run.
std::string defaultResourceDirectory();

}  // namespace docksight::core
