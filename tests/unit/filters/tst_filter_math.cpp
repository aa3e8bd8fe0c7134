// The Kalman filter's mathematics on its own: the chi-square quantiles of its gate, the
// exponential and logarithm of SO(3), and the Euler-rate Jacobian that carries a solver's
// covariance into the filter's rotation-error form and back.
#include <QtTest>

#include "chi_square.hpp"
#include "docksight/pose/euler_derivatives.hpp"
#include "docksight/units.hpp"
#include "euler_covariance.hpp"
#include "so3.hpp"

using namespace docksight;
namespace kalman = docksight::plugins::kalman;

namespace {

core::Pose attitude(double roll_deg, double pitch_deg, double yaw_deg) {
  core::Pose pose;
  pose.position_m = {7.0, 0.4, -0.3};
  pose.roll_rad = core::degToRad(roll_deg);
  pose.pitch_rad = core::degToRad(pitch_deg);
  pose.yaw_rad = core::degToRad(yaw_deg);
  return pose;
}

}  // namespace

class TestFilterMath final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void chiSquareQuantiles_data();
  void chiSquareQuantiles();
  void chiSquareRefusesOddDegrees();
  void expAndLogAreInverse_data();
  void expAndLogAreInverse();
  void leftJacobianLinearisesExp();
  void eulerRateMatrixMatchesDerivatives_data();
  void eulerRateMatrixMatchesDerivatives();
  void covarianceRoundTrip();
  void gimbalLockHasNoEulerCovariance();
};

void TestFilterMath::chiSquareQuantiles_data() {
  QTest::addColumn<double>("probability");
  QTest::addColumn<int>("dof");
  QTest::addColumn<double>("quantile");
  QTest::addColumn<double>("tolerance");
  // Standard tables.
  QTest::newRow("6 dof, 0.95") << 0.95 << 6 << 12.5916 << 1e-4;
  QTest::newRow("6 dof, 0.05") << 0.05 << 6 << 1.6354 << 1e-4;
  QTest::newRow("6 dof, 0.5") << 0.5 << 6 << 5.3481 << 1e-4;
  QTest::newRow("2 dof, 0.95") << 0.95 << 2 << 5.9915 << 1e-4;
  QTest::newRow("10 dof, 0.99") << 0.99 << 10 << 23.2093 << 1e-4;
  // Large k (a run's summed NIS): Wilson-Hilferty, within its own accuracy there.
  const double z975 = 1.959964;
  const double k = 6000.0;
  const double wh = k * std::pow(1.0 - 2.0 / (9.0 * k) + z975 * std::sqrt(2.0 / (9.0 * k)), 3.0);
  QTest::newRow("6000 dof, 0.975") << 0.975 << 6000 << wh << 0.05;
}

void TestFilterMath::chiSquareQuantiles() {
  QFETCH(double, probability);
  QFETCH(int, dof);
  QFETCH(double, quantile);
  QFETCH(double, tolerance);
  const auto x = kalman::chiSquareQuantile(probability, dof);
  QVERIFY(x);
  QVERIFY2(std::abs(*x - quantile) < tolerance, qPrintable(QString("%1 against %2").arg(*x, 0, 'f', 6).arg(quantile)));
  QVERIFY(std::abs(*kalman::chiSquareCdf(*x, dof) - probability) < 1e-9);
}

void TestFilterMath::chiSquareRefusesOddDegrees() {
  QVERIFY(!kalman::chiSquareQuantile(0.95, 3));
  QVERIFY(!kalman::chiSquareQuantile(0.95, 0));
  QVERIFY(!kalman::chiSquareQuantile(1.0, 6));
  QVERIFY(!kalman::chiSquareCdf(1.0, 5));
}

void TestFilterMath::expAndLogAreInverse_data() {
  QTest::addColumn<double>("x");
  QTest::addColumn<double>("y");
  QTest::addColumn<double>("z");
  QTest::newRow("zero") << 0.0 << 0.0 << 0.0;
  QTest::newRow("tiny") << 1e-9 << -2e-9 << 5e-10;
  QTest::newRow("small") << 0.01 << 0.02 << -0.03;
  QTest::newRow("large") << 1.2 << -0.7 << 2.0;
  QTest::newRow("almost pi") << 0.0 << 0.0 << 3.14159;
}

void TestFilterMath::expAndLogAreInverse() {
  QFETCH(double, x);
  QFETCH(double, y);
  QFETCH(double, z);
  const Eigen::Vector3d phi(x, y, z);
  const Eigen::Quaterniond q = kalman::expMap(phi);
  QVERIFY(std::abs(q.norm() - 1.0) < 1e-12);
  QVERIFY((kalman::logMap(q) - phi).norm() < 1e-9);
  // The same rotation as Eigen's angle-axis.
  if (phi.norm() > 0.0) QVERIFY(q.angularDistance(Eigen::Quaterniond(Eigen::AngleAxisd(phi.norm(), phi.normalized()))) < 1e-9);
  // -q is the same rotation: the same logarithm.
  Eigen::Quaterniond minus = q;
  minus.coeffs() = -minus.coeffs();
  QVERIFY((kalman::logMap(minus) - phi).norm() < 1e-9);
}

void TestFilterMath::leftJacobianLinearisesExp() {
  const Eigen::Vector3d phi(0.4, -0.9, 0.3);
  const Eigen::Vector3d d(1e-6, 2e-6, -1.5e-6);
  // Exp(phi + d) Exp(phi)^-1 = Exp(J_l(phi) d) to first order.
  const Eigen::Vector3d lhs = kalman::logMap(kalman::expMap(phi + d) * kalman::expMap(phi).conjugate());
  QVERIFY((lhs - kalman::leftJacobian(phi) * d).norm() < 1e-11);
}

void TestFilterMath::eulerRateMatrixMatchesDerivatives_data() {
  QTest::addColumn<double>("roll_deg");
  QTest::addColumn<double>("pitch_deg");
  QTest::addColumn<double>("yaw_deg");
  QTest::newRow("nose-on") << 5.4 << 2.0 << 180.0;
  QTest::newRow("turned") << -12.0 << 25.0 << 135.0;
  QTest::newRow("steep") << 40.0 << -70.0 << -20.0;
}

void TestFilterMath::eulerRateMatrixMatchesDerivatives() {
  QFETCH(double, roll_deg);
  QFETCH(double, pitch_deg);
  QFETCH(double, yaw_deg);
  const core::Pose pose = attitude(roll_deg, pitch_deg, yaw_deg);
  // Core's analytic dA/dchi_k: dA/dchi_k A^T = [E e_k]x.
  const core::EulerRotation r = core::eulerRotation({pose.roll_rad, pose.pitch_rad, pose.yaw_rad}, false);
  const Eigen::Matrix3d e = kalman::eulerRateMatrix(pose);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Matrix3d w = r.first[k] * r.a.transpose();
    const Eigen::Vector3d axis(w(2, 1), w(0, 2), w(1, 0));
    QVERIFY2((axis - e.col(k)).norm() < 1e-12, qPrintable(QString("column %1").arg(k)));
  }
  QVERIFY((*kalman::inverseEulerRateMatrix(pose) * e - Eigen::Matrix3d::Identity()).norm() < 1e-12);
}

void TestFilterMath::covarianceRoundTrip() {
  const core::Pose pose = attitude(5.4, 10.0, 179.0);
  core::Matrix6d a = core::Matrix6d::Random();
  const core::Matrix6d covariance = a * a.transpose() * 1e-3 + core::Matrix6d::Identity() * 1e-4;
  const core::Matrix6d rotation_error = kalman::eulerToRotationErrorCovariance(covariance, pose);
  QVERIFY((rotation_error.topLeftCorner<3, 3>() - covariance.topLeftCorner<3, 3>()).norm() < 1e-15);
  const auto back = kalman::rotationErrorToEulerCovariance(rotation_error, pose);
  QVERIFY(back);
  QVERIFY((*back - covariance).norm() < 1e-12);
  // Only yaw uncertain: a rotation error about the camera's z (the yaw axis).
  core::Matrix6d yaw_only = core::Matrix6d::Zero();
  yaw_only(5, 5) = 0.01;
  const core::Matrix6d about_z = kalman::eulerToRotationErrorCovariance(yaw_only, pose);
  QVERIFY(std::abs(about_z(5, 5) - 0.01) < 1e-15);
  QVERIFY((about_z.topLeftCorner<5, 5>().isZero()));
}

void TestFilterMath::gimbalLockHasNoEulerCovariance() {
  const core::Pose locked = attitude(0.0, 90.0, 30.0);
  QVERIFY(!kalman::inverseEulerRateMatrix(locked));
  QVERIFY(!kalman::rotationErrorToEulerCovariance(core::Matrix6d::Identity(), locked));
}

QTEST_GUILESS_MAIN(TestFilterMath)
#include "tst_filter_math.moc"
