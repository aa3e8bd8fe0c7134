#pragma once
// The console's main window. It only creates the docks and menus and wires the panels to the
// current pipeline session: results flow runner -> ResultDispatcher -> panels; operator
// actions flow panels -> the runner's queued live controls. Closing the window stops the
// pipeline (PipelineRunner::stop) before anything is destroyed.
//
// Configuration: File > Load configuration... / Save configuration... (the CLI's --config
// format; activeConfiguration() is the running session's, live edits included). Persistence:
// with ConsoleSettings the layout and view presets are restored at construction and saved on
// close, and each session's source is remembered. Operator cues: every session's events go to
// the EventLog (the Event log dock); Lost, camera disconnected, recorder overflow and
// identification ambiguous raise an alarm in the tracker panel and the status bar.
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include <QMainWindow>
#include <QTimer>

#include "docksight/config.hpp"
#include "docksight/plugin_registry.hpp"
#include "docksight/status.hpp"
#include "docksight/ui/session/alarm_conditions.hpp"
#include "docksight/ui/session/manual_docking_setup.hpp"
#include "docksight/ui/session/pipeline_session.hpp"
#include "docksight/ui/video/overlay_style.hpp"

class QAction;
class QActionGroup;
class QDockWidget;
class QLabel;
class QMenu;

namespace docksight::ui {

class ConsoleSettings;
class EventLog;
class EventLogPanel;
class ExposurePanel;
class HealthBar;
class ManualDockingPanel;
class ParameterPanel;
class PosePlotPanel;
class RecordingController;
class RecordingPanel;
class ReplayController;
class ReplayPanel;
class ResultDispatcher;
class ScenePanel;
class TrackerPanel;
class VideoPanel;

class MainWindow final : public QMainWindow {
  Q_OBJECT

 public:
  // `registry` lists the plugins the menus offer; it may be null (tests with fakes).
  explicit MainWindow(std::shared_ptr<core::PluginRegistry> registry, QWidget* parent = nullptr);
  // With `settings` (may be null: nothing remembered): the saved layout and view presets are
  // restored now, and saved again on close and destruction.
  MainWindow(std::shared_ptr<core::PluginRegistry> registry, std::shared_ptr<ConsoleSettings> settings,
             QWidget* parent = nullptr);
  ~MainWindow() override;

  // Builds a session from the configuration and runs it, replacing the current one. On failure
  // the current session keeps running and the reason is returned (and shown).
  core::Status runConfiguration(const core::Configuration& configuration);
  // Runs a session built by the caller (stopping and replacing the current one).
  core::Status runSession(std::unique_ptr<PipelineSession> session);
  // Stops the pipeline; the window stays open.
  void stopSession();
  // Lays resources/config/manual_docking.json over the running configuration (the simulator
  // in scenario `manual`, real time) and runs it: the Manual docking panel's Start.
  core::Status startManualRun();
  PipelineSession* session() const { return session_.get(); }
  // Replays the recording in `directory` (File > Open recording..., --replay DIR) with the
  // configuration it was made with; see ReplayController.
  core::Status openRecording(const QString& directory);

  VideoPanel* videoPanel() const { return video_; }
  ScenePanel* scenePanel() const { return scene_; }
  TrackerPanel* trackerPanel() const { return tracker_; }
  ExposurePanel* exposurePanel() const { return exposure_; }
  ParameterPanel* parameterPanel() const { return parameters_; }
  PosePlotPanel* posePlotPanel() const { return plots_; }
  ManualDockingPanel* manualDockingPanel() const { return manual_; }
  HealthBar* healthBar() const { return health_; }
  RecordingController* recordingController() const { return recording_; }
  RecordingPanel* recordingPanel() const { return recording_panel_; }
  ReplayController* replayController() const { return replay_; }
  ReplayPanel* replayPanel() const { return replay_panel_; }
  ResultDispatcher* dispatcher() const { return dispatcher_; }
  EventLogPanel* eventLogPanel() const { return event_log_panel_; }

  // --- configuration (File menu) ---
  // The running session's configuration with the live parameter edits in force (the runner's
  // values of each edited parameter); the console's defaults when nothing runs. What a
  // recording saves as its configuration.
  core::Configuration activeConfiguration() const;
  // Loads the file as the CLI's --config does (the console's defaults below it), checks it
  // against the registry and runs it. On failure nothing changes and the reason is returned
  // (and shown in the status bar).
  core::Status loadConfigurationFile(const std::string& path);
  // Writes activeConfiguration() in the --config format.
  core::Status saveConfigurationFile(const std::string& path);

  // --- operator cues ---
  // The session's event log (kept across sessions; the recorder adds to it and saves it).
  EventLog* eventLog() const { return event_log_; }
  // The recorder's queue overflowed: an alarm and an event-log entry.
  void reportRecorderOverflow(std::uint64_t dropped_frames);
  const AlarmConditions& alarms() const { return alarms_; }
  void acknowledgeAlarms();

  // --- persistence ---
  // Writes the layout and view presets to the settings (also done on close).
  void saveSettings();

 Q_SIGNALS:
  // A session started (after the panels were wired to it).
  void sessionStarted();
  void sessionFailed(const QString& message);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  QDockWidget* addPanel(QWidget* panel, const QString& title, Qt::DockWidgetArea area);
  void buildMenus();
  void rebuildPluginMenus();
  void wireSession();
  void onResult(const std::shared_ptr<const core::FrameResult>& result);
  void refreshSlow();
  void addSourceEntry(const core::PluginInfo& info, const core::Configuration& current, QActionGroup* group);
  // The running session's configuration, else the console's defaults.
  core::Configuration currentConfiguration() const;
  void changeConfiguration(const std::function<void(core::Configuration&)>& change);
  // Asks for the path a source is opened from and runs it on that path.
  // Asks for the path the source opens (a directory when `directory`, else a file) and runs it.
  void openInput(const std::string& source_id, bool directory);
  // Adds to `menu` one action per kind of path the source opens: "PREFIX<label>..." for a file
  // or a directory, "...file..." and "...folder..." for a source that opens both.
  QAction* addInputActions(QMenu* menu, const core::PluginInfo& info, const QString& prefix);
  DetectorStyles detectorStyles(const std::vector<std::string>& detector_ids) const;
  void saveScreenshot();
  void wireManualDocking(QDockWidget* dock);
  void showMessage(const QString& message, bool error);
  // Configuration, persistence and cues, kept apart from the wiring above.
  void buildConfigurationMenu(QMenu* file);
  void chooseConfigurationToLoad();
  void chooseConfigurationToSave();
  void restoreSettings();
  void rememberSession();
  void wireEventLog(core::PipelineRunner& runner);
  void wireRecorder();
  void updateAlarmsFromResult(const core::FrameResult& result);
  void updateAlarmsFromCounters(const core::RunnerCounters& counters);
  void showAlarms();

  std::shared_ptr<core::PluginRegistry> registry_;
  std::unique_ptr<PipelineSession> session_;
  ResultDispatcher* dispatcher_ = nullptr;
  VideoPanel* video_ = nullptr;
  ScenePanel* scene_ = nullptr;
  TrackerPanel* tracker_ = nullptr;
  ExposurePanel* exposure_ = nullptr;
  ParameterPanel* parameters_ = nullptr;
  PosePlotPanel* plots_ = nullptr;
  ManualDockingPanel* manual_ = nullptr;
  ManualDockingSetup manual_setup_;
  HealthBar* health_ = nullptr;
  RecordingController* recording_ = nullptr;
  RecordingPanel* recording_panel_ = nullptr;
  ReplayController* replay_ = nullptr;
  ReplayPanel* replay_panel_ = nullptr;
  QDockWidget* replay_dock_ = nullptr;
  QLabel* message_ = nullptr;
  QMenu* source_menu_ = nullptr;
  QMenu* plugins_menu_ = nullptr;
  QMenu* view_menu_ = nullptr;
  QTimer slow_timer_;
  std::vector<QMetaObject::Connection> session_connections_;

  std::shared_ptr<ConsoleSettings> settings_;
  // (owner, name) of each parameter the operator edited in this session.
  std::set<std::pair<std::string, std::string>> live_edits_;
  EventLog* event_log_ = nullptr;
  EventLogPanel* event_log_panel_ = nullptr;
  AlarmConditions alarms_;
  bool settings_saved_ = false;
};

}  // namespace docksight::ui
