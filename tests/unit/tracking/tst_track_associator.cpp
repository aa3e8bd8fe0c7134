// Association: prediction, gating in px and px/s, greedy nearest assignment with confirmed
// tracks first, hits/misses/ages, and dropping stale tracks.
#include <QtTest>

#include <cmath>

#include "docksight/tracking/track_associator.hpp"
#include "docksight/tracking/tracker_settings.hpp"
#include "tracking_test_support.hpp"

using namespace docksight::core;
using docksight::test::syntheticLed;
using docksight::test::syntheticLeds;

namespace {

AssociationStep stepAt(double time_s, const std::vector<Detection>& detections) {
  AssociationStep step;
  step.frame_time_s = time_s;
  step.detections = &detections;
  step.gate_px = 20.0;
  step.max_speed_px_s = 100.0;
  return step;
}

const TrackedLed* findById(const TrackAssociator& associator, int id) {
  for (const auto& led : associator.tracks()) {
    if (led.track.id == id) return &led;
  }
  return nullptr;
}

}  // namespace

class TestTrackAssociator final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void followsSteadyMotion_data() {
    QTest::addColumn<double>("vx_px_s");
    QTest::addColumn<double>("vy_px_s");
    QTest::newRow("still") << 0.0 << 0.0;
    QTest::newRow("slow") << 10.0 << -5.0;
    QTest::newRow("fast within the speed gate") << 80.0 << 40.0;
  }
  void followsSteadyMotion() {
    QFETCH(double, vx_px_s);
    QFETCH(double, vy_px_s);
    TrackAssociator associator(defaultTrackerSettings().association);
    const cv::Point2d start{100.0, 100.0};
    const cv::Point2d velocity{vx_px_s, vy_px_s};
    for (int i = 0; i < 30; ++i) {
      const double t = 0.1 * i;
      const auto detections = syntheticLeds({start + velocity * t});
      associator.update(stepAt(t, detections));
    }
    QCOMPARE(associator.tracks().size(), std::size_t{1});
    const Track& track = associator.tracks().front().track;
    QCOMPARE(track.hits, 30);
    QCOMPARE(track.age_frames, 29);
    QCOMPARE(track.consecutive_misses, 0);
    QCOMPARE(track.detection_index, 0);
    QVERIFY(std::hypot(track.velocity_px_s.x - vx_px_s, track.velocity_px_s.y - vy_px_s) < 1e-6);
    const cv::Point2d predicted = associator.predict(associator.tracks().front(), 3.5);
    const cv::Point2d truth = start + velocity * 3.5;
    QVERIFY(std::hypot(predicted.x - truth.x, predicted.y - truth.y) < 1e-6);
  }

  // A jump too far (outside the px gate) or too fast (speed gate) starts a new track instead.
  void rejectsJumps_data() {
    QTest::addColumn<double>("jump_px");
    QTest::addColumn<double>("interval_s");
    QTest::addColumn<bool>("accepted");
    QTest::newRow("small step") << 5.0 << 0.1 << true;
    QTest::newRow("outside the px gate") << 30.0 << 0.1 << false;
    QTest::newRow("inside px gate, too fast") << 15.0 << 0.1 << false;  // 150 px/s > 100
    QTest::newRow("inside px gate, slow enough") << 15.0 << 0.2 << true;  // 75 px/s
  }
  void rejectsJumps() {
    QFETCH(double, jump_px);
    QFETCH(double, interval_s);
    QFETCH(bool, accepted);
    TrackAssociator associator(defaultTrackerSettings().association);
    const auto first = syntheticLeds({{200.0, 200.0}});
    associator.update(stepAt(0.0, first));
    const int id = associator.tracks().front().track.id;
    const auto second = syntheticLeds({{200.0 + jump_px, 200.0}});
    associator.update(stepAt(interval_s, second));
    const TrackedLed* led = findById(associator, id);
    QVERIFY(led != nullptr);
    QCOMPARE(led->track.hits == 2, accepted);
    QCOMPARE(associator.tracks().size(), accepted ? std::size_t{1} : std::size_t{2});
  }

  void confirmedTracksServedFirst() {
    TrackAssociator associator(defaultTrackerSettings().association);
    const auto both = syntheticLeds({{100.0, 100.0}, {112.0, 100.0}});
    associator.update(stepAt(0.0, both));
    QCOMPARE(associator.tracks().size(), std::size_t{2});
    associator.tracks()[1].track.confirmed = true;  // the one at 112
    const int confirmed_id = associator.tracks()[1].track.id;
    // One detection between them, slightly nearer the tentative one: the confirmed track gets it.
    const auto one = syntheticLeds({{105.0, 100.0}});
    associator.update(stepAt(0.1, one));
    QCOMPARE(findById(associator, confirmed_id)->track.consecutive_misses, 0);
    QCOMPARE(findById(associator, confirmed_id)->track.detection_index, 0);
  }

  void nearestWins() {
    TrackAssociator associator(defaultTrackerSettings().association);
    const auto two = syntheticLeds({{100.0, 100.0}, {130.0, 100.0}});
    associator.update(stepAt(0.0, two));
    const int left = associator.tracks()[0].track.id;
    const int right = associator.tracks()[1].track.id;
    const auto swapped_order = syntheticLeds({{131.0, 100.0}, {101.0, 100.0}});
    associator.update(stepAt(0.1, swapped_order));
    QCOMPARE(findById(associator, left)->track.detection_index, 1);
    QCOMPARE(findById(associator, right)->track.detection_index, 0);
  }

  void missesCoastAndDrop_data() {
    QTest::addColumn<bool>("confirmed");
    QTest::addColumn<bool>("keep_confirmed");
    QTest::addColumn<double>("missed_s");
    QTest::addColumn<bool>("kept");
    const AssociationSettings s = defaultTrackerSettings().association;
    QTest::newRow("tentative, short miss") << false << false << s.tentative_coast_s * 0.5 << true;
    QTest::newRow("tentative, long miss") << false << false << s.tentative_coast_s * 2.0 << false;
    QTest::newRow("confirmed, within coast") << true << false << s.confirmed_coast_s * 0.5 << true;
    QTest::newRow("confirmed, past coast") << true << false << s.confirmed_coast_s * 2.0 << false;
    QTest::newRow("confirmed, kept while lost") << true << true << s.confirmed_coast_s * 5.0 << true;
  }
  void missesCoastAndDrop() {
    QFETCH(bool, confirmed);
    QFETCH(bool, keep_confirmed);
    QFETCH(double, missed_s);
    QFETCH(bool, kept);
    TrackAssociator associator(defaultTrackerSettings().association);
    const auto one = syntheticLeds({{50.0, 60.0}});
    associator.update(stepAt(0.0, one));
    associator.tracks().front().track.confirmed = confirmed;
    const std::vector<Detection> none;
    AssociationStep step = stepAt(missed_s, none);
    step.keep_confirmed = keep_confirmed;
    associator.update(step);
    QCOMPARE(associator.tracks().size() == 1, kept);
    if (kept) {
      QCOMPARE(associator.tracks().front().track.consecutive_misses, 1);
      QCOMPARE(associator.tracks().front().track.detection_index, -1);
    }
  }

  void certaintyThresholds() {
    TrackAssociator associator(defaultTrackerSettings().association);
    const std::vector<Detection> dim{syntheticLed({10.0, 10.0}, 0.1)};
    AssociationStep step = stepAt(0.0, dim);
    step.new_track_min_certainty = 0.3;
    associator.update(step);
    QVERIFY(associator.tracks().empty());
    const std::vector<Detection> bright{syntheticLed({10.0, 10.0}, 0.5)};
    step = stepAt(0.1, bright);
    step.new_track_min_certainty = 0.3;
    associator.update(step);
    QCOMPARE(associator.tracks().size(), std::size_t{1});
    // An existing track continues on a dimmer detection when continue_min_certainty allows.
    step = stepAt(0.2, dim);
    step.new_track_min_certainty = 0.3;
    step.continue_min_certainty = 0.05;
    associator.update(step);
    QCOMPARE(associator.tracks().front().track.hits, 2);
  }

  // Active search: where the pose predicts an LED, a dim detection starts or continues a track
  // that elsewhere would need the full certainty.
  void expectedPositionsRelaxCertainty_data() {
    QTest::addColumn<double>("offset_px");
    QTest::addColumn<double>("certainty");
    QTest::addColumn<bool>("tracked");
    QTest::newRow("on the prediction, dim") << 0.0 << 0.05 << true;
    QTest::newRow("inside the radius, dim") << 5.0 << 0.05 << true;
    QTest::newRow("outside the radius, dim") << 9.0 << 0.05 << false;
    QTest::newRow("on the prediction, below the search floor") << 0.0 << 0.01 << false;
    QTest::newRow("outside the radius, bright") << 9.0 << 0.5 << true;
  }
  void expectedPositionsRelaxCertainty() {
    QFETCH(double, offset_px);
    QFETCH(double, certainty);
    QFETCH(bool, tracked);
    const std::vector<cv::Point2d> expected{{200.0, 150.0}, {50.0, 50.0}};
    const std::vector<Detection> detections{syntheticLed({200.0 + offset_px, 150.0}, certainty)};
    TrackAssociator associator(defaultTrackerSettings().association);
    AssociationStep step = stepAt(0.0, detections);
    step.new_track_min_certainty = 0.3;
    step.continue_min_certainty = 0.1;
    step.expected_px = &expected;
    step.expected_radius_px = 6.0;
    step.expected_min_certainty = 0.03;
    associator.update(step);
    QCOMPARE(associator.tracks().size(), std::size_t{tracked ? 1u : 0u});

    // The same relaxation keeps an existing track on dim detections there.
    TrackAssociator existing(defaultTrackerSettings().association);
    const std::vector<Detection> bright{syntheticLed({200.0 + offset_px, 150.0}, 0.8)};
    existing.update(stepAt(0.0, bright));
    step.frame_time_s = 0.1;
    existing.update(step);
    QCOMPARE(existing.tracks().front().track.hits, tracked ? 2 : 1);
  }

  void holdMotionWaitsInPlace() {
    TrackAssociator associator(defaultTrackerSettings().association);
    for (int i = 0; i < 5; ++i) {
      const auto moving = syntheticLeds({{100.0 + 5.0 * i, 100.0}});
      associator.update(stepAt(0.1 * i, moving));
    }
    const TrackedLed& led = associator.tracks().front();
    const cv::Point2d held = associator.predict(led, 10.0, true);
    QCOMPARE(held, led.last_measured_px);
  }

  void badDetectionsIgnoredAndIdsUnique() {
    TrackAssociator associator(defaultTrackerSettings().association);
    std::vector<Detection> detections = syntheticLeds({{10.0, 10.0}, {50.0, 50.0}});
    detections[0].centroid_px.x = std::nan("");
    detections.push_back(syntheticLed({90.0, 90.0}, std::nan("")));
    associator.update(stepAt(0.0, detections));
    QCOMPARE(associator.tracks().size(), std::size_t{1});
    QCOMPARE(associator.tracks().front().track.detection_index, 1);
    const int first_id = associator.tracks().front().track.id;
    associator.clear();
    associator.update(stepAt(1.0, detections));
    QVERIFY(associator.tracks().front().track.id != first_id);
    associator.update(stepAt(2.0, std::vector<Detection>{}));  // nothing: no crash
    AssociationStep null_step;
    null_step.frame_time_s = 3.0;
    associator.update(null_step);
  }

  void maxTracksBound() {
    TrackAssociator associator(defaultTrackerSettings().association);
    AssociationSettings settings = defaultTrackerSettings().association;
    settings.max_tracks = 3;
    associator.setSettings(settings);
    std::vector<cv::Point2d> many;
    for (int i = 0; i < 10; ++i) many.emplace_back(20.0 + 40.0 * i, 20.0);
    const auto detections = syntheticLeds(many);
    associator.update(stepAt(0.0, detections));
    QCOMPARE(associator.tracks().size(), std::size_t{3});
  }
};

QTEST_GUILESS_MAIN(TestTrackAssociator)
#include "tst_track_associator.moc"
