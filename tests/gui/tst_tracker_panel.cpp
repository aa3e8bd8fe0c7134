// TrackerPanel: shows the state, the counts, the pose and the transitions a FrameResult holds.
#include <QtTest>

#include "docksight/ui/panels/tracker_panel.hpp"
#include "docksight/units.hpp"

using namespace docksight;

Q_DECLARE_METATYPE(docksight::core::TrackerState)

class TestTrackerPanel : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void stateIsShown_data() {
    QTest::addColumn<core::TrackerState>("state");
    QTest::newRow("initializing") << core::TrackerState::Initializing;
    QTest::newRow("acquiring") << core::TrackerState::Acquiring;
    QTest::newRow("tracking") << core::TrackerState::Tracking;
    QTest::newRow("lost") << core::TrackerState::Lost;
  }
  void stateIsShown() {
    QFETCH(core::TrackerState, state);
    ui::TrackerPanel panel;
    core::FrameResult result;
    result.state = state;
    result.timestamp_ns = 1'000'000'000;
    panel.showResult(result);
    QCOMPARE(panel.valueText(QStringLiteral("state")), QString::fromStdString(core::toString(state)));
  }

  void poseIsShownInDegreesAndMetres_data() {
    QTest::addColumn<double>("xi");
    QTest::addColumn<double>("mu");
    QTest::addColumn<double>("nu");
    QTest::addColumn<double>("yaw_deg");
    QTest::newRow("ahead") << 7.0 << 0.0 << 0.0 << 180.0;
    QTest::newRow("off to the side") << 5.0 << 1.2 << -0.4 << 150.0;
  }
  void poseIsShownInDegreesAndMetres() {
    QFETCH(double, xi);
    QFETCH(double, mu);
    QFETCH(double, nu);
    QFETCH(double, yaw_deg);
    core::FrameResult result;
    result.state = core::TrackerState::Tracking;
    core::PoseSolution solution;
    solution.valid = true;
    solution.solver_id = "watt-lsq";
    solution.n_leds = 5;
    solution.pose.position_m = {xi, mu, nu};
    solution.pose.roll_rad = core::degToRad(2.0);
    solution.pose.pitch_rad = core::degToRad(-3.0);
    solution.pose.yaw_rad = core::degToRad(yaw_deg);
    result.measurement = solution;
    result.tracks.resize(5);
    result.identities.resize(4);
    result.detections.resize(6);
    ui::TrackerPanel panel;
    core::UuvModel uuv;
    uuv.leds.resize(5);
    panel.setModel(uuv);
    panel.showResult(result);
    const core::Pose& pose = solution.pose;
    QCOMPARE(panel.valueText(QStringLiteral("range")), QStringLiteral("%1 m").arg(pose.range_m(), 0, 'f', 2));
    QCOMPARE(panel.valueText(QStringLiteral("bearing")),
             QStringLiteral("%1°").arg(core::radToDeg(pose.bearing_rad()), 0, 'f', 2));
    QCOMPARE(panel.valueText(QStringLiteral("elevation")),
             QStringLiteral("%1°").arg(core::radToDeg(pose.elevation_rad()), 0, 'f', 2));
    QCOMPARE(panel.valueText(QStringLiteral("roll")), QStringLiteral("2.00°"));
    QCOMPARE(panel.valueText(QStringLiteral("pitch")), QStringLiteral("-3.00°"));
    QCOMPARE(panel.valueText(QStringLiteral("yaw")), QStringLiteral("%1°").arg(yaw_deg, 0, 'f', 2));
    QCOMPARE(panel.valueText(QStringLiteral("leds")), QStringLiteral("5 / 4 of 5"));
    QCOMPARE(panel.valueText(QStringLiteral("detections")), QStringLiteral("6"));
    QCOMPARE(panel.valueText(QStringLiteral("source")), QStringLiteral("watt-lsq"));
  }

  void noPoseShowsDashes() {
    ui::TrackerPanel panel;
    core::FrameResult result;
    result.state = core::TrackerState::Acquiring;
    panel.showResult(result);
    QCOMPARE(panel.valueText(QStringLiteral("range")), QStringLiteral("—"));
    QCOMPARE(panel.valueText(QStringLiteral("yaw")), QStringLiteral("—"));
  }

  void homingShowsDirectionOnly() {
    ui::TrackerPanel panel;
    core::FrameResult result;
    core::PoseSolution homing;
    homing.homing_only = true;
    homing.bearing_rad = core::degToRad(4.0);
    homing.elevation_rad = core::degToRad(-1.5);
    result.measurement = homing;
    panel.showResult(result);
    QCOMPARE(panel.valueText(QStringLiteral("bearing")), QStringLiteral("4.00°"));
    QCOMPARE(panel.valueText(QStringLiteral("elevation")), QStringLiteral("-1.50°"));
    QCOMPARE(panel.valueText(QStringLiteral("range")), QStringLiteral("—"));
  }

  void transitionsAreListedNewestFirst() {
    ui::TrackerPanel panel;
    core::FrameResult first;
    first.timestamp_ns = 2'500'000'000;
    first.state = core::TrackerState::Acquiring;
    first.events = {"Initializing -> Acquiring: no candidate above certainty 0.5 for 2 s"};
    panel.showResult(first);
    core::FrameResult second;
    second.timestamp_ns = 5'000'000'000;
    second.state = core::TrackerState::Tracking;
    second.events = {"Acquiring -> Tracking: 5 tracks persisted 2 s"};
    panel.showResult(second);
    const QStringList events = panel.events();
    QCOMPARE(events.size(), 2);
    QVERIFY(events[0].contains(QStringLiteral("Acquiring -> Tracking")));
    QVERIFY(events[0].startsWith(QStringLiteral("t=5.00 s")));
    QVERIFY(events[1].contains(QStringLiteral("Initializing -> Acquiring")));
  }

  void skippedTransitionIsStillNoted() {
    ui::TrackerPanel panel;
    core::FrameResult a;
    a.state = core::TrackerState::Tracking;
    a.timestamp_ns = 1'000'000'000;
    panel.showResult(a);
    core::FrameResult b;
    b.state = core::TrackerState::Lost;
    b.timestamp_ns = 2'000'000'000;
    panel.showResult(b);
    QCOMPARE(panel.events().size(), 1);
    QVERIFY(panel.events()[0].contains(QStringLiteral("Tracking -> Lost")));
    panel.clearHistory();
    QVERIFY(panel.events().isEmpty());
  }
};

QTEST_MAIN(TestTrackerPanel)
#include "tst_tracker_panel.moc"
