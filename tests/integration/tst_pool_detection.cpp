// Issue 16's goal on the pool scenes, pinned: with the default configuration, detection recall
// of visible LEDs at least 0.95 and at most 10 % of the fused detections away from every LED,
// for the ring in blue, white and green, in 8-bit and in 16-bit colour. Run as a user runs it: `simulate --scenario pool`, then `eval
// --json`, whose `detection` object holds both figures.
#include <QtTest>

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include "cli_run.hpp"

using docksight::fixtures::runCli;

namespace {

// The shipped pool camera with another pixel format: the same optics read out in 16-bit words.
bool writeCameraWithPixelFormat(const QString& path, const QString& pixel_format) {
  QFile shipped(DOCKSIGHT_RESOURCE_DIR "/models/camera-720x576-pool.json");
  if (!shipped.open(QIODevice::ReadOnly)) return false;
  QJsonObject camera = QJsonDocument::fromJson(shipped.readAll()).object();
  if (camera.isEmpty()) return false;
  camera["pixel_format"] = pixel_format;
  QFile out(path);
  return out.open(QIODevice::WriteOnly) && out.write(QJsonDocument(camera).toJson()) > 0;
}

}  // namespace

class TestPoolDetection final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void ringIsFoundAndNothingElse_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<int>("seed");
    QTest::addColumn<QString>("pixel_format");
    QTest::newRow("blue, seed 2, bgr8") << "pool" << 2 << "bgr8";
    QTest::newRow("blue, seed 4, bgr16") << "pool" << 4 << "bgr16";
    // White LEDs beside the lit white interior: its rim carries the lights' reflections.
    QTest::newRow("white, seed 3, bgr8") << "pool-white" << 3 << "bgr8";
    // Green LEDs in green water: the interior, lit through it, clips in green as the halos do.
    QTest::newRow("green, seed 2, bgr8") << "pool-green" << 2 << "bgr8";
    QTest::newRow("green, seed 1, bgr16") << "pool-green" << 1 << "bgr16";
  }

  void ringIsFoundAndNothingElse() {
    QFETCH(QString, scenario);
    QFETCH(int, seed);
    QFETCH(QString, pixel_format);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString camera = dir.filePath("camera.json");
    QVERIFY(writeCameraWithPixelFormat(camera, pixel_format));
    const QString sequence = dir.filePath("pool");
    // 60 frames span the whole approach, 8 m to 1 m: far LEDs a few pixels wide, near ones
    // saturated cores in wide halos in front of the lit dock.
    const auto simulated = runCli({"simulate", "--scenario", scenario, "--seed", QString::number(seed), "--frames", "60",
                                   "--camera", camera, "--out", sequence});
    QVERIFY2(simulated.exited && simulated.exit_code == 0, simulated.err.constData());
    const QString figures = dir.filePath("eval.json");
    const auto evaluated = runCli({"eval", "--input", sequence, "--json", figures});
    QVERIFY2(evaluated.exited && evaluated.exit_code == 0, evaluated.err.constData());

    QFile file(figures);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QJsonObject detection = QJsonDocument::fromJson(file.readAll()).object().value("detection").toObject();
    QVERIFY2(detection.value("visible_leds").toInt() > 300, "the ring must be in view on most frames");
    const double recall = detection.value("recall_any_detection").toDouble(-1.0);
    const double non_led_share = detection.value("non_led_share").toDouble(-1.0);
    qInfo("%s seed %d %s: recall %.4f, non-LED share %.4f", qPrintable(scenario), seed, qPrintable(pixel_format), recall,
          non_led_share);
    QVERIFY2(recall >= 0.95, qPrintable(QString("recall %1").arg(recall)));
    QVERIFY2(non_led_share >= 0.0 && non_led_share <= 0.10, qPrintable(QString("non-LED share %1").arg(non_led_share)));
  }
};

QTEST_GUILESS_MAIN(TestPoolDetection)
#include "tst_pool_detection.moc"
