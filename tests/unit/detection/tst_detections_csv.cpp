// The --detections-out CSV: one row per fused detection per frame.
#include <QTemporaryDir>
#include <QtTest>

#include "docksight/detection/detections_csv.hpp"

using namespace docksight::core;

class TestDetectionsCsv final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void writesOneRowPerDetection() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string path = dir.filePath("detections.csv").toStdString();
    auto writer = DetectionsCsvWriter::create(path);
    QVERIFY2(writer.isOk(), writer.error().c_str());

    UuvModel uuv;
    uuv.leds.resize(2);
    uuv.leds[0].id = "nose";
    uuv.leds[1].id = "fin_top";

    FrameResult result;
    result.sequence = 42;
    Detection a;
    a.centroid_px = {100.25, 50.5};
    a.area_px = 31.0;
    a.peak_intensity = 255.0;
    a.certainty = 1.0;
    a.detectors = {"threshold", "gradient"};
    Detection b = a;
    b.centroid_px = {200.0, 60.0};
    b.certainty = 0.25;
    b.detectors = {"gradient"};
    result.detections = {a, b};
    result.identities.push_back(LedIdentity{1, 0, 0.9});  // b is the nose
    QVERIFY(writer.value()->write(result, uuv).isOk());
    result.sequence = 43;
    result.detections.clear();
    result.identities.clear();
    QVERIFY(writer.value()->write(result, uuv).isOk());  // no detection: no row
    QVERIFY(writer.value()->flush().isOk());
    QVERIFY(!QFile::exists(QString::fromStdString(path)));  // not at its name before finish()
    QVERIFY(writer.value()->finish().isOk());

    auto table = readCsv(path);
    QVERIFY2(table.isOk(), table.error().c_str());
    QCOMPARE(table->columns, DetectionsCsvWriter::columnNames());
    QCOMPARE(table->rows.size(), std::size_t{2});
    const int detectors = table->columnIndex("detectors");
    const int led = table->columnIndex("led_id");
    const int x = table->columnIndex("x_px");
    QCOMPARE(table->rows[0][static_cast<std::size_t>(table->columnIndex("frame"))], std::string("42"));
    QCOMPARE(table->rows[0][static_cast<std::size_t>(detectors)], std::string("threshold+gradient"));
    QCOMPARE(table->rows[0][static_cast<std::size_t>(led)], std::string());
    QCOMPARE(std::stod(table->rows[0][static_cast<std::size_t>(x)]), 100.25);
    QCOMPARE(table->rows[1][static_cast<std::size_t>(detectors)], std::string("gradient"));
    QCOMPARE(table->rows[1][static_cast<std::size_t>(led)], std::string("nose"));
  }

  void mismatchedIdsAreAnError() {
    QTemporaryDir dir;
    auto writer = DetectionsCsvWriter::create(dir.filePath("d.csv").toStdString());
    QVERIFY(writer.isOk());
    const Status status = writer.value()->write(1, {Detection{}}, {"a", "b"});
    QVERIFY(!status.isOk());
    QVERIFY(!status.message().empty());
  }

  void unwritablePathIsAnError() {
    auto writer = DetectionsCsvWriter::create("/nonexistent-directory/detections.csv");
    QVERIFY(!writer.isOk());
    QVERIFY(!writer.error().empty());
  }
};

QTEST_GUILESS_MAIN(TestDetectionsCsv)
#include "tst_detections_csv.moc"
