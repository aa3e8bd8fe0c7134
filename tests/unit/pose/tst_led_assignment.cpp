// The geometry identifier's rule: pose hypotheses checked against the whole layout.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "docksight/pose/led_visibility.hpp"
#include "geometry_identifier.hpp"
#include "layout_assignment.hpp"
#include "pose_test_support.hpp"

using namespace docksight;
using docksight::test::makePose;

namespace geometry = docksight::plugins::geometry;

namespace {

// The rule's options as the plugin's metadata declares them.
geometry::LedAssignmentOptions defaultOptions() { return geometry::geometryParameterBinder().defaults().assignment; }

// The five-LED layout with the hull of resources/models/iver2-5led.json (the nose LED sits on
// the front cap, so the hull must end there).
core::UuvModel fiveLedUuv() {
  core::UuvModel uuv = test::fiveLedUuv();
  uuv.hull.length_m = 1.5;
  uuv.hull.radius_m = 0.075;
  return uuv;
}

}  // namespace

namespace {

// The LEDs the simulator's geometry says are visible at `pose` (not behind the hull, in the
// image), as the truth the identification is scored against.
std::vector<std::size_t> visibleLeds(const core::CameraModel& camera, const core::UuvModel& uuv, const core::Pose& pose) {
  std::vector<std::size_t> seen;
  const Eigen::Vector3d camera_in_body = core::cameraInBody_m(pose);
  for (std::size_t j = 0; j < uuv.leds.size(); ++j) {
    const auto p = core::predictLed(pose, uuv.leds[j], uuv.hull, camera, camera_in_body, 0.0, 0.0);
    if (p.visibility != core::LedVisibility::Hidden) seen.push_back(j);
  }
  return seen;
}

// A six-LED layout (nose, four fins, a dorsal LED mid-body) to show the rule is not tied to
// the five-LED model.
core::UuvModel sixLedUuv() {
  core::UuvModel uuv = fiveLedUuv();
  core::Led dorsal;
  dorsal.id = "dorsal";
  dorsal.position_m = {0.1, 0.0, -0.15};
  uuv.leds.push_back(dorsal);
  return uuv;
}

}  // namespace

class TestLedAssignment final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void assignsVisibleLeds_data();
  void assignsVisibleLeds();
  void partialViewsGiveDistinctLeds();
  void identifiesPartialViewsWithNoiseAndFalseDetection_data();
  void identifiesPartialViewsWithNoiseAndFalseDetection();
  void threeLedsBesideAStrayBlobNeedAPrior();
  void hullHidesFarFin_data();
  void hullHidesFarFin();
  void rejectsBadOptions();
  void identifierNamesItsMethods();
  void fewerThanThreeDetectionsGiveNothing();
  void refusesUnsupportedModel();
};

void TestLedAssignment::assignsVisibleLeds_data() {
  QTest::addColumn<double>("range_m");
  QTest::addColumn<double>("yaw_deg");
  QTest::addColumn<double>("roll_deg");
  QTest::addColumn<double>("bearing_deg");
  QTest::addColumn<QString>("leds");  // which LEDs are detected, e.g. "01234"
  QTest::newRow("nose-on 5 m all") << 5.0 << 180.0 << 0.0 << 4.0 << "01234";
  QTest::newRow("nose-on 12 m all") << 12.0 << 185.0 << 3.0 << -6.0 << "01234";
  QTest::newRow("yawed 30 deg 5 m all") << 5.0 << 150.0 << 5.4 << 4.0 << "01234";
  QTest::newRow("yawed 60 deg 8 m all") << 8.0 << 240.0 << -2.0 << 8.0 << "01234";
  QTest::newRow("yawed 80 deg 3 m all") << 3.0 << 100.0 << 1.0 << -5.0 << "01234";
}

void TestLedAssignment::assignsVisibleLeds() {
  QFETCH(double, range_m);
  QFETCH(double, yaw_deg);
  QFETCH(double, roll_deg);
  QFETCH(double, bearing_deg);
  QFETCH(QString, leds);
  const core::CameraModel camera = test::pinholeCamera();
  const core::UuvModel uuv = fiveLedUuv();
  const core::Pose truth = makePose(range_m, bearing_deg, 1.0, roll_deg, 1.0, yaw_deg);
  // Only LEDs the hull does not hide can be detected.
  const auto unhidden = visibleLeds(camera, uuv, truth);
  std::vector<std::size_t> seen;
  for (QChar c : leds) {
    const auto j = static_cast<std::size_t>(c.digitValue());
    if (std::find(unhidden.begin(), unhidden.end(), j) != unhidden.end()) seen.push_back(j);
  }
  QVERIFY(seen.size() >= 4);
  const auto projected = test::project(camera, uuv, truth, seen);
  QCOMPARE(projected.size(), seen.size());
  // Detections in an order unrelated to the LEDs (certainty order).
  std::vector<core::Detection> detections;
  for (std::size_t i = 0; i < projected.size(); ++i) {
    core::Detection d;
    const auto& c = projected[projected.size() - 1 - i];
    d.centroid_px = {c.pixel.x(), c.pixel.y()};
    d.certainty = 1.0;
    detections.push_back(d);
  }
  const auto assigned = geometry::assignLedsByLayout(detections, uuv, camera, defaultOptions());
  QVERIFY2(assigned.isOk(), assigned.error().c_str());
  QCOMPARE(assigned->size(), seen.size());
  for (const auto& a : assigned.value()) {
    const auto truth_match = std::find_if(projected.begin(), projected.end(),
                                          [&](const core::Correspondence& c) { return (c.pixel - a.pixel).norm() < 1e-9; });
    QVERIFY(truth_match != projected.end());
    QCOMPARE(a.led_index, truth_match->led_index);
  }
}

void TestLedAssignment::partialViewsGiveDistinctLeds() {
  // Every detection gets one distinct LED.
  const core::CameraModel camera = test::pinholeCamera();
  const core::UuvModel uuv = fiveLedUuv();
  const auto projected = test::project(camera, uuv, makePose(6.0, 0.0, 0.0, 0.0, 0.0, 175.0), {0, 1, 2, 3});
  std::vector<core::Detection> detections;
  for (const auto& c : projected) {
    core::Detection d;
    d.centroid_px = {c.pixel.x(), c.pixel.y()};
    detections.push_back(d);
  }
  const auto assigned = geometry::assignLedsByLayout(detections, uuv, camera, defaultOptions());
  QVERIFY(assigned.isOk());
  QCOMPARE(assigned->size(), std::size_t{4});
  std::vector<bool> used(uuv.leds.size(), false);
  for (const auto& a : assigned.value()) {
    QVERIFY(a.led_index < uuv.leds.size());
    QVERIFY(!used[a.led_index]);
    used[a.led_index] = true;
  }
}

void TestLedAssignment::fewerThanThreeDetectionsGiveNothing() {
  std::vector<core::Detection> detections(2);
  detections[1].centroid_px = {300.0, 200.0};
  const auto assigned = geometry::assignLedsByLayout(detections, fiveLedUuv(), test::pinholeCamera(), defaultOptions());
  QVERIFY(assigned.isOk());
  QVERIFY(assigned->empty());
}

void TestLedAssignment::refusesUnsupportedModel() {
  core::UuvModel two;
  two.leds.resize(2);
  const auto assigned = geometry::assignLedsByLayout(std::vector<core::Detection>(3), two, test::pinholeCamera(), defaultOptions());
  QVERIFY(!assigned.isOk());
  QVERIFY(!assigned.error().empty());
}


void TestLedAssignment::identifiesPartialViewsWithNoiseAndFalseDetection_data() {
  QTest::addColumn<int>("layout");   // 5 or 6 LEDs
  QTest::addColumn<double>("range_m");
  QTest::addColumn<double>("yaw_off_deg");
  QTest::addColumn<double>("bearing_deg");
  QTest::addColumn<QString>("drop");  // LEDs also left undetected (e.g. too dim), as digits
  QTest::addColumn<bool>("false_detection");
  QTest::addColumn<int>("seed");
  int seed = 1;
  for (double range : {2.0, 5.0, 8.0, 13.0})
    for (double yaw : {0.0, 25.0, 50.0, 70.0, 85.0}) {
      if (range < 3.0 && yaw > 80.0) continue;  // the tail leaves the image
      const double bearing = (seed % 3 - 1) * 6.0;
      QTest::addRow("5 LEDs %.0f m yaw %.0f", range, yaw) << 5 << range << yaw << bearing << "" << false << seed++;
      QTest::addRow("5 LEDs %.0f m yaw %.0f false", range, -yaw) << 5 << range << -yaw << bearing << "" << true
                                                                 << seed++;
    }
  // Three LEDs seen: the nose and the two fins in the horizontal plane missing (dim).
  QTest::newRow("3 LEDs 5 m nose-on") << 5 << 5.0 << 5.0 << 2.0 << "24" << false << seed++;
  QTest::newRow("3 LEDs 8 m yaw 40") << 5 << 8.0 << 40.0 << -3.0 << "1" << false << seed++;
  QTest::newRow("3 LEDs 11 m yaw 70") << 5 << 11.0 << 70.0 << 4.0 << "3" << false << seed++;
  QTest::newRow("6 LEDs 4 m yaw 30") << 6 << 4.0 << 30.0 << 3.0 << "" << false << seed++;
  QTest::newRow("6 LEDs 9 m yaw 60 false") << 6 << 9.0 << 60.0 << -5.0 << "" << true << seed++;
}

void TestLedAssignment::identifiesPartialViewsWithNoiseAndFalseDetection() {
  QFETCH(int, layout);
  QFETCH(double, range_m);
  QFETCH(double, yaw_off_deg);
  QFETCH(double, bearing_deg);
  QFETCH(QString, drop);
  QFETCH(bool, false_detection);
  QFETCH(int, seed);
  const core::CameraModel camera = test::flatPortCamera();
  const core::UuvModel uuv = layout == 6 ? sixLedUuv() : fiveLedUuv();
  // Nose-on is yaw 180 deg plus the bearing; the UUV rolls a few degrees as mounted.
  const core::Pose truth = makePose(range_m, bearing_deg, 1.0, 5.4, -2.0, 180.0 + bearing_deg + yaw_off_deg);
  std::vector<std::size_t> seen;
  for (std::size_t j : visibleLeds(camera, uuv, truth))
    if (!drop.contains(QChar('0' + static_cast<int>(j)))) seen.push_back(j);
  QVERIFY2(seen.size() >= 3, "the case must show three or more LEDs");
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
  const auto projected = test::project(camera, uuv, truth, seen, 0.7, &rng);
  QCOMPARE(projected.size(), seen.size());
  std::vector<core::Detection> detections;
  for (const auto& c : projected) {
    core::Detection d;
    d.centroid_px = {c.pixel.x(), c.pixel.y()};
    detections.push_back(d);
  }
  std::shuffle(detections.begin(), detections.end(), rng);
  if (false_detection) {
    // A reflection beside the UUV: of a few points around the layout, the one farthest from
    // every LED (hidden ones included). Inside the layout, next to the nose, a false point can
    // be as good a nose as the real one (a small yaw change moves only the nose), so it is
    // put outside.
    const auto all = test::project(camera, uuv, truth, test::firstLeds(uuv.leds.size()));
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    double extent = 0.0;
    for (const auto& c : all) centre += c.pixel / static_cast<double>(all.size());
    for (const auto& c : all) extent = std::max(extent, (c.pixel - centre).norm());
    Eigen::Vector2d chosen = centre;
    double chosen_clearance = -1.0;
    for (int k = 0; k < 8; ++k) {
      const double angle = k * 0.785398;
      const Eigen::Vector2d candidate = centre + 1.5 * extent * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      double clearance = std::numeric_limits<double>::infinity();
      for (const auto& c : all) clearance = std::min(clearance, (c.pixel - candidate).norm());
      if (clearance > chosen_clearance && camera.contains(candidate)) {
        chosen = candidate;
        chosen_clearance = clearance;
      }
    }
    // Close up the layout can fill the frame and leave no clear spot beside it in the image.
    if (chosen_clearance >= 0.5 * extent) {
      core::Detection d;
      d.centroid_px = {chosen.x(), chosen.y()};
      detections.insert(detections.begin() + 1, d);
    }
  }
  const auto assigned = geometry::assignLedsByLayout(detections, uuv, camera, defaultOptions());
  QVERIFY2(assigned.isOk(), assigned.error().c_str());
  QCOMPARE(assigned->size(), seen.size());
  for (const auto& a : assigned.value()) {
    const auto match = std::find_if(projected.begin(), projected.end(),
                                    [&](const core::Correspondence& c) { return (c.pixel - a.pixel).norm() < 1e-9; });
    QVERIFY2(match != projected.end(), "the false detection was taken for an LED");
    QCOMPARE(uuv.leds[a.led_index].id, uuv.leds[match->led_index].id);
  }
}

// Three points fit some pose whatever they are: three LEDs and a stray blob beside them give no
// identification on a frame of its own (the blob says the frame holds clutter, which the three
// may be part of); the same frame with the pose tracked so far as prior is identified, and three
// LEDs alone are.
void TestLedAssignment::threeLedsBesideAStrayBlobNeedAPrior() {
  const core::CameraModel camera = test::flatPortCamera();
  const core::UuvModel uuv = fiveLedUuv();
  const core::Pose truth = makePose(8.0, -3.0, 1.0, 5.4, -2.0, 180.0 - 3.0 + 40.0);
  std::vector<std::size_t> seen;
  for (std::size_t j : visibleLeds(camera, uuv, truth))
    if (j != 1) seen.push_back(j);  // fin_top too dim
  QCOMPARE(seen.size(), std::size_t{3});
  std::vector<core::Detection> detections;
  for (const auto& c : test::project(camera, uuv, truth, seen)) {
    core::Detection d;
    d.centroid_px = {c.pixel.x(), c.pixel.y()};
    detections.push_back(d);
  }
  const auto alone = geometry::assignLedsByLayout(detections, uuv, camera, defaultOptions());
  QVERIFY2(alone.isOk(), alone.error().c_str());
  QCOMPARE(alone->size(), std::size_t{3});

  core::Detection stray;
  stray.centroid_px = {detections[0].centroid_px.x + 150.0, detections[0].centroid_px.y - 90.0};
  detections.push_back(stray);
  const auto cold = geometry::assignLedsByLayout(detections, uuv, camera, defaultOptions());
  QVERIFY2(cold.isOk(), cold.error().c_str());
  QVERIFY(cold->empty());
  const auto tracked = geometry::assignLedsByLayout(detections, uuv, camera, defaultOptions(), truth);
  QVERIFY2(tracked.isOk(), tracked.error().c_str());
  QCOMPARE(tracked->size(), std::size_t{3});
  for (const auto& a : tracked.value()) QVERIFY((a.pixel - Eigen::Vector2d(stray.centroid_px.x, stray.centroid_px.y)).norm() > 1.0);
}

void TestLedAssignment::hullHidesFarFin_data() {
  QTest::addColumn<double>("yaw_off_deg");
  QTest::addColumn<int>("port");       // core::LedVisibility of the port fin
  QTest::addColumn<int>("starboard");  // and of the starboard fin
  const int visible = static_cast<int>(core::LedVisibility::Visible);
  const int hidden = static_cast<int>(core::LedVisibility::Hidden);
  QTest::newRow("nose-on") << 0.0 << visible << visible;
  // Yaw above nose-on turns the starboard side away from the camera: its fin is behind the hull.
  QTest::newRow("yawed 60") << 60.0 << visible << hidden;
  QTest::newRow("yawed -60") << -60.0 << hidden << visible;
}

void TestLedAssignment::hullHidesFarFin() {
  QFETCH(double, yaw_off_deg);
  QFETCH(int, port);
  QFETCH(int, starboard);
  const core::CameraModel camera = test::pinholeCamera();
  const core::UuvModel uuv = fiveLedUuv();
  const core::Pose pose = makePose(6.0, 0.0, 0.0, 0.0, 0.0, 180.0 + yaw_off_deg);
  const Eigen::Vector3d camera_in_body = core::cameraInBody_m(pose);
  const auto p = core::predictLed(pose, uuv.leds[*uuv.indexOf("fin_port")], uuv.hull, camera, camera_in_body, 0.02, 3.0);
  const auto s =
      core::predictLed(pose, uuv.leds[*uuv.indexOf("fin_starboard")], uuv.hull, camera, camera_in_body, 0.02, 3.0);
  QVERIFY(p.pixel.has_value());
  QVERIFY(s.pixel.has_value());
  QCOMPARE(static_cast<int>(p.visibility), port);
  QCOMPARE(static_cast<int>(s.visibility), starboard);
}

void TestLedAssignment::rejectsBadOptions() {
  geometry::LedAssignmentOptions options = defaultOptions();
  options.gate_sigma = 0.0;
  const auto assigned =
      geometry::assignLedsByLayout(std::vector<core::Detection>(4), fiveLedUuv(), test::pinholeCamera(), options);
  QVERIFY(!assigned.isOk());
  QVERIFY(assigned.error().find("gate") != std::string::npos);
}

// The geometry identifier around the rule: only the candidates are considered, each identity
// says how it was decided, and the homing guess is made only for a sequence.
void TestLedAssignment::identifierNamesItsMethods() {
  const core::CameraModel camera = test::pinholeCamera();
  const core::UuvModel uuv = fiveLedUuv();
  const core::Pose truth = makePose(6.0, 2.0, 1.0, 0.0, 1.0, 182.0);
  const auto projected = test::project(camera, uuv, truth, {0, 1, 2, 3, 4});
  std::vector<core::Detection> detections;
  core::Detection clutter;
  clutter.centroid_px = {20.0, 30.0};
  clutter.area_px = 400.0;
  clutter.certainty = 1.0;
  detections.push_back(clutter);  // not a candidate: must not be named
  for (const auto& pixel : projected) {
    core::Detection d;
    d.centroid_px = {pixel.pixel.x(), pixel.pixel.y()};
    d.area_px = 30.0;
    d.certainty = 1.0;
    detections.push_back(d);
  }
  geometry::GeometryIdentifier identifier;
  core::IdentifierInput input;
  input.detections = &detections;
  input.uuv = &uuv;
  input.camera = &camera;
  input.candidates = {1, 2, 3, 4, 5};
  const auto identities = identifier.identify(input);
  QVERIFY2(identities, identities.isOk() ? "" : identities.error().c_str());
  QCOMPARE(identities->size(), std::size_t{5});
  for (const auto& identity : identities.value()) {
    QCOMPARE(identity.method, std::string("layout"));
    QCOMPARE(identity.led_index, identity.detection_index - 1);
  }
  // Two candidates: the larger is the homing LED while tracking, nothing for a single frame.
  detections[2].area_px = 90.0;
  input.candidates = {2, 3};
  const auto guessed = identifier.identify(input);
  QVERIFY(guessed);
  QCOMPARE(guessed->size(), std::size_t{1});
  QCOMPARE(guessed->front().method, std::string("homing guess"));
  QCOMPARE(guessed->front().detection_index, std::size_t{2});
  QCOMPARE(guessed->front().led_index, uuv.homingLedIndex());
  QVERIFY(guessed->front().confidence < 1.0);
  input.sequence = false;
  QVERIFY(identifier.identify(input)->empty());
  input.candidates = {};
  QVERIFY(identifier.identify(input)->empty());  // called on frames without candidates too
  // The schema's limits and its one rule beyond them.
  core::ParameterSet loose;
  loose.set("seed_gate_fraction", 0.01);
  QVERIFY(!identifier.setParameters(loose));
  core::ParameterSet out_of_range;
  out_of_range.set("max_candidates", std::int64_t{97});
  QVERIFY(!identifier.setParameters(out_of_range));
  QVERIFY2(geometry::geometryParameterBinder().status().isOk(),
           geometry::geometryParameterBinder().status().message().c_str());
}

QTEST_GUILESS_MAIN(TestLedAssignment)
#include "tst_led_assignment.moc"
