// The multi-camera solver (Annex B): exact recovery from several cameras, agreement with the
// single-camera solver for one camera, the precision two cameras gain at 13 m, a covered
// camera, and degenerate input.
#include <QtTest>

#include <random>

#include "docksight/io/rig_file.hpp"
#include "docksight/pose/camera_rig.hpp"
#include "docksight/pose/multi_camera_lsq.hpp"
#include "docksight/pose/multi_camera_pose.hpp"
#include "docksight/pose/pose_observations.hpp"
#include "docksight/pose/watt_lsq_pose.hpp"
#include "pose_test_support.hpp"

using namespace docksight;
using docksight::test::makePose;

namespace {

// The plugin's defaults (metadata.json).
core::MultiCameraPoseOptions multiOptions(bool refine = true) {
  core::MultiCameraPoseOptions o;
  o.refine = refine;
  o.max_reprojection_rms_px = 4.0;
  o.ambiguity_ratio = 2.0;
  o.solver_id = "multi-camera";
  return o;
}

core::WattLsqPoseOptions wattOptions(bool refine = true) {
  core::WattLsqPoseOptions o;
  o.refine = refine;
  o.max_reprojection_rms_px = 4.0;
  o.ambiguity_ratio = 2.0;
  o.solver_id = "watt-lsq";
  return o;
}

core::CameraRig shippedRig() {
  auto rig = core::loadCameraRig(std::string(DOCKSIGHT_RESOURCE_DIR) + "/models/rig-2cam-1m.json");
  if (!rig) qFatal("%s", rig.error().c_str());
  return rig.value();
}

core::CameraRig pinholeRig() {
  core::CameraRig rig = shippedRig();
  for (auto& c : rig.cameras) c.camera = test::pinholeCamera();
  return rig;
}

// Each camera's sightings of `leds[c]` at the common-frame pose `truth`.
core::MultiCameraSolverInput observe(const core::CameraRig& rig, const core::UuvModel& uuv, const core::Pose& truth,
                                     const std::vector<std::vector<std::size_t>>& leds, double sigma_px = 0.2,
                                     std::mt19937_64* rng = nullptr) {
  core::MultiCameraSolverInput input;
  input.uuv = &uuv;
  for (std::size_t c = 0; c < rig.cameras.size(); ++c) {
    const core::RigCamera& camera = rig.cameras[c];
    core::CameraSightings s;
    s.camera_name = camera.name;
    s.camera = &camera.camera;
    s.mount = camera.mount;
    s.correspondences = test::project(camera.camera, uuv, core::poseInCamera(camera.mount, truth), leds[c], sigma_px, rng);
    if (s.correspondences.size() != leds[c].size()) qFatal("an LED does not project in camera %s", camera.name.c_str());
    input.cameras.push_back(std::move(s));
  }
  return input;
}

core::MultiCameraSolverInput onlyCamera(const core::MultiCameraSolverInput& all, std::size_t c) {
  core::MultiCameraSolverInput one = all;
  one.cameras = {all.cameras[c]};
  return one;
}

using LedLists = std::vector<std::vector<std::size_t>>;

// (xi, mu, nu, roll, pitch, yaw) of a - b, angles wrapped.
core::Vector6d poseDifference(const core::Pose& a, const core::Pose& b) {
  core::Vector6d d;
  d.head<3>() = a.position_m - b.position_m;
  d[3] = core::wrapAngle(a.roll_rad - b.roll_rad);
  d[4] = core::wrapAngle(a.pitch_rad - b.pitch_rad);
  d[5] = core::wrapAngle(a.yaw_rad - b.yaw_rad);
  return d;
}

}  // namespace

Q_DECLARE_METATYPE(LedLists)

class TestMultiCameraSolver final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void recoversNoiseFreePose_data();
  void recoversNoiseFreePose();
  void leastSquaresAloneIsExact();
  void oneCameraEqualsWattLsq_data();
  void oneCameraEqualsWattLsq();
  void oneCameraAnnexBIsAnnexA();
  void mountedCameraEqualsWattLsqInItsFrame();
  void twoCamerasBeatEitherAloneAt13m();
  void coveredCameraLeavesThePoseToTheOther();
  void priorIsUsedWhenItFits();
  void degenerateInputFails_data();
  void degenerateInputFails();
  void malformedInputIsAnError();

 private:
  core::UuvModel uuv_ = test::fiveLedUuv();
};

void TestMultiCameraSolver::recoversNoiseFreePose_data() {
  QTest::addColumn<bool>("flat_port");
  QTest::addColumn<LedLists>("leds");
  QTest::addColumn<double>("range_m");
  QTest::addColumn<double>("yaw_deg");
  const LedLists all{{0, 1, 2, 3, 4}, {0, 1, 2, 3, 4}};
  for (bool port : {false, true}) {
    const char* model = port ? "flat port" : "pinhole";
    QTest::addRow("%s 5+5 nose-on 5 m", model) << port << all << 5.0 << 180.0;
    QTest::addRow("%s 5+5 13 m yawed", model) << port << all << 13.0 << 200.0;
    QTest::addRow("%s 3+2 8 m", model) << port << LedLists{{0, 1, 2}, {3, 4}} << 8.0 << 170.0;
    QTest::addRow("%s 4+0 6 m", model) << port << LedLists{{0, 1, 2, 4}, {}} << 6.0 << 185.0;
    QTest::addRow("%s 2+1 7 m", model) << port << LedLists{{0, 1}, {2}} << 7.0 << 175.0;
    QTest::addRow("%s 1+1+1 shared nose 9 m", model) << port << LedLists{{0, 2}, {0, 4}} << 9.0 << 190.0;
  }
}

void TestMultiCameraSolver::recoversNoiseFreePose() {
  QFETCH(bool, flat_port);
  QFETCH(LedLists, leds);
  QFETCH(double, range_m);
  QFETCH(double, yaw_deg);
  const core::CameraRig rig = flat_port ? shippedRig() : pinholeRig();
  const core::Pose truth = makePose(range_m, 3.0, -2.0, 4.0, -3.0, yaw_deg);
  auto input = observe(rig, uuv_, truth, leds);
  std::size_t sightings = 0;
  for (const auto& l : leds) sightings += l.size();
  // Three sightings have several exact solutions: the tracker's prior picks one.
  if (sightings == 3) input.prior = makePose(range_m + 0.5, 5.0, 0.0, 0.0, 0.0, yaw_deg + 5.0);
  const auto solved = core::solveMultiCameraPose(input, multiOptions());
  QVERIFY2(solved, solved.isOk() ? "" : solved.error().c_str());
  QVERIFY2(solved->valid, solved->message.c_str());
  const double p = test::positionError(solved->pose, truth);
  const double a = test::angleError(solved->pose, truth);
  qInfo("position error %.3g m, angle error %.3g rad, %d sightings, %d iterations", p, a, solved->n_leds,
        solved->iterations);
  QVERIFY2(p < 1e-9, qPrintable(QString::number(p)));
  QVERIFY2(a < 1e-9, qPrintable(QString::number(a)));
  QVERIFY(solved->covariance.has_value());
}

void TestMultiCameraSolver::leastSquaresAloneIsExact() {
  // Without refinement, on pinhole cameras Annex B's equations are exact: S = 0 at the truth,
  // and the iteration (run to a tight tolerance) lands on it.
  const core::CameraRig rig = pinholeRig();
  const core::Pose truth = makePose(10.0, 4.0, 1.0, 2.0, 3.0, 190.0);
  const auto input = observe(rig, uuv_, truth, {{0, 1, 2, 3, 4}, {0, 1, 2, 3, 4}});
  core::MultiCameraPoseOptions options = multiOptions(false);
  options.lsq.step_tolerance_rad = 1e-12;
  const auto solved = core::solveMultiCameraPose(input, options);
  QVERIFY2(solved && solved->valid, solved ? solved->message.c_str() : solved.error().c_str());
  QVERIFY(test::positionError(solved->pose, truth) < 1e-9);
  QVERIFY(test::angleError(solved->pose, truth) < 1e-9);
  QVERIFY(solved->final_cost < 1e-20);
}

void TestMultiCameraSolver::oneCameraEqualsWattLsq_data() {
  QTest::addColumn<int>("leds");
  QTest::addColumn<bool>("refine");
  QTest::addColumn<bool>("with_prior");
  for (int n : {3, 4, 5}) {
    for (bool refine : {false, true}) {
      for (bool prior : {false, true})
        QTest::addRow("%d LEDs%s%s", n, refine ? " refined" : "", prior ? " prior" : "") << n << refine << prior;
    }
  }
}

void TestMultiCameraSolver::oneCameraEqualsWattLsq() {
  QFETCH(int, leds);
  QFETCH(bool, refine);
  QFETCH(bool, with_prior);
  const core::CameraModel camera = test::flatPortCamera();
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const core::Pose truth = makePose(4.0 + 5.0 * (u(rng) + 1.0), 5.0 * u(rng), 3.0 * u(rng), 8.0 * u(rng),
                                      8.0 * u(rng), 180.0 + 40.0 * u(rng));
    core::SolverInput single;
    single.camera = &camera;
    single.uuv = &uuv_;
    single.correspondences = test::project(camera, uuv_, truth, test::firstLeds(static_cast<std::size_t>(leds)), 0.2, &rng);
    if (with_prior) single.prior = makePose(truth.range_m() + 0.3, 5.0, 0.0, 0.0, 0.0, 185.0);
    core::MultiCameraSolverInput rig;
    rig.uuv = &uuv_;
    rig.prior = single.prior;
    rig.cameras.push_back({"alone", &camera, core::Pose{}, single.correspondences});
    const auto a = core::solveWattLsqPose(single, wattOptions(refine));
    const auto b = core::solveMultiCameraPose(rig, multiOptions(refine));
    QVERIFY(a && b);
    QCOMPARE(b->valid, a->valid);
    QCOMPARE(b->ambiguous, a->ambiguous);
    if (!a->valid) continue;
    // Equal to rounding: the two build the same cost from differently ordered arithmetic, and
    // a maximum-likelihood pose is only defined to within rounding of the flat chi-square, so
    // "equal" is a millionth of the solution's own standard deviation in every component.
    const core::Matrix6d& covariance = *a->covariance;
    const core::Vector6d difference = poseDifference(a->pose, b->pose);
    for (int k = 0; k < 6; ++k) {
      const double sigma = std::sqrt(covariance(k, k));
      QVERIFY2(std::abs(difference[k]) <= 1e-6 * sigma,
               qPrintable(QString("trial %1, component %2: %3 (sigma %4)").arg(trial).arg(k).arg(difference[k]).arg(sigma)));
    }
    QVERIFY(std::abs(a->final_cost - b->final_cost) <= 1e-6 * a->final_cost + 1e-18);
    QVERIFY((covariance - *b->covariance).norm() <= 1e-6 * covariance.norm());
  }
}

void TestMultiCameraSolver::oneCameraAnnexBIsAnnexA() {
  // One camera at the origin: Annex B's cost and position map are Annex A's (to rounding).
  const core::CameraModel camera = test::pinholeCamera();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const core::Pose truth = makePose(3.0 + 10.0 * (u(rng) + 1.0) / 2.0, 5.0 * u(rng), 3.0 * u(rng), 8.0 * u(rng),
                                      8.0 * u(rng), 180.0 + 60.0 * u(rng));
    const std::size_t n = 3 + static_cast<std::size_t>(trial % 3);
    core::SolverInput single{&camera, &uuv_, test::project(camera, uuv_, truth, test::firstLeds(n), 0.5, &rng), std::nullopt};
    const core::PoseObservations obs = core::preparePoseObservations(single).value();
    core::WattLsqSolver annex_a;
    QVERIFY(annex_a.setObservations(obs.normalised, obs.body_m).isOk());
    const core::RigView view = core::viewAtOrigin(camera, obs);
    core::MultiCameraLsq annex_b;
    QVERIFY(annex_b.setObservations({&view, 1}).isOk());
    QCOMPARE(annex_b.groupCount(), annex_a.groupCount());
    const double scale = annex_a.normalMatrix().norm();
    QVERIFY2((annex_b.cost().quadratic - annex_a.normalMatrix()).norm() <= 1e-12 * scale,
             qPrintable(QString::number((annex_b.cost().quadratic - annex_a.normalMatrix()).norm() / scale)));
    QCOMPARE(annex_b.cost().linear.norm(), 0.0);
    QCOMPARE(annex_b.cost().constant, 0.0);
    for (const Eigen::Vector3d& chi : {Eigen::Vector3d(0.1, -0.2, 3.0), Eigen::Vector3d(truth.roll_rad, truth.pitch_rad, truth.yaw_rad)})
      QVERIFY((annex_b.position(chi) - annex_a.position(chi)).norm() <= 1e-12 * annex_a.position(chi).norm());
  }
}

void TestMultiCameraSolver::mountedCameraEqualsWattLsqInItsFrame() {
  // One camera mounted off the origin: the solution is the single-camera one carried into the
  // common frame (the refinement's maximum is frame-independent).
  const core::CameraRig rig = shippedRig();
  const core::RigCamera& starboard = rig.cameras[1];
  std::mt19937_64 rng(7);
  const core::Pose truth = makePose(9.0, 2.0, 1.0, 3.0, -2.0, 175.0);
  const auto input = observe(rig, uuv_, truth, {{}, {0, 1, 2, 3, 4}}, 0.2, &rng);
  const auto fused = core::solveMultiCameraPose(onlyCamera(input, 1), multiOptions());
  core::SolverInput single;
  single.camera = &starboard.camera;
  single.uuv = &uuv_;
  single.correspondences = input.cameras[1].correspondences;
  const auto alone = core::solveWattLsqPose(single, wattOptions());
  QVERIFY(fused && fused->valid && alone && alone->valid);
  const core::Pose carried = core::poseInCommon(starboard.mount, alone->pose);
  QVERIFY2(test::positionError(carried, fused->pose) < 1e-9, qPrintable(QString::number(test::positionError(carried, fused->pose))));
  QVERIFY(test::angleError(carried, fused->pose) < 1e-9);
}

void TestMultiCameraSolver::twoCamerasBeatEitherAloneAt13m() {
  // Monte Carlo: 0.2 px noise, the shipped rig (1 m baseline), the UUV nose-on at 13 m on the
  // docking axis with small attitude changes. Range is measured from the common origin.
  const core::CameraRig rig = shippedRig();
  std::mt19937_64 rng(2018);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  constexpr int kTrials = 400;
  std::array<std::vector<double>, 3> range_error;  // port alone, starboard alone, both
  for (int trial = 0; trial < kTrials; ++trial) {
    core::Pose truth = makePose(13.0, 0.5 * u(rng), 0.5 * u(rng), 3.0 * u(rng), 3.0 * u(rng), 180.0 + 5.0 * u(rng));
    const auto input = observe(rig, uuv_, truth, {{0, 1, 2, 3, 4}, {0, 1, 2, 3, 4}}, 0.2, &rng);
    const std::array<core::MultiCameraSolverInput, 3> cases{onlyCamera(input, 0), onlyCamera(input, 1), input};
    for (std::size_t k = 0; k < 3; ++k) {
      const auto solved = core::solveMultiCameraPose(cases[k], multiOptions());
      QVERIFY2(solved && solved->valid, solved ? solved->message.c_str() : solved.error().c_str());
      range_error[k].push_back(solved->pose.range_m() - truth.range_m());
    }
  }
  std::array<double, 3> std_m{};
  for (std::size_t k = 0; k < 3; ++k) {
    double mean = 0.0;
    for (double e : range_error[k]) mean += e;
    mean /= kTrials;
    double ss = 0.0;
    for (double e : range_error[k]) ss += (e - mean) * (e - mean);
    std_m[k] = std::sqrt(ss / (kTrials - 1));
  }
  qInfo("range error std at 13 m, 0.2 px, %d trials: port alone %.4f m, starboard alone %.4f m, both %.4f m", kTrials,
        std_m[0], std_m[1], std_m[2]);
  QVERIFY(std_m[2] < std_m[0]);
  QVERIFY(std_m[2] < std_m[1]);
}

void TestMultiCameraSolver::coveredCameraLeavesThePoseToTheOther() {
  const core::CameraRig rig = shippedRig();
  std::mt19937_64 rng(3);
  const core::Pose truth = makePose(11.0, 1.0, -1.0, 2.0, 1.0, 182.0);
  auto input = observe(rig, uuv_, truth, {{0, 1, 2, 3, 4}, {0, 1, 2, 3, 4}}, 0.2, &rng);
  const auto both = core::solveMultiCameraPose(input, multiOptions());
  QVERIFY(both && both->valid);
  input.prior = both->pose;
  for (std::size_t covered = 0; covered < 2; ++covered) {
    core::MultiCameraSolverInput one = input;
    one.cameras[covered].correspondences.clear();  // the camera sees nothing
    const auto solved = core::solveMultiCameraPose(one, multiOptions());
    QVERIFY2(solved, solved.isOk() ? "" : solved.error().c_str());
    QVERIFY2(solved->valid, solved->message.c_str());
    QCOMPARE(solved->n_leds, 5);
    QVERIFY(test::positionError(solved->pose, truth) < 0.5);
    QVERIFY(test::angleError(solved->pose, truth) < 0.05);
  }
}

void TestMultiCameraSolver::priorIsUsedWhenItFits() {
  const core::CameraRig rig = shippedRig();
  const core::Pose truth = makePose(7.0, 2.0, 1.0, 1.0, 2.0, 178.0);
  auto input = observe(rig, uuv_, truth, {{0, 1, 2, 3, 4}, {0, 1, 2, 3, 4}});
  const auto cold = core::solveMultiCameraPose(input, multiOptions(false));
  input.prior = makePose(7.2, 2.5, 0.5, 0.0, 0.0, 185.0);
  const auto warm = core::solveMultiCameraPose(input, multiOptions(false));
  QVERIFY(cold && cold->valid && warm && warm->valid);
  QVERIFY(test::positionError(cold->pose, warm->pose) < 1e-6);
}

void TestMultiCameraSolver::degenerateInputFails_data() {
  QTest::addColumn<LedLists>("leds");
  QTest::addColumn<bool>("collinear_model");
  QTest::addColumn<QString>("expected");
  QTest::newRow("no sighting") << LedLists{{}, {}} << false << "0 LED sightings";
  QTest::newRow("one in each camera") << LedLists{{0}, {1}} << false << "2 LED sightings";
  QTest::newRow("two LEDs seen by both") << LedLists{{0, 1}, {0, 1}} << false << "only 2 different LEDs";
  QTest::newRow("collinear LEDs") << LedLists{{0, 1, 2}, {0, 1, 2}} << true << "collinear";
}

void TestMultiCameraSolver::degenerateInputFails() {
  QFETCH(LedLists, leds);
  QFETCH(bool, collinear_model);
  QFETCH(QString, expected);
  core::UuvModel uuv = uuv_;
  if (collinear_model) {
    uuv.leds[1].position_m = {0.0, 0.0, 0.0};
    uuv.leds[2].position_m = {-0.6, 0.0, 0.0};
  }
  const core::CameraRig rig = shippedRig();
  const auto input = observe(rig, uuv, makePose(8.0, 0.0, 0.0, 0.0, 0.0, 180.0), leds);
  const auto solved = core::solveMultiCameraPose(input, multiOptions());
  QVERIFY2(solved, solved.isOk() ? "" : solved.error().c_str());
  QVERIFY(!solved->valid);
  QVERIFY2(QString::fromStdString(solved->message).contains(expected), solved->message.c_str());
}

void TestMultiCameraSolver::malformedInputIsAnError() {
  const core::CameraRig rig = shippedRig();
  const auto good = observe(rig, uuv_, makePose(8.0, 0.0, 0.0, 0.0, 0.0, 180.0), {{0, 1, 2}, {3, 4}});
  const auto expectError = [](const core::MultiCameraSolverInput& input, const char* fragment) {
    const auto solved = core::solveMultiCameraPose(input, multiOptions());
    QVERIFY2(!solved, fragment);
    QVERIFY2(QString::fromStdString(solved.error()).contains(fragment), solved.error().c_str());
  };
  core::MultiCameraSolverInput no_uuv = good;
  no_uuv.uuv = nullptr;
  expectError(no_uuv, "no UUV model");
  core::MultiCameraSolverInput no_cameras = good;
  no_cameras.cameras.clear();
  expectError(no_cameras, "no camera");
  core::MultiCameraSolverInput no_model = good;
  no_model.cameras[1].camera = nullptr;
  expectError(no_model, "camera 'starboard'");
  core::MultiCameraSolverInput unknown_led = good;
  unknown_led.cameras[0].correspondences[0].led_index = 9;
  expectError(unknown_led, "camera 'port'");
  core::MultiCameraSolverInput nan_pixel = good;
  nan_pixel.cameras[1].correspondences[0].pixel.x() = std::numeric_limits<double>::quiet_NaN();
  expectError(nan_pixel, "not finite");
  core::MultiCameraSolverInput nan_mount = good;
  nan_mount.cameras[0].mount.yaw_rad = std::numeric_limits<double>::infinity();
  expectError(nan_mount, "mount pose is not finite");
}

QTEST_GUILESS_MAIN(TestMultiCameraSolver)
#include "tst_multi_camera_solver.moc"
