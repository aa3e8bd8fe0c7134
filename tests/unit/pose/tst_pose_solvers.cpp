// The solver plugins (watt-lsq, opencv-pnp, homing) through the plugin registry, on exact
// synthetic projections: recovery, P3P choice and ambiguity, agreement with OpenCV, degenerate
// input and the homing fallback.
#include <QtTest>

#include "docksight/plugin_registry.hpp"
#include "pose_test_support.hpp"

using namespace docksight;
using docksight::test::makePose;

namespace {

std::string pluginDirectory() { return std::string(DOCKSIGHT_BINARY_DIR) + "/lib/docksight/plugins"; }

}  // namespace

class TestPoseSolvers final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase();
  void recoversNoiseFreePose_data();
  void recoversNoiseFreePose();
  void threeLedsChooseWithPrior_data();
  void threeLedsChooseWithPrior();
  void threeLedsWithoutPriorAreAmbiguous();
  void wattMatchesOpenCv_data();
  void wattMatchesOpenCv();
  void degenerateInputFails_data();
  void degenerateInputFails();
  void fewerThanThreeLedsFallBackToHoming_data();
  void fewerThanThreeLedsFallBackToHoming();
  void multiCameraPluginSolvesARig();
  void singleCameraSolversRefuseARig();

 private:
  std::unique_ptr<core::PoseSolver> solver(const std::string& id, const std::string& method = {}, bool refine = false);
  std::unique_ptr<core::PluginRegistry> registry_;
  core::CameraModel camera_ = test::pinholeCamera();
  core::UuvModel uuv_ = test::fiveLedUuv();
};

void TestPoseSolvers::initTestCase() {
  registry_ = std::make_unique<core::PluginRegistry>(core::PluginContext{});
  registry_->loadDirectory(pluginDirectory());
  for (const auto& rejected : registry_->rejected()) qWarning("rejected %s: %s", rejected.path.c_str(), rejected.reason.c_str());
  for (const char* id : {"watt-lsq", "opencv-pnp", "homing", "multi-camera"})
    QVERIFY2(registry_->find(core::PluginKind::Solver, id) != nullptr, id);
}

std::unique_ptr<core::PoseSolver> TestPoseSolvers::solver(const std::string& id, const std::string& method, bool refine) {
  auto created = registry_->createSolver(id);
  if (!created) return nullptr;
  auto s = std::move(created).value();
  core::ParameterSet p;
  if (!method.empty()) p.set("method", method);
  if (id != "homing") p.set("refine", refine);
  if (!s->setParameters(p).isOk()) return nullptr;
  return s;
}

void TestPoseSolvers::recoversNoiseFreePose_data() {
  QTest::addColumn<QString>("id");
  QTest::addColumn<QString>("method");
  QTest::addColumn<bool>("refine");
  QTest::addColumn<int>("leds");
  QTest::addColumn<bool>("with_prior");
  const struct { const char* id; const char* method; bool refine; } solvers[] = {
      {"watt-lsq", "", true}, {"watt-lsq", "", false}, {"opencv-pnp", "sqpnp", false},
      {"opencv-pnp", "iterative", false}, {"opencv-pnp", "epnp", true}, {"opencv-pnp", "ap3p", true}};
  for (const auto& s : solvers)
    for (int leds : {4, 5})
      for (bool prior : {false, true}) {
        // OpenCV's EPnP is unreliable with four points (nose and three fins): it is the peer
        // as it is, so it is held to recovery with five only.
        if (std::string(s.method) == "epnp" && leds == 4) continue;
        const QString name = QString("%1 %2 refine=%3 %4 LEDs %5").arg(s.id, s.method).arg(s.refine).arg(leds)
                                 .arg(prior ? "prior" : "cold");
        QTest::newRow(qPrintable(name)) << QString(s.id) << QString(s.method) << s.refine << leds << prior;
      }
}

void TestPoseSolvers::recoversNoiseFreePose() {
  QFETCH(QString, id);
  QFETCH(QString, method);
  QFETCH(bool, refine);
  QFETCH(int, leds);
  QFETCH(bool, with_prior);
  auto s = solver(id.toStdString(), method.toStdString(), refine);
  QVERIFY(s);
  // Annex A alone stops at the report's 1e-4 rad step; without refinement it is checked to the
  // accuracy that tolerance gives, with refinement (the default) to 1e-9.
  const bool exact = refine || id != "watt-lsq";
  const double tolerance = exact ? 1e-9 : 1e-6;
  const std::array<core::Pose, 4> truths{makePose(5.0, 0.0, 0.0, 0.0, 0.0, 180.0), makePose(8.0, 6.0, -3.0, 5.4, 2.0, 140.0),
                                         makePose(2.5, -8.0, 4.0, -3.0, -4.0, 250.0),
                                         makePose(13.0, 10.0, 2.0, 10.0, 5.0, 200.0)};
  for (const core::Pose& truth : truths) {
    core::SolverInput input;
    input.camera = &camera_;
    input.uuv = &uuv_;
    input.correspondences = test::project(camera_, uuv_, truth, test::firstLeds(leds));
    QCOMPARE(input.correspondences.size(), static_cast<std::size_t>(leds));
    if (with_prior) input.prior = makePose(truth.range_m() * 1.05, 0.0, 0.0, 0.0, 0.0, core::radToDeg(truth.yaw_rad) + 10.0);
    const auto result = s->solve(input);
    QVERIFY2(result.isOk(), result.error().c_str());
    QVERIFY2(result->valid, result->message.c_str());
    QCOMPARE(result->n_leds, leds);
    QVERIFY(result->covariance.has_value());
    QVERIFY2(test::angleError(result->pose, truth) < tolerance, qPrintable(QString::number(test::angleError(result->pose, truth))));
    QVERIFY2(test::positionError(result->pose, truth) < tolerance * truth.range_m(),
             qPrintable(QString::number(test::positionError(result->pose, truth))));
  }
}

void TestPoseSolvers::threeLedsChooseWithPrior_data() {
  QTest::addColumn<QString>("id");
  QTest::newRow("watt-lsq") << "watt-lsq";
  QTest::newRow("opencv-pnp") << "opencv-pnp";
}

void TestPoseSolvers::threeLedsChooseWithPrior() {
  QFETCH(QString, id);
  auto s = solver(id.toStdString(), {}, true);
  QVERIFY(s);
  for (const core::Pose& truth : {makePose(5.0, 3.0, 1.0, 2.0, -1.0, 170.0), makePose(9.0, -4.0, 2.0, 4.0, 3.0, 205.0)}) {
    core::SolverInput input;
    input.camera = &camera_;
    input.uuv = &uuv_;
    input.correspondences = test::project(camera_, uuv_, truth, {0, 1, 2});  // nose, top and starboard fins
    core::Pose prior = truth;
    prior.yaw_rad += 0.02;
    prior.position_m *= 1.01;
    input.prior = prior;
    const auto result = s->solve(input);
    QVERIFY2(result.isOk(), result.error().c_str());
    QVERIFY2(result->valid, result->message.c_str());
    QVERIFY2(!result->ambiguous, result->message.c_str());
    QVERIFY(test::angleError(result->pose, truth) < 1e-9);
    QVERIFY(test::positionError(result->pose, truth) < 1e-9 * truth.range_m());
  }
}

void TestPoseSolvers::threeLedsWithoutPriorAreAmbiguous() {
  auto s = solver("watt-lsq");
  QVERIFY(s);
  const core::Pose truth = makePose(6.0, 2.0, 1.0, 3.0, 2.0, 175.0);
  core::SolverInput input;
  input.camera = &camera_;
  input.uuv = &uuv_;
  input.correspondences = test::project(camera_, uuv_, truth, {0, 2, 3});
  const auto result = s->solve(input);
  QVERIFY2(result.isOk(), result.error().c_str());
  // Three LEDs have several exact P3P solutions: without a prior the frame must say so.
  if (result->valid) QVERIFY(result->ambiguous);
  QVERIFY(result->message.find("ambiguous") != std::string::npos);
}

void TestPoseSolvers::wattMatchesOpenCv_data() {
  QTest::addColumn<int>("leds");
  QTest::addColumn<double>("range_m");
  QTest::newRow("5 LEDs 4 m") << 5 << 4.0;
  QTest::newRow("5 LEDs 10 m") << 5 << 10.0;
  QTest::newRow("4 LEDs 6 m") << 4 << 6.0;
}

void TestPoseSolvers::wattMatchesOpenCv() {
  QFETCH(int, leds);
  QFETCH(double, range_m);
  // Both refine to the maximum-likelihood pose, so on the same noisy input they must agree far
  // more closely than the noise moves either of them from the truth.
  auto watt = solver("watt-lsq", {}, true);
  auto iterative = solver("opencv-pnp", "iterative", false);
  QVERIFY(watt && iterative);
  std::mt19937_64 rng(42);
  for (int trial = 0; trial < 20; ++trial) {
    const core::Pose truth = makePose(range_m, 5.0 - trial * 0.5, 1.0, 2.0, -1.0, 150.0 + trial * 3.0);
    core::SolverInput input;
    input.camera = &camera_;
    input.uuv = &uuv_;
    input.correspondences = test::project(camera_, uuv_, truth, test::firstLeds(leds), 0.5, &rng);
    const auto a = watt->solve(input);
    const auto b = iterative->solve(input);
    QVERIFY(a.isOk() && b.isOk());
    QVERIFY2(a->valid && b->valid, (a->message + " / " + b->message).c_str());
    QVERIFY(test::angleError(a->pose, b->pose) < 1e-6);
    QVERIFY(test::positionError(a->pose, b->pose) < 1e-6 * range_m);
  }
}

void TestPoseSolvers::degenerateInputFails_data() {
  QTest::addColumn<QString>("id");
  QTest::addColumn<QString>("method");
  QTest::addColumn<QString>("kind");
  for (const char* kind : {"collinear", "behind", "behind-prior", "nan", "unknown-led", "duplicate-led", "no-camera"}) {
    QTest::newRow(qPrintable(QString("watt-lsq %1").arg(kind))) << "watt-lsq" << "" << kind;
    QTest::newRow(qPrintable(QString("opencv-pnp sqpnp %1").arg(kind))) << "opencv-pnp" << "sqpnp" << kind;
    QTest::newRow(qPrintable(QString("opencv-pnp epnp %1").arg(kind))) << "opencv-pnp" << "epnp" << kind;
  }
}

void TestPoseSolvers::degenerateInputFails() {
  QFETCH(QString, id);
  QFETCH(QString, method);
  QFETCH(QString, kind);
  auto s = solver(id.toStdString(), method.toStdString(), true);
  QVERIFY(s);
  core::UuvModel uuv = uuv_;
  const core::Pose truth = makePose(5.0, 2.0, 1.0, 3.0, 2.0, 170.0);
  core::SolverInput input;
  input.camera = &camera_;
  input.uuv = &uuv;
  if (kind == "collinear") {
    // Three LEDs on one line along the hull plus one more on it: rotation about it is unobservable.
    uuv.leds[1].position_m = {0.0, 0.0, 0.0};
    uuv.leds[2].position_m = {-0.3, 0.0, 0.0};
    uuv.leds[3].position_m = {-0.6, 0.0, 0.0};
    input.correspondences = test::project(camera_, uuv, truth, test::firstLeds(4));
  } else if (kind == "behind") {
    // Pixels of LEDs behind the camera (P = mu / xi with xi < 0) at close range, where
    // perspective is strong enough that no pose in front of the camera explains them. (Far
    // away the mirrored pattern is nearly a legitimate one, and is indistinguishable from it.)
    core::Pose behind = makePose(2.0, 2.0, 1.0, 3.0, 2.0, 150.0);
    behind.position_m.x() = -behind.position_m.x();
    for (std::size_t i = 0; i < 5; ++i) {
      const Eigen::Vector3d c = behind.toCamera(uuv.leds[i].position_m);
      core::Correspondence corr;
      corr.led_index = i;
      corr.pixel = {camera_.p0_px + camera_.fx_px * c.y() / c.x(), camera_.q0_px + camera_.fy_px * c.z() / c.x()};
      input.correspondences.push_back(corr);
    }
  } else if (kind == "behind-prior") {
    // Four LEDs and a prior that puts the UUV behind the camera: the solver may recover from
    // it, but never report a pose with an LED behind the camera.
    input.correspondences = test::project(camera_, uuv, truth, test::firstLeds(4));
    core::Pose prior = truth;
    prior.position_m = -truth.position_m;
    input.prior = prior;
    const auto result = s->solve(input);
    QVERIFY2(result.isOk(), result.error().c_str());
    if (result->valid) {
      const Eigen::Matrix3d a = result->pose.rotation();
      for (const auto& led : uuv.leds) QVERIFY((result->pose.position_m + a * led.position_m).x() > 0.0);
      QVERIFY(test::angleError(result->pose, truth) < 1e-6);
    }
    return;
  } else {
    input.correspondences = test::project(camera_, uuv, truth, test::firstLeds(5));
    if (kind == "nan") input.correspondences[2].pixel.x() = std::numeric_limits<double>::quiet_NaN();
    if (kind == "unknown-led") input.correspondences[2].led_index = 7;
    if (kind == "duplicate-led") input.correspondences[2].led_index = 1;
    if (kind == "no-camera") input.camera = nullptr;
  }
  QVERIFY(!input.correspondences.empty());
  const auto result = s->solve(input);
  if (result.isOk()) {
    if (result->valid) qInfo("valid with rms %g px, pose %g %g %g", result->reprojection_rms_px, result->pose.position_m.x(),
                             result->pose.roll_rad, result->pose.yaw_rad);
    QVERIFY2(!result->valid, qPrintable(kind));
    QVERIFY(!result->message.empty());
    qInfo("%s", result->message.c_str());
  } else {
    QVERIFY(!result.error().empty());
    qInfo("%s", result.error().c_str());
  }
}

void TestPoseSolvers::fewerThanThreeLedsFallBackToHoming_data() {
  QTest::addColumn<QString>("id");
  QTest::addColumn<int>("leds");
  for (const char* id : {"watt-lsq", "opencv-pnp", "homing", "multi-camera"})
    for (int leds : {1, 2}) QTest::newRow(qPrintable(QString("%1 %2").arg(id).arg(leds))) << id << leds;
  QTest::newRow("homing 5") << "homing" << 5;
}

void TestPoseSolvers::fewerThanThreeLedsFallBackToHoming() {
  QFETCH(QString, id);
  QFETCH(int, leds);
  auto s = solver(id.toStdString());
  QVERIFY(s);
  const core::Pose truth = makePose(7.0, 8.0, -4.0, 0.0, 0.0, 180.0);
  core::SolverInput input;
  input.camera = &camera_;
  input.uuv = &uuv_;
  input.correspondences = test::project(camera_, uuv_, truth, test::firstLeds(leds));
  const auto result = s->solve(input);
  QVERIFY2(result.isOk(), result.error().c_str());
  QVERIFY(result->homing_only);
  QVERIFY(!result->valid);
  // The nose LED's direction, exactly.
  const Eigen::Vector3d nose = truth.toCamera(uuv_.leds[0].position_m);
  QVERIFY(std::abs(result->bearing_rad - std::atan2(nose.y(), nose.x())) < 1e-12);
  QVERIFY(std::abs(result->elevation_rad - std::asin(nose.z() / nose.norm())) < 1e-12);
  input.correspondences.clear();
  QVERIFY(!s->solve(input).isOk());
}

void TestPoseSolvers::multiCameraPluginSolvesARig() {
  auto s = solver("multi-camera", {}, true);
  QVERIFY(s);
  QVERIFY(s->solvesMultiCamera());
  const core::Pose truth = makePose(9.0, 2.0, -1.0, 3.0, 2.0, 185.0);
  // Two cameras 1 m apart across the docking axis, each seeing some of the LEDs.
  core::Pose port_mount, starboard_mount;
  port_mount.position_m = {0.0, -0.5, 0.0};
  starboard_mount.position_m = {0.0, 0.5, 0.0};
  core::MultiCameraSolverInput rig;
  rig.uuv = &uuv_;
  rig.cameras.push_back({"port", &camera_, port_mount,
                         test::project(camera_, uuv_, core::Pose::fromRotation(truth.rotation(), truth.position_m - port_mount.position_m), {0, 1, 2})});
  rig.cameras.push_back({"starboard", &camera_, starboard_mount,
                         test::project(camera_, uuv_, core::Pose::fromRotation(truth.rotation(), truth.position_m - starboard_mount.position_m), {3, 4})});
  const auto fused = s->solveMultiCamera(rig);
  QVERIFY2(fused, fused.isOk() ? "" : fused.error().c_str());
  QVERIFY2(fused->valid, fused->message.c_str());
  QCOMPARE(fused->n_leds, 5);
  QCOMPARE(fused->solver_id, std::string("multi-camera"));
  QVERIFY(test::positionError(fused->pose, truth) < 1e-9);
  QVERIFY(test::angleError(fused->pose, truth) < 1e-9);
  // A single camera through the ordinary interface: the pose watt-lsq gives.
  core::SolverInput one{&camera_, &uuv_, test::project(camera_, uuv_, truth, test::firstLeds(5)), std::nullopt};
  const auto alone = s->solve(one);
  const auto watt = solver("watt-lsq", {}, true)->solve(one);
  QVERIFY(alone && alone->valid && watt && watt->valid);
  QVERIFY(test::positionError(alone->pose, watt->pose) < 1e-9);
  QVERIFY(test::angleError(alone->pose, watt->pose) < 1e-9);
}

void TestPoseSolvers::singleCameraSolversRefuseARig() {
  for (const char* id : {"watt-lsq", "opencv-pnp", "homing"}) {
    auto s = solver(id);
    QVERIFY(s);
    QVERIFY(!s->solvesMultiCamera());
    core::MultiCameraSolverInput rig;
    rig.uuv = &uuv_;
    rig.cameras.push_back({"only", &camera_, core::Pose{}, test::project(camera_, uuv_, makePose(6, 0, 0, 0, 0, 180), test::firstLeds(5))});
    const auto refused = s->solveMultiCamera(rig);
    QVERIFY2(!refused, id);
    QVERIFY2(QString::fromStdString(refused.error()).contains("multi-camera solver"), refused.error().c_str());
  }
}

QTEST_GUILESS_MAIN(TestPoseSolvers)
#include "tst_pose_solvers.moc"
