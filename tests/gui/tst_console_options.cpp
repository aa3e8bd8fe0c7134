// The console's command line.
#include <QtTest>

#include "docksight/ui/session/pipeline_session.hpp"
#include "docksight/ui/shell/console_options.hpp"

using namespace docksight;

namespace {

core::Result<ui::ConsoleOptions> parse(QStringList arguments) {
  static const auto registry = ui::makeDefaultRegistry();
  QCommandLineParser parser;
  ui::addConsoleOptions(parser);
  arguments.prepend(QStringLiteral("docksight"));
  if (!parser.parse(arguments)) return core::Status::error(parser.errorText().toStdString());
  return ui::consoleOptionsFrom(parser, *registry);
}

// The value in force for a source parameter: the console's defaults, then the command line.
QJsonValue valueOf(const core::Configuration& configuration, const std::string& owner, const QString& name) {
  for (const auto* layer : {&configuration.parameters, &configuration.default_parameters}) {
    const auto it = layer->find(owner);
    if (it != layer->end() && it->second.contains(name)) return it->second.value(name);
  }
  return QJsonValue();
}

}  // namespace

class TestConsoleOptions : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void defaultsRunTheSimulatorLive() {
    const auto options = parse({});
    QVERIFY2(options.isOk(), options.isOk() ? "" : options.error().c_str());
    QCOMPARE(options->configuration.source, std::string("simulator"));
    QCOMPARE(valueOf(options->configuration, "simulator", QStringLiteral("real_time")).toBool(), true);
    QCOMPARE(valueOf(options->configuration, "simulator", QStringLiteral("loop")).toBool(), true);
    QCOMPARE(valueOf(options->configuration, "tracker", QStringLiteral("exposure_controller")).toString(),
             QStringLiteral("band"));
    QVERIFY(!options->screenshot_path);
    QVERIFY(!options->quit_after_s);
    QVERIFY(!options->summary);
  }

  void unattendedRun() {
    const auto options = parse({"--source", "simulator", "--screenshot", "out.png", "--quit-after-s", "20",
                                "--summary", "--scenario", "barge", "--seed", "7"});
    QVERIFY(options.isOk());
    QCOMPARE(*options->screenshot_path, std::string("out.png"));
    QCOMPARE(*options->quit_after_s, 20.0);
    QVERIFY(options->summary);
    const QJsonObject simulator = options->configuration.parameters.at("simulator");
    QCOMPARE(simulator.value(QStringLiteral("scenario")).toString(), QStringLiteral("barge"));
    QCOMPARE(simulator.value(QStringLiteral("seed")).toInteger(), 7);
  }

  void setAssignsTypedValues_data() {
    QTest::addColumn<QString>("assignment");
    QTest::addColumn<QString>("owner");
    QTest::addColumn<QString>("name");
    QTest::addColumn<QJsonValue>("value");
    QTest::newRow("double") << "simulator.frame_rate_hz=25.5" << "simulator" << "frame_rate_hz" << QJsonValue(25.5);
    QTest::newRow("int") << "threshold.erode_px=5" << "threshold" << "erode_px" << QJsonValue(5);
    QTest::newRow("bool") << "simulator.real_time=false" << "simulator" << "real_time" << QJsonValue(false);
    QTest::newRow("string") << "simulator.camera=camera-1392x1040" << "simulator" << "camera"
                            << QJsonValue(QStringLiteral("camera-1392x1040"));
  }
  void setAssignsTypedValues() {
    QFETCH(QString, assignment);
    QFETCH(QString, owner);
    QFETCH(QString, name);
    QFETCH(QJsonValue, value);
    const auto options = parse({"--set", assignment});
    QVERIFY2(options.isOk(), options.isOk() ? "" : options.error().c_str());
    QCOMPARE(options->configuration.parameters.at(owner.toStdString()).value(name), value);
  }

  void badOptionsAreRefused_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::newRow("set without value") << QStringList{"--set", "simulator.seed"};
    QTest::newRow("negative quit time") << QStringList{"--quit-after-s", "-1"};
    QTest::newRow("quit time not a number") << QStringList{"--quit-after-s", "soon"};
    QTest::newRow("scenario on a sequence") << QStringList{"--input", "/tmp", "--scenario", "docking"};
    QTest::newRow("bad plugin id") << QStringList{"--solver", "Bad Id"};
  }
  void badOptionsAreRefused() {
    QFETCH(QStringList, arguments);
    const auto options = parse(arguments);
    QVERIFY(!options.isOk());
    QVERIFY(!options.error().empty());
  }
};

QTEST_MAIN(TestConsoleOptions)
#include "tst_console_options.moc"
