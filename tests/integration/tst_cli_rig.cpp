// docksight-cli simulate --rig as a user scripts it: one sequence per camera of the shipped rig
// rendered at the same instants, each in its own camera's frame and processable alone, the rig
// copied beside them; the multi-camera solver on the rendered LED centres of both cameras
// recovers the common-frame truth; refusals with their exit codes (2 options, 1 data).
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include "cli_run.hpp"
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
