#pragma once
// What the console remembers between runs (QSettings, organisation "DockSight", application
// "docksight", or an INI file of the caller's choosing for tests): the window's geometry and
// dock layout, the 3-D view's preset and the video's zoom mode, the last source (its id and
// parameters) and the last configuration file loaded or saved. The command line always wins:
// the remembered source and file are used only when it names none (RememberedSession).
// --reset-layout discards everything (reset()).
#include <memory>
#include <optional>
#include <string>

#include <QByteArray>
#include <QJsonObject>

class QSettings;

namespace docksight::ui {

// The last session's source and configuration file, offered to the command line.
struct RememberedSession final {
  std::optional<std::string> configuration_path;
  std::optional<std::string> source;
  QJsonObject source_parameters;  // the user layers' values of that source
};

// The views' remembered presets.
struct ViewPresets final {
  std::optional<int> scene_preset;  // ScenePreset
  bool video_fitting = true;
  double video_zoom = 1.0;          // widget pixels per image pixel, when not fitting
};

class ConsoleSettings final {
 public:
  // The user's settings (DockSight/docksight in the platform's place).
  static std::shared_ptr<ConsoleSettings> openDefault();
  // An INI file at `path` (tests, or a site's own place).
  static std::shared_ptr<ConsoleSettings> openFile(const std::string& path);
  ~ConsoleSettings();
  ConsoleSettings(const ConsoleSettings&) = delete;
  ConsoleSettings& operator=(const ConsoleSettings&) = delete;

  // Forgets the layout, the presets and the remembered session.
  void reset();
  void sync();
  std::string fileName() const;

  // The version given to QMainWindow::saveState/restoreState: bumped when the docks change, so
  // an old layout is ignored rather than misapplied.
  static constexpr int kLayoutVersion = 1;
  QByteArray windowGeometry() const;
  QByteArray windowState() const;
  void setWindowLayout(const QByteArray& geometry, const QByteArray& state);

  ViewPresets viewPresets() const;
  void setViewPresets(const ViewPresets& presets);

  RememberedSession rememberedSession() const;
  void setLastSource(const std::string& source, const QJsonObject& parameters);
  void setLastConfigurationPath(const std::string& path);

 private:
  explicit ConsoleSettings(std::unique_ptr<QSettings> settings);
  std::unique_ptr<QSettings> settings_;
};

}  // namespace docksight::ui
