// The true world drawn from an error budget (true_world.hpp) and a simulation run with one:
// deterministic per world seed, spread as the budget says, `none` changing nothing, the
// written truth stating the reference pose beside the rendered pixels.
#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <functional>
#include <vector>

#include "docksight/io/json_file.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/io/sequence.hpp"
#include "docksight/simulator/error_budget.hpp"
#include "docksight/simulator/simulation_run.hpp"
#include "docksight/simulator/true_world.hpp"
#include "simulator_test_support.hpp"

using namespace docksight;
using namespace docksight::core;

namespace {

ErrorBudget everyTerm() {
  ErrorBudget budget;
  budget.camera = {0.01, 5.0, 0.05, 0.03, 0.003, 0.5};
  budget.leds = {5.0, 2.0};
  budget.camera_vibration_deg = 0.05;
  budget.reference_truth = {0.005, 0.9, 0.15, 0.3, 0.3, 0.3};
  return budget;
}

struct Spread final {
  double mean = 0.0;
  double std_dev = 0.0;
};

Spread spreadOf(const std::vector<double>& values) {
  Spread s;
  for (double v : values) s.mean += v / static_cast<double>(values.size());
  for (double v : values) s.std_dev += (v - s.mean) * (v - s.mean);
  s.std_dev = std::sqrt(s.std_dev / static_cast<double>(values.size() - 1));
  return s;
}

// `values` look like draws of N(0, sigma): mean within 4 standard errors, deviation within 8 %
// (about 5 standard errors at 2000 draws).
bool looksNormal(const std::vector<double>& values, double sigma, const char* what) {
  const Spread s = spreadOf(values);
  const double n = static_cast<double>(values.size());
  const bool ok = std::abs(s.mean) < 4.0 * sigma / std::sqrt(n) && std::abs(s.std_dev / sigma - 1.0) < 0.08;
  if (!ok) qWarning("%s: mean %g, std %g, expected std %g", what, s.mean, s.std_dev, sigma);
  return ok;
}

QByteArray fileBytes(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return file.readAll();
}

SimulationRunOptions bargeRun(const QString& directory, std::size_t frames) {
  SimulationRunOptions options;
  options.scenario = "barge";
  options.out_directory = directory.toStdString();
  options.scenario_options.frames = frames;
  options.scenario_options.seed = 2;
  return options;
}

}  // namespace

class TestTrueWorld final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void sameSeedSameWorldOtherSeedOtherWorld() {
    const ErrorBudget budget = everyTerm();
    auto a = drawTrueWorld(simtest::shippedCamera(), simtest::shippedUuv(), budget, 7);
    auto b = drawTrueWorld(simtest::shippedCamera(), simtest::shippedUuv(), budget, 7);
    auto c = drawTrueWorld(simtest::shippedCamera(), simtest::shippedUuv(), budget, 8);
    QVERIFY(a.isOk() && b.isOk() && c.isOk());
    QCOMPARE(cameraModelToJson(a->camera), cameraModelToJson(b->camera));
    QCOMPARE(uuvModelToJson(a->uuv), uuvModelToJson(b->uuv));
    QVERIFY(cameraModelToJson(a->camera) != cameraModelToJson(c->camera));
    QVERIFY(uuvModelToJson(a->uuv) != uuvModelToJson(c->uuv));
    const Pose pose = simtest::noseOnRequest(8.0, 20.0).pose;
    QCOMPARE(vibratedPose(pose, budget, 7, 3).position_m, vibratedPose(pose, budget, 7, 3).position_m);
    QVERIFY(vibratedPose(pose, budget, 7, 3).position_m != vibratedPose(pose, budget, 7, 4).position_m);
    QCOMPARE(referenceTruthPose(pose, budget, 7).position_m, referenceTruthPose(pose, budget, 7).position_m);
    QVERIFY(referenceTruthPose(pose, budget, 7).position_m != referenceTruthPose(pose, budget, 8).position_m);
  }

  void zeroBudgetChangesNothing() {
    const CameraModel camera = simtest::shippedCamera();
    const UuvModel uuv = simtest::shippedUuv();
    auto world = drawTrueWorld(camera, uuv, ErrorBudget{}, 5);
    QVERIFY(world.isOk());
    QCOMPARE(cameraModelToJson(world->camera), cameraModelToJson(camera));
    QCOMPARE(uuvModelToJson(world->uuv), uuvModelToJson(uuv));
    QVERIFY(!world->camera.distortion);
    Pose pose = simtest::noseOnRequest(5.0, 35.0).pose;
    pose.roll_rad = 0.09;
    const Pose vibrated = vibratedPose(pose, ErrorBudget{}, 5, 11);
    const Pose stated = referenceTruthPose(pose, ErrorBudget{}, 5);
    for (const Pose& p : {vibrated, stated}) {
      QCOMPARE(p.position_m, pose.position_m);
      QCOMPARE(p.roll_rad, pose.roll_rad);
      QCOMPARE(p.yaw_rad, pose.yaw_rad);
    }
  }

  void spreadOfManyWorldsMatchesTheBudget() {
    const ErrorBudget budget = everyTerm();
    const CameraModel camera = simtest::shippedCamera();
    const UuvModel uuv = simtest::shippedUuv();
    std::vector<double> focal, p0, q0, k1, k2, port, tilt, led_x, led_z, apparent;
    for (std::uint64_t seed = 1; seed <= 2000; ++seed) {
      auto world = drawTrueWorld(camera, uuv, budget, seed);
      QVERIFY2(world.isOk(), world.error().c_str());
      // The true models are the believed ones moved by exactly what was drawn.
      QCOMPARE(world->camera.fx_px, camera.fx_px * (1.0 + world->drawn.focal_fraction));
      QCOMPARE(world->camera.p0_px, camera.p0_px + world->drawn.principal_point_px.x());
      QCOMPARE(world->uuv.leds[2].position_m, uuv.leds[2].position_m + world->drawn.led_offsets_m[2]);
      focal.push_back(world->camera.fx_px / camera.fx_px - 1.0);
      QCOMPARE(world->camera.fy_px / world->camera.fx_px, 1.0);  // one calibration constant
      p0.push_back(world->camera.p0_px - camera.p0_px);
      q0.push_back(world->camera.q0_px - camera.q0_px);
      k1.push_back(world->camera.distortion->k[0]);
      k2.push_back(world->camera.distortion->k[1]);
      port.push_back(world->camera.refraction->port_distance_m - camera.refraction->port_distance_m);
      tilt.push_back(radToDeg(world->camera.refraction->tilt_nu_rad));
      led_x.push_back(1e3 * (world->uuv.leds[0].position_m.x() - uuv.leds[0].position_m.x()));
      led_z.push_back(1e3 * (world->uuv.leds[4].position_m.z() - uuv.leds[4].position_m.z()));
      apparent.push_back(1e3 * world->uuv.leds[1].apparent_centre_m_per_rad);
    }
    QVERIFY(looksNormal(focal, 0.01, "focal"));
    QVERIFY(looksNormal(p0, 5.0, "p0"));
    QVERIFY(looksNormal(q0, 5.0, "q0"));
    QVERIFY(looksNormal(k1, 0.05, "k1"));
    QVERIFY(looksNormal(k2, 0.03, "k2"));
    QVERIFY(looksNormal(port, 0.003, "port distance"));
    QVERIFY(looksNormal(tilt, 0.5, "port tilt"));
    QVERIFY(looksNormal(led_x, 5.0, "LED x"));
    QVERIFY(looksNormal(led_z, 5.0, "LED z"));
    QVERIFY(looksNormal(apparent, 2.0, "apparent centre"));
  }

  void vibrationAndReferenceErrorsSpreadAsTheBudgetSays() {
    const ErrorBudget budget = everyTerm();
    Pose pose = simtest::noseOnRequest(8.0, 10.0).pose;
    std::vector<double> turn_mu, bearing, elevation, range, yaw;
    for (std::uint64_t i = 0; i < 2000; ++i) {
      // Vibration: frame by frame. A camera turned about nu by a small angle a moves the bearing by -a.
      const Pose vibrated = vibratedPose(pose, budget, 3, i);
      QVERIFY(std::abs(vibrated.range_m() - pose.range_m()) < 1e-9);  // a rotation keeps the range
      turn_mu.push_back(radToDeg(wrapAngle(vibrated.bearing_rad() - pose.bearing_rad())));
      // Reference truth: one draw per pose, so vary the pose a little.
      Pose other = pose;
      other.position_m.y() = 1e-3 * static_cast<double>(i);
      const Pose stated = referenceTruthPose(other, budget, 3);
      bearing.push_back(radToDeg(wrapAngle(stated.bearing_rad() - other.bearing_rad())));
      elevation.push_back(radToDeg(stated.elevation_rad() - other.elevation_rad()));
      range.push_back(stated.range_m() / other.range_m() - 1.0);
      yaw.push_back(radToDeg(wrapAngle(stated.yaw_rad - other.yaw_rad)));
    }
    QVERIFY(looksNormal(turn_mu, 0.05, "vibration bearing"));
    QVERIFY(looksNormal(bearing, 0.9, "reference bearing"));
    QVERIFY(looksNormal(elevation, 0.15, "reference elevation"));
    QVERIFY(looksNormal(range, 0.005, "reference range"));
    QVERIFY(looksNormal(yaw, 0.3, "reference yaw"));
  }

  void apparentCentreMovesAcrossTheAxisTowardsTheCamera() {
    // The nose LED 40 deg off nose-on, with a large coefficient: its pixel moves by about
    // coefficient x angle, towards the camera's side of the LED axis; nose-on it stays.
    UuvModel uuv = simtest::shippedUuv();
    SceneRenderer plain(simtest::shippedCamera(), uuv);
    uuv.leds[0].apparent_centre_m_per_rad = 0.02;
    SceneRenderer shifted(simtest::shippedCamera(), uuv);
    const RenderRequest nose_on = simtest::noseOnRequest(4.0, 0.0);
    QVERIFY((plain.appearance(nose_on)[0].pixel - shifted.appearance(nose_on)[0].pixel).norm() < 1e-9);
    const RenderRequest turned = simtest::noseOnRequest(4.0, 40.0);
    const LedAppearance a = plain.appearance(turned)[0];
    const LedAppearance b = shifted.appearance(turned)[0];
    // The shift lies across the LED axis, which is turned theta from the line of sight, so the
    // image sees cos(theta) of it.
    const double expected_m = 0.02 * a.off_axis_angle_rad * std::cos(a.off_axis_angle_rad);
    const Eigen::Vector2d moved = b.pixel - a.pixel;
    QVERIFY2(std::abs(moved.norm() / 956.0 * a.range_m / expected_m - 1.0) < 0.1,
             qPrintable(QString("moved %1 px").arg(moved.norm())));
    // Towards the camera across the axis: back towards the body origin's line of sight, so the
    // pixel comes nearer the body origin's.
    const Eigen::Vector2d origin_px = *simtest::shippedCamera().project(turned.pose.position_m);
    QVERIFY((b.pixel - origin_px).norm() < (a.pixel - origin_px).norm());
    QCOMPARE(shifted.groundTruth(turned).leds[0].pixel, b.pixel);  // the truth is where the light is
  }

  void noneReproducesTodaysFramesExactly() {
    QTemporaryDir dir;
    SimulationRunOptions today = bargeRun(dir.filePath("today"), 6);
    SimulationRunOptions none = bargeRun(dir.filePath("none"), 6);
    auto budget = loadErrorBudget("none");
    QVERIFY(budget.isOk());
    none.error_budget = budget.value();
    none.error_budget_source = "none";
    none.world_seed = 9;
    QVERIFY(runSimulation(today, simtest::shippedCamera(), simtest::shippedUuv()).isOk());
    QVERIFY(runSimulation(none, simtest::shippedCamera(), simtest::shippedUuv()).isOk());
    for (const char* name : {"frames.csv", "truth.csv", "camera.json", "uuv.json", "frames/000000.png", "frames/000005.png"}) {
      const QByteArray a = fileBytes(dir.filePath(QString("today/") + name));
      QVERIFY2(!a.isEmpty(), name);
      QVERIFY2(a == fileBytes(dir.filePath(QString("none/") + name)), name);
    }
    QVERIFY(!QFile::exists(dir.filePath("today/truth-camera.json")));
    QCOMPARE(fileBytes(dir.filePath("none/truth-camera.json")), fileBytes(dir.filePath("none/camera.json")));
  }

  void budgetRunWritesTheBelievedAndTheTrueModels() {
    QTemporaryDir dir;
    SimulationRunOptions options = bargeRun(dir.filePath("report"), 8);
    options.error_budget = everyTerm();
    options.error_budget_source = "every term";
    options.world_seed = 4;
    auto summary = runSimulation(options, simtest::shippedCamera(), simtest::shippedUuv());
    QVERIFY2(summary.isOk(), summary.error().c_str());

    const std::string out = options.out_directory + "/";
    auto believed = loadCameraModel(out + "camera.json");
    auto truth_camera = loadCameraModel(out + "truth-camera.json");
    auto truth_uuv = loadUuvModel(out + "truth-uuv.json");
    auto record = readJsonObject(out + "error-budget.json");
    QVERIFY(believed.isOk() && truth_camera.isOk() && truth_uuv.isOk() && record.isOk());
    QCOMPARE(cameraModelToJson(believed.value()), cameraModelToJson(simtest::shippedCamera()));
    QCOMPARE(record->value("world_seed").toInteger(), 4);
    QCOMPARE(record->value("budget").toObject(), errorBudgetToJson(everyTerm()));
    // truth-camera.json is camera.json moved by the drawn amounts error-budget.json states.
    const QJsonObject drawn = record->value("drawn").toObject();
    QVERIFY(std::abs(truth_camera->fx_px - believed->fx_px * (1.0 + drawn.value("focal_fraction").toDouble())) < 1e-9);
    QVERIFY(std::abs(truth_camera->q0_px - believed->q0_px - drawn.value("principal_point_px").toArray()[1].toDouble()) < 1e-9);
    QVERIFY(std::abs(truth_camera->distortion->k[0] - drawn.value("k1").toDouble()) < 1e-12);
    QVERIFY(std::abs(radToDeg(truth_camera->refraction->tilt_mu_rad) - drawn.value("port_tilt_deg").toArray()[0].toDouble()) < 1e-9);
    QVERIFY(truth_camera->fx_px != believed->fx_px);
    const QJsonArray leds = drawn.value("leds").toArray();
    QCOMPARE(leds.size(), 5);
    const UuvModel believed_uuv = simtest::shippedUuv();
    for (qsizetype i = 0; i < leds.size(); ++i) {
      const QJsonArray mm = leds[i].toObject().value("offset_mm").toArray();
      const Eigen::Vector3d offset = truth_uuv->leds[static_cast<std::size_t>(i)].position_m -
                                     believed_uuv.leds[static_cast<std::size_t>(i)].position_m;
      for (int axis = 0; axis < 3; ++axis) QVERIFY(std::abs(1e3 * offset[axis] - mm[axis].toDouble()) < 1e-9);
    }

    // truth.csv: the reference pose, the same on both frames of each barge pose and off the
    // scenario's by the survey error; the directory still reads as a sequence.
    auto reader = SequenceReader::open(options.out_directory);
    QVERIFY2(reader.isOk(), reader.error().c_str());
    auto scenario = makeScenario("barge", options.scenario_options);
    QVERIFY(scenario.isOk());
    for (std::size_t i = 0; i < 8; i += 2) {
      auto first = reader.value()->read(i);
      auto second = reader.value()->read(i + 1);
      QVERIFY(first.isOk() && second.isOk());
      const Pose& a = first.value()->truth->pose;
      const Pose& b = second.value()->truth->pose;
      QVERIFY((a.position_m - b.position_m).norm() < 1e-9);
      QVERIFY(std::abs(a.yaw_rad - b.yaw_rad) < 1e-9);
      const Pose scenario_pose = scenario.value()->sample(i)->pose;
      QVERIFY((a.position_m - scenario_pose.position_m).norm() > 1e-4);
      const Pose expected = referenceTruthPose(scenario_pose, everyTerm(), 4);
      QVERIFY((a.position_m - expected.position_m).norm() < 1e-5);  // truth.csv's precision
    }
  }

  void vibrationMovesThePixelsNotTheTruthPose() {
    QTemporaryDir dir;
    SimulationRunOptions still = bargeRun(dir.filePath("still"), 4);
    SimulationRunOptions shaking = bargeRun(dir.filePath("shaking"), 4);
    ErrorBudget vibration;
    vibration.camera_vibration_deg = 0.3;
    shaking.error_budget = vibration;
    shaking.world_seed = 2;
    QVERIFY(runSimulation(still, simtest::shippedCamera(), simtest::shippedUuv()).isOk());
    QVERIFY(runSimulation(shaking, simtest::shippedCamera(), simtest::shippedUuv()).isOk());
    auto a = SequenceReader::open(still.out_directory);
    auto b = SequenceReader::open(shaking.out_directory);
    QVERIFY(a.isOk() && b.isOk());
    for (std::size_t i = 0; i < 4; ++i) {
      auto fa = a.value()->read(i);
      auto fb = b.value()->read(i);
      QVERIFY(fa.isOk() && fb.isOk());
      const GroundTruth& ta = *fa.value()->truth;
      const GroundTruth& tb = *fb.value()->truth;
      QCOMPARE(tb.pose.position_m, ta.pose.position_m);
      QCOMPARE(tb.pose.yaw_rad, ta.pose.yaw_rad);
      // 0.3 deg is about 5 px at 956 px: every visible LED's pixel moved by about that much.
      for (std::size_t led = 0; led < ta.leds.size(); ++led) {
        if (!ta.leds[led].visible) continue;
        const double moved_px = (tb.leds[led].pixel - ta.leds[led].pixel).norm();
        QVERIFY2(moved_px > 0.05 && moved_px < 40.0, qPrintable(QString::number(moved_px)));
      }
      QVERIFY(fileBytes(dir.filePath(QString("still/frames/%1.png").arg(i, 6, 10, QChar('0')))) !=
              fileBytes(dir.filePath(QString("shaking/frames/%1.png").arg(i, 6, 10, QChar('0')))));
    }
  }

  void unusableTrueWorldIsRefused() {
    ErrorBudget absurd;
    absurd.camera.focal_fraction = 50.0;  // some seed turns the focal length negative
    bool refused = false;
    for (std::uint64_t seed = 1; seed <= 20 && !refused; ++seed) {
      auto world = drawTrueWorld(simtest::shippedCamera(), simtest::shippedUuv(), absurd, seed);
      if (!world.isOk()) {
        refused = true;
        QVERIFY2(world.error().find("true camera") != std::string::npos, world.error().c_str());
      }
    }
    QVERIFY(refused);
  }
};

QTEST_GUILESS_MAIN(TestTrueWorld)
#include "tst_true_world.moc"
