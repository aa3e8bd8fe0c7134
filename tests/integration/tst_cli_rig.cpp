// docksight-cli simulate --rig and process --rig as a user scripts them: one sequence per camera
// of the shipped rig rendered at the same instants, each in its own camera's frame and
// processable alone, the rig copied beside them; the multi-camera solver on the rendered LED
// centres of both cameras recovers the common-frame truth; the rig processed as one, with a
// camera covered for a second (the other keeps the pose valid) and a range error smaller than
// either camera's alone; refusals with their exit codes (2 options, 1 data).
#include <cmath>
#include <functional>
#include <map>
#include <set>

#include <Eigen/Core>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include "cli_run.hpp"
#include "docksight/io/csv.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/io/rig_file.hpp"
#include "docksight/io/sequence.hpp"
#include "docksight/pose/camera_rig.hpp"
#include "docksight/pose/multi_camera_pose.hpp"

using namespace docksight;
using docksight::fixtures::runCli;
using Run = docksight::fixtures::CliRun;

namespace {

const QString kRig = QString(DOCKSIGHT_RESOURCE_DIR) + "/models/rig-2cam-1m.json";
constexpr int kFrames = 4;

// The standard deviation of the range error of a results CSV's valid poses against a truth
// CSV, over the frames `use` accepts; NaN with fewer than 3.
double rangeErrorSd(const core::CsvTable& results, const core::CsvTable& truth, const std::function<bool(int)>& use) {
  std::map<int, double> true_range_m;
  const int tf = truth.columnIndex("frame"), tx = truth.columnIndex("x_m"), ty = truth.columnIndex("y_m"),
            tz = truth.columnIndex("z_m");
  for (const auto& row : truth.rows) {
    const double x = std::stod(row[tx]), y = std::stod(row[ty]), z = std::stod(row[tz]);
    true_range_m[std::stoi(row[tf])] = std::sqrt(x * x + y * y + z * z);
  }
  const int rf = results.columnIndex("frame"), rv = results.columnIndex("pose_valid"), rr = results.columnIndex("range_m");
  std::vector<double> errors;
  for (const auto& row : results.rows) {
    const int frame = std::stoi(row[rf]);
    if (row[rv] != "1" || !use(frame) || !true_range_m.count(frame)) continue;
    errors.push_back(std::stod(row[rr]) - true_range_m[frame]);
  }
  if (errors.size() < 3) return std::nan("");
  double mean = 0.0;
  for (double e : errors) mean += e / static_cast<double>(errors.size());
  double squares = 0.0;
  for (double e : errors) squares += (e - mean) * (e - mean);
  return std::sqrt(squares / static_cast<double>(errors.size() - 1));
}

}  // namespace

class TestCliRig final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    QVERIFY(work_.isValid());
    out_ = work_.filePath("rig-run");
    const Run run = runCli({"simulate", "--rig", kRig, "--scenario", "static", "--frames", QString::number(kFrames),
                            "--exposure", "truth", "--seed", "3", "--out", out_});
    QVERIFY2(run.exit_code == 0, run.err.constData());
    for (const char* name : {"rig.json", "port/frames.csv", "port/truth.csv", "port/camera.json", "starboard/frames.csv",
                             "starboard/truth.csv", "starboard/frames/000003.png"})
      QVERIFY2(QFile::exists(out_ + "/" + name), name);
  }

  void copiedRigNamesEachSequencesCamera() {
    const auto rig = core::loadCameraRig((out_ + "/rig.json").toStdString());
    QVERIFY2(rig, rig.isOk() ? "" : rig.error().c_str());
    QCOMPARE(rig->cameras.size(), std::size_t{2});
    QCOMPARE(rig->cameras[0].camera_file, std::string("port/camera.json"));
    QCOMPARE(rig->cameras[1].camera_file, std::string("starboard/camera.json"));
    const auto shipped = core::loadCameraRig(kRig.toStdString());
    QVERIFY(shipped.isOk());
    QVERIFY((rig->cameras[1].mount.position_m - shipped->cameras[1].mount.position_m).norm() < 1e-12);
  }

  void camerasSeeOnePoseThroughTheirMounts() {
    const auto rig = core::loadCameraRig((out_ + "/rig.json").toStdString());
    const auto uuv = core::loadUuvModel((out_ + "/port/uuv.json").toStdString());
    QVERIFY(rig.isOk() && uuv.isOk());
    const auto port = core::readTruthCsv((out_ + "/port/truth.csv").toStdString(), uuv.value());
    const auto starboard = core::readTruthCsv((out_ + "/starboard/truth.csv").toStdString(), uuv.value());
    QVERIFY2(port && starboard, port ? starboard.error().c_str() : port.error().c_str());
    QCOMPARE(port->size(), std::size_t{kFrames});
    QCOMPARE(starboard->size(), std::size_t{kFrames});
    core::MultiCameraPoseOptions options;
    options.refine = true;
    options.max_reprojection_rms_px = 4.0;
    options.ambiguity_ratio = 2.0;
    options.solver_id = "multi-camera";
    for (std::size_t f = 0; f < port->size(); ++f) {
      const core::Pose from_port = core::poseInCommon(rig->cameras[0].mount, port.value()[f].second.pose);
      const core::Pose from_starboard = core::poseInCommon(rig->cameras[1].mount, starboard.value()[f].second.pose);
      // truth.csv has six decimals in metres and degrees.
      QVERIFY((from_port.position_m - from_starboard.position_m).norm() < 1e-5);
      QVERIFY((from_port.rotation() - from_starboard.rotation()).norm() < 1e-5);
      // Each camera saw its own view: 1 m apart across the axis (less the 2 deg toe-in's share).
      QVERIFY(std::abs(port.value()[f].second.pose.position_m.y() - starboard.value()[f].second.pose.position_m.y()) > 0.3);
      // The rendered LED centres of both cameras, solved together, give the common-frame pose.
      core::MultiCameraSolverInput input;
      input.uuv = &uuv.value();
      for (std::size_t c = 0; c < 2; ++c) {
        const core::GroundTruth& truth = c == 0 ? port.value()[f].second : starboard.value()[f].second;
        core::CameraSightings sightings{rig->cameras[c].name, &rig->cameras[c].camera, rig->cameras[c].mount, {}};
        for (std::size_t i = 0; i < truth.leds.size(); ++i)
          if (truth.leds[i].visible) sightings.correspondences.push_back({i, truth.leds[i].pixel, 0.2});
        input.cameras.push_back(std::move(sightings));
      }
      const auto solved = core::solveMultiCameraPose(input, options);
      QVERIFY2(solved && solved->valid, solved ? solved->message.c_str() : solved.error().c_str());
      QVERIFY2((solved->pose.position_m - from_port.position_m).norm() < 0.05,
               qPrintable(QString::number((solved->pose.position_m - from_port.position_m).norm())));
    }
  }

  void eachCameraProcessesAlone() {
    const QString results = work_.filePath("starboard.csv");
    const Run run = runCli({"process", "--input", out_ + "/starboard", "--out", results});
    QVERIFY2(run.exit_code == 0, run.err.constData());
    QFile file(results);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QCOMPARE(file.readAll().count('\n'), kFrames + 1);
  }

  // At 13 m, port covered from 2 s to 3 s (frames 20-29 at 10 fps).
  void processesTheRigAsOne() {
    const QString rig_run = work_.filePath("covered-run");
    Run run = runCli({"simulate", "--rig", kRig, "--scenario", "static", "--range-m", "13", "--frames", "40", "--seed",
                      "5", "--cover", "port:2-3", "--out", rig_run});
    QVERIFY2(run.exit_code == 0, run.err.constData());
    const QString fused = work_.filePath("fused.csv"), truth = work_.filePath("fused-truth.csv");
    const QString per_camera = work_.filePath("per-camera");
    run = runCli({"process", "--rig", rig_run, "--out", fused, "--truth-out", truth, "--per-camera-out", per_camera});
    QVERIFY2(run.exit_code == 0, run.err.constData());
    QVERIFY2(run.err.contains("camera 'port': Tracking -> Lost"), run.err.constData());
    const auto fused_rows = core::readCsv(fused.toStdString());
    const auto truth_rows = core::readCsv(truth.toStdString());
    const auto port_rows = core::readCsv((per_camera + "/port.csv").toStdString());
    const auto starboard_rows = core::readCsv((per_camera + "/starboard.csv").toStdString());
    const auto port_truth = core::readCsv((rig_run + "/port/truth.csv").toStdString());
    const auto starboard_truth = core::readCsv((rig_run + "/starboard/truth.csv").toStdString());
    for (const auto* table : {&fused_rows, &truth_rows, &port_rows, &starboard_rows, &port_truth, &starboard_truth})
      QVERIFY2(*table, table->isOk() ? "" : table->error().c_str());
    QCOMPARE(fused_rows->rows.size(), std::size_t{40});
    QCOMPARE(truth_rows->rows.size(), std::size_t{40});
    // The common-frame truth: 13 m ahead on the docking axis.
    QVERIFY(std::abs(std::stod(truth_rows->rows[0][truth_rows->columnIndex("x_m")]) - 13.0) < 1e-3);
    // While port is covered it sees nothing and has no pose; the rig's pose stays valid.
    const int valid = fused_rows->columnIndex("pose_valid"), detections = port_rows->columnIndex("n_detections");
    int first_fused = -1;
    for (int f = 0; f < 40; ++f)
      if (first_fused < 0 && fused_rows->rows[f][valid] == "1") first_fused = f;
    QVERIFY2(first_fused >= 0 && first_fused < 20, qPrintable(QString::number(first_fused)));
    for (int f = 20; f < 30; ++f) {
      QCOMPARE(QString::fromStdString(port_rows->rows[f][detections]), QString("0"));
      QCOMPARE(QString::fromStdString(port_rows->rows[f][valid]), QString("0"));
    }
    for (int f = first_fused; f < 40; ++f)
      QVERIFY2(fused_rows->rows[f][valid] == "1", qPrintable(QString("frame %1").arg(f)));
    // Where both cameras have a pose of their own, the 1 m baseline measures range better than
    // either view.
    std::set<int> both_see;
    for (int f = 0; f < 40; ++f)
      if (port_rows->rows[f][valid] == "1" && starboard_rows->rows[f][valid] == "1") both_see.insert(f);
    QVERIFY2(both_see.size() >= 15, qPrintable(QString::number(both_see.size())));
    const auto seen_by_both = [&both_see](int frame) { return both_see.count(frame) > 0; };
    const double both_sd = rangeErrorSd(fused_rows.value(), truth_rows.value(), seen_by_both);
    const double port_sd = rangeErrorSd(port_rows.value(), port_truth.value(), seen_by_both);
    const double starboard_sd = rangeErrorSd(starboard_rows.value(), starboard_truth.value(), seen_by_both);
    qInfo("range error sd at 13 m: both %.4f m, port %.4f m, starboard %.4f m", both_sd, port_sd, starboard_sd);
    QVERIFY(std::isfinite(both_sd) && std::isfinite(port_sd) && std::isfinite(starboard_sd));
    QVERIFY(both_sd < port_sd && both_sd < starboard_sd);
  }

  // Both cameras covered for a second (2-3 s): no camera sees the UUV, yet the kalman filter
  // coasts the rig's pose through and takes the poses back without a jump.
  void aDropoutOfEveryCameraIsCoasted() {
    const QString rig_run = work_.filePath("dropout-run");
    Run run = runCli({"simulate", "--rig", kRig, "--scenario", "static", "--range-m", "9", "--frames", "50", "--seed",
                      "6", "--cover", "port:2-3", "--cover", "starboard:2-3", "--out", rig_run});
    QVERIFY2(run.exit_code == 0, run.err.constData());
    const QString fused = work_.filePath("dropout.csv"), truth = work_.filePath("dropout-truth.csv");
    run = runCli({"process", "--rig", rig_run, "--filter", "kalman", "--out", fused, "--truth-out", truth});
    QVERIFY2(run.exit_code == 0, run.err.constData());
    const auto rows = core::readCsv(fused.toStdString());
    const auto truth_rows = core::readCsv(truth.toStdString());
    QVERIFY(rows && truth_rows);
    const int valid = rows->columnIndex("pose_valid"), filtered = rows->columnIndex("filt_valid"),
              fx = rows->columnIndex("filt_x_m"), fy = rows->columnIndex("filt_y_m"), fz = rows->columnIndex("filt_z_m"),
              state = rows->columnIndex("state"), tx = truth_rows->columnIndex("x_m");
    const auto position = [&](int f) {
      const auto& row = rows->rows[static_cast<std::size_t>(f)];
      return Eigen::Vector3d(std::stod(row[fx]), std::stod(row[fy]), std::stod(row[fz]));
    };
    for (int f = 20; f < 30; ++f) QCOMPARE(QString::fromStdString(rows->rows[f][valid]), QString("0"));
    QVERIFY2(rows->rows[25][state] == "Lost", rows->rows[25][state].c_str());  // every camera gave up
    for (int f = 15; f < 50; ++f) {
      QVERIFY2(rows->rows[f][filtered] == "1", qPrintable(QString("frame %1 has no filtered pose").arg(f)));
      // Coasted or measured, never a jump: the UUV holds station at 9 m.
      QVERIFY2(std::abs(position(f).x() - std::stod(truth_rows->rows[f][tx])) < 0.05, qPrintable(QString("frame %1").arg(f)));
      if (f > 15) QVERIFY2((position(f) - position(f - 1)).norm() < 0.02, qPrintable(QString("frame %1 jumps").arg(f)));
    }
  }

  // --set reaches the rig's solver and filter (no camera's pipeline has them); a bad value for
  // them is refused naming the owner.
  void rigParametersReachTheRigsSolverAndFilter() {
    const QString results = work_.filePath("rig-set.csv");
    Run run = runCli({"process", "--rig", out_, "--filter", "kalman", "--set", "multi-camera.refine=false", "--set",
                      "kalman.gate_probability=0.99", "--out", results});
    QVERIFY2(run.exit_code == 0, run.err.constData());
    QVERIFY(QFile::exists(results));
    run = runCli({"process", "--rig", out_, "--set", "multi-camera.max_iterations=-3", "--out", work_.filePath("bad.csv")});
    QCOMPARE(run.exit_code, 2);
    QVERIFY2(run.err.contains("multi-camera") && run.err.contains("max_iterations"), run.err.constData());
    QVERIFY(!QFile::exists(work_.filePath("bad.csv")));
  }

  void rigRefusals_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<int>("exit_code");
    QTest::addColumn<QString>("message");
    const QString dir = "@out", results = "@work/r.csv";
    QTest::newRow("rig and input") << QStringList{"process", "--rig", dir, "--input", dir + "/port", "--out", results} << 2
                                   << "--rig excludes --input";
    QTest::newRow("single-camera rig solver") << QStringList{"process", "--rig", dir, "--rig-solver", "watt-lsq", "--out", results}
                                              << 2 << "multi-camera solver";
    QTest::newRow("per-camera out without rig")
        << QStringList{"process", "--input", dir + "/port", "--per-camera-out", "@work/pc", "--out", results} << 2
        << "--per-camera-out applies with --rig only";
    QTest::newRow("no rig.json") << QStringList{"process", "--rig", dir + "/port", "--out", results} << 1 << "no rig.json";
    QTest::newRow("output inside a sequence") << QStringList{"process", "--rig", dir, "--out", dir + "/port/frames.csv"} << 2
                                              << "--out";
    QTest::newRow("cover malformed") << QStringList{"simulate", "--scenario", "static", "--cover", "3-2", "--out", "@work/c1"}
                                     << 2 << "must end after it starts";
    QTest::newRow("cover names a camera without rig")
        << QStringList{"simulate", "--scenario", "static", "--cover", "port:1-2", "--out", "@work/c2"} << 2 << "give --rig";
    QTest::newRow("rig cover without a camera")
        << QStringList{"simulate", "--rig", kRig, "--scenario", "static", "--cover", "1-2", "--out", "@work/c3"} << 2
        << "names its camera";
    QTest::newRow("rig cover of an unknown camera")
        << QStringList{"simulate", "--rig", kRig, "--scenario", "static", "--cover", "bow:1-2", "--out", "@work/c4"} << 2
        << "no camera of that name";
    QTest::newRow("range on a moving scenario")
        << QStringList{"simulate", "--scenario", "docking", "--range-m", "5", "--out", "@work/c5"} << 2 << "static scenario only";
  }

  void rigRefusals() {
    QFETCH(QStringList, arguments);
    QFETCH(int, exit_code);
    QFETCH(QString, message);
    for (QString& argument : arguments) {
      argument.replace("@out", out_);
      argument.replace("@work", work_.path());
    }
    const Run run = runCli(arguments);
    QCOMPARE(run.exit_code, exit_code);
    QVERIFY2(run.err.contains(message.toUtf8()), run.err.constData());
    QVERIFY(!QFile::exists(work_.filePath("r.csv")));
  }

  void refusals() {
    Run run = runCli({"simulate", "--rig", kRig, "--camera", QString(DOCKSIGHT_RESOURCE_DIR) + "/models/camera-696x520.json",
                      "--scenario", "static", "--out", work_.filePath("x")});
    QCOMPARE(run.exit_code, 2);
    QVERIFY2(run.err.contains("--rig excludes --camera"), run.err.constData());
    run = runCli({"simulate", "--rig", kRig, "--scenario", "checkerboard", "--out", work_.filePath("y")});
    QCOMPARE(run.exit_code, 2);
    const QString bad = work_.filePath("bad-rig.json");
    QFile file(bad);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(R"({"cameras": [{"name": "a", "camera": "missing.json", "position_m": [0, 0, 0], "attitude_deg": [0, 0, 0]}]})");
    file.close();
    run = runCli({"simulate", "--rig", bad, "--scenario", "static", "--frames", "1", "--out", work_.filePath("z")});
    QCOMPARE(run.exit_code, 1);
    QVERIFY2(run.err.contains("bad-rig.json") && run.err.contains("missing.json"), run.err.constData());
    // A directory that already holds the rig's sequences is never written over.
    run = runCli({"simulate", "--rig", kRig, "--scenario", "static", "--frames", "1", "--exposure", "truth", "--out", out_});
    QCOMPARE(run.exit_code, 1);
    QVERIFY(QFile::exists(out_ + "/port/frames/000003.png"));
  }

 private:
  QTemporaryDir work_;
  QString out_;
};

QTEST_GUILESS_MAIN(TestCliRig)
#include "tst_cli_rig.moc"
