#include "docksight/ui/shell/main_window.hpp"

#include <algorithm>
#include <cstdio>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QStatusBar>

#include "docksight/ui/panels/event_log_panel.hpp"
#include "docksight/ui/panels/exposure_panel.hpp"
#include "docksight/ui/panels/manual_docking_panel.hpp"
#include "docksight/ui/panels/parameter_panel.hpp"
#include "docksight/ui/panels/parameter_variant.hpp"
#include "docksight/ui/panels/pose_plot_panel.hpp"
#include "docksight/ui/panels/recording_panel.hpp"
#include "docksight/ui/panels/replay_panel.hpp"
#include "docksight/ui/panels/tracker_panel.hpp"
#include "docksight/ui/scene/scene_panel.hpp"
#include "docksight/ui/session/recording_controller.hpp"
#include "docksight/ui/session/replay_controller.hpp"
#include "docksight/ui/session/event_log.hpp"
#include "docksight/ui/session/manual_docking_setup.hpp"
#include "docksight/ui/session/result_dispatcher.hpp"
#include "docksight/ui/shell/console_options.hpp"
#include "docksight/ui/shell/console_settings.hpp"
#include "docksight/ui/shell/health_bar.hpp"
#include "docksight/ui/shell/window_capture.hpp"
#include "docksight/ui/video/video_panel.hpp"
#include "docksight/ui/video/video_view.hpp"

namespace docksight::ui {

namespace {

QString pluginLabel(const core::PluginInfo& info) {
  return QStringLiteral("%1  —  %2").arg(QString::fromStdString(info.id), QString::fromStdString(info.description));
}

QJsonValue jsonValue(const core::ParameterValue& value) {
  return std::visit(
      [](const auto& v) -> QJsonValue {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>) return QString::fromStdString(v);
        else if constexpr (std::is_same_v<T, std::int64_t>) return static_cast<qint64>(v);
        else return v;
      },
      value);
}

}  // namespace

MainWindow::MainWindow(std::shared_ptr<core::PluginRegistry> registry, QWidget* parent)
    : MainWindow(std::move(registry), nullptr, parent) {}

MainWindow::MainWindow(std::shared_ptr<core::PluginRegistry> registry, std::shared_ptr<ConsoleSettings> settings,
                       QWidget* parent)
    : QMainWindow(parent), registry_(std::move(registry)), settings_(std::move(settings)) {
  setObjectName(QStringLiteral("mainWindow"));
  setWindowTitle(tr("DockSight"));
  resize(1600, 1000);
  setDockNestingEnabled(true);
  // Every panel is a dock; the central widget is only the anchor Qt requires.
  auto* anchor = new QWidget(this);
  anchor->setMaximumSize(0, 0);
  setCentralWidget(anchor);

  dispatcher_ = new ResultDispatcher(this);
  connect(dispatcher_, &ResultDispatcher::resultReady, this, &MainWindow::onResult);

  video_ = new VideoPanel(this);
  scene_ = new ScenePanel(this);
  tracker_ = new TrackerPanel(this);
  exposure_ = new ExposurePanel(this);
  parameters_ = new ParameterPanel(this);
  plots_ = new PosePlotPanel(this);
  event_log_ = new EventLog(this);
  event_log_panel_ = new EventLogPanel(this);
  event_log_panel_->setLog(event_log_);
  QDockWidget* video_dock = addPanel(video_, tr("Video"), Qt::LeftDockWidgetArea);
  QDockWidget* scene_dock = addPanel(scene_, tr("3-D view"), Qt::RightDockWidgetArea);
  QDockWidget* tracker_dock = addPanel(tracker_, tr("Tracker"), Qt::RightDockWidgetArea);
  QDockWidget* exposure_dock = addPanel(exposure_, tr("Exposure"), Qt::RightDockWidgetArea);
  QDockWidget* parameter_dock = addPanel(parameters_, tr("Parameters"), Qt::RightDockWidgetArea);
  QDockWidget* plot_dock = addPanel(plots_, tr("Pose plots"), Qt::LeftDockWidgetArea);
  QDockWidget* event_log_dock = addPanel(event_log_panel_, tr("Event log"), Qt::RightDockWidgetArea);
  splitDockWidget(video_dock, plot_dock, Qt::Vertical);
  splitDockWidget(scene_dock, tracker_dock, Qt::Vertical);
  splitDockWidget(tracker_dock, exposure_dock, Qt::Horizontal);
  tabifyDockWidget(exposure_dock, parameter_dock);
  manual_ = new ManualDockingPanel(this);
  QDockWidget* manual_dock = addPanel(manual_, tr("Manual docking"), Qt::RightDockWidgetArea);
  tabifyDockWidget(parameter_dock, manual_dock);
  // Recording and replay: their own docks beside the parameters.
  recording_ = new RecordingController(this);
  recording_panel_ = new RecordingPanel(recording_, this);
  replay_ = new ReplayController(
      registry_, [this](std::unique_ptr<PipelineSession> session) { return runSession(std::move(session)); }, this);
  replay_panel_ = new ReplayPanel(replay_, this);
  QDockWidget* recording_dock = addPanel(recording_panel_, tr("Recording"), Qt::RightDockWidgetArea);
  replay_dock_ = addPanel(replay_panel_, tr("Replay"), Qt::RightDockWidgetArea);
  tabifyDockWidget(parameter_dock, recording_dock);
  tabifyDockWidget(recording_dock, replay_dock_);
  tabifyDockWidget(parameter_dock, event_log_dock);
  exposure_dock->raise();
  resizeDocks({video_dock, scene_dock}, {900, 700}, Qt::Horizontal);
  resizeDocks({video_dock, plot_dock}, {680, 240}, Qt::Vertical);
  resizeDocks({scene_dock, tracker_dock}, {520, 400}, Qt::Vertical);

  health_ = new HealthBar(this);
  statusBar()->addWidget(health_, 1);
  message_ = new QLabel(this);
  message_->setObjectName(QStringLiteral("statusMessage"));
  statusBar()->addPermanentWidget(message_);

  // Operator actions -> the runner's queued live controls.
  connect(video_->view(), &VideoView::ignoreMaskChanged, this, [this] {
    if (session_) session_->runner().setIgnoreMask(video_->view()->ignoreMask().toPipelineMask());
  });
  connect(exposure_, &ExposurePanel::manualModeRequested, this, [this](bool manual) {
    if (session_) session_->runner().setExposureMode(manual ? core::ExposureMode::Manual : core::ExposureMode::Auto);
  });
  connect(exposure_, &ExposurePanel::manualExposureRequested, this, [this](double exposure_us) {
    if (session_) session_->runner().setManualExposure(exposure_us);
  });
  connect(exposure_, &ExposurePanel::manualGainRequested, this, [this](double gain_db) {
    if (session_) session_->runner().setManualGain(gain_db);
  });
  connect(parameters_, &ParameterPanel::parameterEdited, this,
          [this](const QString& owner, const QString& name, const QVariant& value) {
            if (!session_) return;
            live_edits_.emplace(owner.toStdString(), name.toStdString());
            session_->runner().setParameter(owner.toStdString(), name.toStdString(), fromVariant(value));
          });
  connect(tracker_, &TrackerPanel::alarmsAcknowledged, this, &MainWindow::acknowledgeAlarms);

  wireManualDocking(manual_dock);
  wireRecorder();
  connect(recording_panel_, &RecordingPanel::recordRequested, this, [this](const QString& directory) {
    const core::Status started = session_ ? recording_->start(*session_, directory)
                                          : core::Status::error("no pipeline is running: nothing to record");
    if (!started) recording_panel_->showError(QString::fromStdString(started.message()));
  });
  connect(recording_panel_, &RecordingPanel::stopRequested, recording_, &RecordingController::stop);
  connect(replay_panel_, &ReplayPanel::openRequested, this, [this] {
    const QString directory = QFileDialog::getExistingDirectory(this, tr("Open recording"));
    if (!directory.isEmpty()) (void)openRecording(directory);
  });
  connect(this, &MainWindow::sessionStarted, replay_, [this] { replay_->attach(session_.get()); });

  buildMenus();
  slow_timer_.setInterval(500);
  connect(&slow_timer_, &QTimer::timeout, this, &MainWindow::refreshSlow);
  slow_timer_.start();
  restoreSettings();
}

MainWindow::~MainWindow() {
  saveSettings();
  stopSession();
  session_.reset();
}

QDockWidget* MainWindow::addPanel(QWidget* panel, const QString& title, Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName(panel->objectName() + QStringLiteral("Dock"));
  dock->setWidget(panel);
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                    QDockWidget::DockWidgetClosable);
  addDockWidget(area, dock);
  return dock;
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  // One "Open" per source that is opened from a path (its metadata's input hint).
  bool first_open = true;
  if (registry_) {
    for (const auto* info : registry_->ofKind(core::PluginKind::Source)) {
      if (info->hints.input_parameter.empty()) continue;
      QAction* open = addInputActions(file, *info, tr("Open "));
      if (first_open) open->setShortcut(QKeySequence::Open);
      first_open = false;
    }
  }
  file->addAction(tr("Open recording..."), this, [this] {
    const QString directory = QFileDialog::getExistingDirectory(this, tr("Open recording"));
    if (!directory.isEmpty()) (void)openRecording(directory);
  });
  buildConfigurationMenu(file);
  file->addAction(tr("Save screenshot..."), QKeySequence(tr("Ctrl+S")), this, &MainWindow::saveScreenshot);
  file->addSeparator();
  file->addAction(tr("Quit"), QKeySequence::Quit, this, &QWidget::close);

  source_menu_ = menuBar()->addMenu(tr("&Source"));
  plugins_menu_ = menuBar()->addMenu(tr("&Plugins"));

  QMenu* tracker = menuBar()->addMenu(tr("&Tracker"));
  tracker->addAction(tr("Reset tracker"), QKeySequence(tr("Ctrl+R")), this, [this] {
    if (session_) session_->runner().resetTracker();
  });
  tracker->addAction(tr("Clear mask"), this, [this] { video_->view()->clearIgnoreMask(); });
  tracker->addAction(tr("Stop pipeline"), this, &MainWindow::stopSession);

  view_menu_ = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* dock : findChildren<QDockWidget*>()) view_menu_->addAction(dock->toggleViewAction());

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("Controls"), this, [this] {
    QMessageBox::information(
        this, tr("DockSight controls"),
        tr("Video: wheel zooms about the cursor, drag pans (Pan tool, or right/middle button anywhere), "
           "double-click or F fits, 1 shows 1:1, +/- zoom. Mask tool: left-drag paints a region the "
           "detectors ignore; Erase removes it; Esc returns to Pan.\n\n"
           "3-D view: left-drag orbits, right/middle-drag or shift+left-drag pans, wheel zooms; "
           "the tool bar has preset views.\n\n"
           "Ctrl+R resets the tracker, Ctrl+S saves a screenshot, Ctrl+Q quits."));
  });
  rebuildPluginMenus();
}

void MainWindow::rebuildPluginMenus() {
  source_menu_->clear();
  plugins_menu_->clear();
  const core::Configuration current = currentConfiguration();
  if (!registry_) {
    source_menu_->addAction(tr("(no plugin registry)"))->setEnabled(false);
    return;
  }
  // Live sources (cameras, the simulator) first, then those that play files; what each offers
  // comes from its metadata's hints.
  auto* sources = new QActionGroup(source_menu_);
  for (const bool live : {true, false}) {
    bool section_started = false;
    for (const auto* info : registry_->ofKind(core::PluginKind::Source)) {
      if (info->hints.live != live) continue;
      if (!section_started && !source_menu_->isEmpty()) source_menu_->addSeparator();
      section_started = true;
      addSourceEntry(*info, current, sources);
    }
  }
  if (!registry_->rejected().empty()) {
    QMenu* rejected = source_menu_->addMenu(tr("Rejected plugins"));
    for (const auto& plugin : registry_->rejected())
      rejected->addAction(QStringLiteral("%1: %2").arg(QString::fromStdString(plugin.path),
                                                       QString::fromStdString(plugin.reason)))
          ->setEnabled(false);
  }

  QMenu* detectors = plugins_menu_->addMenu(tr("Detectors"));
  for (const auto* info : registry_->ofKind(core::PluginKind::Detector)) {
    const std::string id = info->id;
    QAction* action = detectors->addAction(pluginLabel(*info));
    action->setCheckable(true);
    action->setChecked(std::find(current.detectors.begin(), current.detectors.end(), id) != current.detectors.end());
    connect(action, &QAction::toggled, this, [this, id](bool on) {
      changeConfiguration([id, on](core::Configuration& c) {
        auto& list = c.detectors;
        list.erase(std::remove(list.begin(), list.end(), id), list.end());
        if (on) list.push_back(id);
      });
    });
  }
  const auto addRole = [&](const QString& title, core::PluginKind kind, const std::string& selected,
                           const QString& none_label, const std::string& none_id,
                           std::string core::Configuration::*member) {
    QMenu* menu = plugins_menu_->addMenu(title);
    auto* group = new QActionGroup(menu);
    const auto addChoice = [&](const QString& label, const std::string& id) {
      QAction* action = menu->addAction(label);
      action->setCheckable(true);
      action->setChecked(selected == id);
      group->addAction(action);
      connect(action, &QAction::triggered, this, [this, id, member] {
        changeConfiguration([id, member](core::Configuration& c) { c.*member = id; });
      });
    };
    if (!none_label.isEmpty()) addChoice(none_label, none_id);
    for (const auto* info : registry_->ofKind(kind)) addChoice(pluginLabel(*info), info->id);
  };
  addRole(tr("Identifier"), core::PluginKind::Identifier, current.identifier, tr("none (no pose)"), "",
          &core::Configuration::identifier);
  addRole(tr("Solver"), core::PluginKind::Solver, current.solver, QString(), "", &core::Configuration::solver);
  addRole(tr("Filter"), core::PluginKind::Filter, current.hasFilter() ? current.filter : "none", tr("none"), "none",
          &core::Configuration::filter);
}

core::Status MainWindow::runConfiguration(const core::Configuration& configuration) {
  if (!registry_) {
    showMessage(tr("no plugin registry"), true);
    return core::Status::error("no plugin registry");
  }
  auto session = PipelineSession::create(registry_, configuration);
  if (!session) {
    showMessage(QString::fromStdString(session.error()), true);
    Q_EMIT sessionFailed(QString::fromStdString(session.error()));
    return session.status();
  }
  return runSession(std::move(session).value());
}

core::Status MainWindow::runSession(std::unique_ptr<PipelineSession> session) {
  stopSession();
  session_ = std::move(session);
  if (!session_) return core::Status::error("no session");
  wireSession();
  const core::Status started = session_->start();
  if (!started) {
    showMessage(tr("could not start: %1").arg(QString::fromStdString(started.message())), true);
    Q_EMIT sessionFailed(QString::fromStdString(started.message()));
    return started;
  }
  const auto& c = session_->configuration();
  rememberSession();
  event_log_->add(EventSeverity::Info, EventOrigin::Pipeline,
                  "session started: source " + c.source + (c.solver.empty() ? std::string() : ", solver " + c.solver));
  showMessage(tr("running: source %1, solver %2").arg(QString::fromStdString(c.source), QString::fromStdString(c.solver)),
              false);
  Q_EMIT sessionStarted();
  return started;
}

void MainWindow::stopSession() {
  dispatcher_->setRunner(nullptr);
  for (auto& connection : session_connections_) disconnect(connection);
  session_connections_.clear();
  if (session_) session_->stop();
  // A recording belongs to its session; it ends after the pipeline, with every processed frame.
  (void)recording_->stop();
}

core::Status MainWindow::openRecording(const QString& directory) {
  auto base = consoleDefaultConfiguration();
  const core::Status opened = base ? replay_->open(directory, base.value()) : base.status();
  if (!opened) {
    showMessage(QString::fromStdString(opened.message()), true);
    Q_EMIT sessionFailed(QString::fromStdString(opened.message()));
    return opened;
  }
  replay_dock_->raise();
  return opened;
}

void MainWindow::wireSession() {
  core::PipelineRunner& runner = session_->runner();
  dispatcher_->setRunner(&runner);
  session_connections_.push_back(connect(&runner, &core::PipelineRunner::commandFailed, this, [this](const QString& m) {
    parameters_->showCommandFailure(m);
    showMessage(m, true);
  }));
  session_connections_.push_back(connect(&runner, &core::PipelineRunner::sourceFailed, this,
                                         [this](const QString& reason) {
                                           tracker_->showWarning(tr("source: %1").arg(reason));
                                         }));
  wireEventLog(runner);
  session_connections_.push_back(connect(&runner, &core::PipelineRunner::sourceFinished, this,
                                         [this](const QString& reason) {
                                           showMessage(tr("source finished: %1").arg(reason), false);
                                         }));

  video_->setModels(runner.camera(), runner.uuv());
  video_->view()->setDetectorStyles(detectorStyles(runner.detectorIds()));
  scene_->setModels(runner.camera(), runner.uuv());
  tracker_->setModel(runner.uuv());
  tracker_->clearHistory();
  live_edits_.clear();
  alarms_.clear();
  showAlarms();
  plots_->clear();
  exposure_->setCapabilities(runner.sourceCapabilities());
  exposure_->setManual(runner.exposureMode() == core::ExposureMode::Manual);

  std::vector<ParameterPanel::OwnerSchema> owners;
  for (const auto& owner : runner.parameterOwners()) {
    const core::ParameterSchema* schema = runner.schemaOf(owner);
    owners.emplace_back(owner, schema ? *schema : core::ParameterSchema{});
  }
  parameters_->setSchemas(owners);
  refreshSlow();

  // A mask drawn for this camera's image size still applies.
  VideoView* view = video_->view();
  if (view->ignoreMask().width() == runner.camera().width_px && view->ignoreMask().height() == runner.camera().height_px &&
      !view->ignoreMask().isEmpty())
    runner.setIgnoreMask(view->ignoreMask().toPipelineMask());
  // Later: this may run inside a menu action's own signal, which clearing the menu would delete.
  QTimer::singleShot(0, this, &MainWindow::rebuildPluginMenus);
}

DetectorStyles MainWindow::detectorStyles(const std::vector<std::string>& detector_ids) const {
  DetectorStyles styles;
  for (const auto& id : detector_ids) {
    const core::PluginInfo* info = registry_ ? registry_->find(core::PluginKind::Detector, id) : nullptr;
    styles.add(id, info && !info->hints.colour.empty() ? QColor(QString::fromStdString(info->hints.colour)) : QColor());
  }
  return styles;
}

void MainWindow::onResult(const std::shared_ptr<const core::FrameResult>& result) {
  if (!result) return;
  video_->showResult(result);
  scene_->showResult(*result);
  tracker_->showResult(*result);
  exposure_->showResult(*result);
  const core::RecordedFrameResult* recorded =
      replay_->isActive() && replay_->recorded() ? replay_->recorded()->find(result->sequence) : nullptr;
  plots_->showResult(*result, recorded);
  replay_->noteResult(*result);
  manual_->showResult(*result);
  event_log_->addResult(*result);
  updateAlarmsFromResult(*result);
}

void MainWindow::wireManualDocking(QDockWidget* dock) {
  // The source flown and its manual scenario come from resources/config/manual_docking.json.
  auto setup = loadManualDockingSetup();
  if (!setup) {
    manual_->setEnabled(false);
    manual_->setToolTip(QString::fromStdString(setup.error()));
    return;
  }
  manual_setup_ = setup.value();
  if (registry_) {
    if (const auto* source = registry_->find(core::PluginKind::Source, manual_setup_.source))
      manual_->setSourceSchema(source->schema);
  }
  manual_->flyFrom(video_->view());
  connect(manual_, &ManualDockingPanel::sourceParameterRequested, this, [this](const QString& name, const QVariant& value) {
    if (session_ && session_->configuration().source == manual_setup_.source)
      session_->runner().setParameter(manual_setup_.source, name.toStdString(), fromVariant(value));
  });
  connect(manual_, &ManualDockingPanel::manualRunRequested, this, [this] { (void)startManualRun(); });
  // However the manual run was started (the panel, the Source menu, --scenario manual), the
  // panel follows the source's values and counts the run from its first frame; any other
  // session ends a manual run (its summary is shown).
  connect(this, &MainWindow::sessionStarted, this, [this, dock] {
    const core::ParameterSet values = session_ ? session_->runner().valuesOf(manual_setup_.source) : core::ParameterSet{};
    if (!session_ || !manual_setup_.isManualRun(session_->configuration(), values)) {
      if (manual_->runActive()) (void)manual_->endRun();
      return;
    }
    manual_->setSourceValues(values);
    manual_->beginRun();
    dock->raise();
    manual_->setFocus();
  });
}

// The recorder's news goes where an operator looks for it: the event log, the alarms, the
// status bar. Beside a finished recording go the session's event log (events.csv) and, for a
// manual run, the run summary at End run (run_summary.json).
void MainWindow::wireRecorder() {
  connect(recording_, &RecordingController::started, this, [this](const QString& directory) {
    event_log_->add(EventSeverity::Info, EventOrigin::Recorder, "recording to " + directory.toStdString());
    if (manual_->runActive()) manual_->setSummaryDirectory(directory);
  });
  connect(recording_, &RecordingController::overflowed, this,
          [this](quint64 count) { reportRecorderOverflow(static_cast<std::uint64_t>(count)); });
  connect(recording_, &RecordingController::failed, this, [this](const QString& message) {
    event_log_->add(EventSeverity::Alarm, EventOrigin::Recorder, "recording failed: " + message.toStdString());
    showMessage(tr("recording failed: %1").arg(message), true);
  });
  connect(recording_, &RecordingController::stopped, this, [this](const QString& directory) {
    event_log_->add(EventSeverity::Info, EventOrigin::Recorder, "recording complete in " + directory.toStdString());
    const std::string path = QDir(directory).filePath(QStringLiteral("events.csv")).toStdString();
    if (auto written = event_log_->writeCsv(path); !written)
      showMessage(tr("the event log could not be saved with the recording: %1")
                      .arg(QString::fromStdString(written.message())),
                  true);
  });
}

core::Status MainWindow::startManualRun() {
  auto configuration = manual_setup_.applyTo(currentConfiguration());
  if (!configuration) {
    showMessage(QString::fromStdString(configuration.error()), true);
    return configuration.status();
  }
  return runConfiguration(configuration.value());
}

void MainWindow::refreshSlow() {
  if (!session_) return;
  const core::PipelineRunner& runner = session_->runner();
  const core::RunnerCounters counters = runner.counters();
  health_->showCounters(counters, dispatcher_->dispatchRate());
  updateAlarmsFromCounters(counters);
  for (const auto& owner : parameters_->owners()) {
    core::ParameterSet values = runner.valuesOf(owner);
    if (values.empty()) {
      if (const auto* schema = runner.schemaOf(owner)) values = core::defaults(*schema);
    }
    parameters_->setValues(owner, values);
  }
}

void MainWindow::addSourceEntry(const core::PluginInfo& info, const core::Configuration& current,
                                QActionGroup* group) {
  const std::string id = info.id;
  const QString label = QString::fromStdString(info.label());
  if (const core::ParameterSpec* spec = core::findSpec(info.schema, info.hints.menu_choices)) {
    // One entry per choice of the parameter the hint names (the simulator's scenarios).
    QMenu* menu = source_menu_->addMenu(label);
    const QString parameter = QString::fromStdString(spec->name);
    const auto values = core::ownerValues(current, id, info.schema);
    const std::string chosen = current.source == id && values ? values->getString(spec->name, "") : std::string();
    for (const auto& choice : spec->choices) {
      QAction* action = menu->addAction(QString::fromStdString(choice), this, [this, id, parameter, choice] {
        changeConfiguration([&](core::Configuration& c) {
          c.source = id;
          c.parameters[id].insert(parameter, QString::fromStdString(choice));
        });
      });
      action->setCheckable(true);
      action->setChecked(chosen == choice);
      group->addAction(action);
    }
    return;
  }
  if (!info.hints.input_parameter.empty()) {
    addInputActions(source_menu_, info, QString());
    return;
  }
  QAction* action = source_menu_->addAction(QStringLiteral("%1  —  %2").arg(label, QString::fromStdString(info.description)));
  action->setCheckable(true);
  action->setChecked(current.source == id);
  group->addAction(action);
  connect(action, &QAction::triggered, this,
          [this, id] { changeConfiguration([id](core::Configuration& c) { c.source = id; }); });
}

core::Configuration MainWindow::currentConfiguration() const {
  if (session_) return session_->configuration();
  auto defaults = consoleDefaultConfiguration();
  return defaults ? std::move(defaults).value() : core::Configuration{};
}

void MainWindow::changeConfiguration(const std::function<void(core::Configuration&)>& change) {
  core::Configuration configuration = currentConfiguration();
  change(configuration);
  (void)runConfiguration(configuration);
}

QAction* MainWindow::addInputActions(QMenu* menu, const core::PluginInfo& info, const QString& prefix) {
  const std::string id = info.id;
  const QString label = prefix + QString::fromStdString(info.label());
  if (info.hints.input_kind == "any") {
    QAction* first = menu->addAction(tr("%1 file...").arg(label), this, [this, id] { openInput(id, false); });
    menu->addAction(tr("%1 folder...").arg(label), this, [this, id] { openInput(id, true); });
    return first;
  }
  const bool directory = info.hints.input_kind == "directory";
  return menu->addAction(tr("%1...").arg(label), this, [this, id, directory] { openInput(id, directory); });
}

void MainWindow::openInput(const std::string& source_id, bool directory) {
  const core::PluginInfo* info = registry_ ? registry_->find(core::PluginKind::Source, source_id) : nullptr;
  if (!info || info->hints.input_parameter.empty()) return;
  const QString title = tr("Open %1").arg(QString::fromStdString(info->label()));
  const QString path = directory ? QFileDialog::getExistingDirectory(this, title) : QFileDialog::getOpenFileName(this, title);
  if (path.isEmpty()) return;
  const QString parameter = QString::fromStdString(info->hints.input_parameter);
  changeConfiguration([&](core::Configuration& c) {
    c.source = source_id;
    c.parameters[source_id].insert(parameter, path);
  });
}

void MainWindow::saveScreenshot() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save screenshot"), QStringLiteral("docksight.png"),
                                                    tr("PNG images (*.png)"));
  if (path.isEmpty()) return;
  if (captureWindow(this).save(path)) showMessage(tr("saved %1").arg(path), false);
  else showMessage(tr("could not save %1").arg(path), true);
}

void MainWindow::showMessage(const QString& message, bool error) {
  message_->setText(message);
  message_->setStyleSheet(error ? QStringLiteral("color: #d03030") : QString());
  if (error) std::fprintf(stderr, "docksight: %s\n", message.toLocal8Bit().constData());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  saveSettings();
  stopSession();
  event->accept();
}

// --- configuration -------------------------------------------------------------------------

void MainWindow::buildConfigurationMenu(QMenu* file) {
  QAction* load = file->addAction(tr("Load configuration..."), this, &MainWindow::chooseConfigurationToLoad);
  load->setObjectName(QStringLiteral("loadConfigurationAction"));
  QAction* save = file->addAction(tr("Save configuration..."), this, &MainWindow::chooseConfigurationToSave);
  save->setObjectName(QStringLiteral("saveConfigurationAction"));
  file->addSeparator();
}

core::Configuration MainWindow::activeConfiguration() const {
  core::Configuration configuration = currentConfiguration();
  if (!session_) return configuration;
  const core::PipelineRunner& runner = session_->runner();
  for (const auto& [owner, name] : live_edits_) {
    const core::ParameterSet values = runner.valuesOf(owner);
    const auto found = values.values().find(name);
    if (found == values.values().end()) continue;  // not applied yet, or refused
    configuration.parameters[owner].insert(QString::fromStdString(name), jsonValue(found->second));
  }
  return configuration;
}

core::Status MainWindow::loadConfigurationFile(const std::string& path) {
  // The CLI's path for --config: the shipped defaults (the console's over them), then the file.
  core::PipelineOverrides overrides;
  overrides.config_path = path;
  overrides.extra_defaults = {consoleDefaultsPath()};
  auto configuration = core::resolveConfiguration(overrides);
  core::Status status = configuration ? core::Status::ok() : configuration.status();
  if (status && registry_) status = core::validateAgainst(configuration.value(), *registry_);
  // The operator is told which file, whichever check refused it.
  if (!status && status.message().find(path) == std::string::npos) status = core::Status::error(path + ": " + status.message());
  if (!status) {
    showMessage(tr("configuration not loaded: %1").arg(QString::fromStdString(status.message())), true);
    return status;
  }
  if (auto started = runConfiguration(configuration.value()); !started) return started;
  if (settings_) settings_->setLastConfigurationPath(path);
  event_log_->add(EventSeverity::Info, EventOrigin::Command, "configuration loaded from " + path);
  showMessage(tr("configuration loaded from %1").arg(QString::fromStdString(path)), false);
  return core::Status::ok();
}

core::Status MainWindow::saveConfigurationFile(const std::string& path) {
  const core::Status saved = core::saveConfiguration(path, activeConfiguration());
  if (!saved) {
    showMessage(tr("configuration not saved: %1").arg(QString::fromStdString(saved.message())), true);
    return saved;
  }
  if (settings_) settings_->setLastConfigurationPath(path);
  showMessage(tr("configuration saved to %1").arg(QString::fromStdString(path)), false);
  return saved;
}

void MainWindow::chooseConfigurationToLoad() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Load configuration"), QString(),
                                                    tr("DockSight configurations (*.json);;All files (*)"));
  if (path.isEmpty()) return;
  if (auto loaded = loadConfigurationFile(path.toStdString()); !loaded)
    QMessageBox::warning(this, tr("Configuration not loaded"),
                         tr("%1\n\nThe running session is unchanged.").arg(QString::fromStdString(loaded.message())));
}

void MainWindow::chooseConfigurationToSave() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save configuration"), QStringLiteral("docksight.json"),
                                                    tr("DockSight configurations (*.json)"));
  if (path.isEmpty()) return;
  if (auto saved = saveConfigurationFile(path.toStdString()); !saved)
    QMessageBox::warning(this, tr("Configuration not saved"), QString::fromStdString(saved.message()));
}

// --- persistence ---------------------------------------------------------------------------

void MainWindow::restoreSettings() {
  if (!settings_) return;
  const QByteArray geometry = settings_->windowGeometry();
  if (!geometry.isEmpty()) restoreGeometry(geometry);
  const QByteArray state = settings_->windowState();
  if (!state.isEmpty()) restoreState(state, ConsoleSettings::kLayoutVersion);
  const ViewPresets presets = settings_->viewPresets();
  if (presets.scene_preset && *presets.scene_preset >= static_cast<int>(ScenePreset::Oblique) &&
      *presets.scene_preset <= static_cast<int>(ScenePreset::Fit))
    scene_->view()->setPreset(static_cast<ScenePreset>(*presets.scene_preset));
  VideoView* view = video_->view();
  if (presets.video_fitting) view->fitToWindow();
  else view->setZoom(presets.video_zoom, QPointF(view->width() / 2.0, view->height() / 2.0));
}

void MainWindow::saveSettings() {
  if (!settings_) return;
  settings_->setWindowLayout(saveGeometry(), saveState(ConsoleSettings::kLayoutVersion));
  ViewPresets presets;
  presets.scene_preset = static_cast<int>(scene_->view()->preset());
  presets.video_fitting = video_->view()->isFitting();
  presets.video_zoom = video_->view()->zoom();
  settings_->setViewPresets(presets);
  settings_->sync();
}

void MainWindow::rememberSession() {
  if (!settings_ || !session_) return;
  const core::Configuration& c = session_->configuration();
  const auto found = c.parameters.find(c.source);
  settings_->setLastSource(c.source, found == c.parameters.end() ? QJsonObject{} : found->second);
  settings_->sync();
}

// --- operator cues -------------------------------------------------------------------------

void MainWindow::wireEventLog(core::PipelineRunner& runner) {
  session_connections_.push_back(connect(&runner, &core::PipelineRunner::sourceFailed, this, [this](const QString& reason) {
    event_log_->addSourceFailure(reason.toStdString());
  }));
  session_connections_.push_back(connect(&runner, &core::PipelineRunner::commandFailed, this, [this](const QString& m) {
    event_log_->addCommandFailure(m.toStdString());
  }));
}

void MainWindow::reportRecorderOverflow(std::uint64_t dropped_frames) {
  event_log_->addRecorderOverflow(dropped_frames);
  alarms_.raise(AlarmKind::RecorderOverflow, std::to_string(dropped_frames) + " frames not written");
  showAlarms();
}

void MainWindow::acknowledgeAlarms() {
  if (alarms_.acknowledge()) event_log_->add(EventSeverity::Info, EventOrigin::Command, "alarms acknowledged");
  showAlarms();
}

void MainWindow::updateAlarmsFromResult(const core::FrameResult& result) {
  bool changed = false;
  std::string lost_reason;
  for (const auto& text : result.events) {
    const EventClass kind = classifyPipelineEvent(text);
    if (kind.origin == EventOrigin::Tracker && kind.severity == EventSeverity::Alarm) lost_reason = text;
    if (kind.origin == EventOrigin::Source && kind.severity == EventSeverity::Alarm)
      changed = alarms_.set(AlarmKind::SourceDisconnected, true, text) || changed;
  }
  if (!result.single_frame)
    changed = alarms_.set(AlarmKind::Lost, result.state == core::TrackerState::Lost, lost_reason) || changed;
  const auto ambiguous = std::count_if(result.identities.begin(), result.identities.end(),
                                       [](const core::LedIdentity& id) { return id.ambiguous; });
  changed = alarms_.set(AlarmKind::IdentificationAmbiguous, ambiguous > 0,
                        ambiguous > 0 ? std::to_string(ambiguous) + " of " + std::to_string(result.identities.size()) +
                                            " identities fit another assignment about as well"
                                      : std::string()) ||
            changed;
  if (changed) showAlarms();
}

void MainWindow::updateAlarmsFromCounters(const core::RunnerCounters& counters) {
  const bool disconnected = !counters.source.connected;
  const std::string reason = counters.source.last_error.empty() ? "the camera does not answer" : counters.source.last_error;
  if (alarms_.set(AlarmKind::SourceDisconnected, disconnected, disconnected ? reason : std::string())) showAlarms();
}

void MainWindow::showAlarms() {
  const std::vector<Alarm> shown = alarms_.shown();
  tracker_->showAlarms(shown);
  QStringList parts;
  for (const auto& alarm : shown) parts << QString::fromStdString(toString(alarm.kind));
  health_->showAlarm(parts.join(QStringLiteral(" · ")));
}

}  // namespace docksight::ui
