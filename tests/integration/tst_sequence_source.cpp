// The sequence source plugin: real-time pacing follows the recording's gaps but never waits
// longer than max_gap_s, so a jump in the timestamps cannot stall playback (or a console that
// wants to quit).
#include <QtTest>

#include <QElapsedTimer>
#include <QJsonObject>
#include <QTemporaryDir>

#include "docksight/io/model_files.hpp"
#include "docksight/io/sequence.hpp"
#include "docksight/plugin_registry.hpp"

using namespace docksight::core;

class TestSequenceSource final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void timestampJumpDoesNotStall() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("jump").toStdString();
    auto uuv = loadUuvModel(DOCKSIGHT_RESOURCE_DIR "/models/iver2-5led.json");
    QVERIFY(uuv);
    auto writer = SequenceWriter::create(path, CameraModel(64, 48, 32.0, 24.0, 90.0, 90.0), uuv.value());
    QVERIFY(writer);
    // Frames at 0, 0.01, 0.02 s, then a recording resumed a million seconds later.
    const std::vector<double> times_s{0.0, 0.01, 0.02, 1.0e6, 1.0e6 + 0.01};
    for (double t_s : times_s) {
      Frame frame;
      frame.image = cv::Mat(48, 64, CV_8UC1, cv::Scalar(10));
      frame.timestamp_ns = static_cast<std::int64_t>(t_s * 1e9);
      frame.exposure_us = 1000.0;
      frame.significant_bits = 8;
      QVERIFY(writer.value()->write(frame));
    }
    QVERIFY(writer.value()->finish());

    PluginRegistry registry(PluginContext{DOCKSIGHT_RESOURCE_DIR, {}});
    registry.loadDirectory(PluginRegistry::defaultPluginDirectory());
    auto source = registry.createSource("sequence");
    QVERIFY2(source, source.isOk() ? "" : source.error().c_str());
    ParameterSet parameters;
    parameters.set("path", path);
    parameters.set("real_time", true);
    parameters.set("max_gap_s", 0.05);
    QVERIFY(source.value()->configure(parameters));
    QVERIFY(source.value()->open());
    QVERIFY(source.value()->start());
    QElapsedTimer wall;
    wall.start();
    for (double t_s : times_s) {
      auto frame = source.value()->grab();
      QVERIFY2(frame, frame.isOk() ? "" : frame.error().c_str());
      QCOMPARE(frame.value()->timestamp_s(), t_s);  // the recording's own time is kept
    }
    QVERIFY(source.value()->grab().status().code() == StatusCode::EndOfStream);
    // Playing five frames must not take the recorded million seconds; a generous bound that
    // tells "stalled" from "played".
    QVERIFY2(wall.elapsed() < 30000, qPrintable(QString::number(wall.elapsed())));
    (void)source.value()->stop();
    source.value()->close();

    ParameterSet bad;
    bad.set("max_gap_s", -1.0);
    QVERIFY(!source.value()->configure(bad));
  }

  // speed (the console's replay speed) is declared once, in metadata.json, from 0.25x to 8x;
  // outside that, or not a number, the source refuses it and says which parameter.
  void speedIsValidated_data() {
    QTest::addColumn<QVariant>("speed");
    QTest::addColumn<bool>("accepted");
    QTest::newRow("quarter") << QVariant(0.25) << true;
    QTest::newRow("double") << QVariant(2.0) << true;
    QTest::newRow("eight") << QVariant(8.0) << true;
    QTest::newRow("zero") << QVariant(0.0) << false;
    QTest::newRow("negative") << QVariant(-1.0) << false;
    QTest::newRow("too fast") << QVariant(8.5) << false;
    QTest::newRow("text") << QVariant(QStringLiteral("fast")) << false;
  }
  void speedIsValidated() {
    QFETCH(QVariant, speed);
    QFETCH(bool, accepted);
    PluginRegistry registry(PluginContext{DOCKSIGHT_RESOURCE_DIR, {}});
    registry.loadDirectory(PluginRegistry::defaultPluginDirectory());
    const PluginInfo* info = registry.find(PluginKind::Source, "sequence");
    QVERIFY(info);
    const ParameterSpec* spec = findSpec(info->schema, "speed");
    QVERIFY(spec);
    auto source = registry.createSource("sequence");
    QVERIFY(source);
    QJsonObject json;
    json.insert("speed", QJsonValue::fromVariant(speed));
    // The host checks values against the schema before configure(); the source's own binder
    // checks them again.
    auto parsed = parametersFromJson(info->schema, json, "sequence");
    QCOMPARE(parsed.isOk(), accepted);
    if (!accepted) {
      QVERIFY2(QString::fromStdString(parsed.error()).contains("speed"), parsed.error().c_str());
      ParameterSet raw;
      if (speed.typeId() == QMetaType::Double) raw.set("speed", speed.toDouble());
      else raw.set("speed", speed.toString().toStdString());
      const Status refused = source.value()->configure(raw);
      QVERIFY(!refused);
      QVERIFY2(QString::fromStdString(refused.message()).contains("speed"), refused.message().c_str());
    } else {
      QVERIFY2(source.value()->configure(parsed.value()), "an accepted speed configures the source");
    }
  }
};

QTEST_GUILESS_MAIN(TestSequenceSource)
#include "tst_sequence_source.moc"
