// The band controller on a simple plant: blob area proportional to log exposure,
// area = slope * ln(E / E0) (a blurred spot's area above a threshold). It must bring the area
// into the band and hold it there without hunting, also while E0 falls (the UUV approaching).
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "docksight/tracking/band_exposure_controller.hpp"
#include "docksight/tracking/report_exposure_controller.hpp"
#include "docksight/tracking/tracker_settings.hpp"

using namespace docksight::core;

namespace {

double plantArea(double slope_px, double exposure_us, double threshold_exposure_us) {
  return std::max(0.0, slope_px * std::log(exposure_us / threshold_exposure_us));
}

// The reversal-hold cases: the default band with a 1 s hold, and a small blob (10 px at
// 100 us, at time 0) that asks for more light.
BandExposureSettings holdingOneSecond() {
  BandExposureSettings settings = defaultTrackerSettings().band;
  settings.reverse_hold_s = 1.0;
  return settings;
}

ExposureMeasurement smallBlob(std::optional<int> track_id) {
  ExposureMeasurement m;
  m.has_blob = true;
  m.blob_track_id = track_id;
  m.applied_exposure_us = 100.0;
  m.blob_area_px = 10.0;
  m.frame_time_s = 0.0;
  return m;
}

struct Run final {
  int reversals = 0;
  int commands = 0;
  int in_band_frames = 0;
  int frames = 0;
  double final_area_px = 0.0;
  double first_exposure_us = 0.0;
  double final_exposure_us = 0.0;
};

// Frames at 10 Hz; the camera applies each command before the next frame. E0 goes from
// e0_start to e0_end geometrically; `skip` first frames are not counted in the band figures.
Run simulate(ExposureController& controller, double slope_px, double start_us, double e0_start_us,
             double e0_end_us, int frames, int skip) {
  Run run;
  run.first_exposure_us = start_us;
  double exposure_us = start_us;
  int last_direction = 0;
  const ExposureLimits limits{1.0, 1.0e6};
  for (int i = 0; i < frames; ++i) {
    const double fraction = frames > 1 ? static_cast<double>(i) / (frames - 1) : 0.0;
    const double e0 = e0_start_us * std::pow(e0_end_us / e0_start_us, fraction);
    ExposureMeasurement m;
    m.frame_time_s = 0.1 * i;
    m.applied_exposure_us = exposure_us;
    m.blob_area_px = plantArea(slope_px, exposure_us, e0);
    m.has_blob = m.blob_area_px > 0.0;
    m.peak_fraction = 1.0;
    m.saturated_fraction = 0.3;
    if (i >= skip) {
      ++run.frames;
      if (m.blob_area_px >= controller.targetLowAreaPx() && m.blob_area_px <= controller.targetHighAreaPx()) {
        ++run.in_band_frames;
      }
    }
    if (const auto command = controller.update(m, limits)) {
      const int direction = *command > exposure_us ? 1 : -1;
      if (last_direction != 0 && direction != last_direction) ++run.reversals;
      last_direction = direction;
      ++run.commands;
      exposure_us = *command;
    }
    run.final_area_px = plantArea(slope_px, exposure_us, e0);
  }
  run.final_exposure_us = exposure_us;
  return run;
}

}  // namespace

class TestBandExposureController final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void convergesWithoutHunting_data() {
    QTest::addColumn<double>("slope_px");
    QTest::addColumn<double>("start_us");
    QTest::newRow("shallow plant, from short") << 15.0 << 20.0;
    QTest::newRow("moderate plant, from short") << 40.0 << 20.0;
    QTest::newRow("steep plant, from short") << 150.0 << 11.0;
    QTest::newRow("steep plant, from long") << 150.0 << 5000.0;
    QTest::newRow("moderate plant, from long") << 40.0 << 100000.0;
  }
  void convergesWithoutHunting() {
    QFETCH(double, slope_px);
    QFETCH(double, start_us);
    BandExposureController controller(defaultTrackerSettings().band);
    const double e0_us = 10.0;
    const Run run = simulate(controller, slope_px, start_us, e0_us, e0_us, 100, 0);
    qInfo("slope %.0f px: %d commands, %d reversals, final area %.1f px", slope_px, run.commands, run.reversals,
          run.final_area_px);
    QVERIFY(run.final_area_px >= controller.targetLowAreaPx());
    QVERIFY(run.final_area_px <= controller.targetHighAreaPx());
    QVERIFY2(run.reversals <= 1, "the controller hunts");
    // Once arrived it stays put: no command at all in the last half of the run.
    BandExposureController again(defaultTrackerSettings().band);
    const Run longer = simulate(again, slope_px, start_us, e0_us, e0_us, 200, 0);
    QCOMPARE(longer.commands, run.commands);
  }

  // The UUV approaching: the exposure that keeps the area falls by two orders of magnitude.
  void followsApproach_data() {
    QTest::addColumn<double>("slope_px");
    QTest::newRow("moderate") << 40.0;
    QTest::newRow("steep") << 120.0;
  }
  void followsApproach() {
    QFETCH(double, slope_px);
    BandExposureController controller(defaultTrackerSettings().band);
    const Run run = simulate(controller, slope_px, 20000.0, 2000.0, 20.0, 600, 50);
    const double in_band = static_cast<double>(run.in_band_frames) / run.frames;
    qInfo("approach, slope %.0f px: %.1f %% of frames in band, %d commands, %d reversals, exposure %.0f -> %.1f us",
          slope_px, 100.0 * in_band, run.commands, run.reversals, run.first_exposure_us, run.final_exposure_us);
    QVERIFY(in_band >= 0.9);
    QVERIFY(run.reversals <= 2);
    QVERIFY(run.first_exposure_us / run.final_exposure_us >= 50.0);
  }

  void elasticityIsLearned() {
    BandExposureController controller(defaultTrackerSettings().band);
    const double slope_px = 60.0;
    const Run run = simulate(controller, slope_px, 12.0, 10.0, 10.0, 30, 0);
    // The plant's area = slope ln(exposure / threshold) has the elasticity slope / area at the
    // area where the controller settled.
    const double expected = slope_px / run.final_area_px;
    QVERIFY2(controller.elasticity() > 0.5 * expected && controller.elasticity() < 2.0 * expected,
             qPrintable(QString::number(controller.elasticity())));
  }

  void saturationAndPeakNudges_data() {
    QTest::addColumn<double>("area_px");
    QTest::addColumn<double>("saturated_fraction");
    QTest::addColumn<double>("peak_fraction");
    QTest::addColumn<int>("expected_direction");  // +1 up, -1 down, 0 none
    const BandExposureSettings s = defaultTrackerSettings().band;
    const double centre = 0.5 * (s.low_area_px + s.high_area_px);
    QTest::newRow("saturated above centre: down") << centre + 5.0 << 0.95 << 1.0 << -1;
    QTest::newRow("saturated below centre: hold") << centre - 5.0 << 0.95 << 1.0 << 0;
    QTest::newRow("dim below centre: up") << centre - 5.0 << 0.0 << 0.3 << 1;
    QTest::newRow("dim above centre: hold") << centre + 5.0 << 0.0 << 0.3 << 0;
    QTest::newRow("fine: hold") << centre << 0.5 << 0.9 << 0;
  }
  void saturationAndPeakNudges() {
    QFETCH(double, area_px);
    QFETCH(double, saturated_fraction);
    QFETCH(double, peak_fraction);
    QFETCH(int, expected_direction);
    BandExposureController controller(defaultTrackerSettings().band);
    ExposureMeasurement m;
    m.has_blob = true;
    m.applied_exposure_us = 100.0;
    m.blob_area_px = area_px;
    m.saturated_fraction = saturated_fraction;
    m.peak_fraction = peak_fraction;
    const auto command = controller.update(m, {});
    const int direction = command ? (*command > 100.0 ? 1 : -1) : 0;
    QCOMPARE(direction, expected_direction);
  }

  // A blob that does not grow as the exposure rises is not one exposure helps: a saturated
  // fragment of an overexposed glow, or a glint. The controller never raises on a saturated
  // blob, and stops raising max_unanswered_raise_ratio above where the blob last grew.
  void unansweredRaisesStop_data() {
    QTest::addColumn<double>("saturated_fraction");
    QTest::addColumn<bool>("lowers");
    QTest::newRow("saturated fragment: lowered") << 1.0 << true;
    QTest::newRow("unsaturated, not growing: raises stop") << 0.3 << false;
  }
  void unansweredRaisesStop() {
    QFETCH(double, saturated_fraction);
    QFETCH(bool, lowers);
    const BandExposureSettings settings = defaultTrackerSettings().band;
    BandExposureController controller(settings);
    const ExposureLimits limits{1.0, 1.0e7};
    double exposure_us = 500.0;
    double highest_us = exposure_us;
    for (int i = 0; i < 40; ++i) {
      ExposureMeasurement m;
      m.frame_time_s = 0.1 * i;
      m.applied_exposure_us = exposure_us;
      m.has_blob = true;
      m.blob_track_id = 1;
      m.blob_area_px = 12.0;  // far below the band, whatever the exposure
      m.peak_fraction = 1.0;
      m.saturated_fraction = saturated_fraction;
      if (const auto command = controller.update(m, limits)) exposure_us = *command;
      highest_us = std::max(highest_us, exposure_us);
    }
    if (lowers) {
      QVERIFY(exposure_us < 500.0);
      QCOMPARE(highest_us, 500.0);
    } else {
      QVERIFY(highest_us <= 500.0 * settings.max_unanswered_raise_ratio * (1.0 + 1e-9));
      QVERIFY(highest_us > 500.0);  // it did try
    }
  }

  void noQuickReversal() {
    BandExposureController controller(holdingOneSecond());
    ExposureMeasurement m = smallBlob(std::nullopt);
    const auto up = controller.update(m, {});
    QVERIFY(up && *up > 100.0);
    m.applied_exposure_us = *up;
    m.blob_area_px = 200.0;  // overshoot (e.g. the UUV closed in): down wanted
    m.frame_time_s = 0.5;
    QVERIFY(!controller.update(m, {}).has_value());
    m.frame_time_s = 1.2;
    const auto down = controller.update(m, {});
    QVERIFY(down && *down < m.applied_exposure_us);
  }

  // Another LED's blob is no response to the last step: the reversal hold made for the old
  // LED does not keep the new one out of the band, and no slope is learned from the jump.
  void anotherLedLiftsTheReversalHold() {
    const BandExposureSettings settings = holdingOneSecond();
    BandExposureController controller(settings);
    ExposureMeasurement m = smallBlob(3);
    const auto up = controller.update(m, {});
    QVERIFY(up && *up > 100.0);
    // Half a second later the watched blob is another LED's, far too large: down at once (for
    // the same LED, noQuickReversal shows the hold).
    m.applied_exposure_us = *up;
    m.blob_track_id = 4;
    m.blob_area_px = 200.0;
    m.frame_time_s = 0.5;
    const auto down = controller.update(m, {});
    QVERIFY(down && *down < m.applied_exposure_us);
    // Had the jump 10 -> 200 px been learned as the response to the up step, the learned
    // elasticity would make the step differ from a fresh controller's.
    BandExposureController fresh(settings);
    const auto fresh_down = fresh.update(m, {});
    QVERIFY(fresh_down.has_value());
    QCOMPARE(*down, *fresh_down);
  }

  // Two LEDs handed back and forth (a detector finding one of them on alternate frames): the
  // return to the LED watched just before is no new LED, and the reversal hold still stands, so
  // the exposure does not go up and down on alternate frames.
  void aReturnToTheLastLedKeepsTheHold() {
    BandExposureController controller(holdingOneSecond());
    ExposureMeasurement m = smallBlob(3);
    const auto up = controller.update(m, {});
    QVERIFY(up && *up > 100.0);
    m.applied_exposure_us = *up;
    m.blob_track_id = 4;  // another LED, too large: down at once
    m.blob_area_px = 200.0;
    m.frame_time_s = 0.1;
    const auto down = controller.update(m, {});
    QVERIFY(down && *down < m.applied_exposure_us);
    m.applied_exposure_us = *down;
    m.blob_track_id = 3;  // back to the first, small again: up is a reversal within the hold
    m.blob_area_px = 10.0;
    m.frame_time_s = 0.2;
    QVERIFY(!controller.update(m, {}).has_value());
    m.frame_time_s = 1.2;  // the hold is over
    const auto again = controller.update(m, {});
    QVERIFY(again && *again > m.applied_exposure_us);
  }

  void limitsAndBadInput() {
    BandExposureController controller(defaultTrackerSettings().band);
    ExposureMeasurement m;
    m.has_blob = true;
    m.applied_exposure_us = 100.0;
    m.blob_area_px = 1.0;
    const auto command = controller.update(m, {1.0, 120.0});
    QVERIFY(command && *command <= 120.0);
    m.applied_exposure_us = 120.0;
    QVERIFY(!controller.update(m, {1.0, 120.0}).has_value());  // pinned at the limit
    m.blob_area_px = std::nan("");
    QVERIFY(!controller.update(m, {}).has_value());
    m.blob_area_px = 10.0;
    m.has_blob = false;
    QVERIFY(!controller.update(m, {}).has_value());
  }

  // For the record: the report's fixed 20 % step on a steep plant crosses the band back and
  // forth, which is what the band controller is for.
  void comparedWithReportRule() {
    ReportExposureController report(defaultTrackerSettings().report);
    BandExposureController band(defaultTrackerSettings().band);
    const Run report_run = simulate(report, 250.0, 11.5, 10.0, 10.0, 100, 0);
    const Run band_run = simulate(band, 250.0, 11.5, 10.0, 10.0, 100, 0);
    qInfo("steep plant: report rule %d reversals, band controller %d", report_run.reversals, band_run.reversals);
    QVERIFY(band_run.reversals <= report_run.reversals);
    QVERIFY(band_run.reversals <= 1);
  }
};

QTEST_GUILESS_MAIN(TestBandExposureController)
#include "tst_band_exposure_controller.moc"
