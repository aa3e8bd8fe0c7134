// The report's exposure rule, step by step: under 40 px +20 %, over 70 px -20 %, within limits.
#include <QtTest>

#include <cmath>
#include <optional>

#include "docksight/tracking/report_exposure_controller.hpp"
#include "docksight/tracking/tracker_settings.hpp"

using namespace docksight::core;

class TestReportExposureController final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void rule_data() {
    QTest::addColumn<double>("area_px");
    QTest::addColumn<double>("applied_us");
    QTest::addColumn<double>("min_us");
    QTest::addColumn<double>("max_us");
    QTest::addColumn<bool>("expect_command");
    QTest::addColumn<double>("expected_us");
    const ReportExposureSettings s = defaultTrackerSettings().report;
    const double up = 1.0 + s.step_fraction;
    const double down = 1.0 - s.step_fraction;
    QTest::newRow("small blob: up") << 10.0 << 1000.0 << 1.0 << 1e6 << true << 1000.0 * up;
    QTest::newRow("just under low: up") << s.low_area_px - 0.5 << 500.0 << 1.0 << 1e6 << true << 500.0 * up;
    QTest::newRow("at low: hold") << s.low_area_px << 500.0 << 1.0 << 1e6 << false << 0.0;
    QTest::newRow("inside: hold") << 55.0 << 500.0 << 1.0 << 1e6 << false << 0.0;
    QTest::newRow("at high: hold") << s.high_area_px << 500.0 << 1.0 << 1e6 << false << 0.0;
    QTest::newRow("just over high: down") << s.high_area_px + 0.5 << 500.0 << 1.0 << 1e6 << true << 500.0 * down;
    QTest::newRow("huge blob: down") << 5000.0 << 20.0 << 1.0 << 1e6 << true << 20.0 * down;
    QTest::newRow("up clamped to max") << 10.0 << 900.0 << 1.0 << 1000.0 << true << 1000.0;
    QTest::newRow("at max: nothing") << 10.0 << 1000.0 << 1.0 << 1000.0 << false << 0.0;
    QTest::newRow("down clamped to min") << 500.0 << 11.0 << 10.0 << 1e6 << true << 10.0;
    QTest::newRow("at min: nothing") << 500.0 << 10.0 << 10.0 << 1e6 << false << 0.0;
  }
  void rule() {
    QFETCH(double, area_px);
    QFETCH(double, applied_us);
    QFETCH(double, min_us);
    QFETCH(double, max_us);
    QFETCH(bool, expect_command);
    QFETCH(double, expected_us);
    ReportExposureController controller(defaultTrackerSettings().report);
    ExposureMeasurement m;
    m.has_blob = true;
    m.blob_area_px = area_px;
    m.applied_exposure_us = applied_us;
    const auto command = controller.update(m, {min_us, max_us});
    QCOMPARE(command.has_value(), expect_command);
    if (command) QVERIFY(std::abs(*command - expected_us) < 1e-9 * expected_us);
  }

  // Step by step on a sequence of blob areas: every command is the applied exposure times the
  // rule's factor, and the camera applies it before the next frame.
  void sequence() {
    const ReportExposureSettings s = defaultTrackerSettings().report;
    ReportExposureController controller(s);
    const double areas[] = {12.0, 20.0, 33.0, 45.0, 80.0, 75.0, 68.0};
    double exposure_us = 100.0;
    for (double area : areas) {
      ExposureMeasurement m;
      m.has_blob = true;
      m.blob_area_px = area;
      m.applied_exposure_us = exposure_us;
      const auto command = controller.update(m, {});
      double factor = 1.0;
      if (area < s.low_area_px) factor = 1.0 + s.step_fraction;
      if (area > s.high_area_px) factor = 1.0 - s.step_fraction;
      QCOMPARE(command.has_value(), factor != 1.0);
      if (command) {
        QVERIFY(std::abs(*command - exposure_us * factor) < 1e-9 * exposure_us);
        exposure_us = *command;
      }
    }
  }

  void customBand() {
    ReportExposureController controller({.low_area_px = 100.0, .high_area_px = 200.0, .step_fraction = 0.5});
    QCOMPARE(controller.targetLowAreaPx(), 100.0);
    QCOMPARE(controller.targetHighAreaPx(), 200.0);
    ExposureMeasurement m;
    m.has_blob = true;
    m.blob_area_px = 50.0;
    m.applied_exposure_us = 10.0;
    const auto command = controller.update(m, {});
    QVERIFY(command.has_value());
    QCOMPARE(*command, 15.0);
  }

  void noBlobOrBadInputHolds_data() {
    QTest::addColumn<bool>("has_blob");
    QTest::addColumn<double>("area_px");
    QTest::addColumn<double>("applied_us");
    QTest::newRow("no blob") << false << 10.0 << 100.0;
    QTest::newRow("nan area") << true << std::nan("") << 100.0;
    QTest::newRow("zero exposure") << true << 10.0 << 0.0;
    QTest::newRow("negative exposure") << true << 10.0 << -5.0;
    QTest::newRow("inf exposure") << true << 10.0 << HUGE_VAL;
  }
  void noBlobOrBadInputHolds() {
    QFETCH(bool, has_blob);
    QFETCH(double, area_px);
    QFETCH(double, applied_us);
    ReportExposureController controller(defaultTrackerSettings().report);
    ExposureMeasurement m;
    m.has_blob = has_blob;
    m.blob_area_px = area_px;
    m.applied_exposure_us = applied_us;
    QVERIFY(!controller.update(m, {}).has_value());
  }
};

QTEST_GUILESS_MAIN(TestReportExposureController)
#include "tst_report_exposure_controller.moc"
