// docksight-cli simulate --scenario checkerboard and calibrate --checkerboard as a user scripts
// them: a calibration written and loaded back, its JSON report, and every refusal with its
// exit code (2 for options, 1 for the data).
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "cli_run.hpp"
#include "docksight/io/model_files.hpp"

namespace {

using docksight::fixtures::runCli;
using Run = docksight::fixtures::CliRun;

}  // namespace

class TestCliCheckerboard final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    QVERIFY(work_.isValid());
    board_ = work_.filePath("board");
    const Run run = runCli({"simulate", "--scenario", "checkerboard", "--pattern", "9x6", "--square-mm", "25", "--frames",
                            "8", "--seed", "5", "--out", board_});
    QVERIFY2(run.exit_code == 0, run.err.constData());
    for (const char* name : {"camera.json", "board.json", "board_truth.csv", "frames.csv", "frames/000007.png"})
      QVERIFY2(QFile::exists(board_ + "/" + name), name);
  }

  void calibrateWritesAValidatedCamera() {
    const QString camera = work_.filePath("fitted.json");
    const QString report = work_.filePath("report.json");
    const Run run = runCli({"calibrate", "--checkerboard", board_, "--pattern", "9x6", "--square-mm", "25",
                            "--camera-out", camera, "--json", report});
    QVERIFY2(run.exit_code == 0, run.err.constData());
    QVERIFY(run.out.contains("found in 8 of 8 frames"));
    QVERIFY(run.out.contains("port_distance_m"));
    QVERIFY(run.out.contains("pinhole against refractive"));
    auto loaded = docksight::core::loadCameraModel(camera.toStdString());
    QVERIFY2(loaded.isOk(), loaded.error().c_str());
    QVERIFY(loaded->refraction.has_value());
    QVERIFY(std::abs(loaded->fx_px / 956.0 - 1.0) < 0.005);

    QFile file(report);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
    QCOMPARE(json.value("format").toString(), QString("docksight-checkerboard-calibration"));
    QCOMPARE(json.value("views").toInt(), 8);
    QVERIFY(json.value("pinhole").toObject().value("residuals").toObject().contains("edge_rms_px"));
    QVERIFY(json.value("refractive").toObject().value("parameters").toObject().contains("port_distance_m"));
    QCOMPARE(json.value("pinhole_vs_refractive_edge").toArray().size(), 3);
  }

  void boardJsonStandsInForThePatternOptions() {
    const QString camera = work_.filePath("pinhole.json");
    const Run run = runCli({"calibrate", "--checkerboard", board_, "--model", "pinhole", "--camera-out", camera});
    QVERIFY2(run.exit_code == 0, run.err.constData());
    auto loaded = docksight::core::loadCameraModel(camera.toStdString());
    QVERIFY2(loaded.isOk(), loaded.error().c_str());
    QVERIFY(!loaded->refraction.has_value());
    QVERIFY(loaded->distortion.has_value());
  }

  void wrongPatternIsRefused() {
    const Run run = runCli({"calibrate", "--checkerboard", board_, "--pattern", "7x5", "--square-mm", "25"});
    QCOMPARE(run.exit_code, 1);
    QVERIFY2(run.err.contains("no 7x5 (25 mm) board found in any of the 8 frames"), run.err.constData());
  }

  void tooFewViewsAreRefused() {
    const QString few = work_.filePath("few");
    Run run = runCli({"simulate", "--scenario", "checkerboard", "--square-mm", "25", "--frames", "3", "--out", few});
    QVERIFY2(run.exit_code == 0, run.err.constData());
    run = runCli({"calibrate", "--checkerboard", few});
    QCOMPARE(run.exit_code, 1);
    QVERIFY2(run.err.contains("needs at least 4"), run.err.constData());
  }

  void badOptionsAreRefused_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<int>("exit_code");
    QTest::addColumn<QString>("message");
    const auto row = [](const char* name, QStringList arguments, int code, const char* message) {
      QTest::newRow(name) << arguments << code << QString(message);
    };
    row("no directory", {"calibrate", "--pattern", "9x6", "--square-mm", "25"}, 2, "--checkerboard DIR is required");
    row("pattern text", {"calibrate", "--checkerboard", "BOARD", "--pattern", "9", "--square-mm", "25"}, 2,
        "COLUMNSxROWS");
    row("pattern too small", {"calibrate", "--checkerboard", "BOARD", "--pattern", "2x6", "--square-mm", "25"}, 2,
        "inner corners a side");
    row("square not a number", {"calibrate", "--checkerboard", "BOARD", "--pattern", "9x6", "--square-mm", "big"}, 2,
        "--square-mm needs a number");
    row("negative square", {"calibrate", "--checkerboard", "BOARD", "--pattern", "9x6", "--square-mm", "-25"}, 2,
        "square size");
    row("pattern without square", {"calibrate", "--checkerboard", "BOARD", "--pattern", "9x6"}, 2,
        "both --pattern and --square-mm");
    row("model", {"calibrate", "--checkerboard", "BOARD", "--model", "fisheye"}, 2, "--model must be");
    row("water index", {"calibrate", "--checkerboard", "BOARD", "--water-index", "3"}, 2, "--water-index must be");
    row("focal", {"calibrate", "--checkerboard", "BOARD", "--focal", "both"}, 2, "--focal must be");
    row("output over the input", {"calibrate", "--checkerboard", "BOARD", "--camera-out", "BOARD/camera.json"}, 2,
        "one of the input's own files");
    row("no such directory", {"calibrate", "--checkerboard", "BOARD/none", "--pattern", "9x6", "--square-mm", "25"}, 1,
        "not a directory");
    row("board options elsewhere", {"simulate", "--scenario", "static", "--pattern", "9x6", "--out", "OUT"}, 2,
        "applies only to --scenario checkerboard");
    row("simulate pattern", {"simulate", "--scenario", "checkerboard", "--pattern", "9by6", "--out", "OUT"}, 2,
        "COLUMNSxROWS");
    row("board too large", {"simulate", "--scenario", "checkerboard", "--square-mm", "400", "--out", "OUT"}, 1,
        "fits nowhere");
  }
  void badOptionsAreRefused() {
    QFETCH(QStringList, arguments);
    QFETCH(int, exit_code);
    QFETCH(QString, message);
    for (QString& argument : arguments) {
      argument.replace("BOARD", board_);
      argument.replace("OUT", work_.filePath("out-" + QString::number(++outputs_)));
    }
    const Run run = runCli(arguments);
    QCOMPARE(run.exit_code, exit_code);
    QVERIFY2(run.err.contains(message.toUtf8()), run.err.constData());
  }

 private:
  QTemporaryDir work_;
  QString board_;
  int outputs_ = 0;
};

QTEST_GUILESS_MAIN(TestCliCheckerboard)
#include "tst_cli_checkerboard.moc"
