// modelPoseCovariance: what a stated camera and LED uncertainty adds to the pose covariance,
// checked against the spread of refined poses when the true model is drawn from the stated one
// (noise-free pixels, so all error is model error).
#include <QtTest>

#include <random>

#include <Eigen/Eigenvalues>

#include "docksight/pose/model_uncertainty.hpp"
#include "docksight/pose/pose_observations.hpp"
#include "docksight/pose/pose_refinement.hpp"
#include "pose_test_support.hpp"

using namespace docksight;
using docksight::test::fiveLedUuv;
using docksight::test::makePose;

namespace {

std::vector<core::Correspondence> seenThrough(const core::CameraModel& camera, const core::UuvModel& uuv,
                                              const core::Pose& pose, double sigma_px) {
  std::vector<core::Correspondence> seen;
  for (std::size_t i = 0; i < uuv.leds.size(); ++i) {
    const auto pixel = camera.project(pose.position_m + pose.rotation() * uuv.leds[i].position_m);
    if (!pixel) continue;
    core::Correspondence c;
    c.led_index = i;
    c.pixel = *pixel;
    c.sigma_px = sigma_px;
    seen.push_back(c);
  }
  return seen;
}

core::Vector6d poseError(const core::Pose& estimate, const core::Pose& truth) {
  core::Vector6d e;
  e.head<3>() = estimate.position_m - truth.position_m;
  e[3] = core::wrapAngle(estimate.roll_rad - truth.roll_rad);
  e[4] = core::wrapAngle(estimate.pitch_rad - truth.pitch_rad);
  e[5] = core::wrapAngle(estimate.yaw_rad - truth.yaw_rad);
  return e;
}

}  // namespace

class TestModelUncertainty final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void nothingStatedAddsNothing() {
    const auto camera = test::pinholeCamera();
    const auto uuv = fiveLedUuv();
    QVERIFY(!core::hasModelUncertainty(camera, uuv));
    const auto pose = makePose(8.0, 3.0, -1.0, 5.4, 0.0, 180.0);
    auto covariance = core::modelPoseCovariance(camera, uuv, seenThrough(camera, uuv, pose, 0.2), pose);
    QVERIFY2(covariance.isOk(), covariance.error().c_str());
    QCOMPARE(covariance->norm(), 0.0);
  }

  // Draw true models from the stated uncertainty, image the UUV through each without pixel
  // noise, refine with the believed model: the spread of the poses is the model covariance.
  void statedUncertaintyPredictsThePoseSpread_data() {
    QTest::addColumn<bool>("flat_port");
    QTest::addColumn<bool>("camera_uncertain");
    QTest::addColumn<bool>("leds_uncertain");
    QTest::newRow("pinhole, camera") << false << true << false;
    QTest::newRow("pinhole, LEDs") << false << false << true;
    QTest::newRow("flat port, camera and LEDs") << true << true << true;
  }
  void statedUncertaintyPredictsThePoseSpread() {
    QFETCH(bool, flat_port);
    QFETCH(bool, camera_uncertain);
    QFETCH(bool, leds_uncertain);
    core::CameraModel believed = flat_port ? test::flatPortCamera() : test::pinholeCamera();
    core::UuvModel uuv = fiveLedUuv();
    core::CameraUncertainty u;
    if (camera_uncertain) {
      u.fx_px = u.fy_px = 4.0;  // one calibration constant: fx and fy move together
      u.p0_px = 3.0;
      u.q0_px = 2.0;
      Eigen::Matrix4d c = Eigen::Matrix4d::Zero();
      c(0, 0) = c(1, 1) = c(0, 1) = c(1, 0) = 16.0;
      c(2, 2) = 9.0;
      c(3, 3) = 4.0;
      u.intrinsics_covariance_px2 = c;
      if (flat_port) u.port_distance_m = 0.003;
      believed.uncertainty = u;
    }
    const Eigen::Vector3d led_sigma_m(0.004, 0.003, 0.003);
    if (leds_uncertain)
      for (auto& led : uuv.leds) led.position_sigma_m = led_sigma_m;
    QVERIFY(core::hasModelUncertainty(believed, uuv));
    const auto pose = makePose(9.0, 4.0, -2.0, 5.4, 3.0, 160.0);
    const double sigma_px = 0.3;
    auto predicted = core::modelPoseCovariance(believed, uuv, seenThrough(believed, uuv, pose, sigma_px), pose);
    QVERIFY2(predicted.isOk(), predicted.error().c_str());

    std::mt19937_64 random(5);
    std::normal_distribution<double> normal;
    const int draws = 1500;
    core::Matrix6d spread = core::Matrix6d::Zero();
    for (int d = 0; d < draws; ++d) {
      core::CameraModel truth_camera = believed;
      truth_camera.uncertainty.reset();
      if (camera_uncertain) {
        const double focal = 4.0 * normal(random);
        truth_camera.fx_px += focal;
        truth_camera.fy_px += focal;
        truth_camera.p0_px += 3.0 * normal(random);
        truth_camera.q0_px += 2.0 * normal(random);
        if (flat_port) truth_camera.refraction->port_distance_m += 0.003 * normal(random);
      }
      core::UuvModel truth_uuv = uuv;
      if (leds_uncertain)
        for (auto& led : truth_uuv.leds)
          for (int k = 0; k < 3; ++k) led.position_m[k] += led_sigma_m[k] * normal(random);
      // What the camera sees of the true world, solved with the believed model.
      core::SolverInput input;
      input.camera = &believed;
      input.uuv = &uuv;
      input.correspondences = seenThrough(truth_camera, truth_uuv, pose, sigma_px);
      QCOMPARE(input.correspondences.size(), uuv.leds.size());
      auto observations = core::preparePoseObservations(input);
      QVERIFY2(observations.isOk(), observations.error().c_str());
      const auto refined = core::refinePose(believed, observations.value(), pose);
      QVERIFY(refined.converged);
      const core::Vector6d e = poseError(refined.pose, pose);
      spread += e * e.transpose() / draws;
    }
    // Same covariance to sampling error and second-order terms: compare along the predicted
    // covariance's own axes (whitened, the spread should be the identity).
    Eigen::SelfAdjointEigenSolver<core::Matrix6d> eig(predicted.value());
    for (int k = 0; k < 6; ++k) {
      const double lambda = eig.eigenvalues()[k];
      if (lambda < 1e-6 * eig.eigenvalues()[5]) continue;  // a direction the model hardly moves
      const core::Vector6d axis = eig.eigenvectors().col(k);
      const double ratio = axis.dot(spread * axis) / lambda;
      QVERIFY2(ratio > 0.85 && ratio < 1.15, qPrintable(QString("axis %1: spread / predicted %2").arg(k).arg(ratio)));
    }
  }
};

QTEST_GUILESS_MAIN(TestModelUncertainty)
#include "tst_model_uncertainty.moc"
