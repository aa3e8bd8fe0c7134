// The tracker's state machine over synthetic detection lists in frame time: every transition,
// persistence, the LED count, distractors, jumps, Lost and its timeout, exposure control in
// each state, regions of interest, the stage schedule's output and bad input.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "docksight/tracking/tracker.hpp"
#include "shipped_configuration.hpp"
#include "tracking_test_support.hpp"

using namespace docksight::core;
using docksight::test::crossPattern;
using docksight::test::parameters;
using docksight::test::syntheticLed;
using docksight::test::syntheticLeds;
using docksight::test::TrackerDriver;

namespace {

// A light whose certainty grows with exposure (ambient glow, marine snow): certainty =
// exposure / full_certainty_us, capped at 1.
Detection ambientAt(cv::Point2d centre, double exposure_us, double full_certainty_us) {
  return syntheticLed(centre, std::min(1.0, exposure_us / full_certainty_us), 30.0);
}

bool nearAny(const cv::Point2d& p, const std::vector<cv::Point2d>& points, double tolerance_px) {
  return std::any_of(points.begin(), points.end(),
                     [&](const cv::Point2d& q) { return std::hypot(p.x - q.x, p.y - q.y) <= tolerance_px; });
}


// A synthetic docking approach: five LEDs (nose and four fins) seen nose-on while the range
// falls linearly. Each LED is a Gaussian spot whose peak is exposure x gain / range^2 and whose
// width grows as the range shrinks; the detector's area is the part above a threshold, its
// certainty follows the report's rules loosely. Detections outside the regions of interest are
// not found, as with the real detectors.
struct ApproachModel final {
  double start_range_m = 13.0;
  double end_range_m = 2.0;
  double duration_s = 60.0;
  double focal_px = 956.0;
  double fin_offset_m = 0.2;
  double gain_per_us_m2 = 5.0e-3;  // peak (fraction of full scale) per us at 1 m
  double threshold_fraction = 0.3;
  double base_sigma_px = 1.0;
  double led_size_m = 0.01;

  double rangeAt(double t_s) const {
    return start_range_m + (end_range_m - start_range_m) * std::clamp(t_s / duration_s, 0.0, 1.0);
  }
  std::vector<Detection> detect(double t_s, double exposure_us, const std::vector<cv::Rect>& rois) const {
    const double range_m = rangeAt(t_s);
    const cv::Point2d centre{348.0, 260.0};
    const double offset_px = focal_px * fin_offset_m / range_m;
    const std::vector<cv::Point2d> leds{centre, centre + cv::Point2d(0, -offset_px), centre + cv::Point2d(offset_px, 0),
                                        centre + cv::Point2d(0, offset_px), centre + cv::Point2d(-offset_px, 0)};
    const double peak = exposure_us * gain_per_us_m2 / (range_m * range_m);
    const double sigma_px = base_sigma_px + focal_px * led_size_m / range_m;
    std::vector<Detection> detections;
    if (peak <= threshold_fraction) return detections;
    const double area_px = 2.0 * std::numbers::pi * sigma_px * sigma_px * std::log(peak / threshold_fraction);
    if (area_px < 1.0) return detections;
    const double certainty = std::min(1.0, peak) * std::min(1.0, area_px / 20.0);
    for (const auto& p : leds) {
      if (!rois.empty() && std::none_of(rois.begin(), rois.end(), [&](const cv::Rect& r) { return r.contains(cv::Point(p)); })) {
        continue;
      }
      Detection d = syntheticLed(p, certainty, area_px);
      d.peak_intensity = 255.0 * std::min(1.0, peak);
      d.saturated_fraction = peak > 1.0 ? std::min(1.0, std::log(peak) / std::log(peak / threshold_fraction)) : 0.0;
      detections.push_back(d);
    }
    return detections;
  }
};

}  // namespace

class TestTracker final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void schemaIsComplete() {
    const ParameterSchema schema = Tracker::schema();
    QVERIFY(schema.size() > 30);
    const auto snake_case = [](const std::string& name) {
      return !name.empty() && name.front() >= 'a' && name.front() <= 'z' &&
             std::all_of(name.begin(), name.end(), [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; });
    };
    for (const auto& spec : schema) {
      QVERIFY2(snake_case(spec.name), spec.name.c_str());
      QVERIFY2(!spec.help.empty(), spec.name.c_str());
      QVERIFY2(validateValue(spec, spec.default_value).isOk(), spec.name.c_str());
    }
    QVERIFY(findSpec(schema, "persistence_s") && findSpec(schema, "lost_timeout_s") &&
            findSpec(schema, "gate_px") && findSpec(schema, "max_speed_px_s") &&
            findSpec(schema, "exposure_controller") && findSpec(schema, "full_scan_every_frames"));
  }

  void startsInitializing() {
    Tracker tracker;
    QVERIFY((tracker.state()) == TrackerState::Initializing);
    QCOMPARE(tracker.exposureController().id(), std::string("report"));
  }

  // Initializing: from a long exposure, shorter while the glow is a candidate; then hold.
  void initializingShortensUntilNothingSeen_data() {
    QTest::addColumn<double>("full_certainty_us");
    QTest::newRow("bright ambient") << 200.0;
    QTest::newRow("moderate ambient") << 5000.0;
    QTest::newRow("dim ambient") << 300000.0;
  }
  void initializingShortensUntilNothingSeen() {
    QFETCH(double, full_certainty_us);
    TrackerDriver driver;
    const TrackerSettings s = driver.tracker.settings();
    double entered_hold_s = -1.0;
    double transition_s = -1.0;
    std::vector<double> applied_history;
    for (int i = 0; i < 500 && transition_s < 0.0; ++i) {
      const double t = driver.time_s;
      const std::vector<Detection> glow{ambientAt({400.0, 100.0}, driver.exposure_us, full_certainty_us)};
      // The last run of frames without a candidate, once the start exposure is applied.
      if (glow[0].certainty >= s.init_min_certainty || driver.commands_us.empty()) {
        entered_hold_s = -1.0;
      } else if (entered_hold_s < 0.0) {
        entered_hold_s = t;
      }
      applied_history.push_back(driver.exposure_us);
      const auto output = driver.step(glow);
      if (output.state == TrackerState::Acquiring) transition_s = t;
    }
    QVERIFY(transition_s >= 0.0);
    QVERIFY(driver.sawEvent("Initializing -> Acquiring: no candidate above certainty"));
    // The first command is the long start exposure.
    QVERIFY(!driver.commands_us.empty());
    QCOMPARE(driver.commands_us.front(), std::min(s.init_start_exposure_us, driver.exposure_max_us));
    // Then only shorter, by the step each time.
    for (std::size_t i = 1; i < driver.commands_us.size(); ++i) {
      QVERIFY(std::abs(driver.commands_us[i] / driver.commands_us[i - 1] - s.init_exposure_step) < 1e-9);
    }
    // It stopped at the first exposure without a candidate: one step longer would have had one.
    const double held_us = driver.exposure_us;
    QVERIFY(held_us / full_certainty_us < s.init_min_certainty);
    QVERIFY(held_us / s.init_exposure_step / full_certainty_us >= s.init_min_certainty);
    // And held it for the hold time (frame time) before moving on.
    QVERIFY(transition_s - entered_hold_s >= s.init_hold_s - 1e-9);
    QVERIFY(transition_s - entered_hold_s < s.init_hold_s + 2.0 * driver.frame_interval_s);
  }

  // An approaching UUV's LED brightens: shed by a shortening, it comes back at the same place.
  // Shortening again for it would chase it (and dim its neighbours away) until the timeout; it
  // is not chased once it has stayed away init_return_min_absence_s. One back sooner (a light
  // at the threshold) still counts, and 0 switches the rule off.
  void initializingDoesNotChaseABrighteningLight_data() {
    QTest::addColumn<double>("min_absence_s");
    QTest::newRow("rule on") << 1.0;
    QTest::newRow("rule off") << 0.0;
  }
  void initializingDoesNotChaseABrighteningLight() {
    QFETCH(double, min_absence_s);
    TrackerDriver driver;
    QVERIFY(driver.tracker.setParameters(parameters({{"init_return_min_absence_s", min_absence_s}})).isOk());
    const double start_us = driver.tracker.settings().init_start_exposure_us;
    double acquiring_s = -1.0, acquiring_exposure_us = 0.0;
    for (int i = 0; i < 200 && acquiring_s < 0.0; ++i) {
      // Certainty in proportion to the exposure, growing by its start value each second.
      const double certainty = std::min(1.0, 0.3 * driver.exposure_us / start_us * (1.0 + driver.time_s));
      const double t = driver.time_s;
      const double exposure_us = driver.exposure_us;
      if (driver.step({syntheticLed({348.0, 260.0}, certainty, 30.0)}).state == TrackerState::Acquiring) {
        acquiring_s = t;
        acquiring_exposure_us = exposure_us;
      }
    }
    QVERIFY2(acquiring_s >= 0.0, "never left Initializing");
    const std::size_t shortenings = driver.commands_us.size() - 1;  // after the start exposure
    if (min_absence_s > 0.0) {
      // Shed at 0.5 x start, back after 0.5 s (too soon: shortened again); shed at 0.25 x start,
      // back after 1.6 s: not chased, and the hold runs out.
      QCOMPARE(shortenings, std::size_t{2});
      QCOMPARE(acquiring_exposure_us, 0.25 * start_us);
      QVERIFY2(driver.sawEvent("1 brightening light a shortening shed and not chased"), qPrintable(QString::fromStdString(driver.events.back())));
      QVERIFY(acquiring_s < driver.tracker.settings().init_timeout_s);
    } else {
      QVERIFY2(shortenings >= 3, qPrintable(QString::number(shortenings)));
      QVERIFY(acquiring_exposure_us < 0.25 * start_us);
      QVERIFY(!driver.sawEvent("brightening light"));
    }
  }

  void initializingHoldRestartsOnCandidate() {
    TrackerDriver driver;
    const TrackerSettings s = driver.tracker.settings();
    // Settle at the start exposure with nothing seen, then a bright candidate mid-hold.
    for (int i = 0; i < 5; ++i) driver.step({});
    const double before_us = driver.exposure_us;
    const auto output = driver.step({syntheticLed({200.0, 200.0}, 1.0)});
    QVERIFY(output.exposure_command_us.has_value());
    QVERIFY(*output.exposure_command_us < before_us);
    const double restart_s = driver.time_s;
    double transition_s = -1.0;
    for (int i = 0; i < 100 && transition_s < 0.0; ++i) {
      const double t = driver.time_s;
      if (driver.step({}).state == TrackerState::Acquiring) transition_s = t;
    }
    QVERIFY(transition_s - restart_s >= s.init_hold_s - driver.frame_interval_s - 1e-9);
  }

  void initializingAtShortestExposure() {
    TrackerDriver driver;
    driver.exposure_min_us = 50.0;
    bool acquiring = false;
    for (int i = 0; i < 300 && !acquiring; ++i) {
      acquiring = driver.step({syntheticLed({100.0, 100.0}, 1.0)}).state == TrackerState::Acquiring;
    }
    QVERIFY(acquiring);
    QCOMPARE(driver.exposure_us, driver.exposure_min_us);
    QVERIFY(driver.sawEvent("remain at the shortest exposure"));
  }

  // A recording: commands are advisory and the exposure never changes; Initializing cannot
  // shorten anything, so it holds and moves on.
  void initializingOnRecording() {
    TrackerDriver driver;
    driver.exposure_control = false;
    driver.exposure_us = 2000.0;
    bool acquiring = false;
    for (int i = 0; i < 100 && !acquiring; ++i) {
      acquiring = driver.step({syntheticLed({100.0, 100.0}, 1.0)}).state == TrackerState::Acquiring;
    }
    QVERIFY(acquiring);
    QCOMPARE(driver.exposure_us, 2000.0);
    QVERIFY(!driver.commands_us.empty());  // what it would have sent
    QVERIFY(driver.sawEvent("exposure not controllable"));
  }

  // A video file or image folder: the exposure is unknown (0 here, as Frame leaves it). The
  // tracker still acquires, tracks and loses the LEDs, but builds no command from it and does
  // not complain about it on every frame.
  void unknownExposureBuildsNoCommand() {
    TrackerDriver driver;
    driver.exposure_control = false;
    driver.exposure_known = false;
    driver.exposure_us = 0.0;
    const auto leds = crossPattern();
    QVERIFY(driver.runToTracking(leds, 0.9));
    for (int i = 0; i < 5; ++i) driver.step(syntheticLeds(leds, 0.9, 500.0));  // far above the band
    bool lost = false;
    for (int i = 0; i < 60; ++i) lost = lost || driver.step({}).state == TrackerState::Lost;
    QVERIFY(lost);
    QCOMPARE(driver.commands_us.size(), std::size_t{0});
    QVERIFY(!driver.sawEvent("applied exposure"));
    QVERIFY(!driver.sawEvent("nan"));
    QVERIFY(!driver.sawEvent(" 0 us"));
    QVERIFY(driver.sawEvent("at an unknown exposure"));
  }

  // Acquiring: stationary candidates are reported after the persistence time, not before.
  void acquiringPersistence_data() {
    QTest::addColumn<double>("persistence_s");
    QTest::addColumn<double>("certainty");
    QTest::newRow("0.5 s") << 0.5 << 0.2;
    QTest::newRow("1 s") << 1.0 << 0.2;
    QTest::newRow("2 s, dim") << 2.0 << 0.12;
    QTest::newRow("3 s, bright") << 3.0 << 0.9;
  }
  void acquiringPersistence() {
    QFETCH(double, persistence_s);
    QFETCH(double, certainty);
    TrackerDriver driver;
    QVERIFY(driver.tracker.setParameters(parameters({{"persistence_s", persistence_s}})).isOk());
    QVERIFY(driver.runToAcquiring());
    const double first_s = driver.time_s;
    const auto leds = crossPattern();
    double tracking_s = -1.0;
    TrackerOutput output;
    for (int i = 0; i < 200 && tracking_s < 0.0; ++i) {
      const double t = driver.time_s;
      output = driver.step(syntheticLeds(leds, certainty));
      if (output.state == TrackerState::Tracking) {
        tracking_s = t;
      } else {
        QVERIFY(output.tracks.empty());  // nothing reported before
        QVERIFY((output.state) == TrackerState::Acquiring);
      }
    }
    QVERIFY(tracking_s >= 0.0);
    QVERIFY(tracking_s - first_s >= persistence_s - 1e-9);
    QVERIFY(tracking_s - first_s < persistence_s + 1.5 * driver.frame_interval_s);
    QCOMPARE(output.tracks.size(), leds.size());
    QVERIFY(driver.sawEvent("Acquiring -> Tracking: 4 tracks persisted"));
    for (const Track& track : output.tracks) {
      QVERIFY(track.confirmed);
      QVERIFY(track.detection_index >= 0 && track.detection_index < static_cast<int>(leds.size()));
      QCOMPARE(track.position_px, leds[static_cast<std::size_t>(track.detection_index)]);
    }
  }

  void acquiringNeedsStillAndCertainCandidates_data() {
    QTest::addColumn<double>("speed_px_s");
    QTest::addColumn<double>("certainty");
    QTest::newRow("moving") << 30.0 << 0.5;
    QTest::newRow("too dim") << 0.0 << 0.05;
  }
  void acquiringNeedsStillAndCertainCandidates() {
    QFETCH(double, speed_px_s);
    QFETCH(double, certainty);
    TrackerDriver driver;
    QVERIFY(driver.runToAcquiring());
    const double start_s = driver.time_s;
    for (int i = 0; i < 100; ++i) {
      const cv::Point2d p{100.0 + speed_px_s * (driver.time_s - start_s), 300.0};
      QVERIFY((driver.step({syntheticLed(p, certainty)}).state) == TrackerState::Acquiring);
    }
  }

  void acquireMinTracks() {
    TrackerDriver driver;
    QVERIFY(driver.tracker.setParameters(parameters({{"acquire_min_tracks", std::int64_t{3}}})).isOk());
    QVERIFY(driver.runToAcquiring());
    for (int i = 0; i < 60; ++i) {
      QVERIFY((driver.step(syntheticLeds({{100.0, 100.0}, {130.0, 100.0}})).state) == TrackerState::Acquiring);
    }
    QVERIFY(driver.runToTracking({{100.0, 100.0}, {130.0, 100.0}, {115.0, 120.0}}));
  }

  // No more confirmed tracks than LEDs on the UUV.
  void ledCountCap_data() {
    QTest::addColumn<int>("led_count");
    QTest::addColumn<int>("visible");
    QTest::newRow("3 of 6") << 3 << 6;
    QTest::newRow("5 of 7") << 5 << 7;
    QTest::newRow("5 of 4") << 5 << 4;
  }
  void ledCountCap() {
    QFETCH(int, led_count);
    QFETCH(int, visible);
    TrackerDriver driver;
    driver.led_count = static_cast<std::size_t>(led_count);
    std::vector<cv::Point2d> leds;
    for (int i = 0; i < visible; ++i) leds.emplace_back(200.0 + 12.0 * i, 200.0 + 5.0 * (i % 2));
    QVERIFY(driver.runToTracking(leds));
    for (int i = 0; i < 80; ++i) {
      const auto output = driver.step(syntheticLeds(leds));
      QVERIFY(static_cast<int>(output.tracks.size()) <= led_count);
      if (i == 79) QCOMPARE(static_cast<int>(output.tracks.size()), std::min(led_count, visible));
    }
  }

  // All LEDs hidden for a while: short gaps are bridged, 2 s goes Lost and comes back to
  // Tracking, past the timeout goes to Initializing.
  void hiddenLeds_data() {
    QTest::addColumn<double>("hidden_s");
    QTest::addColumn<bool>("expect_lost");
    QTest::addColumn<bool>("expect_initializing");
    const TrackerSettings s = defaultTrackerSettings();
    QTest::newRow("short gap") << s.lost_after_s * 0.5 << false << false;
    QTest::newRow("2 s") << 2.0 << true << false;
    QTest::newRow("past the timeout") << s.lost_timeout_s + 1.0 << true << true;
  }
  void hiddenLeds() {
    QFETCH(double, hidden_s);
    QFETCH(bool, expect_lost);
    QFETCH(bool, expect_initializing);
    TrackerDriver driver;
    const TrackerSettings s = driver.tracker.settings();
    const auto leds = crossPattern();
    QVERIFY(driver.runToTracking(leds));
    for (int i = 0; i < 5; ++i) driver.step(syntheticLeds(leds));
    const double hide_s = driver.time_s;
    double lost_at_s = -1.0;
    while (driver.time_s < hide_s + hidden_s - 1e-9) {
      const double t = driver.time_s;
      const auto output = driver.step({});
      if (output.state == TrackerState::Lost && lost_at_s < 0.0) lost_at_s = t;
      QVERIFY(output.tracks.empty());
    }
    QCOMPARE(lost_at_s >= 0.0, expect_lost);
    if (expect_lost) {
      QVERIFY(lost_at_s - hide_s >= s.lost_after_s - driver.frame_interval_s - 1e-9);
      QVERIFY(lost_at_s - hide_s <= s.lost_after_s + driver.frame_interval_s + 1e-9);
      QVERIFY(driver.sawEvent("Tracking -> Lost: no confirmed track seen for"));
    }
    QCOMPARE(driver.tracker.state() == TrackerState::Initializing, expect_initializing);
    if (expect_initializing) {
      QVERIFY(driver.sawEvent("Lost -> Initializing"));
      return;
    }
    // They come back.
    const double back_s = driver.time_s;
    double tracking_s = -1.0;
    for (int i = 0; i < 50 && tracking_s < 0.0; ++i) {
      const double t = driver.time_s;
      if (driver.step(syntheticLeds(leds)).state == TrackerState::Tracking) tracking_s = t;
    }
    QVERIFY(tracking_s >= 0.0);
    if (expect_lost) {
      QVERIFY(driver.sawEvent("Lost -> Tracking"));
      QVERIFY(tracking_s - back_s >= s.reacquire_s - 1e-9);
      QVERIFY(tracking_s - back_s < s.persistence_s);  // the old tracks, not a fresh acquisition
    } else {
      QCOMPARE(tracking_s, back_s);
    }
  }

  // Lost raises the exposure gradually, never past its factor or the source's maximum.
  void lostRaisesExposure_data() {
    QTest::addColumn<double>("maximum_us");
    QTest::newRow("room to grow") << 1.0e6;
    QTest::newRow("source limit") << 2500.0;
  }
  void lostRaisesExposure() {
    QFETCH(double, maximum_us);
    TrackerDriver driver;
    driver.exposure_max_us = maximum_us;
    const TrackerSettings s = driver.tracker.settings();
    const auto leds = crossPattern();
    QVERIFY(driver.runToTracking(leds, 0.9));
    // Hold the blob in band so the tracking controller stays quiet.
    driver.exposure_us = 1000.0;
    for (int i = 0; i < 5; ++i) driver.step(syntheticLeds(leds, 0.9, 55.0));
    const double start_us = driver.exposure_us;
    double previous_us = start_us;
    double lost_s = -1.0;
    for (int i = 0; i < 45; ++i) {
      const double t = driver.time_s;
      const auto output = driver.step({});
      if (output.state == TrackerState::Lost && lost_s < 0.0) lost_s = t;
      if (output.exposure_command_us) {
        QVERIFY((output.state) == TrackerState::Lost);
        QVERIFY(*output.exposure_command_us > previous_us);
        QVERIFY(*output.exposure_command_us <= std::min(maximum_us, start_us * s.lost_max_exposure_factor) + 1e-9);
        // Gradual: no faster than the rate per second.
        QVERIFY(driver.exposure_us <= start_us * std::pow(s.lost_exposure_rate_per_s, t - lost_s) * (1.0 + 1e-9));
        previous_us = *output.exposure_command_us;
      }
    }
    QVERIFY(lost_s >= 0.0);
    QVERIFY(driver.exposure_us > start_us);
  }

  // A distractor crossing the image while tracking is never confirmed as an LED; an LED that
  // appears beside the tracked ones and moves with them is.
  void distractorNotConfirmed_data() {
    QTest::addColumn<double>("speed_px_s");
    QTest::addColumn<double>("offset_y_px");
    QTest::newRow("slow, through the UUV") << 40.0 << 0.0;
    QTest::newRow("fast, through the UUV") << 150.0 << 3.0;
    QTest::newRow("very fast") << 400.0 << 0.0;
    QTest::newRow("slow, beside the UUV") << 35.0 << 30.0;
  }
  void distractorNotConfirmed() {
    QFETCH(double, speed_px_s);
    QFETCH(double, offset_y_px);
    TrackerDriver driver;
    const auto leds = crossPattern({300.0, 200.0}, 20.0);
    const std::vector<cv::Point2d> first_three(leds.begin(), leds.begin() + 3);
    QVERIFY(driver.runToTracking(first_three));
    const double start_s = driver.time_s;
    bool fourth_confirmed = false;
    for (int i = 0; i < 150; ++i) {
      const double elapsed_s = driver.time_s - start_s;
      std::vector<cv::Point2d> visible = first_three;
      if (elapsed_s >= 1.0) visible.push_back(leds[3]);  // the fourth LED comes into view
      auto detections = syntheticLeds(visible);
      const cv::Point2d distractor{0.0 + speed_px_s * elapsed_s, 200.0 + offset_y_px};
      if (distractor.x < 696.0) detections.insert(detections.begin(), syntheticLed(distractor, 0.9, 60.0));
      const auto output = driver.step(detections);
      QVERIFY((output.state) == TrackerState::Tracking);
      for (const Track& track : output.tracks) {
        QVERIFY2(nearAny(track.position_px, leds, 1e-6), "a distractor became an LED track");
        if (std::hypot(track.position_px.x - leds[3].x, track.position_px.y - leds[3].y) < 1e-6) {
          fourth_confirmed = true;
        }
      }
    }
    QVERIFY(fourth_confirmed);
    QVERIFY(driver.sawEvent("confirmed: persisted"));
  }

  // Active search: a new LED where the pose predicts one joins after search_persistence_s, dim
  // or not; elsewhere, or beside an LED already tracked there, it waits the full persistence.
  void predictedLedJoinsWithoutTheFullWait_data() {
    QTest::addColumn<bool>("predicted");
    QTest::addColumn<double>("certainty");
    QTest::addColumn<bool>("beside_a_tracked_led");
    QTest::addColumn<bool>("joins_fast");
    QTest::newRow("predicted") << true << 0.8 << false << true;
    QTest::newRow("predicted, dim") << true << 0.05 << false << true;
    QTest::newRow("not predicted") << false << 0.8 << false << false;
    QTest::newRow("predicted where a tracked LED is") << true << 0.8 << true << false;
  }
  void predictedLedJoinsWithoutTheFullWait() {
    QFETCH(bool, predicted);
    QFETCH(double, certainty);
    QFETCH(bool, beside_a_tracked_led);
    QFETCH(bool, joins_fast);
    TrackerDriver driver;
    const auto leds = crossPattern({300.0, 200.0}, 20.0);
    const std::vector<cv::Point2d> first_three(leds.begin(), leds.begin() + 3);
    QVERIFY(driver.runToTracking(first_three));
    // The newcomer: the fourth LED, or a second blob 4 px from a tracked one.
    const cv::Point2d newcomer = beside_a_tracked_led ? first_three[0] + cv::Point2d(4.0, 0.0) : leds[3];
    if (predicted) driver.expected_led_px = beside_a_tracked_led ? first_three : leds;
    const double search_persistence_s = driver.tracker.settings().search_persistence_s;
    QVERIFY(search_persistence_s < 0.5 * driver.tracker.settings().persistence_s);
    std::size_t reported = 0;
    const double start_s = driver.time_s;
    while (driver.time_s - start_s < search_persistence_s + 2.5 * driver.frame_interval_s) {
      auto detections = syntheticLeds(first_three);
      detections.push_back(syntheticLed(newcomer, certainty));
      const auto output = driver.step(detections);
      QVERIFY(output.state == TrackerState::Tracking);
      reported = output.tracks.size();
    }
    QCOMPARE(reported, joins_fast ? std::size_t{4} : std::size_t{3});
    QCOMPARE(driver.sawEvent("where the pose predicts an LED"), joins_fast);
  }

  void predictedLedsGetWindows() {
    TrackerDriver driver;
    QVERIFY(driver.tracker.setParameters(parameters({{"full_scan_every_frames", std::int64_t{1000}}})).isOk());
    const auto leds = crossPattern({300.0, 200.0}, 20.0);
    QVERIFY(driver.runToTracking(leds));
    const cv::Point2d far_led{600.0, 400.0};  // outside the tracked LEDs' group box
    driver.expected_led_px = {far_led};
    const auto output = driver.step(syntheticLeds(leds));
    QVERIFY(!output.regions_of_interest.empty());
    QVERIFY(std::any_of(output.regions_of_interest.begin(), output.regions_of_interest.end(),
                        [&](const cv::Rect& r) { return r.contains(cv::Point(far_led)); }));
  }

  // An LED whose detection jumps too far too fast is not followed there.
  void jumpRejected() {
    TrackerDriver driver;
    auto leds = crossPattern({300.0, 200.0}, 20.0);
    QVERIFY(driver.runToTracking(leds));
    auto output = driver.step(syntheticLeds(leds));
    int jumping_id = -1;
    for (const Track& track : output.tracks) {
      if (track.position_px == leds[1]) jumping_id = track.id;
    }
    QVERIFY(jumping_id > 0);
    leds[1] += cv::Point2d(60.0, 0.0);
    for (int i = 0; i < 5; ++i) {
      output = driver.step(syntheticLeds(leds));
      QVERIFY((output.state) == TrackerState::Tracking);
      QCOMPARE(output.tracks.size(), std::size_t{3});
      for (const Track& track : output.tracks) {
        QVERIFY(track.id != jumping_id);
        QVERIFY(track.position_px != leds[1]);
      }
    }
  }

  // Tracking runs the chosen controller on the largest tracked blob; the applied exposure is
  // read back, and no new command goes out before the last one is applied.
  void trackingExposureControl_data() {
    QTest::addColumn<QString>("controller");
    QTest::addColumn<double>("area_px");
    QTest::addColumn<int>("direction");
    QTest::newRow("report, small blob") << "report" << 20.0 << 1;
    QTest::newRow("report, large blob") << "report" << 120.0 << -1;
    QTest::newRow("report, in band") << "report" << 55.0 << 0;
    QTest::newRow("band, small blob") << "band" << 20.0 << 1;
    QTest::newRow("band, large blob") << "band" << 120.0 << -1;
    QTest::newRow("band, in band") << "band" << 55.0 << 0;
  }
  void trackingExposureControl() {
    QFETCH(QString, controller);
    QFETCH(double, area_px);
    QFETCH(int, direction);
    TrackerDriver driver;
    QVERIFY(driver.tracker.setParameters(parameters({{"exposure_controller", controller.toStdString()}})).isOk());
    QCOMPARE(driver.tracker.exposureController().id(), controller.toStdString());
    const auto leds = crossPattern();
    QVERIFY(driver.runToTracking(leds));
    const double before_us = driver.exposure_us;
    auto detections = syntheticLeds(leds, 0.9, 30.0);
    detections[2].area_px = area_px;  // the largest
    const auto output = driver.step(detections);
    QCOMPARE(output.blob_area_px, std::max(area_px, 30.0));
    const int seen = output.exposure_command_us ? (*output.exposure_command_us > before_us ? 1 : -1) : 0;
    QCOMPARE(seen, direction);
    if (controller == "report" && direction != 0) {
      const double factor = 1.0 + direction * driver.tracker.settings().report.step_fraction;
      QVERIFY(std::abs(*output.exposure_command_us - before_us * factor) < 1e-9 * before_us);
    }
  }

  // The watched blob (the controller's input) changes to another LED only when that one is
  // clearly more extreme, so that LEDs of about the same size do not take turns.
  void watchedBlobSwitchesOnlyOnAClearDifference_data() {
    QTest::addColumn<QString>("which");
    QTest::addColumn<double>("switch_ratio");
    QTest::addColumn<double>("first_area_px");   // LED 0's, the others 50 px
    QTest::addColumn<double>("second_area_px");  // then LED 1's
    QTest::addColumn<double>("watched_px");      // what the controller watches at the end
    QTest::newRow("smallest, about the same: kept") << "smallest" << 0.8 << 45.0 << 40.0 << 45.0;
    QTest::newRow("smallest, clearly smaller: switch") << "smallest" << 0.8 << 45.0 << 30.0 << 30.0;
    QTest::newRow("smallest, ratio 1: always the smallest") << "smallest" << 1.0 << 45.0 << 40.0 << 40.0;
    QTest::newRow("largest, about the same: kept") << "largest" << 0.8 << 60.0 << 70.0 << 60.0;
    QTest::newRow("largest, clearly larger: switch") << "largest" << 0.8 << 60.0 << 90.0 << 90.0;
  }
  void watchedBlobSwitchesOnlyOnAClearDifference() {
    QFETCH(QString, which);
    QFETCH(double, switch_ratio);
    QFETCH(double, first_area_px);
    QFETCH(double, second_area_px);
    QFETCH(double, watched_px);
    TrackerDriver driver;
    QVERIFY(driver.tracker.setParameters(parameters({{"exposure_blob", which.toStdString()},
                                                     {"exposure_blob_switch_ratio", switch_ratio}})).isOk());
    const auto leds = crossPattern();
    QVERIFY(driver.runToTracking(leds));
    auto detections = syntheticLeds(leds, 0.9, 50.0);
    detections[0].area_px = first_area_px;
    QCOMPARE(driver.step(detections).blob_area_px, first_area_px);
    detections[1].area_px = second_area_px;
    QCOMPARE(driver.step(detections).blob_area_px, watched_px);
  }

  void waitsForTheCameraToApply() {
    TrackerDriver driver;
    const auto leds = crossPattern();
    QVERIFY(driver.runToTracking(leds));
    driver.exposure_control = true;
    const double applied_us = driver.exposure_us;
    // A camera that ignores the command for a while: the tracker must not keep stepping.
    TrackerInput input;
    const auto small = syntheticLeds(leds, 0.9, 10.0);
    input.detections = &small;
    input.applied_exposure_us = applied_us;
    input.exposure_max_us = driver.exposure_max_us;
    int commands = 0;
    const double timeout_s = driver.tracker.settings().exposure_settle_timeout_s;
    const double start_s = driver.time_s;
    for (double t = start_s; t < start_s + timeout_s - 1e-9; t += 0.1) {
      input.frame_time_s = t;
      if (driver.tracker.update(input).exposure_command_us) ++commands;
    }
    QCOMPARE(commands, 1);
  }

  void regionsOfInterest() {
    TrackerDriver driver;
    const int every = 5;
    QVERIFY(driver.tracker.setParameters(parameters({{"full_scan_every_frames", std::int64_t{every}}})).isOk());
    const auto leds = crossPattern({300.0, 200.0}, 20.0);
    QVERIFY(driver.runToTracking(leds));
    int full_frames = 0;
    for (int i = 0; i < 4 * every; ++i) {
      const auto output = driver.step(syntheticLeds(leds));
      if (output.regions_of_interest.empty()) {
        ++full_frames;
        continue;
      }
      for (const auto& led : leds) {
        const bool covered = std::any_of(output.regions_of_interest.begin(), output.regions_of_interest.end(),
                                         [&](const cv::Rect& r) { return r.contains(cv::Point(led)); });
        QVERIFY(covered);
      }
      for (const auto& r : output.regions_of_interest) QVERIFY(r.x >= 0 && r.y >= 0 && r.br().x <= 696 && r.br().y <= 520);
    }
    QCOMPARE(full_frames, 4);
  }

  void searchingStatesUseTheFullFrame() {
    TrackerDriver driver;
    for (int i = 0; i < 5; ++i) QVERIFY(driver.step({syntheticLed({10.0, 10.0}, 0.2)}).regions_of_interest.empty());
    QVERIFY(driver.runToAcquiring());
    QVERIFY(driver.step({syntheticLed({10.0, 10.0}, 0.2)}).regions_of_interest.empty());
  }

  // The default schedule: far-stage overrides on the first frame, then only on change; the
  // tracker's own overrides applied internally.
  void scheduleOutput() {
    TrackerDriver driver;
    const StageSchedule schedule = docksight::fixtures::shippedSchedule();
    QVERIFY(driver.tracker.setSchedule(schedule).isOk());
    auto output = driver.step({});
    QVERIFY(output.scheduled_parameters.count("threshold") == 1);
    QVERIFY(output.scheduled_parameters.count("tracker") == 0);
    QVERIFY(output.scheduled_parameters.at("threshold").values() ==
            schedule.stages.front().parameters.at("threshold").values());
    output = driver.step({});
    QVERIFY(output.scheduled_parameters.empty());
    // Track a widely spread UUV: the near stage takes over.
    const auto wide = crossPattern({348.0, 260.0}, 120.0);
    QVERIFY(driver.runToAcquiring());
    std::optional<ParameterSet> last_threshold;
    for (int i = 0; i < 100; ++i) {
      output = driver.step(syntheticLeds(wide, 0.9));
      if (output.scheduled_parameters.count("threshold") == 1) last_threshold = output.scheduled_parameters.at("threshold");
    }
    QVERIFY(output.state == TrackerState::Tracking);
    QVERIFY(last_threshold.has_value());
    QVERIFY(last_threshold->values() == schedule.stages.back().parameters.at("threshold").values());
    QCOMPARE(output.min_certainty, schedule.stages.back().parameters.at("tracker").getDouble("min_certainty", -1.0));
  }

  // The same configuration on a camera with twice the focal length: its pixel lengths and speeds
  // double, its blob areas too, and the stage schedule reads the LEDs' separation in the
  // reference camera's pixels (120 px here is 60 px there: the middle stage, not the near one).
  void settingsScaleWithTheCamera_data() {
    QTest::addColumn<double>("scale");
    QTest::addColumn<int>("stage");
    QTest::newRow("reference camera") << 1.0 << 2;
    QTest::newRow("twice the focal length") << 2.0 << 1;
  }
  void settingsScaleWithTheCamera() {
    QFETCH(double, scale);
    QFETCH(int, stage);
    TrackerDriver driver;
    driver.scene_scale = scale;
    const StageSchedule schedule = docksight::fixtures::shippedSchedule();
    QVERIFY(driver.tracker.setSchedule(schedule).isOk());
    const TrackerSettings declared = defaultTrackerSettings();
    driver.step({});
    const TrackerSettings& in_force = driver.tracker.settings();
    QCOMPARE(in_force.gate_px, declared.gate_px * scale);
    QCOMPARE(in_force.search_radius_px, declared.search_radius_px * scale);
    QCOMPARE(in_force.max_speed_px_s, declared.max_speed_px_s * scale);
    QCOMPARE(in_force.report.low_area_px, declared.report.low_area_px * scale);
    QCOMPARE(in_force.band.high_area_px, declared.report.high_area_px * scale);
    QCOMPARE(in_force.persistence_s, declared.persistence_s);  // time is not scaled
    QCOMPARE(driver.tracker.exposureController().targetLowAreaPx(), declared.report.low_area_px * scale);
    QVERIFY(driver.runToTracking(crossPattern({348.0, 260.0}, 60.0), 0.9));
    TrackerOutput output;
    for (int i = 0; i < 40; ++i) output = driver.step(syntheticLeds(crossPattern({348.0, 260.0}, 60.0), 0.9));
    QVERIFY(output.state == TrackerState::Tracking);
    const double expected = schedule.stages[static_cast<std::size_t>(stage)].parameters.at("tracker").getDouble("min_certainty", -1.0);
    QCOMPARE(output.min_certainty, expected);
  }

  // More LED-like candidates than the UUV has LEDs outside the tracked ones: the exposure has
  // reached the ambient light (daylit water at depth 3 m floods the image past a few hundred ms).
  // The exposure is cut and kept below that ceiling, whatever the controller asks for later. A
  // clutter that answers (ambient light dims with the exposure) is cut until it is gone; one that
  // does not (lamps) is cut once and not chased.
  void ambientLightSetsACeiling_data() {
    QTest::addColumn<bool>("answers");
    QTest::newRow("ambient light, dims with the exposure") << true;
    QTest::newRow("lamps, do not dim") << false;
  }
  void ambientLightSetsACeiling() {
    QFETCH(bool, answers);
    TrackerDriver driver;
    const auto leds = crossPattern();
    QVERIFY(driver.runToTracking(leds));
    const double flooded_us = driver.exposure_us;
    const auto sceneAt = [&](double exposure_us) {
      auto detections = syntheticLeds(leds, 0.9, 20.0);  // small: the controller wants more light
      for (int i = 0; i < 8; ++i) {
        const cv::Point2d p{40.0 + 70.0 * i, 450.0};
        detections.push_back(answers ? ambientAt(p, exposure_us, 2.0 * flooded_us) : syntheticLed(p, 0.5, 30.0));
      }
      return detections;
    };
    auto output = driver.step(sceneAt(driver.exposure_us));
    QVERIFY(driver.sawEvent("8 untracked candidates"));
    QVERIFY(driver.sawEvent("the ambient light is up"));
    QVERIFY(output.exposure_command_us.has_value());
    const double ceiling_us = flooded_us * driver.tracker.settings().init_exposure_step;
    QCOMPARE(*output.exposure_command_us, ceiling_us);
    double highest_us = 0.0;
    for (int i = 0; i < 60; ++i) {
      output = driver.step(sceneAt(driver.exposure_us));
      QVERIFY(output.state == TrackerState::Tracking);
      highest_us = std::max(highest_us, driver.exposure_us);
    }
    QVERIFY(highest_us <= ceiling_us * (1.0 + 1e-9));
    const auto cuts = std::count_if(driver.events.begin(), driver.events.end(), [](const std::string& e) {
      return e.find("the ambient light is up") != std::string::npos;
    });
    if (answers) {
      QVERIFY(cuts >= 2);  // cut until the ambient blobs fall below the acquiring certainty
      QVERIFY(driver.exposure_us <= 0.2 * flooded_us);
    } else {
      QCOMPARE(cuts, static_cast<long>(1));
      QVERIFY(driver.exposure_us >= 0.5 * ceiling_us);
    }
    QCOMPARE(output.tracks.size(), leds.size());
  }

  void parameterValidation() {
    Tracker tracker;
    Status unknown = tracker.setParameters(parameters({{"no_such_parameter", 1.0}}));
    QVERIFY(!unknown.isOk());
    QVERIFY(!unknown.message().empty());
    Status band = tracker.setParameters(parameters({{"exposure_low_area_px", 80.0}}));
    QVERIFY(!band.isOk());
    QVERIFY(band.message().find("exposure_low_area_px") != std::string::npos);
    Status range = tracker.setParameters(parameters({{"persistence_s", -1.0}}));
    QVERIFY(!range.isOk());
    QVERIFY(tracker.setParameters(parameters({{"persistence_s", 0.7}})).isOk());
    QCOMPARE(tracker.settings().persistence_s, 0.7);
    // All or nothing: a bad value leaves the rest unchanged.
    QVERIFY(!tracker.setParameters(parameters({{"persistence_s", 0.9}, {"gate_px", -3.0}})).isOk());
    QCOMPARE(tracker.settings().persistence_s, 0.7);

    StageSchedule schedule;
    schedule.stages.resize(1);
    schedule.stages[0].parameters["tracker"].set("no_such_parameter", 1.0);
    const Status bad_schedule = tracker.setSchedule(schedule);
    QVERIFY(!bad_schedule.isOk());
    QVERIFY(bad_schedule.message().find("stages[0].parameters.tracker.no_such_parameter") != std::string::npos);
    schedule.stages[0].parameters["tracker"] = parameters({{"gate_px", std::int64_t{30}}});
    QVERIFY(tracker.setSchedule(schedule).isOk());
    QCOMPARE(tracker.settings().gate_px, 30.0);
  }

  void badInput() {
    TrackerDriver driver;
    const auto leds = crossPattern();
    QVERIFY(driver.runToTracking(leds));
    TrackerInput input;
    input.frame_time_s = std::nan("");
    auto output = driver.tracker.update(input);
    QVERIFY((output.state) == TrackerState::Tracking);
    QVERIFY(!output.events.empty());

    input.frame_time_s = driver.time_s;  // no detections vector at all
    input.detections = nullptr;
    input.applied_exposure_us = std::nan("");
    output = driver.tracker.update(input);
    QVERIFY(!output.exposure_command_us.has_value());
    QVERIFY(!output.events.empty());

    std::vector<Detection> broken = syntheticLeds(leds);
    broken[0].centroid_px.x = HUGE_VAL;
    broken[1].certainty = std::nan("");
    input.detections = &broken;
    input.frame_time_s = driver.time_s + 0.1;
    input.applied_exposure_us = 1000.0;
    input.exposure_min_us = 100.0;
    input.exposure_max_us = 10.0;  // inverted
    output = driver.tracker.update(input);
    QVERIFY(!output.exposure_command_us.has_value());
    QVERIFY(output.tracks.size() <= 2);

    input.frame_time_s = 0.0;  // backwards
    output = driver.tracker.update(input);
    QVERIFY((output.state) == TrackerState::Initializing);
    bool reset_event = false;
    for (const auto& event : output.events) reset_event |= event.find("backwards") != std::string::npos;
    QVERIFY(reset_event);
  }

  // Closed loop on the synthetic approach: Initializing -> Acquiring -> Tracking and stays;
  // the band controller keeps the blob in its band, exposure falls with range, no hunting.
  void syntheticDockingApproach_data() {
    QTest::addColumn<QString>("controller");
    QTest::newRow("band") << "band";
    QTest::newRow("report") << "report";
  }
  void syntheticDockingApproach() {
    QFETCH(QString, controller);
    TrackerDriver driver;
    QVERIFY(driver.tracker.setParameters(parameters({{"exposure_controller", controller.toStdString()}})).isOk());
    const ApproachModel model;
    std::vector<cv::Rect> rois;
    std::vector<TrackerState> states;
    int tracking_frames = 0;
    int in_band = 0;
    int reversals = 0;
    int last_direction = 0;
    double first_tracking_exposure_us = 0.0;
    double previous_us = driver.exposure_us;
    const double low = driver.tracker.exposureController().targetLowAreaPx();
    const double high = driver.tracker.exposureController().targetHighAreaPx();
    while (driver.time_s <= model.duration_s) {
      const auto output = driver.step(model.detect(driver.time_s, driver.exposure_us, rois));
      rois = output.regions_of_interest;
      if (states.empty() || states.back() != output.state) states.push_back(output.state);
      if (output.state == TrackerState::Tracking) {
        if (first_tracking_exposure_us == 0.0) first_tracking_exposure_us = driver.exposure_us;
        ++tracking_frames;
        if (output.blob_area_px >= low && output.blob_area_px <= high) ++in_band;
        QCOMPARE(output.tracks.size(), std::size_t{5});
        if (driver.exposure_us != previous_us) {
          const int direction = driver.exposure_us > previous_us ? 1 : -1;
          if (last_direction != 0 && direction != last_direction) ++reversals;
          last_direction = direction;
        }
      }
      previous_us = driver.exposure_us;
    }
    const std::vector<TrackerState> expected{TrackerState::Initializing, TrackerState::Acquiring, TrackerState::Tracking};
    QVERIFY(states == expected);
    const double band_fraction = static_cast<double>(in_band) / tracking_frames;
    const double fall = first_tracking_exposure_us / driver.exposure_us;
    qInfo("%s: approach %.0f -> %.0f m: %d tracking frames, %.1f %% in band, exposure fell %.0fx (%.0f -> %.1f us), "
          "%d reversals", qPrintable(controller), model.start_range_m, model.end_range_m, tracking_frames, 100.0 * band_fraction, fall,
          first_tracking_exposure_us, driver.exposure_us, reversals);
    QVERIFY(fall >= 20.0);
    if (controller == "band") {  // the report's rule is not designed to hold a band tightly
      QVERIFY(band_fraction >= 0.9);
      QVERIFY(reversals <= 3);
    }
  }

  void resetReturnsToInitializing() {
    TrackerDriver driver;
    QVERIFY(driver.runToTracking(crossPattern()));
    driver.tracker.reset();
    QVERIFY((driver.tracker.state()) == TrackerState::Initializing);
    driver.time_s = 0.0;
    QVERIFY(driver.runToTracking(crossPattern()));
  }
};

QTEST_GUILESS_MAIN(TestTracker)
#include "tst_tracker.moc"
