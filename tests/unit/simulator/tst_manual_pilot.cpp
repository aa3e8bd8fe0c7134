// ManualPilot: commanded rates integrated over time steps move the UUV in its own axes from a
// nose-on start; the current drifts it across the view; the limits keep it in front of the
// camera and stop it at the contact range.
#include <QtTest>

#include <cmath>
#include <numbers>

#include "docksight/simulator/manual_pilot.hpp"
#include "docksight/units.hpp"

using namespace docksight::core;

Q_DECLARE_METATYPE(Eigen::Vector3d)

class TestManualPilot final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void startsNoseOnOnTheOpticalAxis() {
    const ManualPilot pilot(ManualPilotLimits{}, 8.0);
    QCOMPARE(pilot.pose().position_m, Eigen::Vector3d(8.0, 0.0, 0.0));
    QCOMPARE(pilot.pose().yaw_rad, std::numbers::pi);
    QCOMPARE(pilot.pose().roll_rad, 0.0);
    QCOMPARE(pilot.pose().pitch_rad, 0.0);
    // Nose-on: the body's nose axis points back along the optical axis, towards the camera.
    const Eigen::Vector3d nose = pilot.pose().rotation() * Eigen::Vector3d::UnitX();
    QVERIFY((nose - Eigen::Vector3d(-1.0, 0.0, 0.0)).norm() < 1e-12);
    QVERIFY(!pilot.atContact());
  }

  // Body rates at nose-on: surge closes the range, sway to starboard is camera-left (-mu),
  // heave down is camera-down (+nu).
  void ratesTimesTimeGiveTheDisplacement_data() {
    QTest::addColumn<double>("surge_mps");
    QTest::addColumn<double>("sway_mps");
    QTest::addColumn<double>("heave_mps");
    QTest::addColumn<double>("dt_s");
    QTest::addColumn<int>("steps");
    QTest::addColumn<Eigen::Vector3d>("displacement_m");
    QTest::newRow("surge 0.5 m/s, 10 x 0.1 s") << 0.5 << 0.0 << 0.0 << 0.1 << 10 << Eigen::Vector3d(-0.5, 0.0, 0.0);
    QTest::newRow("surge -0.2 m/s (astern), 4 x 0.5 s") << -0.2 << 0.0 << 0.0 << 0.5 << 4 << Eigen::Vector3d(0.4, 0.0, 0.0);
    QTest::newRow("sway 0.3 m/s, 20 x 0.05 s") << 0.0 << 0.3 << 0.0 << 0.05 << 20 << Eigen::Vector3d(0.0, -0.3, 0.0);
    QTest::newRow("heave 0.1 m/s, 1 x 2 s") << 0.0 << 0.0 << 0.1 << 2.0 << 1 << Eigen::Vector3d(0.0, 0.0, 0.2);
    QTest::newRow("all three, 25 x 0.04 s") << 1.0 << -0.5 << -0.25 << 0.04 << 25 << Eigen::Vector3d(-1.0, 0.5, -0.25);
    QTest::newRow("no time") << 1.0 << 1.0 << 1.0 << 0.0 << 5 << Eigen::Vector3d(0.0, 0.0, 0.0);
    QTest::newRow("negative step ignored") << 1.0 << 1.0 << 1.0 << -0.1 << 5 << Eigen::Vector3d(0.0, 0.0, 0.0);
  }
  void ratesTimesTimeGiveTheDisplacement() {
    QFETCH(double, surge_mps);
    QFETCH(double, sway_mps);
    QFETCH(double, heave_mps);
    QFETCH(double, dt_s);
    QFETCH(int, steps);
    QFETCH(Eigen::Vector3d, displacement_m);
    ManualPilot pilot(ManualPilotLimits{}, 8.0);
    pilot.setRates({.surge_mps = surge_mps, .sway_mps = sway_mps, .heave_mps = heave_mps, .yaw_rate_dps = 0.0});
    for (int i = 0; i < steps; ++i) pilot.advance(dt_s);
    const Eigen::Vector3d moved = pilot.pose().position_m - Eigen::Vector3d(8.0, 0.0, 0.0);
    QVERIFY2((moved - displacement_m).norm() < 1e-9,
             qPrintable(QStringLiteral("moved %1 %2 %3").arg(moved.x()).arg(moved.y()).arg(moved.z())));
    QCOMPARE(pilot.pose().yaw_rad, std::numbers::pi);
  }

  void yawRateTurnsTheHeading_data() {
    QTest::addColumn<double>("yaw_rate_dps");
    QTest::addColumn<double>("seconds");
    QTest::addColumn<double>("yaw_deg");
    QTest::newRow("10 deg/s for 1 s") << 10.0 << 1.0 << -170.0;   // 180 + 10, wrapped
    QTest::newRow("-15 deg/s for 2 s") << -15.0 << 2.0 << 150.0;
    QTest::newRow("a full turn") << 36.0 << 10.0 << 180.0;
  }
  void yawRateTurnsTheHeading() {
    QFETCH(double, yaw_rate_dps);
    QFETCH(double, seconds);
    QFETCH(double, yaw_deg);
    ManualPilot pilot(ManualPilotLimits{}, 8.0);
    pilot.setRates({.yaw_rate_dps = yaw_rate_dps});
    for (int i = 0; i < 100; ++i) pilot.advance(seconds / 100.0);
    QVERIFY(std::abs(wrapAngle(pilot.pose().yaw_rad - degToRad(yaw_deg))) < 1e-9);
    QCOMPARE(pilot.pose().position_m, Eigen::Vector3d(8.0, 0.0, 0.0));  // turning on the spot
  }

  // Surging while turned 90 deg to port moves the UUV across the view, not towards the camera.
  void surgeFollowsTheHeading() {
    ManualPilot pilot(ManualPilotLimits{}, 8.0);
    pilot.setRates({.yaw_rate_dps = -90.0});
    for (int i = 0; i < 10; ++i) pilot.advance(0.1);   // yaw 90 deg: nose along +mu
    QVERIFY(std::abs(wrapAngle(pilot.pose().yaw_rad - degToRad(90.0))) < 1e-9);
    pilot.setRates({.surge_mps = 0.5});
    for (int i = 0; i < 10; ++i) pilot.advance(0.1);
    QVERIFY((pilot.pose().position_m - Eigen::Vector3d(8.0, 0.5, 0.0)).norm() < 1e-9);
  }

  void currentDriftsAcrossTheView() {
    ManualPilot pilot(ManualPilotLimits{}, 6.0);
    pilot.setCurrentDrift(0.2);
    pilot.setRates({.surge_mps = 0.5});
    for (int i = 0; i < 20; ++i) pilot.advance(0.1);
    QVERIFY((pilot.pose().position_m - Eigen::Vector3d(5.0, 0.4, 0.0)).norm() < 1e-9);
    QCOMPARE(pilot.currentDrift(), 0.2);
  }

  // The UUV stops at the contact range (never behind the camera) and can back off again.
  void stopsAtTheContactRange() {
    ManualPilotLimits limits;
    limits.contact_range_m = 1.0;
    ManualPilot pilot(limits, 2.0);
    pilot.setRates({.surge_mps = 2.0});
    pilot.advance(5.0);
    QCOMPARE(pilot.pose().position_m.x(), 1.0);
    QVERIFY(pilot.atContact());
    pilot.setRates({.surge_mps = -0.5});
    pilot.advance(1.0);
    QCOMPARE(pilot.pose().position_m.x(), 1.5);
    QVERIFY(!pilot.atContact());
  }

  void staysWithinTheFieldAndRange() {
    ManualPilotLimits limits;
    limits.max_range_m = 20.0;
    limits.max_off_axis_ratio = 0.5;
    ManualPilot pilot(limits, 10.0);
    pilot.setRates({.surge_mps = -3.0, .sway_mps = 3.0, .heave_mps = -3.0});
    pilot.advance(100.0);
    QCOMPARE(pilot.pose().position_m.x(), 20.0);
    QCOMPARE(pilot.pose().position_m.y(), -10.0);
    QCOMPARE(pilot.pose().position_m.z(), -10.0);
  }

  void restartKeepsRatesAndClampsTheStart() {
    ManualPilot pilot(ManualPilotLimits{}, 8.0);
    pilot.setRates({.surge_mps = 0.4});
    pilot.advance(1.0);
    pilot.restart(0.2);  // inside the contact range: starts at contact
    QCOMPARE(pilot.pose().position_m, Eigen::Vector3d(1.0, 0.0, 0.0));
    QCOMPARE(pilot.rates().surge_mps, 0.4);
    QCOMPARE(pilot.startRange(), 1.0);
  }

  void badLimitsAreNamed() {
    ManualPilotLimits limits;
    limits.contact_range_m = -1.0;
    QVERIFY(ManualPilot::problemOf(limits, 5.0)->find("contact range") != std::string::npos);
    QVERIFY(ManualPilot::problemOf(ManualPilotLimits{}, std::nan(""))->find("start range") != std::string::npos);
    QVERIFY(!ManualPilot::problemOf(ManualPilotLimits{}, 5.0));
  }
};

QTEST_GUILESS_MAIN(TestManualPilot)
#include "tst_manual_pilot.moc"
