// The docking envelope: a pose inside the capture window, and one just past each limit with
// that limit named; the dwell tracker's time inside (continuous and total) by timestamps, and
// "docked" after the hold time at the dock range.
#include <QtTest>

#include <numbers>

#include "docksight/docking/docking_envelope.hpp"
#include "docksight/units.hpp"

using namespace docksight::core;

Q_DECLARE_METATYPE(EnvelopeLimit)

namespace {

Pose noseOnAt(double range_m, double mu_m = 0.0, double nu_m = 0.0) {
  Pose pose;
  pose.position_m = Eigen::Vector3d(range_m, mu_m, nu_m);
  pose.yaw_rad = std::numbers::pi;
  return pose;
}

constexpr std::int64_t kPeriod_ns = 100'000'000;  // 10 Hz

}  // namespace

class TestDockingEnvelope final : public QObject {
  Q_OBJECT

  DockingEnvelopeSettings defaults_ = dockingEnvelopeParameterBinder().defaults();

 private Q_SLOTS:
  void defaultsAreDeclaredOnce() {
    QVERIFY2(dockingEnvelopeParameterBinder().status(), dockingEnvelopeParameterBinder().status().message().c_str());
    QCOMPARE(dockingEnvelopeParameterBinder().schema().size(), std::size_t{9});
    QCOMPARE(defaults_.min_range_m, 1.0);
    QCOMPARE(defaults_.max_range_m, 4.0);
    QCOMPARE(defaults_.dock_range_m, 1.5);
    QCOMPARE(defaults_.dock_hold_s, 2.0);
    ParameterSet changed;
    changed.set("max_lateral_m", 0.5);
    auto settings = dockingEnvelopeParameterBinder().apply(changed, defaults_);
    QVERIFY(settings);
    QCOMPARE(settings->max_lateral_m, 0.5);
    changed.set("max_lateral_m", -1.0);
    QVERIFY(!dockingEnvelopeParameterBinder().apply(changed, defaults_));
  }

  void eachLimit_data() {
    QTest::addColumn<double>("xi_m");
    QTest::addColumn<double>("mu_m");
    QTest::addColumn<double>("nu_m");
    QTest::addColumn<double>("roll_deg");
    QTest::addColumn<double>("pitch_deg");
    QTest::addColumn<double>("yaw_error_deg");
    QTest::addColumn<EnvelopeLimit>("limit");
    QTest::addColumn<QString>("reason");
    QTest::newRow("inside, centred") << 2.0 << 0.0 << 0.0 << 0.0 << 0.0 << 0.0 << EnvelopeLimit::None << "";
    QTest::newRow("inside, at every limit") << 4.0 << -0.25 << 0.25 << -14.99 << 9.99 << -9.99 << EnvelopeLimit::None << "";
    QTest::newRow("too close") << 0.9 << 0.0 << 0.0 << 0.0 << 0.0 << 0.0 << EnvelopeLimit::RangeTooClose << "range 0.90 m < 1.00 m";
    QTest::newRow("too far") << 4.2 << 0.0 << 0.0 << 0.0 << 0.0 << 0.0 << EnvelopeLimit::RangeTooFar << "range 4.20 m > 4.00 m";
    QTest::newRow("lateral, right") << 2.0 << 0.3 << 0.0 << 0.0 << 0.0 << 0.0 << EnvelopeLimit::Lateral << "lateral offset 0.30 m > 0.25 m";
    QTest::newRow("lateral, left") << 2.0 << -0.3 << 0.0 << 0.0 << 0.0 << 0.0 << EnvelopeLimit::Lateral << "lateral offset 0.30 m > 0.25 m";
    QTest::newRow("vertical") << 2.0 << 0.0 << -0.4 << 0.0 << 0.0 << 0.0 << EnvelopeLimit::Vertical << "vertical offset 0.40 m > 0.25 m";
    QTest::newRow("roll") << 2.0 << 0.0 << 0.0 << 20.0 << 0.0 << 0.0 << EnvelopeLimit::Roll << "roll 20.00 deg > 15.00 deg";
    QTest::newRow("pitch") << 2.0 << 0.0 << 0.0 << 0.0 << -12.0 << 0.0 << EnvelopeLimit::Pitch << "pitch 12.00 deg > 10.00 deg";
    QTest::newRow("yaw error") << 2.0 << 0.0 << 0.0 << 0.0 << 0.0 << 25.0 << EnvelopeLimit::YawError << "yaw error 25.00 deg > 10.00 deg";
    QTest::newRow("yaw error across +-180") << 2.0 << 0.0 << 0.0 << 0.0 << 0.0 << -25.0 << EnvelopeLimit::YawError << "yaw error 25.00 deg > 10.00 deg";
    QTest::newRow("the first limit broken is named") << 6.0 << 1.0 << 0.0 << 0.0 << 0.0 << 0.0 << EnvelopeLimit::RangeTooFar << "range 6.00 m > 4.00 m";
  }
  void eachLimit() {
    QFETCH(double, xi_m);
    QFETCH(double, mu_m);
    QFETCH(double, nu_m);
    QFETCH(double, roll_deg);
    QFETCH(double, pitch_deg);
    QFETCH(double, yaw_error_deg);
    QFETCH(EnvelopeLimit, limit);
    QFETCH(QString, reason);
    Pose pose = noseOnAt(xi_m, mu_m, nu_m);
    pose.roll_rad = degToRad(roll_deg);
    pose.pitch_rad = degToRad(pitch_deg);
    pose.yaw_rad = wrapAngle(std::numbers::pi + degToRad(yaw_error_deg));
    const DockingEnvelope envelope(defaults_);
    const EnvelopeCheck check = envelope.check(pose);
    QCOMPARE(check.inside, limit == EnvelopeLimit::None);
    QVERIFY2(check.limit == limit, toString(check.limit).c_str());
    QCOMPARE(QString::fromStdString(check.reason), reason);
    QCOMPARE(envelope.contains(pose), check.inside);
  }

  void aPoseThatIsNotFiniteIsOutside() {
    Pose pose = noseOnAt(2.0);
    pose.position_m.y() = std::nan("");
    const EnvelopeCheck check = DockingEnvelope(defaults_).check(pose);
    QVERIFY(!check.inside);
    QVERIFY(check.limit == EnvelopeLimit::NotFinite);
  }

  // Inside from frame 3 to frame 12 (10 frames at 10 Hz), out at 13, in again from 15.
  void dwellCountsTimeInsideByTimestamps() {
    DockingDwell dwell(defaults_);
    QVERIFY(!dwell.inside());
    QCOMPARE(dwell.last().reason, std::string("no pose"));
    for (int frame = 0; frame <= 20; ++frame) {
      const bool in = (frame >= 3 && frame <= 12) || frame >= 15;
      dwell.update(frame * kPeriod_ns, in ? std::optional<Pose>(noseOnAt(3.0)) : std::optional<Pose>(noseOnAt(6.0)));
      QCOMPARE(dwell.inside(), in);
      if (frame == 12) QVERIFY(std::abs(dwell.insideContinuously_s() - 0.9) < 1e-9);
      if (frame == 13) QCOMPARE(dwell.insideContinuously_s(), 0.0);
    }
    QVERIFY(std::abs(dwell.insideContinuously_s() - 0.5) < 1e-9);          // frames 15..20
    QVERIFY(std::abs(dwell.insideTotal_s() - (1.0 + 0.5)) < 1e-9);          // 3->13 and 15->20
    QVERIFY(!dwell.docked());                                                 // 3 m: not at the dock range
  }

  void noPoseCountsAsOutside() {
    DockingDwell dwell(defaults_);
    dwell.update(0, noseOnAt(2.0));
    dwell.update(kPeriod_ns, std::nullopt);
    dwell.update(2 * kPeriod_ns, noseOnAt(2.0));
    QCOMPARE(dwell.insideContinuously_s(), 0.0);
    QVERIFY(std::abs(dwell.insideTotal_s() - 0.1) < 1e-9);
    QVERIFY(dwell.last().limit == EnvelopeLimit::None);
  }

  // Docked once inside at <= 1.5 m for 2 s; leaving the dock range before that starts the hold again.
  void dockedAfterTheHoldTime() {
    DockingDwell dwell(defaults_);
    std::int64_t t = 0;
    for (int i = 0; i < 10; ++i, t += kPeriod_ns) dwell.update(t, noseOnAt(1.4));   // 0.9 s close
    dwell.update(t, noseOnAt(1.6));                                                 // inside, not close
    t += kPeriod_ns;
    QVERIFY(dwell.inside() && !dwell.docked());
    const std::int64_t close_from = t;
    for (; t <= close_from + 20 * kPeriod_ns; t += kPeriod_ns) {
      dwell.update(t, noseOnAt(1.2));
      QCOMPARE(dwell.docked(), t - close_from >= 20 * kPeriod_ns);
    }
    QCOMPARE(*dwell.dockedAt_ns(), close_from + 20 * kPeriod_ns);
    dwell.update(t, noseOnAt(3.0));  // backing off keeps the run docked
    QVERIFY(dwell.docked());
  }

  void timestampsGoingBackStartTheStreakAgain() {
    DockingDwell dwell(defaults_);
    dwell.update(10 * kPeriod_ns, noseOnAt(2.0));
    dwell.update(11 * kPeriod_ns, noseOnAt(2.0));
    dwell.update(0, noseOnAt(2.0));
    QCOMPARE(dwell.insideContinuously_s(), 0.0);
    QVERIFY(std::abs(dwell.insideTotal_s() - 0.1) < 1e-9);
  }
};

QTEST_GUILESS_MAIN(TestDockingEnvelope)
#include "tst_docking_envelope.moc"
