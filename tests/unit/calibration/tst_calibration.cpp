// The calibration fit on exact synthetic observations: a true world that differs from the
// believed models (focal 1 % off, principal point 5 px off, LEDs 5 mm off), seen at barge-like
// poses with pixel noise. The fit must recover the truth, state uncertainties the errors agree
// with, reject what is wrong and refuse what it cannot fit.
#include <QtTest>

#include <cmath>
#include <random>

#include "../pose/pose_test_support.hpp"
#include "docksight/calibration/calibration.hpp"
#include "docksight/calibration/least_squares.hpp"

using namespace docksight;
using docksight::test::makePose;

namespace {

constexpr double kNoise_px = 0.3;

struct World {
  core::CameraModel true_camera;
  core::UuvModel true_uuv;
  core::CameraModel believed_camera;
  core::UuvModel believed_uuv;
};

World barge() {
  World world;
  world.believed_camera = test::pinholeCamera();
  world.believed_uuv = test::fiveLedUuv();
  world.true_camera = world.believed_camera;
  world.true_camera.fx_px = world.true_camera.fy_px = 956.0 * 1.01;
  world.true_camera.p0_px += 5.0;
  world.true_camera.q0_px -= 4.0;
  world.true_uuv = world.believed_uuv;
  const double offsets_m[5][3] = {{0.005, 0.0, -0.003}, {-0.004, 0.003, 0.005}, {0.0, -0.005, 0.004},
                                  {0.005, 0.004, 0.0}, {-0.003, -0.004, -0.005}};
  for (std::size_t l = 0; l < 5; ++l)
    world.true_uuv.leds[l].position_m += Eigen::Vector3d(offsets_m[l][0], offsets_m[l][1], offsets_m[l][2]);
  return world;
}

// Barge-like poses: ranges 2..13 m, bearings across the field, two heights, yaw 0..75 deg off
// nose-on, a roll offset; detections are the true projections with Gaussian noise, plus a
// stray light far from every LED.
std::vector<core::CalibrationFrame> observe(const World& world, std::uint64_t seed, int frames_per_pose = 1) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, kNoise_px);
  std::vector<core::CalibrationFrame> frames;
  for (double range : {2.0, 5.0, 8.0, 11.0, 13.0})
    for (double bearing : {-12.0, 0.0, 12.0})
      for (double elevation : {0.0, -6.0})
        for (double yaw_off : {0.0, 30.0, 60.0, 75.0})
          for (int repeat = 0; repeat < frames_per_pose; ++repeat) {
            core::CalibrationFrame frame;
            frame.frame = frames.size();
            frame.truth_pose = makePose(range, bearing, elevation, 5.4, 0.0, 180.0 + bearing + yaw_off);
            for (const auto& led : world.true_uuv.leds) {
              const auto pixel = world.true_camera.project(frame.truth_pose.toCamera(led.position_m));
              const bool visible = pixel && world.true_camera.contains(*pixel);
              frame.led_visible.push_back(visible);
              if (visible) frame.detections_px.push_back(*pixel + Eigen::Vector2d(noise(rng), noise(rng)));
            }
            frame.detections_px.emplace_back(30.0, 30.0);
            frames.push_back(frame);
          }
  return frames;
}

core::CalibrationOptions options(bool leds) {
  core::CalibrationOptions options;
  options.selection.leds = leds;
  return options;
}

}  // namespace

class TestCalibration final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void levenbergMarquardtFitsACurve();
  void selectionNames_data();
  void selectionNames();
  void associationSkipsAmbiguousLeds();
  void recoversCameraAndLeds();
  void uncertaintiesMatchTheErrors();
  void recoversDistortion();
  void outliersAreRejected();
  void refusesWhatItCannotFit();
  void uncertaintyGoesIntoTheModels();
};

// y = a exp(b t): the solver finds a and b from exact samples, from a start far off.
void TestCalibration::levenbergMarquardtFitsACurve() {
  const auto function = [](const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd* j) {
    r.resize(20);
    if (j) j->resize(20, 2);
    for (int i = 0; i < 20; ++i) {
      const double t = 0.1 * i;
      const double model = x[0] * std::exp(x[1] * t);
      r[i] = model - 2.0 * std::exp(-1.5 * t);
      if (j) {
        (*j)(i, 0) = std::exp(x[1] * t);
        (*j)(i, 1) = x[0] * t * std::exp(x[1] * t);
      }
    }
    return true;
  };
  const auto solution = core::solveLevenbergMarquardt(function, Eigen::Vector2d(10.0, 1.0));
  QVERIFY2(solution, solution.isOk() ? "" : solution.error().c_str());
  QVERIFY(solution->converged);
  QVERIFY(std::abs(solution->x[0] - 2.0) < 1e-8);
  QVERIFY(std::abs(solution->x[1] + 1.5) < 1e-8);
}

void TestCalibration::selectionNames_data() {
  QTest::addColumn<QString>("names");
  QTest::addColumn<bool>("leds");
  QTest::addColumn<QString>("expected");  // empty: accepted
  QTest::newRow("default") << "focal,principal_point" << false << "";
  QTest::newRow("all") << "focal,principal_point,distortion,port" << true << "";
  QTest::newRow("leds only") << "" << true << "";
  QTest::newRow("unknown") << "focal,skew" << false << "unknown name 'skew' (known: focal, principal_point, distortion, port)";
  QTest::newRow("twice") << "focal,focal" << false << "'focal' is named twice";
  QTest::newRow("empty name") << "focal,,port" << false << "an empty name";
  QTest::newRow("trailing comma") << "focal," << false << "an empty name";
  QTest::newRow("nothing") << "" << false << "names nothing to fit";
}

void TestCalibration::selectionNames() {
  QFETCH(QString, names);
  QFETCH(bool, leds);
  QFETCH(QString, expected);
  const auto selection = core::calibrationSelectionFrom(names.toStdString(), leds);
  if (expected.isEmpty()) {
    QVERIFY2(selection, selection.isOk() ? "" : selection.error().c_str());
    QCOMPARE(selection->leds, leds);
    QCOMPARE(selection->focal, names.contains("focal"));
    QCOMPARE(selection->port, names.contains("port"));
  } else {
    QVERIFY(!selection);
    QVERIFY2(QString::fromStdString(selection.error()).contains(expected), selection.error().c_str());
  }
}

// Two lights inside one LED's gate: that LED is left out, the others are paired.
void TestCalibration::associationSkipsAmbiguousLeds() {
  const World world = barge();
  std::vector<core::CalibrationFrame> frames = observe(world, 1);
  frames.resize(1);
  const std::size_t visible = static_cast<std::size_t>(std::count(frames[0].led_visible.begin(), frames[0].led_visible.end(), true));
  const auto clean = core::associateLeds(frames, world.believed_camera, world.believed_uuv, 12.0);
  QCOMPARE(clean.counts.visible, visible);
  QCOMPARE(clean.counts.associated, visible);
  QCOMPARE(clean.observations.size(), visible);
  frames[0].detections_px.push_back(frames[0].detections_px[0] + Eigen::Vector2d(2.0, 1.0));
  const auto doubled = core::associateLeds(frames, world.believed_camera, world.believed_uuv, 12.0);
  QCOMPARE(doubled.counts.ambiguous, std::size_t{1});
  QCOMPARE(doubled.counts.associated, visible - 1);
  for (const auto& o : doubled.observations) QVERIFY(o.led_index != 0);
  // A gate too small for the model error pairs nothing.
  const auto tight = core::associateLeds(frames, world.believed_camera, world.believed_uuv, 0.01);
  QCOMPARE(tight.counts.associated, std::size_t{0});
  QCOMPARE(tight.counts.no_detection, visible);
}

void TestCalibration::recoversCameraAndLeds() {
  const World world = barge();
  const auto frames = observe(world, 2);
  const auto result = core::calibrate(frames, world.believed_camera, world.believed_uuv, options(true));
  QVERIFY2(result, result.isOk() ? "" : result.error().c_str());
  const core::CalibrationFit& fit = result->fit;
  QVERIFY(fit.converged);
  QCOMPARE(fit.parameters.size(), Eigen::Index{3 + 15});
  // The calibration constant within 0.2 % (it is far better), fy following fx.
  QVERIFY2(std::abs(fit.camera.fx_px / world.true_camera.fx_px - 1.0) < 0.002, qPrintable(QString::number(fit.camera.fx_px)));
  QCOMPARE(fit.camera.fy_px, fit.camera.fx_px);
  QVERIFY(std::abs(fit.camera.p0_px - world.true_camera.p0_px) < 1.0);
  QVERIFY(std::abs(fit.camera.q0_px - world.true_camera.q0_px) < 1.0);
  for (std::size_t l = 0; l < world.true_uuv.leds.size(); ++l) {
    const double error_m = (fit.uuv.leds[l].position_m - world.true_uuv.leds[l].position_m).norm();
    QVERIFY2(error_m < 0.002, qPrintable(QString("%1 off by %2 mm").arg(world.true_uuv.leds[l].id.c_str()).arg(error_m * 1e3)));
  }
  // The residuals fall to the pixel noise.
  QVERIFY(result->believed.overall.rms_px > 3.0);
  QVERIFY2(std::abs(result->fitted.overall.rms_px / (std::sqrt(2.0) * kNoise_px) - 1.0) < 0.15,
           qPrintable(QString::number(result->fitted.overall.rms_px)));
  QVERIFY(std::abs(fit.residual_sigma_px / kNoise_px - 1.0) < 0.15);
  QCOMPARE(result->fitted.by_range.size(), std::size_t{5});
  QCOMPARE(result->fitted.by_led.size(), std::size_t{5});
}

// Errors in units of the stated sigmas: over 50 worlds of noise, the normalised errors of the
// calibration constant and principal point are standard normal (within sampling spread).
void TestCalibration::uncertaintiesMatchTheErrors() {
  const World world = barge();
  double sum_squares = 0.0;
  int count = 0;
  for (std::uint64_t seed = 10; seed < 40; ++seed) {
    const auto result = core::calibrate(observe(world, seed), world.believed_camera, world.believed_uuv, options(false));
    QVERIFY2(result, result.isOk() ? "" : result.error().c_str());
    const Eigen::Vector3d truth(world.true_camera.fx_px, world.true_camera.p0_px, world.true_camera.q0_px);
    for (int i = 0; i < 3; ++i) {
      const double z = (result->fit.values[i] - truth[i]) / result->fit.sigmas[i];
      QVERIFY2(std::abs(z) < 4.0, qPrintable(QString("seed %1 parameter %2: %3 sigma").arg(seed).arg(i).arg(z)));
      sum_squares += z * z;
      ++count;
    }
  }
  // Mean of z^2 is 1; over 90 samples its spread is about 0.15.
  const double mean_square = sum_squares / count;
  QVERIFY2(mean_square > 0.6 && mean_square < 1.5, qPrintable(QString::number(mean_square)));
}

void TestCalibration::recoversDistortion() {
  World world = barge();
  world.true_camera.distortion = core::BrownDistortion{{0.05, -0.1, 0.0, 0.0, 0.0}};
  core::CalibrationOptions with_distortion = options(false);
  with_distortion.selection.distortion = true;
  const auto result = core::calibrate(observe(world, 3, 2), world.believed_camera, world.believed_uuv, with_distortion);
  QVERIFY2(result, result.isOk() ? "" : result.error().c_str());
  QVERIFY(result->fit.camera.distortion);
  const double k1 = result->fit.camera.distortion->k[0];
  QVERIFY2(std::abs(k1 - 0.05) < 4.0 * result->fit.sigmas[3] && result->fit.sigmas[3] < 0.02,
           qPrintable(QString("k1 %1 +- %2").arg(k1).arg(result->fit.sigmas[3])));
  QVERIFY(std::abs(result->fit.camera.fx_px / world.true_camera.fx_px - 1.0) < 0.002);
}

// Lights displaced by 6 px inside the gate (a reflection taken for the LED) are rejected and do
// not pull the fit.
void TestCalibration::outliersAreRejected() {
  const World world = barge();
  auto frames = observe(world, 4);
  std::size_t displaced = 0;
  for (std::size_t f = 0; f < frames.size(); f += 7) {
    if (frames[f].detections_px.size() < 2) continue;  // only the stray light
    frames[f].detections_px[0] += Eigen::Vector2d(6.0, -3.0);
    ++displaced;
  }
  const auto result = core::calibrate(frames, world.believed_camera, world.believed_uuv, options(true));
  QVERIFY2(result, result.isOk() ? "" : result.error().c_str());
  // Each displaced light is rejected, or not paired at all (at long range a displaced light can
  // fall into a neighbour's gate, which makes it ambiguous): none is kept.
  QVERIFY2(result->fit.rejected + 2 >= displaced && result->fit.rejected < displaced + 10,
           qPrintable(QString("%1 rejected of %2").arg(result->fit.rejected).arg(displaced)));
  QCOMPARE(result->fitted.overall.count + result->fit.rejected, result->association.observations.size());
  QVERIFY2(result->fitted.overall.max_px < 8.0 * kNoise_px, qPrintable(QString::number(result->fitted.overall.max_px)));
  QVERIFY(std::abs(result->fit.camera.fx_px / world.true_camera.fx_px - 1.0) < 0.002);
  QVERIFY(std::abs(result->fit.residual_sigma_px / kNoise_px - 1.0) < 0.2);
}

void TestCalibration::refusesWhatItCannotFit() {
  const World world = barge();
  // No frames.
  auto none = core::calibrate({}, world.believed_camera, world.believed_uuv, options(false));
  QVERIFY(!none);
  QVERIFY2(QString::fromStdString(none.error()).contains("no frames"), none.error().c_str());
  // Frames without detections.
  auto frames = observe(world, 5);
  auto empty = frames;
  for (auto& frame : empty) frame.detections_px.clear();
  auto nothing = core::calibrate(empty, world.believed_camera, world.believed_uuv, options(false));
  QVERIFY(!nothing);
  QVERIFY2(QString::fromStdString(nothing.error()).contains("no detection lies within"), nothing.error().c_str());
  // One LED in one frame: two residuals for three parameters.
  std::vector<core::CalibrationFrame> one{frames[0]};
  one[0].led_visible.assign(one[0].led_visible.size(), false);
  one[0].led_visible[0] = true;
  auto few = core::calibrate(one, world.believed_camera, world.believed_uuv, options(false));
  QVERIFY(!few);
  QVERIFY2(QString::fromStdString(few.error()).contains("cannot determine 3 parameters"), few.error().c_str());
  // The port of a camera without one.
  core::CalibrationOptions port = options(false);
  port.selection.port = true;
  auto no_port = core::calibrate(frames, world.believed_camera, world.believed_uuv, port);
  QVERIFY(!no_port);
  QVERIFY2(QString::fromStdString(no_port.error()).contains("no flat port"), no_port.error().c_str());
  // Nose-on frames at one range cannot tell focal from LED spread along with everything else: a
  // single pose is degenerate for focal + principal point + LEDs.
  std::vector<core::CalibrationFrame> single(20, frames[0]);
  auto degenerate = core::calibrate(single, world.believed_camera, world.believed_uuv, options(true));
  QVERIFY(!degenerate);
  QVERIFY2(QString::fromStdString(degenerate.error()).contains("cannot be told apart"), degenerate.error().c_str());
}

// The fitted parameters' deviations reach camera.uncertainty and position_sigma_m; what was not
// fitted stays unknown.
void TestCalibration::uncertaintyGoesIntoTheModels() {
  const World world = barge();
  const auto result = core::calibrate(observe(world, 6), world.believed_camera, world.believed_uuv, options(true));
  QVERIFY2(result, result.isOk() ? "" : result.error().c_str());
  const core::CameraModel& camera = result->fit.camera;
  QVERIFY(camera.uncertainty);
  QCOMPARE(*camera.uncertainty->fx_px, result->fit.sigmas[0]);
  QCOMPARE(*camera.uncertainty->fy_px, result->fit.sigmas[0]);
  QCOMPARE(*camera.uncertainty->p0_px, result->fit.sigmas[1]);
  QVERIFY(!camera.uncertainty->distortion_k[0]);
  QVERIFY(!camera.uncertainty->port_distance_m);
  QVERIFY(camera.uncertainty->intrinsics_covariance_px2);
  const Eigen::Matrix4d& covariance = *camera.uncertainty->intrinsics_covariance_px2;
  QVERIFY(std::abs(covariance(0, 1) - covariance(0, 0)) < 1e-12 * covariance(0, 0));  // fx, fy fully correlated
  QVERIFY(!camera.validate());
  for (const auto& led : result->fit.uuv.leds) {
    QVERIFY(led.position_sigma_m);
    QVERIFY(led.position_sigma_m->maxCoeff() > 0.0 && led.position_sigma_m->maxCoeff() < 0.002);
  }
}

QTEST_GUILESS_MAIN(TestCalibration)
#include "tst_calibration.moc"
