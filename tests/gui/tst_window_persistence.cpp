// What the console remembers (ConsoleSettings on an INI file of the test's own): the dock layout
// and window size survive destroying the window and making a new one, so do the 3-D view's
// preset and the video's zoom; --reset-layout brings back the default layout; the last source
// and the last configuration file are used at start only when the command line names none.
#include <QtTest>

#include <QDockWidget>
#include <QTemporaryDir>

#include "docksight/ui/scene/scene_panel.hpp"
#include "docksight/ui/session/pipeline_session.hpp"
#include "docksight/ui/shell/console_options.hpp"
#include "docksight/ui/shell/console_settings.hpp"
#include "docksight/ui/shell/main_window.hpp"
#include "docksight/ui/video/video_panel.hpp"
#include "docksight/ui/video/video_view.hpp"

using namespace docksight;

namespace {

struct DockState {
  bool hidden = false;
  bool floating = false;
  Qt::DockWidgetArea area = Qt::NoDockWidgetArea;
  bool operator==(const DockState&) const = default;
};

std::map<QString, DockState> docksOf(ui::MainWindow& window) {
  std::map<QString, DockState> docks;
  for (QDockWidget* dock : window.findChildren<QDockWidget*>())
    docks[dock->objectName()] = DockState{dock->isHidden(), dock->isFloating(), window.dockWidgetArea(dock)};
  return docks;
}

QDockWidget* dock(ui::MainWindow& window, const char* name) {
  return window.findChild<QDockWidget*>(QString::fromLatin1(name));
}

core::Result<ui::ConsoleOptions> parse(QStringList arguments, const core::PluginRegistry& registry,
                                       const ui::RememberedSession& remembered) {
  QCommandLineParser parser;
  ui::addConsoleOptions(parser);
  arguments.prepend(QStringLiteral("docksight"));
  if (!parser.parse(arguments)) return core::Status::error(parser.errorText().toStdString());
  return ui::consoleOptionsFrom(parser, registry, remembered);
}

}  // namespace

class TestWindowPersistence : public QObject {
  Q_OBJECT

 private:
  std::shared_ptr<core::PluginRegistry> registry_;
  QTemporaryDir directory_;

  std::string settingsPath(const char* name) const { return directory_.filePath(QString::fromLatin1(name)).toStdString(); }

 private Q_SLOTS:
  void initTestCase() {
    registry_ = ui::makeDefaultRegistry();
    QVERIFY(directory_.isValid());
  }

  void layoutSurvivesARestart() {
    const std::string path = settingsPath("layout.ini");
    std::map<QString, DockState> defaults;
    {
      ui::MainWindow fresh(registry_, ui::ConsoleSettings::openFile(settingsPath("untouched.ini")));
      fresh.show();
      defaults = docksOf(fresh);
    }
    QCOMPARE(defaults.size(), std::size_t{10});  // every panel of the console is a dock
    std::map<QString, DockState> moved;
    {
      auto window = std::make_unique<ui::MainWindow>(registry_, ui::ConsoleSettings::openFile(path));
      window->show();
      window->resize(1500, 950);  // not the default size, above the minimum
      QVERIFY(docksOf(*window) == defaults);  // nothing saved yet: the default layout
      dock(*window, "posePlotPanelDock")->close();
      window->addDockWidget(Qt::LeftDockWidgetArea, dock(*window, "trackerPanelDock"));
      dock(*window, "exposurePanelDock")->setFloating(true);
      window->scenePanel()->view()->setPreset(ui::ScenePreset::Top);
      ui::VideoView* video = window->videoPanel()->view();
      video->setZoom(2.0, QPointF(video->width() / 2.0, video->height() / 2.0));
      QApplication::processEvents();
      moved = docksOf(*window);
      QVERIFY(moved != defaults);
      QVERIFY(moved.at(QStringLiteral("posePlotPanelDock")).hidden);
      QVERIFY(moved.at(QStringLiteral("trackerPanelDock")).area == Qt::LeftDockWidgetArea);
      window.reset();  // destroyed without close(): saved all the same
    }
    ui::MainWindow restored(registry_, ui::ConsoleSettings::openFile(path));
    restored.show();
    QApplication::processEvents();
    QVERIFY(docksOf(restored) == moved);
    QCOMPARE(restored.size(), QSize(1500, 950));
    QCOMPARE(static_cast<int>(restored.scenePanel()->view()->preset()), static_cast<int>(ui::ScenePreset::Top));
    QVERIFY(!restored.videoPanel()->view()->isFitting());
    QCOMPARE(restored.videoPanel()->view()->zoom(), 2.0);
    restored.close();

    // --settings names the file the console keeps all this in.
    {
      QCommandLineParser parser;
      ui::addConsoleOptions(parser);
      QVERIFY(parser.parse({QStringLiteral("docksight"), QStringLiteral("--settings"), QString::fromStdString(path)}));
      QCOMPARE(ui::consoleSettingsFrom(parser)->fileName(), path);
      QCOMPARE(static_cast<int>(ui::consoleSettingsFrom(parser)->viewPresets().scene_preset.value_or(0)),
               static_cast<int>(ui::ScenePreset::Top));
    }

    // --reset-layout: the options say so and the console forgets the file's contents.
    auto settings = ui::ConsoleSettings::openFile(path);
    const auto options = parse({"--reset-layout"}, *registry_, settings->rememberedSession());
    QVERIFY2(options.isOk(), options.isOk() ? "" : options.error().c_str());
    QVERIFY(options->reset_layout);
    settings->reset();
    ui::MainWindow reset(registry_, ui::ConsoleSettings::openFile(path));
    reset.show();
    QApplication::processEvents();
    QVERIFY(docksOf(reset) == defaults);
    QCOMPARE(static_cast<int>(reset.scenePanel()->view()->preset()), static_cast<int>(ui::ScenePreset::Oblique));
    QVERIFY(reset.videoPanel()->view()->isFitting());
  }

  // A session's source is remembered; a start whose command line names no source uses it, one
  // that names a source (or a shortcut of one) does not.
  void lastSourceIsUsedWhenTheCommandLineNamesNone() {
    const std::string path = settingsPath("source.ini");
    const core::PluginInfo* simulator = registry_->find(core::PluginKind::Source, "simulator");
    QVERIFY(simulator != nullptr);
    const core::ParameterSpec* scenario = core::findSpec(simulator->schema, "scenario");
    QVERIFY(scenario && scenario->choices.size() >= 2);
    const QString chosen = QString::fromStdString(scenario->choices.back());
    {
      ui::MainWindow window(registry_, ui::ConsoleSettings::openFile(path));
      auto configuration = ui::consoleDefaultConfiguration();
      QVERIFY(configuration.isOk());
      configuration->parameters["simulator"].insert(QStringLiteral("scenario"), chosen);
      configuration->parameters["simulator"].insert(QStringLiteral("seed"), 5);
      QVERIFY(window.runConfiguration(configuration.value()));
      window.close();
    }
    const ui::RememberedSession remembered = ui::ConsoleSettings::openFile(path)->rememberedSession();
    QCOMPARE(*remembered.source, std::string("simulator"));
    QCOMPARE(remembered.source_parameters.value(QStringLiteral("scenario")).toString(), chosen);

    auto options = parse({}, *registry_, remembered);
    QVERIFY(options.isOk());
    QVERIFY(options->used_remembered_source);
    QCOMPARE(options->configuration.source, std::string("simulator"));
    const QJsonObject used = options->configuration.parameters.at("simulator");
    QCOMPARE(used.value(QStringLiteral("scenario")).toString(), chosen);
    QCOMPARE(used.value(QStringLiteral("seed")).toInteger(), 5);

    options = parse({"--scenario", QString::fromStdString(scenario->choices.front())}, *registry_, remembered);
    QVERIFY(options.isOk());
    QVERIFY(!options->used_remembered_source);
    QCOMPARE(options->configuration.parameters.at("simulator").value(QStringLiteral("scenario")).toString(),
             QString::fromStdString(scenario->choices.front()));

    // --reset-layout forgets it before the start.
    options = parse({"--reset-layout"}, *registry_, remembered);
    QVERIFY(options.isOk());
    QVERIFY(!options->used_remembered_source);
    QCOMPARE(options->configuration.parameters.count("simulator") ? options->configuration.parameters.at("simulator")
                                                                        .value(QStringLiteral("scenario"))
                                                                        .toString()
                                                                  : QString(),
             QString());

    // A remembered source the registry lacks is skipped with a warning.
    ui::RememberedSession gone;
    gone.source = "no-such-camera";
    options = parse({}, *registry_, gone);
    QVERIFY(options.isOk());
    QCOMPARE(options->configuration.source, std::string("simulator"));
    QCOMPARE(options->warnings.size(), std::size_t{1});
  }

  // The configuration file last loaded or saved is laid in where --config would be; the
  // command line's own --config, or its role options, win over it.
  void lastConfigurationIsUsedWhenTheCommandLineNamesNone() {
    const std::string path = settingsPath("configuration.ini");
    const std::string file = directory_.filePath(QStringLiteral("only-threshold.json")).toStdString();
    {
      ui::MainWindow window(registry_, ui::ConsoleSettings::openFile(path));
      auto configuration = ui::consoleDefaultConfiguration();
      QVERIFY(configuration.isOk());
      configuration->detectors = {"threshold"};
      configuration->parameters["threshold"].insert(QStringLiteral("erode_px"), 4);
      QVERIFY(window.runConfiguration(configuration.value()));
      QVERIFY(window.saveConfigurationFile(file));
      window.close();
    }
    const ui::RememberedSession remembered = ui::ConsoleSettings::openFile(path)->rememberedSession();
    QCOMPARE(*remembered.configuration_path, file);
    auto options = parse({}, *registry_, remembered);
    QVERIFY2(options.isOk(), options.isOk() ? "" : options.error().c_str());
    QVERIFY(options->used_remembered_configuration);
    QCOMPARE(options->configuration.detectors, std::vector<std::string>{"threshold"});
    QCOMPARE(options->configuration.parameters.at("threshold").value(QStringLiteral("erode_px")).toInteger(), 4);

    options = parse({"--detectors", "gradient"}, *registry_, remembered);
    QVERIFY(options.isOk());
    QCOMPARE(options->configuration.detectors, std::vector<std::string>{"gradient"});
    QCOMPARE(options->configuration.parameters.at("threshold").value(QStringLiteral("erode_px")).toInteger(), 4);

    options = parse({"--config", QString::fromStdString(core::defaultConfigurationPath())}, *registry_, remembered);
    QVERIFY(options.isOk());
    QVERIFY(!options->used_remembered_configuration);
    QCOMPARE(options->configuration.detectors, (std::vector<std::string>{"threshold", "gradient"}));

    // Gone since: skipped with a warning, the start goes on.
    ui::RememberedSession gone;
    gone.configuration_path = directory_.filePath(QStringLiteral("deleted.json")).toStdString();
    options = parse({}, *registry_, gone);
    QVERIFY(options.isOk());
    QVERIFY(!options->used_remembered_configuration);
    QCOMPARE(options->warnings.size(), std::size_t{1});
    QVERIFY(QString::fromStdString(options->warnings.front()).contains(QStringLiteral("deleted.json")));
  }
};

QTEST_MAIN(TestWindowPersistence)
#include "tst_window_persistence.moc"
