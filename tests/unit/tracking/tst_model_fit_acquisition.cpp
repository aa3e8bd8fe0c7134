// Model-vouched acquisition: tentative tracks that the UUV model fits together are confirmed at
// once in Initializing and Acquiring, while clutter, a passing light and poor or ambiguous
// fits wait for the ordinary persistence rule (or never become tracks). The fit itself is the
// pipeline's (identification and the solver); here it is a stand-in that accepts exactly the
// detections at a known layout's image positions, so the tracker's rule is what is tested.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "docksight/tracking/tracker.hpp"
#include "tracking_test_support.hpp"

using namespace docksight::core;
using docksight::test::crossPattern;
using docksight::test::parameters;
using docksight::test::syntheticLed;
using docksight::test::syntheticLeds;
using docksight::test::TrackerDriver;

namespace {

// The layout's LEDs among `detections`: each candidate within 0.5 px of a layout point is
// "identified"; a fit needs every layout point found.
struct LayoutFit final {
  LayoutFit(std::vector<cv::Point2d> layout, double rms = 0.2, bool is_ambiguous = false)
      : layout_px(std::move(layout)), rms_px(rms), ambiguous(is_ambiguous) {}
  std::vector<cv::Point2d> layout_px;
  double rms_px;
  bool ambiguous;
  const std::vector<Detection>* detections = nullptr;
  std::vector<std::vector<std::size_t>> calls;  // what each call was given
  double first_call_s = std::numeric_limits<double>::quiet_NaN();
  const double* clock_s = nullptr;

  ModelFit operator()(const std::vector<std::size_t>& candidates) {
    calls.push_back(candidates);
    if (std::isnan(first_call_s) && clock_s != nullptr) first_call_s = *clock_s;
    ModelFit fit;
    for (const auto& point : layout_px) {
      for (const std::size_t index : candidates) {
        const cv::Point2d p = (*detections)[index].centroid_px;
        if (std::hypot(p.x - point.x, p.y - point.y) <= 0.5) {
          fit.detection_indices.push_back(index);
          break;
        }
      }
    }
    if (fit.detection_indices.size() < layout_px.size()) return ModelFit{};
    fit.reprojection_rms_px = rms_px;
    fit.range_m = 10.0;
    fit.ambiguous = ambiguous;
    return fit;
  }
};

// Static clutter: a few blobs scattered away from the LEDs, as certain as the LEDs.
std::vector<cv::Point2d> clutterPoints() { return {{100.0, 400.0}, {520.0, 90.0}, {610.0, 450.0}, {60.0, 60.0}}; }

// The cross of four LEDs among the static clutter, every blob as certain, and a fit that takes
// exactly the cross, wired into `driver`.
struct LedsAmidClutter final {
  explicit LedsAmidClutter(TrackerDriver& driver) : leds(crossPattern()), layout(leds) {
    std::vector<cv::Point2d> scene = leds;
    for (const auto& p : clutterPoints()) scene.push_back(p);
    detections = syntheticLeds(scene, 0.8);
    layout.detections = &detections;
    layout.clock_s = &driver.time_s;
    driver.fit_model = [this](const std::vector<std::size_t>& c) { return layout(c); };
  }
  LedsAmidClutter(const LedsAmidClutter&) = delete;  // the driver's fit refers to this one
  LedsAmidClutter& operator=(const LedsAmidClutter&) = delete;

  std::vector<cv::Point2d> leds;
  std::vector<Detection> detections;
  LayoutFit layout;
};

}  // namespace

class TestModelFitAcquisition final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  // The LEDs in view once Acquiring holds the exposure, with static clutter around: Tracking
  // within the fit's persistence plus a frame, the four LEDs confirmed and reported, the
  // clutter not.
  void confirmsFittingTracksAtOnce_data() {
    QTest::addColumn<double>("persistence_s");
    QTest::newRow("0.5 s") << 0.5;
    QTest::newRow("1.0 s") << 1.0;
  }
  void confirmsFittingTracksAtOnce() {
    QFETCH(double, persistence_s);
    TrackerDriver driver;
    QVERIFY(driver.tracker.setParameters(parameters({{"model_fit_persistence_s", persistence_s}})).isOk());
    QVERIFY(driver.runToAcquiring());
    LedsAmidClutter scene(driver);
    const auto& leds = scene.leds;
    const auto& detections = scene.detections;
    const LayoutFit& layout = scene.layout;
    const double start_s = driver.time_s;
    TrackerOutput output;
    for (int i = 0; i < 100 && output.state != TrackerState::Tracking; ++i) output = driver.step(detections);
    QVERIFY(output.state == TrackerState::Tracking);
    QVERIFY(driver.sawEvent("4 tracks fit the UUV model"));
    // Offered only once tracks had persisted, and Tracking came on that frame.
    QVERIFY(layout.first_call_s - start_s >= persistence_s - 1e-9);
    QVERIFY(driver.time_s - driver.frame_interval_s - start_s <= persistence_s + driver.frame_interval_s + 1e-9);
    QCOMPARE(output.tracks.size(), leds.size());
    for (const auto& track : output.tracks) {
      const bool is_led = std::any_of(leds.begin(), leds.end(), [&](const cv::Point2d& p) {
        return std::hypot(p.x - track.position_px.x, p.y - track.position_px.y) <= 0.5;
      });
      QVERIFY2(is_led, "a clutter blob was confirmed");
    }
    // The clutter stays tentative in Tracking (it does not move with the LEDs' group, it is
    // outside it).
    for (int i = 0; i < 30; ++i) output = driver.step(detections);
    QVERIFY(output.state == TrackerState::Tracking);
    QCOMPARE(output.tracks.size(), leds.size());
  }

  // A lone lamp taken for the homing LED, followed before the UUV could be resolved: once the
  // UUV's LEDs are seen beside it and fit the model, they are confirmed and the lamp, which no
  // layout explains, is released to a tentative track.
  void reanchorsALoneTrackOnTheModel() {
    TrackerDriver driver;
    QVERIFY(driver.runToAcquiring());
    const cv::Point2d lamp{100.0, 400.0};
    const auto leds = crossPattern();
    std::vector<Detection> lamp_only = syntheticLeds({lamp}, 0.8);
    std::vector<cv::Point2d> scene = leds;
    scene.push_back(lamp);
    std::vector<Detection> detections = syntheticLeds(scene, 0.8);
    LayoutFit layout(leds);
    layout.detections = &detections;
    driver.fit_model = [&layout](const std::vector<std::size_t>& c) { return layout(c); };
    TrackerOutput output;
    for (int i = 0; i < 200 && output.state != TrackerState::Tracking; ++i) output = driver.step(lamp_only);
    QVERIFY(output.state == TrackerState::Tracking);
    QCOMPARE(output.tracks.size(), std::size_t{1});
    for (int i = 0; i < 100 && !driver.sawEvent("fit the UUV model while tracking"); ++i) output = driver.step(detections);
    QVERIFY(driver.sawEvent("4 tracks fit the UUV model while tracking"));
    QVERIFY(driver.sawEvent("1 followed track released"));
    for (int i = 0; i < 10; ++i) output = driver.step(detections);
    QVERIFY(output.state == TrackerState::Tracking);
    QCOMPARE(output.tracks.size(), leds.size());
    for (const auto& track : output.tracks)
      QVERIFY2(std::hypot(track.position_px.x - lamp.x, track.position_px.y - lamp.y) > 1.0, "the lamp is still followed");
  }

  // A UUV already in view while Initializing shortens the exposure: the search exists to shed
  // ambient light and marine life, which no layout explains, so tracks that fit the model go
  // straight to Tracking once they have persisted, at the exposure reached, with no hold and no
  // Acquiring wait.
  void initializingTakesAFittingUuv() {
    TrackerDriver driver;
    LedsAmidClutter scene(driver);
    const auto& leds = scene.leds;
    const auto& detections = scene.detections;
    TrackerOutput output;
    for (int i = 0; i < 50 && output.state == TrackerState::Initializing; ++i) output = driver.step(detections);
    QVERIFY(output.state == TrackerState::Tracking);
    QVERIFY(driver.sawEvent("Initializing -> Tracking: 4 tracks fit the UUV model"));
    // Within the fit's persistence (0.5 s) of the first settled frame, two frames of slack.
    QVERIFY(driver.time_s <= 0.5 + 3.0 * driver.frame_interval_s + 1e-9);
    QCOMPARE(output.tracks.size(), leds.size());
    for (const auto& track : output.tracks) {
      const bool is_led = std::any_of(leds.begin(), leds.end(), [&](const cv::Point2d& p) {
        return std::hypot(p.x - track.position_px.x, p.y - track.position_px.y) <= 0.5;
      });
      QVERIFY2(is_led, "a clutter blob was confirmed");
    }
  }

  // The fins show only at the longest exposures (far away, in dark water) while the nose is seen
  // at every one. Shortening each frame would pass those exposures in 0.3 s, before the fit's
  // persistence; a layout-sized group of tracks forming holds the exposure for it, once.
  void initializingWaitsForAFormingLayout_data() {
    QTest::addColumn<bool>("fit_on");
    QTest::newRow("fit on: waits, then Tracking") << true;
    QTest::newRow("fit off: no wait") << false;
  }
  void initializingWaitsForAFormingLayout() {
    QFETCH(bool, fit_on);
    TrackerDriver driver;
    if (!fit_on) QVERIFY(driver.tracker.setParameters(parameters({{"model_fit_min_leds", std::int64_t{0}}})).isOk());
    const auto fins = crossPattern();
    const cv::Point2d nose{300.0, 195.0};
    std::vector<Detection> detections;
    LayoutFit layout(fins);
    layout.detections = &detections;
    driver.fit_model = [&layout](const std::vector<std::size_t>& c) { return layout(c); };
    double longest_held_us = 0.0;
    TrackerOutput output;
    for (int i = 0; i < 60 && output.state == TrackerState::Initializing; ++i) {
      detections = syntheticLeds({nose}, 0.9);
      if (driver.exposure_us >= 2.5e5) {
        for (const auto& p : fins) detections.push_back(syntheticLed(p, 0.3, 10.0));
        longest_held_us = std::max(longest_held_us, driver.exposure_us);
      }
      output = driver.step(detections);
    }
    if (fit_on) {
      QVERIFY(output.state == TrackerState::Tracking);
      QVERIFY(driver.sawEvent("Initializing -> Tracking: 4 tracks fit the UUV model"));
      QCOMPARE(output.tracks.size(), fins.size());
    } else {
      QVERIFY(output.state != TrackerState::Tracking);
      QVERIFY(layout.calls.empty());
      QVERIFY(driver.exposure_us < 2.5e5);  // shortened straight past the fins' exposures
    }
    QVERIFY(longest_held_us > 0.0);
  }

  // Without a layout to fit (clutter only, or the fit refusing), Initializing runs as before:
  // it shortens, holds, and hands over to Acquiring, never to Tracking.
  void initializingWithoutAFitShortensAndHolds() {
    TrackerDriver driver;
    std::vector<Detection> detections = syntheticLeds(clutterPoints(), 0.8);
    LayoutFit layout(crossPattern());
    layout.detections = &detections;
    driver.fit_model = [&layout](const std::vector<std::size_t>& c) { return layout(c); };
    TrackerOutput output;
    for (int i = 0; i < 400 && output.state == TrackerState::Initializing; ++i) output = driver.step(detections);
    QVERIFY(output.state == TrackerState::Acquiring);
    QVERIFY(!layout.calls.empty());  // offered, and refused
    QVERIFY(!driver.sawEvent("fit the UUV model"));
    QVERIFY(driver.commands_us.size() > 3);
    QVERIFY(driver.exposure_us < 1000.0);  // shortened below where it started
  }

  // A fit that does not vouch: too large a reprojection error, an ambiguous pose, too few LEDs
  // (three fit any triangle), or the rule switched off. No early Tracking; the ordinary rule
  // (persistence_s in Acquiring) still applies later.
  void poorFitsDoNotVouch_data() {
    QTest::addColumn<double>("rms_px");
    QTest::addColumn<bool>("ambiguous");
    QTest::addColumn<int>("layout_leds");
    QTest::addColumn<int>("min_leds");
    QTest::newRow("rms above the limit") << 1.5 << false << 4 << 4;
    QTest::newRow("ambiguous") << 0.2 << true << 4 << 4;
    QTest::newRow("three LEDs") << 0.2 << false << 3 << 4;
    QTest::newRow("rule off") << 0.2 << false << 4 << 0;
  }
  void poorFitsDoNotVouch() {
    QFETCH(double, rms_px);
    QFETCH(bool, ambiguous);
    QFETCH(int, layout_leds);
    QFETCH(int, min_leds);
    TrackerDriver driver;
    QVERIFY(driver.tracker.setParameters(parameters({{"model_fit_min_leds", static_cast<std::int64_t>(min_leds)},
                                                     {"persistence_s", 2.0}}))
                .isOk());
    QVERIFY(driver.runToAcquiring());
    auto leds = crossPattern();
    leds.resize(static_cast<std::size_t>(layout_leds));
    std::vector<Detection> detections = syntheticLeds(leds, 0.8);
    LayoutFit layout(leds, rms_px, ambiguous);
    layout.detections = &detections;
    driver.fit_model = [&layout](const std::vector<std::size_t>& c) { return layout(c); };
    const double start_s = driver.time_s;
    TrackerOutput output;
    for (int i = 0; i < 100 && output.state != TrackerState::Tracking; ++i) output = driver.step(detections);
    QVERIFY(output.state == TrackerState::Tracking);
    QVERIFY(!driver.sawEvent("fit the UUV model"));
    QVERIFY(driver.time_s - start_s >= 2.0);
    if (min_leds == 0) QVERIFY(layout.calls.empty());
  }

  // Candidates are the tentative tracks seen this frame, the most certain first, as many as
  // the model has LEDs and then two more: many faint blobs cannot crowd the LEDs out, nor
  // drown them in a set the layout cannot explain.
  void offersTheMostCertainTracks() {
    TrackerDriver driver;
    driver.led_count = 4;
    QVERIFY(driver.runToAcquiring());
    const auto leds = crossPattern();
    std::vector<Detection> detections = syntheticLeds(leds, 0.9);
    for (int i = 0; i < 20; ++i) detections.push_back(syntheticLed({30.0 + 30.0 * i, 480.0}, 0.3));
    LayoutFit layout(leds);
    layout.detections = &detections;
    driver.fit_model = [&layout](const std::vector<std::size_t>& c) { return layout(c); };
    TrackerOutput output;
    for (int i = 0; i < 30 && output.state != TrackerState::Tracking; ++i) output = driver.step(detections);
    QVERIFY(output.state == TrackerState::Tracking);
    QVERIFY(!layout.calls.empty());
    for (const auto& call : layout.calls) QVERIFY(call.size() <= 6);
    QCOMPARE(layout.calls.back().size(), std::size_t{4});
  }

  // A light crossing the image (a fish under a lamp) passes, frame after frame, the one place
  // where three static blobs would make a layout of four: a fit would take it there, but a
  // track that does not stay put is never offered, so nothing is confirmed.
  void passingLightNeverOffered() {
    TrackerDriver driver;
    QVERIFY(driver.tracker.setParameters(parameters({{"persistence_s", 600.0}, {"init_timeout_s", 0.0}})).isOk());
    QVERIFY(driver.runToAcquiring());
    const auto layout_points = crossPattern();
    const std::vector<cv::Point2d> fixed_blobs(layout_points.begin(), layout_points.begin() + 3);
    const cv::Point2d gap = layout_points[3];
    std::vector<Detection> detections;
    LayoutFit layout(layout_points);
    layout.detections = &detections;
    driver.fit_model = [&layout](const std::vector<std::size_t>& c) { return layout(c); };
    bool light_at_gap = false;
    for (int i = 0; i < 300; ++i) {
      detections = syntheticLeds(fixed_blobs, 0.8);
      detections.push_back(syntheticLed(clutterPoints()[0], 0.8));  // so that four stay put
      // 10 px per frame (100 px/s) along the row through the gap, back and forth over 200 px,
      // exactly at the gap once per pass.
      const int phase = i % 40;
      const double x = gap.x - 100.0 + 10.0 * (phase < 20 ? phase : 40 - phase);
      detections.push_back(syntheticLed({x, gap.y}, 0.9));
      light_at_gap = light_at_gap || std::abs(x - gap.x) < 1e-9;
      const TrackerOutput output = driver.step(detections);
      QVERIFY(output.state != TrackerState::Tracking);
      QVERIFY(output.tracks.empty());
    }
    QVERIFY(light_at_gap);
    // The static blobs were offered (four persisted), only never with the light.
    QVERIFY(!layout.calls.empty());
  }
};

QTEST_GUILESS_MAIN(TestModelFitAcquisition)
#include "tst_model_fit_acquisition.moc"
