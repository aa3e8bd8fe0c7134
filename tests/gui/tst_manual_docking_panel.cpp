// The Manual docking panel: a key press changes the commanded rate by the step shown and asks
// for the simulator parameter; the envelope light turns on for a pose inside the window and
// off (with the limit) outside; End run shows the summary and saves run_summary.json. Then the
// whole console: Start manual run flies the real simulator through the full pipeline, and a
// key press moves the true pose by rate x elapsed frame time.
#include <QtTest>

#include <QDoubleSpinBox>
#include <QPushButton>
#include <QTemporaryDir>
#include <numbers>

#include "docksight/io/json_file.hpp"
#include "docksight/ui/panels/manual_docking_panel.hpp"
#include "docksight/ui/session/result_dispatcher.hpp"
#include "docksight/ui/shell/main_window.hpp"

using namespace docksight;

namespace {

core::FrameResult resultWithPose(std::int64_t timestamp_ns, const Eigen::Vector3d& position_m, double yaw_error_deg = 0.0) {
  core::FrameResult result;
  result.timestamp_ns = timestamp_ns;
  result.state = core::TrackerState::Tracking;
  core::PoseSolution solution;
  solution.valid = true;
  solution.pose.position_m = position_m;
  solution.pose.yaw_rad = core::wrapAngle(std::numbers::pi + yaw_error_deg * std::numbers::pi / 180.0);
  result.measurement = solution;
  auto frame = std::make_shared<core::Frame>();
  frame->timestamp_ns = timestamp_ns;
  auto truth = std::make_shared<core::GroundTruth>();
  truth->pose = solution.pose;
  frame->truth = truth;
  result.frame = frame;
  return result;
}

}  // namespace

class TestManualDockingPanel : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void keyChangesTheRateByTheStep_data() {
    QTest::addColumn<int>("key");
    QTest::addColumn<QString>("parameter");
    QTest::addColumn<double>("step");
    QTest::addColumn<double>("expected");
    QTest::newRow("W surge forward") << int(Qt::Key_W) << "pilot_surge_mps" << 0.25 << 0.25;
    QTest::newRow("S surge astern") << int(Qt::Key_S) << "pilot_surge_mps" << 0.1 << -0.1;
    QTest::newRow("D sway starboard") << int(Qt::Key_D) << "pilot_sway_mps" << 0.05 << 0.05;
    QTest::newRow("A sway port") << int(Qt::Key_A) << "pilot_sway_mps" << 0.2 << -0.2;
    QTest::newRow("F heave down") << int(Qt::Key_F) << "pilot_heave_mps" << 0.1 << 0.1;
    QTest::newRow("R heave up") << int(Qt::Key_R) << "pilot_heave_mps" << 0.1 << -0.1;
    QTest::newRow("E yaw starboard") << int(Qt::Key_E) << "pilot_yaw_rate_dps" << 3.0 << 3.0;
    QTest::newRow("Q yaw port") << int(Qt::Key_Q) << "pilot_yaw_rate_dps" << 3.0 << -3.0;
  }
  void keyChangesTheRateByTheStep() {
    QFETCH(int, key);
    QFETCH(QString, parameter);
    QFETCH(double, step);
    QFETCH(double, expected);
    ui::ManualDockingPanel panel;
    panel.show();
    const bool yaw = parameter.contains(QStringLiteral("yaw"));
    auto* step_box = panel.findChild<QDoubleSpinBox*>(yaw ? QStringLiteral("yawStep") : QStringLiteral("linearStep"));
    QVERIFY(step_box);
    step_box->setValue(step);
    QSignalSpy requested(&panel, &ui::ManualDockingPanel::sourceParameterRequested);
    QTest::keyClick(&panel, static_cast<Qt::Key>(key));
    QCOMPARE(requested.count(), 1);
    QCOMPARE(requested.at(0).at(0).toString(), parameter);
    QCOMPARE(requested.at(0).at(1).toDouble(), expected);
    QTest::keyClick(&panel, static_cast<Qt::Key>(key));
    QCOMPARE(requested.count(), 2);
    QCOMPARE(requested.at(1).at(1).toDouble(), 2.0 * expected);
    // The commanded rate is on screen.
    QVERIFY2(panel.valueText(QStringLiteral("rates")).contains(QString::number(2.0 * expected, 'f', yaw ? 1 : 2)),
             qPrintable(panel.valueText(QStringLiteral("rates"))));
    // Space stops everything; Ctrl+W is not a flying key.
    QTest::keyClick(&panel, Qt::Key_Space);
    QCOMPARE(requested.count(), 3);
    QCOMPARE(requested.at(2).at(1).toDouble(), 0.0);
    QTest::keyClick(&panel, Qt::Key_W, Qt::ControlModifier);
    QCOMPARE(requested.count(), 3);
  }

  void presetsAreSentAsSourceParameters() {
    ui::ManualDockingPanel panel;
    QSignalSpy requested(&panel, &ui::ManualDockingPanel::sourceParameterRequested);
    auto* turbidity = panel.findChild<QDoubleSpinBox*>(QStringLiteral("preset_turbidity"));
    auto* distractors = panel.findChild<QDoubleSpinBox*>(QStringLiteral("preset_distractors"));
    QVERIFY(turbidity && distractors);
    turbidity->setValue(1.5);
    distractors->setValue(4);
    QCOMPARE(requested.count(), 2);
    QCOMPARE(requested.at(0).at(0).toString(), QStringLiteral("turbidity"));
    QCOMPARE(requested.at(0).at(1).toDouble(), 1.5);
    QCOMPARE(requested.at(1).at(0).toString(), QStringLiteral("distractors"));
    QCOMPARE(requested.at(1).at(1).toLongLong(), 4);
    // Values coming from the running source are shown, not sent back.
    core::ParameterSet values;
    values.set("turbidity", 0.3);
    values.set("pilot_surge_mps", 0.4);
    panel.setSourceValues(values);
    QCOMPARE(requested.count(), 2);
    QCOMPARE(turbidity->value(), 0.3);
    QCOMPARE(panel.rates().surge_mps, 0.4);
  }

  void envelopeLightFollowsThePose_data() {
    QTest::addColumn<double>("xi");
    QTest::addColumn<double>("mu");
    QTest::addColumn<double>("yaw_error_deg");
    QTest::addColumn<bool>("inside");
    QTest::addColumn<QString>("reason");
    QTest::newRow("inside") << 2.0 << 0.1 << 2.0 << true << "";
    QTest::newRow("too far") << 6.0 << 0.0 << 0.0 << false << "range 6.00 m > 4.00 m";
    QTest::newRow("off to the side") << 2.0 << 0.6 << 0.0 << false << "lateral offset 0.60 m";
    QTest::newRow("turned away") << 2.0 << 0.0 << 30.0 << false << "yaw error 30.00 deg";
  }
  void envelopeLightFollowsThePose() {
    QFETCH(double, xi);
    QFETCH(double, mu);
    QFETCH(double, yaw_error_deg);
    QFETCH(bool, inside);
    QFETCH(QString, reason);
    ui::ManualDockingPanel panel;
    panel.beginRun();
    QCOMPARE(panel.valueText(QStringLiteral("light")), QStringLiteral("outside"));  // nothing seen yet
    for (int i = 0; i <= 10; ++i) panel.showResult(resultWithPose(i * 100'000'000LL, {xi, mu, 0.0}, yaw_error_deg));
    QCOMPARE(panel.valueText(QStringLiteral("light")), inside ? QStringLiteral("inside") : QStringLiteral("outside"));
    if (inside) {
      QVERIFY2(panel.valueText(QStringLiteral("inside_time")).startsWith(QStringLiteral("inside for 1.0 s")),
               qPrintable(panel.valueText(QStringLiteral("inside_time"))));
    } else {
      QVERIFY2(panel.valueText(QStringLiteral("reason")).contains(reason), qPrintable(panel.valueText(QStringLiteral("reason"))));
    }
    // The light goes off when the UUV leaves, and on again when it comes back.
    panel.showResult(resultWithPose(1'100'000'000LL, {8.0, 0.0, 0.0}));
    QCOMPARE(panel.valueText(QStringLiteral("light")), QStringLiteral("outside"));
    panel.showResult(resultWithPose(1'200'000'000LL, {2.0, 0.0, 0.0}));
    QCOMPARE(panel.valueText(QStringLiteral("light")), QStringLiteral("inside"));
  }

  void dockedAndSummarySaved() {
    QTemporaryDir directory;
    QVERIFY(directory.isValid());
    ui::ManualDockingPanel panel;
    panel.setSummaryDirectory(directory.path());
    panel.beginRun();
    for (int i = 0; i <= 25; ++i) panel.showResult(resultWithPose(i * 100'000'000LL, {1.2, 0.0, 0.0}));
    QCOMPARE(panel.valueText(QStringLiteral("docked")), QStringLiteral("DOCKED"));
    QSignalSpy ended(&panel, &ui::ManualDockingPanel::runEnded);
    auto* end = panel.findChild<QPushButton*>(QStringLiteral("endManualRun"));
    QVERIFY(end);
    QTest::mouseClick(end, Qt::LeftButton);
    QCOMPARE(ended.count(), 1);
    QVERIFY(!panel.runActive());
    QVERIFY2(panel.valueText(QStringLiteral("summary")).contains(QStringLiteral("DOCKED at 2.0 s")),
             qPrintable(panel.valueText(QStringLiteral("summary"))));
    auto saved = core::readJsonObject(directory.filePath(QStringLiteral("run_summary.json")).toStdString());
    QVERIFY2(saved, saved.error().c_str());
    QCOMPARE(saved->value("frames").toInt(), 26);
    QCOMPARE(saved->value("docked").toObject().value("by_truth").toBool(), true);
  }

  // The whole console on the real simulator: Start manual run, then W with a 0.5 m/s step.
  // The command reaches the source a frame or two after the key press, so the tolerance is
  // rate x two frame periods.
  void keyPressMovesTheSimulatedUuv() {
    auto registry = ui::makeDefaultRegistry();
    QVERIFY(registry->find(core::PluginKind::Source, "simulator"));
    ui::MainWindow window(registry);
    window.resize(1400, 900);
    window.show();
    ui::ManualDockingPanel* panel = window.manualDockingPanel();
    QVERIFY(panel);
    QVERIFY2(panel->isEnabled(), qPrintable(panel->toolTip()));  // resources/config/manual_docking.json read
    QSignalSpy started(&window, &ui::MainWindow::sessionStarted);
    auto* start = panel->findChild<QPushButton*>(QStringLiteral("startManualRun"));
    QVERIFY(start);
    QTest::mouseClick(start, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(started.count() == 1, 10000);
    QVERIFY(panel->runActive());
    const double frame_period_s =
        1.0 / window.session()->runner().valuesOf("simulator").getDouble("frame_rate_hz", 10.0);
    QCOMPARE(window.session()->runner().valuesOf("simulator").getString("scenario", ""), std::string("manual"));

    std::vector<std::pair<double, double>> xi_by_time;  // (frame time s, true xi m)
    connect(window.dispatcher(), &ui::ResultDispatcher::resultReady, this,
            [&xi_by_time](const std::shared_ptr<const core::FrameResult>& result) {
              if (result && result->frame && result->frame->truth)
                xi_by_time.emplace_back(result->frame->timestamp_s(), result->frame->truth->pose.position_m.x());
            });
    QTRY_VERIFY_WITH_TIMEOUT(xi_by_time.size() >= 5, 15000);
    // Nothing commanded: the UUV holds its start range.
    QCOMPARE(xi_by_time.back().second, 8.0);

    panel->findChild<QDoubleSpinBox*>(QStringLiteral("linearStep"))->setValue(0.5);
    panel->setFocus();
    const double pressed_at_s = xi_by_time.back().first;
    QTest::keyClick(panel, Qt::Key_W);
    QCOMPARE(panel->rates().surge_mps, 0.5);
    const std::size_t seen = xi_by_time.size();
    QTRY_VERIFY_WITH_TIMEOUT(xi_by_time.size() >= seen + 20, 20000);
    const auto [last_s, last_xi] = xi_by_time.back();
    const double expected_m = 0.5 * (last_s - pressed_at_s);
    const double moved_m = 8.0 - last_xi;
    qInfo("surge 0.5 m/s: moved %.3f m in %.2f s of frame time (expected %.3f m)", moved_m, last_s - pressed_at_s,
          expected_m);
    QVERIFY2(std::abs(moved_m - expected_m) <= 0.5 * 2.0 * frame_period_s + 1e-9,
             qPrintable(QStringLiteral("moved %1 m in %2 s of frame time, expected %3 m")
                            .arg(moved_m)
                            .arg(last_s - pressed_at_s)
                            .arg(expected_m)));
    // The motion is the commanded rate frame to frame: exactly 0.05 m a 0.1 s frame at 0.5 m/s.
    const auto& [before_s, before_xi] = xi_by_time[xi_by_time.size() - 2];
    QVERIFY(std::abs((before_xi - last_xi) - 0.5 * (last_s - before_s)) < 1e-9);
    // Pose kept across the live change: it did not jump back to the start.
    QVERIFY(last_xi < 8.0 - 0.5);
    window.close();
  }
};

QTEST_MAIN(TestManualDockingPanel)
#include "tst_manual_docking_panel.moc"
