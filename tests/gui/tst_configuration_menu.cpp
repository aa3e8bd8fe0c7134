// File > Save configuration... / Load configuration...: a running session of the console's
// default pipeline (the simulator) edited live is saved in the CLI's --config format, and a
// fresh window that loads the file runs with the same values in the runner and the panel. A bad
// file gives a clear reason and leaves the running session as it was.
#include <QtTest>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QJsonDocument>
#include <QLabel>
#include <QSpinBox>
#include <QTemporaryDir>

#include "docksight/ui/panels/parameter_panel.hpp"
#include "docksight/ui/panels/parameter_variant.hpp"
#include "docksight/ui/session/result_dispatcher.hpp"
#include "docksight/ui/shell/console_options.hpp"
#include "docksight/ui/shell/main_window.hpp"

using namespace docksight;

namespace {

bool sameValue(const core::ParameterValue& a, const core::ParameterValue& b) {
  const auto number = [](const core::ParameterValue& v) -> std::optional<double> {
    if (const auto* d = std::get_if<double>(&v)) return *d;
    if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
    return std::nullopt;
  };
  if (number(a) && number(b)) return std::abs(*number(a) - *number(b)) < 1e-9;
  return a == b;
}

std::optional<core::ParameterValue> valueInForce(const ui::MainWindow& window, const std::string& owner,
                                                 const std::string& name) {
  if (!window.session()) return std::nullopt;
  const auto values = window.session()->runner().valuesOf(owner);
  const auto found = values.values().find(name);
  if (found == values.values().end()) return std::nullopt;
  return found->second;
}

// Sets the editor as an operator would, so the edit travels the panel -> runner path.
void edit(QWidget* editor, const QVariant& value) {
  if (auto* d = qobject_cast<QDoubleSpinBox*>(editor)) d->setValue(value.toDouble());
  if (auto* i = qobject_cast<QSpinBox*>(editor)) i->setValue(value.toInt());
  if (auto* b = qobject_cast<QCheckBox*>(editor)) b->setChecked(value.toBool());
  if (auto* c = qobject_cast<QComboBox*>(editor)) c->setCurrentText(value.toString());
}

QVariant shown(QWidget* editor) {
  if (auto* d = qobject_cast<QDoubleSpinBox*>(editor)) return d->value();
  if (auto* i = qobject_cast<QSpinBox*>(editor)) return qlonglong{i->value()};
  if (auto* b = qobject_cast<QCheckBox*>(editor)) return b->isChecked();
  if (auto* c = qobject_cast<QComboBox*>(editor)) return c->currentText();
  return {};
}

}  // namespace

class TestConfigurationMenu : public QObject {
  Q_OBJECT

 private:
  std::shared_ptr<core::PluginRegistry> registry_;
  QTemporaryDir directory_;

  // A window running the console's default pipeline, with a first result in.
  std::unique_ptr<ui::MainWindow> runningWindow() {
    auto window = std::make_unique<ui::MainWindow>(registry_);
    window->resize(1200, 800);
    window->show();
    auto configuration = ui::consoleDefaultConfiguration();
    if (!configuration) qFatal("defaults: %s", configuration.error().c_str());
    QSignalSpy results(window->dispatcher(), &ui::ResultDispatcher::resultReady);
    if (!window->runConfiguration(configuration.value())) qFatal("the default pipeline does not start");
    if (!results.wait(10000)) qFatal("no result from the default pipeline");
    return window;
  }

 private Q_SLOTS:
  void initTestCase() {
    registry_ = ui::makeDefaultRegistry();
    QVERIFY(directory_.isValid());
  }

  // Parameters the stage schedule leaves alone, one of each editor type, over several owners.
  void savedConfigurationLoadsBackToTheSameValues_data() {
    QTest::addColumn<QString>("owner");
    QTest::addColumn<QString>("name");
    QTest::addColumn<QVariant>("value");
    QTest::newRow("double, detector") << "gradient" << "max_area_fraction" << QVariant(0.2);
    QTest::newRow("choice, detector") << "threshold" << "channel" << QVariant(QStringLiteral("green"));
    QTest::newRow("int, solver") << "watt-lsq" << "max_iterations" << QVariant(qlonglong{40});
    QTest::newRow("bool, solver") << "watt-lsq" << "sort_and_weight" << QVariant(false);
    QTest::newRow("int, identifier") << "geometry" << "max_candidates" << QVariant(qlonglong{6});
  }
  void savedConfigurationLoadsBackToTheSameValues() {
    QFETCH(QString, owner);
    QFETCH(QString, name);
    QFETCH(QVariant, value);
    const std::string o = owner.toStdString();
    const std::string n = name.toStdString();
    const core::ParameterValue wanted = ui::fromVariant(value);
    const std::string path = directory_.filePath(owner + QLatin1Char('-') + name + QStringLiteral(".json")).toStdString();
    {
      auto window = runningWindow();
      QVERIFY(!sameValue(*valueInForce(*window, o, n), wanted));  // a real change
      QWidget* editor = window->parameterPanel()->editor(o, n);
      QVERIFY(editor != nullptr);
      edit(editor, value);
      QTRY_VERIFY_WITH_TIMEOUT(sameValue(*valueInForce(*window, o, n), wanted), 5000);
      QVERIFY(window->saveConfigurationFile(path));
      window->close();
    }
    // The file holds the edit, in the format --config reads, and passes the CLI's checks.
    core::PipelineOverrides cli;
    cli.config_path = path;
    const auto as_cli = core::resolveConfiguration(cli);
    QVERIFY2(as_cli.isOk(), as_cli.isOk() ? "" : as_cli.error().c_str());
    QVERIFY(core::validateAgainst(as_cli.value(), *registry_));
    QCOMPARE(as_cli->parameters.at(o).value(name).toVariant(), value);

    auto fresh = std::make_unique<ui::MainWindow>(registry_);
    fresh->show();
    const auto loaded = fresh->loadConfigurationFile(path);
    QVERIFY2(loaded.isOk(), loaded.message().c_str());
    QVERIFY(fresh->session() != nullptr);
    QTRY_VERIFY_WITH_TIMEOUT(valueInForce(*fresh, o, n) && sameValue(*valueInForce(*fresh, o, n), wanted), 5000);
    QWidget* editor = fresh->parameterPanel()->editor(o, n);
    QVERIFY(editor != nullptr);
    QTRY_COMPARE_WITH_TIMEOUT(shown(editor), value, 5000);
    QTRY_VERIFY_WITH_TIMEOUT(fresh->parameterPanel()->isChanged(o, n), 5000);
    // What a recording would save: the same value.
    QCOMPARE(fresh->activeConfiguration().parameters.at(o).value(name).toVariant(), value);
    fresh->close();
  }

  void badFileChangesNothing_data() {
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QString>("reason");
    QTest::newRow("not JSON") << QByteArray("{ \"source\": ") << "";
    QTest::newRow("unknown solver") << QByteArray(R"({"solver": "no-such-solver"})") << "no-such-solver";
    QTest::newRow("value out of range") << QByteArray(R"({"parameters": {"threshold": {"erode_px": 400}}})")
                                        << "erode_px";
    QTest::newRow("not a choice") << QByteArray(R"({"parameters": {"threshold": {"channel": "purple"}}})")
                                  << "channel";
    QTest::newRow("unknown parameter") << QByteArray(R"({"parameters": {"threshold": {"no_such": 1}}})")
                                       << "no_such";
    QTest::newRow("missing file") << QByteArray() << "";
  }
  void badFileChangesNothing() {
    QFETCH(QByteArray, content);
    QFETCH(QString, reason);
    const QString path = directory_.filePath(QStringLiteral("bad-%1.json").arg(QTest::currentDataTag()).replace(' ', '-'));
    if (!content.isEmpty()) {
      QFile file(path);
      QVERIFY(file.open(QIODevice::WriteOnly));
      file.write(content);
    }
    auto window = runningWindow();
    ui::PipelineSession* before = window->session();
    const core::Configuration configuration_before = window->activeConfiguration();
    const auto loaded = window->loadConfigurationFile(path.toStdString());
    QVERIFY(!loaded.isOk());
    const QString message = QString::fromStdString(loaded.message());
    QVERIFY2(message.contains(reason), qPrintable(message));
    // The operator is told which file.
    QVERIFY2(message.contains(path), qPrintable(message));
    auto* status = window->findChild<QLabel*>(QStringLiteral("statusMessage"));
    QVERIFY(status->text().contains(QStringLiteral("configuration not loaded")));
    QCOMPARE(window->session(), before);
    QVERIFY(window->session()->runner().isRunning());
    QCOMPARE(window->activeConfiguration().detectors, configuration_before.detectors);
    QCOMPARE(window->activeConfiguration().solver, configuration_before.solver);
    window->close();
  }
};

QTEST_MAIN(TestConfigurationMenu)
#include "tst_configuration_menu.moc"
