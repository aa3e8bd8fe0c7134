// PoseConsistency: the chi-square quantiles it bands with, and NEES of poses whose errors are
// drawn from a known covariance (honest, pessimistic, optimistic), yaw through 180 deg.
#include <QtTest>

#include <cmath>
#include <random>

#include <Eigen/Cholesky>

#include "docksight/pose/pose_consistency.hpp"
#include "pose_test_support.hpp"

using namespace docksight;
using docksight::test::makePose;

namespace {

core::Matrix6d exampleCovariance() {
  // Range far less certain than bearing, correlated with yaw as a nose-on UUV's are.
  core::Vector6d sigma;
  sigma << 0.05, 0.01, 0.01, 0.02, 0.015, 0.03;
  core::Matrix6d correlation = core::Matrix6d::Identity();
  correlation(0, 5) = correlation(5, 0) = 0.6;
  correlation(1, 4) = correlation(4, 1) = -0.3;
  return sigma.asDiagonal() * correlation * sigma.asDiagonal();
}

// `count` poses whose errors are drawn from `true_covariance`, reported with `claimed`.
core::PoseConsistency drawn(const core::Matrix6d& true_covariance, const core::Matrix6d& claimed, int count,
                            unsigned seed) {
  const core::Matrix6d root = true_covariance.llt().matrixL();
  std::mt19937_64 random(seed);
  std::normal_distribution<double> normal;
  core::PoseConsistency consistency;
  const core::Pose truth = makePose(8.0, 3.0, -2.0, 3.0, 1.0, 180.0);
  for (int i = 0; i < count; ++i) {
    core::Vector6d z;
    for (int k = 0; k < 6; ++k) z[k] = normal(random);
    const core::Vector6d e = root * z;
    core::PoseSolution solution;
    solution.valid = true;
    solution.n_leds = 3 + i % 3;
    solution.pose = truth;
    solution.pose.position_m += e.head<3>();
    solution.pose.roll_rad += e[3];
    solution.pose.pitch_rad += e[4];
    solution.pose.yaw_rad = core::wrapAngle(solution.pose.yaw_rad + e[5]);
    solution.covariance = claimed;
    consistency.add(truth, solution);
  }
  return consistency;
}

}  // namespace

class TestPoseConsistency final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void chiSquareQuantiles_data() {
    QTest::addColumn<double>("probability");
    QTest::addColumn<double>("dof");
    QTest::addColumn<double>("expected");
    // Reference values of the chi-square distribution.
    QTest::newRow("6 dof, 95 %") << 0.95 << 6.0 << 12.59159;
    QTest::newRow("1 dof, 95 %") << 0.95 << 1.0 << 3.841459;
    QTest::newRow("6 dof, 2.5 %") << 0.025 << 6.0 << 1.237344;
    QTest::newRow("6 dof, 97.5 %") << 0.975 << 6.0 << 14.44938;
    QTest::newRow("100 dof, 50 %") << 0.5 << 100.0 << 99.33412;
    QTest::newRow("100 dof, 97.5 %") << 0.975 << 100.0 << 129.5612;
  }
  void chiSquareQuantiles() {
    QFETCH(double, probability);
    QFETCH(double, dof);
    QFETCH(double, expected);
    QVERIFY2(std::abs(core::chiSquareQuantile(probability, dof) - expected) < 2e-5 * expected + 1e-6,
             qPrintable(QString::number(core::chiSquareQuantile(probability, dof))));
  }

  void honestCovarianceIsInsideTheBand() {
    const auto c = exampleCovariance();
    const auto consistency = drawn(c, c, 3000, 2);
    const core::NeesSummary s = consistency.summary(3);
    QCOMPARE(s.count, std::size_t{3000});
    QVERIFY2(s.inside(), qPrintable(QString("mean %1 band %2-%3").arg(s.mean).arg(s.band_low).arg(s.band_high)));
    QVERIFY(std::abs(s.fraction_above_95 - 0.05) < 0.015);
    QVERIFY(s.band_low < 6.0 && s.band_high > 6.0);
    // Fewer poses, wider band.
    QVERIFY(consistency.summary(5).band_high - consistency.summary(5).band_low > s.band_high - s.band_low);
  }

  void pessimisticAndOptimisticCovariancesAreOutside_data() {
    QTest::addColumn<double>("claimed_scale");
    QTest::addColumn<bool>("mean_below_band");
    QTest::newRow("claimed 4x too large") << 4.0 << true;
    QTest::newRow("claimed 4x too small") << 0.25 << false;
  }
  void pessimisticAndOptimisticCovariancesAreOutside() {
    QFETCH(double, claimed_scale);
    QFETCH(bool, mean_below_band);
    const auto c = exampleCovariance();
    const core::NeesSummary s = drawn(c, claimed_scale * c, 500, 11).summary(3);
    QVERIFY(!s.inside());
    QCOMPARE(s.mean < s.band_low, mean_below_band);
    QVERIFY(std::abs(s.mean - 6.0 / claimed_scale) < 0.2 * 6.0 / claimed_scale);
  }

  void yawErrorWrapsThrough180Degrees() {
    const core::Pose truth = makePose(6.0, 0.0, 0.0, 0.0, 0.0, 180.0 - core::radToDeg(0.01));
    core::PoseSolution s;
    s.valid = true;
    s.n_leds = 5;
    s.pose = truth;
    s.pose.yaw_rad = core::wrapAngle(truth.yaw_rad + 0.02);  // just past 180 deg: -179.4 deg
    s.covariance = core::Matrix6d::Identity() * 1e-4;
    QVERIFY(std::abs(core::poseNees(truth, s) - 4.0) < 1e-6);  // (0.02 / 0.01)^2
  }

  void posesWithoutAUsableCovarianceAreNotCounted() {
    const core::Pose truth = makePose(6.0, 0.0, 0.0, 0.0, 0.0, 180.0);
    core::PoseConsistency consistency;
    core::PoseSolution none;
    none.valid = true;
    none.n_leds = 4;
    none.pose = truth;
    consistency.add(truth, none);  // no covariance
    core::PoseSolution singular = none;
    singular.covariance = core::Matrix6d::Zero();
    consistency.add(truth, singular);
    core::PoseSolution invalid = none;
    invalid.valid = false;
    invalid.covariance = core::Matrix6d::Identity();
    consistency.add(truth, invalid);
    QCOMPARE(consistency.summary(3).count, std::size_t{0});
    QVERIFY(!consistency.summary(3).inside());
    QCOMPARE(consistency.toJson().value("3+").toObject().value("count").toInt(), 0);
  }
};

QTEST_GUILESS_MAIN(TestPoseConsistency)
#include "tst_pose_consistency.moc"
