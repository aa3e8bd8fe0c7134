// docksight-cli calibrate as a user runs it, on a world whose truth differs from the belief:
// a barge sequence rendered with a true camera (calibration constant 1 % off, principal point
// 5 and 4 px off) and true LED positions (5 mm off), then given the believed (shipped) models.
// The fit must recover the truth, write files that load, state uncertainties the errors agree
// with, and refuse what it cannot do with a clear message.
#include <QtTest>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <cmath>

#include "cli_run.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/simulator/simulation_run.hpp"

using docksight::fixtures::runCli;
using Run = docksight::fixtures::CliRun;
using namespace docksight;

namespace {

// The stated deviations are statistical (from the residual scatter); the simulated detector's
// own centroid bias, a few hundredths of a pixel, is a systematic error they cannot see (see
// README, calibrate). Errors are checked against 3 sigma plus that floor.
constexpr double kCentroidBias_px = 0.05;
constexpr double kLedBias_m = 0.0002;

core::CameraModel believedCamera() {
  return core::loadCameraModel(DOCKSIGHT_RESOURCE_DIR "/models/camera-696x520.json").value();
}
core::UuvModel believedUuv() { return core::loadUuvModel(DOCKSIGHT_RESOURCE_DIR "/models/iver2-5led.json").value(); }

core::CameraModel trueCamera() {
  core::CameraModel camera = believedCamera();
  camera.fx_px = camera.fy_px = camera.fx_px * 1.01;
  camera.p0_px += 5.0;
  camera.q0_px -= 4.0;
  return camera;
}

core::UuvModel trueUuv() {
  core::UuvModel uuv = believedUuv();
  const double offsets_m[5][3] = {{0.005, 0.0, -0.003}, {-0.004, 0.003, 0.005}, {0.0, -0.005, 0.004},
                                  {0.005, 0.004, 0.0}, {-0.003, -0.004, -0.005}};
  for (std::size_t l = 0; l < uuv.leds.size() && l < 5; ++l)
    uuv.leds[l].position_m += Eigen::Vector3d(offsets_m[l][0], offsets_m[l][1], offsets_m[l][2]);
  return uuv;
}

QJsonObject readJson(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return QJsonDocument::fromJson(file.readAll()).object();
}

bool copyDirectory(const QString& from, const QString& to) {
  QDir().mkpath(to + "/frames");
  for (const QString& name : QDir(from).entryList(QDir::Files))
    if (!QFile::copy(from + "/" + name, to + "/" + name)) return false;
  for (const QString& name : QDir(from + "/frames").entryList(QDir::Files))
    if (!QFile::copy(from + "/frames/" + name, to + "/frames/" + name)) return false;
  return true;
}

}  // namespace

class TestCalibrate final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase();
  void recoversTheTrueWorld();
  void sequencesAreFittedTogether();
  void optionsAreChecked_data();
  void optionsAreChecked();
  void refusesSequencesItCannotUse();

 private:
  QTemporaryDir work_;
  QString sequence_;
};

// The barge matrix at one depth, one frame per pose, two image positions: every range and yaw
// in 140 frames, rendered with the true models and then handed the believed ones.
void TestCalibrate::initTestCase() {
  QVERIFY(work_.isValid());
  sequence_ = work_.filePath("barge");
  core::SimulationRunOptions options;
  options.scenario = "barge";
  options.out_directory = sequence_.toStdString();
  options.scenario_options.seed = 1;
  options.scenario_options.depth_m = 20.0;
  options.scenario_options.frames_per_pose = 1;
  options.scenario_options.horizontal_positions = 2;
  const auto run = core::runSimulation(options, trueCamera(), trueUuv());
  QVERIFY2(run, run.isOk() ? "" : run.error().c_str());
  QVERIFY(run->frames_written >= 100);
  QVERIFY(core::saveCameraModel((sequence_ + "/camera.json").toStdString(), believedCamera()));
  QVERIFY(core::saveUuvModel((sequence_ + "/uuv.json").toStdString(), believedUuv()));
}

void TestCalibrate::recoversTheTrueWorld() {
  const QString camera_out = work_.filePath("calibrated-camera.json");
  const QString uuv_out = work_.filePath("calibrated-uuv.json");
  const QString report = work_.filePath("calibration.json");
  const Run run = runCli({"calibrate", "--input", sequence_, "--camera-out", camera_out, "--fit-leds", "--uuv-out",
                          uuv_out, "--json", report});
  QVERIFY2(run.exited && run.exit_code == 0, run.err.constData());
  QVERIFY(run.out.contains("Residuals, RMS px"));
  { QFile f("/tmp/calibwork/t140.txt"); if (f.open(QIODevice::WriteOnly)) f.write(run.out); }
  QVERIFY(run.out.contains("fy = "));  // says fy follows fx

  const auto camera = core::loadCameraModel(camera_out.toStdString());
  QVERIFY2(camera, camera.isOk() ? "" : camera.error().c_str());
  const auto uuv = core::loadUuvModel(uuv_out.toStdString());
  QVERIFY2(uuv, uuv.isOk() ? "" : uuv.error().c_str());
  const core::CameraModel truth = trueCamera();
  const core::UuvModel true_uuv = trueUuv();

  // The calibration constant within 0.2 %, the LEDs within 2 mm.
  QVERIFY2(std::abs(camera->fx_px / truth.fx_px - 1.0) < 0.002, qPrintable(QString::number(camera->fx_px)));
  QCOMPARE(camera->fy_px, camera->fx_px);
  for (std::size_t l = 0; l < true_uuv.leds.size(); ++l) {
    const double error_m = (uuv->leds[l].position_m - true_uuv.leds[l].position_m).norm();
    QVERIFY2(error_m < 0.002, qPrintable(QString("%1 off by %2 mm").arg(true_uuv.leds[l].id.c_str()).arg(error_m * 1e3)));
  }
  // The stated uncertainties: present for what was fitted, consistent with the errors.
  QVERIFY(camera->uncertainty);
  const core::CameraUncertainty& u = *camera->uncertainty;
  QVERIFY(u.fx_px && u.fy_px && u.p0_px && u.q0_px && u.intrinsics_covariance_px2);
  QVERIFY(!u.distortion_k[0] && !u.port_distance_m);  // not fitted: unknown
  const auto within = [](double error, double sigma, double floor) { return std::abs(error) <= 3.0 * sigma + floor; };
  QVERIFY2(within(camera->fx_px - truth.fx_px, *u.fx_px, kCentroidBias_px * 20.0),
           qPrintable(QString("fx error %1, sigma %2").arg(camera->fx_px - truth.fx_px).arg(*u.fx_px)));
  QVERIFY2(within(camera->p0_px - truth.p0_px, *u.p0_px, kCentroidBias_px),
           qPrintable(QString("p0 error %1, sigma %2").arg(camera->p0_px - truth.p0_px).arg(*u.p0_px)));
  QVERIFY2(within(camera->q0_px - truth.q0_px, *u.q0_px, kCentroidBias_px),
           qPrintable(QString("q0 error %1, sigma %2").arg(camera->q0_px - truth.q0_px).arg(*u.q0_px)));
  for (std::size_t l = 0; l < true_uuv.leds.size(); ++l) {
    QVERIFY(uuv->leds[l].position_sigma_m);
    for (int axis = 0; axis < 3; ++axis) {
      const double error = uuv->leds[l].position_m[axis] - true_uuv.leds[l].position_m[axis];
      QVERIFY2(within(error, (*uuv->leds[l].position_sigma_m)[axis], kLedBias_m),
               qPrintable(QString("%1 axis %2: error %3 m, sigma %4 m").arg(true_uuv.leds[l].id.c_str()).arg(axis)
                              .arg(error).arg((*uuv->leds[l].position_sigma_m)[axis])));
    }
  }
  // The JSON report: the residuals fall from the model error to the detector's noise.
  const QJsonObject json = readJson(report);
  QCOMPARE(json.value("parameters").toArray().size(), 3 + 15);
  const double before = json["residuals_believed"].toObject()["overall"].toObject()["rms_px"].toDouble();
  const double after = json["residuals_fitted"].toObject()["overall"].toObject()["rms_px"].toDouble();
  QVERIFY2(before > 3.0 && after < 0.5, qPrintable(QString("%1 -> %2 px").arg(before).arg(after)));
  QVERIFY(json["residuals_fitted"].toObject()["by_range"].toArray().size() >= 4);
  QVERIFY(json.contains("observations_rejected"));
}

// Two sequences of one world (another noise seed) go into one fit; the true models beside the
// second are reported against, never read by the fit.
void TestCalibrate::sequencesAreFittedTogether() {
  const QString second = work_.filePath("barge-seed-2");
  core::SimulationRunOptions options;
  options.scenario = "barge";
  options.out_directory = second.toStdString();
  options.scenario_options.seed = 2;
  options.scenario_options.depth_m = 5.0;
  options.scenario_options.frames = 30;
  options.scenario_options.frames_per_pose = 1;
  QVERIFY(core::runSimulation(options, trueCamera(), trueUuv()));
  QVERIFY(core::saveCameraModel((second + "/camera.json").toStdString(), believedCamera()));
  QVERIFY(core::saveUuvModel((second + "/uuv.json").toStdString(), believedUuv()));
  QVERIFY(core::saveCameraModel((second + "/truth-camera.json").toStdString(), trueCamera()));
  QVERIFY(core::saveUuvModel((second + "/truth-uuv.json").toStdString(), trueUuv()));

  const QString report = work_.filePath("two.json");
  const Run run = runCli({"calibrate", "--input", sequence_, "--input", second, "--camera-out",
                          work_.filePath("two-camera.json"), "--json", report});
  QVERIFY2(run.exited && run.exit_code == 0, run.err.constData());
  const QJsonObject json = readJson(report);
  QCOMPARE(json["inputs"].toArray().size(), 2);
  QVERIFY(json["frames_with_truth"].toInt() > 30);
  const auto one = runCli({"calibrate", "--input", sequence_, "--camera-out", work_.filePath("one-camera.json"),
                           "--json", work_.filePath("one.json")});
  QVERIFY(one.exit_code == 0);
  QCOMPARE(json["frames_with_truth"].toInt(), readJson(work_.filePath("one.json"))["frames_with_truth"].toInt() + 30);
  const auto camera = core::loadCameraModel(work_.filePath("two-camera.json").toStdString());
  QVERIFY(camera);
  QVERIFY(std::abs(camera->fx_px / trueCamera().fx_px - 1.0) < 0.002);
  QVERIFY2(run.out.contains("Against the true models of " + second.toUtf8()), run.out.constData());
  QVERIFY(run.out.contains("fitted-true"));
  QVERIFY(run.out.contains("calibration constant: believed -0.990 %"));
}

void TestCalibrate::optionsAreChecked_data() {
  QTest::addColumn<QStringList>("arguments");
  QTest::addColumn<QString>("expected");
  QTest::newRow("no input") << QStringList{"--camera-out", "c.json"} << "--input DIR";
  QTest::newRow("no camera out") << QStringList{"--input", "SEQ"} << "--camera-out FILE is required";
  QTest::newRow("unknown fit name") << QStringList{"--input", "SEQ", "--camera-out", "c.json", "--fit", "focal,skew"}
                                    << "unknown name 'skew' (known: focal, principal_point, distortion, port)";
  QTest::newRow("fit twice") << QStringList{"--input", "SEQ", "--camera-out", "c.json", "--fit", "focal,focal"}
                             << "named twice";
  QTest::newRow("leds without uuv out") << QStringList{"--input", "SEQ", "--camera-out", "c.json", "--fit-leds"}
                                        << "--fit-leds and --uuv-out go together";
  QTest::newRow("bad gate") << QStringList{"--input", "SEQ", "--camera-out", "c.json", "--gate-px", "-3"}
                            << "--gate-px must be a positive number";
  QTest::newRow("output over the input") << QStringList{"--input", "SEQ", "--camera-out", "SEQ/camera.json"}
                                         << "is a file of the input sequence";
}

void TestCalibrate::optionsAreChecked() {
  QFETCH(QStringList, arguments);
  QFETCH(QString, expected);
  arguments.replaceInStrings("SEQ", sequence_);
  arguments.replaceInStrings("c.json", work_.filePath("never.json"));
  const Run run = runCli(QStringList{"calibrate"} + arguments);
  QVERIFY(run.exited);
  QCOMPARE(run.exit_code, 2);
  QVERIFY2(run.err.contains(expected.toUtf8()), run.err.constData());
  QVERIFY(!QFile::exists(work_.filePath("never.json")));
}

void TestCalibrate::refusesSequencesItCannotUse() {
  const QString out = work_.filePath("refused.json");
  // No truth.csv.
  const QString no_truth = work_.filePath("no-truth");
  QVERIFY(copyDirectory(sequence_, no_truth));
  QVERIFY(QFile::remove(no_truth + "/truth.csv"));
  Run run = runCli({"calibrate", "--input", no_truth, "--camera-out", out});
  QCOMPARE(run.exit_code, 1);
  QVERIFY2(run.err.contains("has no truth.csv"), run.err.constData());
  // Two sequences of different cameras.
  const QString other = work_.filePath("other-camera");
  QVERIFY(copyDirectory(sequence_, other));
  core::CameraModel different = believedCamera();
  different.fx_px = different.fy_px = 900.0;
  QVERIFY(core::saveCameraModel((other + "/camera.json").toStdString(), different));
  run = runCli({"calibrate", "--input", sequence_, "--input", other, "--camera-out", out, "--frames", "3"});
  QCOMPARE(run.exit_code, 1);
  QVERIFY2(run.err.contains("camera model differs"), run.err.constData());
  // Too few observations for the parameters: one frame, LED positions and the whole camera.
  run = runCli({"calibrate", "--input", sequence_, "--camera-out", out, "--frames", "1", "--fit",
                "focal,principal_point,distortion", "--fit-leds", "--uuv-out", work_.filePath("refused-uuv.json")});
  QCOMPARE(run.exit_code, 1);
  QVERIFY2(run.err.contains("cannot determine") || run.err.contains("cannot be told apart"), run.err.constData());
  // The port of a camera that has none.
  const QString pinhole = work_.filePath("pinhole");
  QVERIFY(copyDirectory(sequence_, pinhole));
  core::CameraModel no_port = believedCamera();
  no_port.refraction.reset();
  QVERIFY(core::saveCameraModel((pinhole + "/camera.json").toStdString(), no_port));
  run = runCli({"calibrate", "--input", pinhole, "--camera-out", out, "--frames", "5", "--fit", "focal,port"});
  QCOMPARE(run.exit_code, 1);
  QVERIFY2(run.err.contains("no flat port"), run.err.constData());
  QVERIFY(!QFile::exists(out));
}

QTEST_GUILESS_MAIN(TestCalibrate)
#include "tst_calibrate.moc"
