// The "ewma" pose filter (plugins/filters/ewma), the baseline: alpha = 1 passes the pose
// through unchanged, smaller alphas smooth noise, the orientation blends on the manifold
// through yaw +-180 deg, a held average expires, reset() forgets.
#include <QtTest>

#include "ewma_filter.hpp"
#include "filter_test_support.hpp"

using namespace docksight;
using docksight::plugins::ewma::EwmaPoseFilter;

namespace {

std::unique_ptr<EwmaPoseFilter> makeFilter(double alpha) {
  auto filter = std::make_unique<EwmaPoseFilter>();
  core::ParameterSet parameters;
  parameters.set("alpha", alpha);
  return filter->setParameters(parameters) ? std::move(filter) : nullptr;
}

}  // namespace

class TestEwmaFilter final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void alphaOneReturnsTheMeasurement_data();
  void alphaOneReturnsTheMeasurement();
  void alphaZeroIsRefused();
  void smoothsNoise();
  void yawThrough180BlendsOnTheShortArc();
  void heldAverageExpires();
  void resetForgets();
};

void TestEwmaFilter::alphaOneReturnsTheMeasurement_data() {
  QTest::addColumn<double>("roll_deg");
  QTest::addColumn<double>("pitch_deg");
  QTest::addColumn<double>("yaw_deg");
  QTest::newRow("nose-on") << 5.4 << 2.0 << 180.0;
  QTest::newRow("just past -180") << -3.0 << 1.5 << -179.9;
  QTest::newRow("level, tail-on") << 0.0 << 0.0 << 0.0;
  QTest::newRow("steep pitch") << 20.0 << -60.0 << 95.0;
}

void TestEwmaFilter::alphaOneReturnsTheMeasurement() {
  QFETCH(double, roll_deg);
  QFETCH(double, pitch_deg);
  QFETCH(double, yaw_deg);
  auto filter = makeFilter(1.0);
  QVERIFY(filter);
  test::NoisyMeasurer measurer({0.1, 3.0, 0.0}, 5);
  test::ConstantVelocityTrajectory trajectory;
  trajectory.roll_deg = roll_deg;
  trajectory.pitch_deg = pitch_deg;
  trajectory.yaw_deg = yaw_deg;
  for (int frame = 0; frame < 20; ++frame) {
    const core::PoseSolution measured = measurer.measure(trajectory.at(0.1 * frame));
    const core::PoseEstimate estimate = filter->update(test::frameTime_ns(frame), measured);
    QVERIFY(estimate.valid);
    // Exactly, bit for bit: nothing is blended.
    QCOMPARE(estimate.pose.position_m.x(), measured.pose.position_m.x());
    QCOMPARE(estimate.pose.position_m.y(), measured.pose.position_m.y());
    QCOMPARE(estimate.pose.position_m.z(), measured.pose.position_m.z());
    QCOMPARE(estimate.pose.roll_rad, measured.pose.roll_rad);
    QCOMPARE(estimate.pose.pitch_rad, measured.pose.pitch_rad);
    QCOMPARE(estimate.pose.yaw_rad, measured.pose.yaw_rad);
    QVERIFY(estimate.covariance == *measured.covariance);  // alpha / (2 - alpha) = 1
  }
}

void TestEwmaFilter::alphaZeroIsRefused() {
  EwmaPoseFilter filter;
  core::ParameterSet zero;
  zero.set("alpha", 0.0);
  QVERIFY(!filter.setParameters(zero));
  core::ParameterSet above_one;
  above_one.set("alpha", 1.5);
  QVERIFY(!filter.setParameters(above_one));
  QVERIFY(plugins::ewma::ewmaParameterBinder().status());
}

void TestEwmaFilter::smoothsNoise() {
  // A still target: the average's error is sqrt(alpha / (2 - alpha)) of the raw one.
  auto filter = makeFilter(0.2);
  test::NoisyMeasurer measurer({0.05, 1.0, 0.0}, 8);
  const core::Pose truth = test::ConstantVelocityTrajectory{}.at(0.0);
  std::vector<double> raw_position, filtered_position, raw_attitude, filtered_attitude;
  for (int frame = 0; frame < 300; ++frame) {
    const core::PoseSolution measured = measurer.measure(truth);
    const core::PoseEstimate estimate = filter->update(test::frameTime_ns(frame), measured);
    if (frame < 20) continue;
    raw_position.push_back(test::positionError_m(measured.pose, truth));
    filtered_position.push_back(test::positionError_m(estimate.pose, truth));
    raw_attitude.push_back(test::attitudeError_deg(measured.pose, truth));
    filtered_attitude.push_back(test::attitudeError_deg(estimate.pose, truth));
  }
  const double expected_ratio = std::sqrt(0.2 / 1.8);  // 0.33
  QVERIFY(test::rms(filtered_position) < 1.5 * expected_ratio * test::rms(raw_position));
  QVERIFY(test::rms(filtered_attitude) < 1.5 * expected_ratio * test::rms(raw_attitude));
}

void TestEwmaFilter::yawThrough180BlendsOnTheShortArc() {
  auto filter = makeFilter(0.3);
  test::ConstantVelocityTrajectory trajectory;
  trajectory.velocity_mps.setZero();
  trajectory.yaw_deg = 175.0;
  trajectory.yaw_rate_dps = 5.0;  // 175 -> 180 = -180 -> -165 deg
  std::optional<core::Pose> previous;
  for (int frame = 0; frame < 40; ++frame) {
    const core::Pose truth = trajectory.at(0.1 * frame);
    const core::PoseEstimate estimate = filter->update(test::frameTime_ns(frame), test::exactMeasurement(truth));
    // It lags (about (1 - alpha) / alpha frames of 0.5 deg) but never swings through zero.
    QVERIFY2(test::attitudeError_deg(estimate.pose, truth) < 2.0,
             qPrintable(QString("frame %1: %2 deg off").arg(frame).arg(test::attitudeError_deg(estimate.pose, truth))));
    if (previous) QVERIFY(std::abs(core::radToDeg(core::wrapAngle(estimate.pose.yaw_rad - previous->yaw_rad))) < 1.0);
    previous = estimate.pose;
  }
}

void TestEwmaFilter::heldAverageExpires() {
  auto filter = makeFilter(0.5);  // max_hold_s 1 s by default
  const core::Pose truth = test::ConstantVelocityTrajectory{}.at(0.0);
  QVERIFY(filter->update(test::frameTime_ns(0), test::exactMeasurement(truth)).valid);
  core::PoseSolution invalid = test::exactMeasurement(truth);
  invalid.valid = false;
  QVERIFY(filter->update(test::frameTime_ns(5), invalid).valid);
  QVERIFY(filter->update(test::frameTime_ns(10), std::nullopt).valid);
  QVERIFY(!filter->update(test::frameTime_ns(11), std::nullopt).valid);
  // The next pose after the hold starts the average afresh: it is taken whole.
  core::Pose moved = truth;
  moved.position_m.x() -= 1.0;
  const core::PoseEstimate estimate = filter->update(test::frameTime_ns(12), test::exactMeasurement(moved));
  QVERIFY(estimate.valid);
  QCOMPARE(estimate.pose.position_m.x(), moved.position_m.x());
}

void TestEwmaFilter::resetForgets() {
  auto filter = makeFilter(0.1);
  core::Pose far = test::ConstantVelocityTrajectory{}.at(0.0);
  for (int frame = 0; frame < 10; ++frame) filter->update(test::frameTime_ns(frame), test::exactMeasurement(far));
  filter->reset();
  QVERIFY(!filter->update(test::frameTime_ns(10), std::nullopt).valid);
  core::Pose near = far;
  near.position_m = {2.0, 0.0, 0.0};
  const core::PoseEstimate estimate = filter->update(test::frameTime_ns(11), test::exactMeasurement(near));
  QVERIFY(estimate.valid);
  QCOMPARE(estimate.pose.position_m.x(), 2.0);  // nothing of the old average is left
}

QTEST_GUILESS_MAIN(TestEwmaFilter)
#include "tst_ewma_filter.moc"
