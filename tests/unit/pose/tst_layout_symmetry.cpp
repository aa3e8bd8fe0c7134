// The geometry identifier on layouts beyond the five-LED vehicle: a layout's symmetries are
// found, an assignment a symmetry cannot tell from another is reported ambiguous (and stays so
// while the lock it began lasts), large layouts and three candidates per LED are identified,
// and a prior pose is followed.
#include <QtTest>

#include <algorithm>
#include <random>
#include <set>

#include "docksight/io/model_files.hpp"
#include "docksight/pose/led_visibility.hpp"
#include "geometry_identifier.hpp"
#include "layout_analysis.hpp"
#include "layout_assignment.hpp"
#include "pose_test_support.hpp"

using namespace docksight;
using docksight::test::makePose;

namespace geometry = docksight::plugins::geometry;

namespace {

core::UuvModel loadModel(const char* file) {
  auto model = core::loadUuvModel(std::string(DOCKSIGHT_RESOURCE_DIR) + "/models/" + file);
  if (!model) qFatal("%s", model.error().c_str());
  return model.value();
}

// No attitude assumption: every roll, pitch and yaw is a hypothesis, none preferred.
geometry::LedAssignmentOptions unconstrainedOptions() {
  geometry::LedAssignmentOptions options = geometry::geometryParameterBinder().defaults().assignment;
  options.max_roll_deg = 180.0;
  options.max_pitch_deg = 90.0;
  options.max_yaw_offset_deg = 180.0;
  options.attitude_sigma_deg = 0.0;
  return options;
}

// A rigid, irregular layout of `n` LEDs on a 2 m x 1 m x 1 m body, seeded.
core::UuvModel irregularLayout(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  core::UuvModel uuv;
  uuv.name = "irregular";
  uuv.hull = core::Hull{0.0, 0.0};  // lights on a frame: nothing hides them
  for (std::size_t j = 0; j < n; ++j) {
    core::Led led;
    led.id = "led" + std::to_string(j);
    led.position_m = {2.0 * u(rng), u(rng), u(rng)};
    uuv.leds.push_back(led);
  }
  return uuv;
}

struct View final {
  std::vector<core::Detection> detections;
  std::vector<int> truth_led;  // per detection: the LED it shows, -1 for clutter
};

// The given LEDs' exact pixels and `clutter` seeded random points away from the layout's image
// (near it, a point where a tilted vehicle's nose would be is a fair competitor, which the rule
// flags as ambiguous), clutter first when `clutter_first` (the order a detector's certainty
// could give), else shuffled.
View makeView(const core::CameraModel& camera, const core::UuvModel& uuv, const core::Pose& pose,
              const std::vector<std::size_t>& leds, std::size_t clutter, std::uint64_t seed, bool clutter_first) {
  View view;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::pair<Eigen::Vector2d, int>> points;
  for (const auto& c : test::project(camera, uuv, pose, leds)) points.emplace_back(c.pixel, static_cast<int>(c.led_index));
  if (points.size() != leds.size()) qFatal("an LED does not project");
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& point : points) centre += point.first / static_cast<double>(points.size());
  // Clear of the layout by its size in 3-D seen face-on: any tilt the other LEDs cannot
  // measure keeps a substitute LED inside.
  double diameter_m = 0.0;
  for (const auto& a : uuv.leds)
    for (const auto& b : uuv.leds) diameter_m = std::max(diameter_m, (a.position_m - b.position_m).norm());
  double radius_px = diameter_m * camera.fx_px / pose.range_m();
  for (const auto& point : points) radius_px = std::max(radius_px, (point.first - centre).norm());
  std::vector<std::pair<Eigen::Vector2d, int>> noise;
  for (int attempt = 0; noise.size() < clutter && attempt < 100000; ++attempt) {
    const Eigen::Vector2d pixel(u(rng) * camera.width_px, u(rng) * camera.height_px);
    if ((pixel - centre).norm() > radius_px + 10.0) noise.emplace_back(pixel, -1);
  }
  if (noise.size() != clutter) qFatal("no room for the clutter beside the layout");
  if (clutter_first) {
    points.insert(points.begin(), noise.begin(), noise.end());
  } else {
    points.insert(points.end(), noise.begin(), noise.end());
    std::shuffle(points.begin(), points.end(), rng);
  }
  for (const auto& [pixel, led] : points) {
    core::Detection d;
    d.centroid_px = {pixel.x(), pixel.y()};
    d.certainty = 1.0;
    view.detections.push_back(d);
    view.truth_led.push_back(led);
  }
  return view;
}

// The LEDs the hull does not hide at `pose` (the simulator's occlusion geometry).
std::vector<std::size_t> unhiddenLeds(const core::CameraModel& camera, const core::UuvModel& uuv, const core::Pose& pose) {
  std::vector<std::size_t> seen;
  const Eigen::Vector3d camera_in_body = core::cameraInBody_m(pose);
  for (std::size_t j = 0; j < uuv.leds.size(); ++j)
    if (core::predictLed(pose, uuv.leds[j], uuv.hull, camera, camera_in_body, 0.0, 0.0).visibility !=
        core::LedVisibility::Hidden)
      seen.push_back(j);
  return seen;
}

int truthOf(const View& view, const core::Correspondence& c) {
  for (std::size_t i = 0; i < view.detections.size(); ++i)
    if (view.detections[i].centroid_px.x == c.pixel.x() && view.detections[i].centroid_px.y == c.pixel.y())
      return view.truth_led[i];
  return -2;
}

// True when every correspondence names its detection's true LED carried by one permutation of
// the layout (the identity included).
bool isImageOfTruth(const View& view, const std::vector<core::Correspondence>& assigned,
                    const std::vector<std::size_t>& image) {
  for (const auto& c : assigned) {
    const int truth = truthOf(view, c);
    if (truth < 0 || image[static_cast<std::size_t>(truth)] != c.led_index) return false;
  }
  return true;
}

}  // namespace

class TestLayoutSymmetry final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void findsLayoutSymmetries_data();
  void findsLayoutSymmetries();
  void refusesLayoutsItCannotHandle();
  void symmetricViewIsAmbiguousUnlessLimitsDecide_data();
  void symmetricViewIsAmbiguousUnlessLimitsDecide();
  void ambiguityLastsThroughTheLock();
  void identifiesLargeLayoutsInClutter_data();
  void identifiesLargeLayoutsInClutter();
  void followsThePrior();
  void anLedSeenButNotACandidateIsNotMissing_data();
  void anLedSeenButNotACandidateIsNotMissing();
  void flagsARivalWhenAsked_data();
  void flagsARivalWhenAsked();
};

void TestLayoutSymmetry::findsLayoutSymmetries_data() {
  QTest::addColumn<QString>("layout");
  QTest::addColumn<int>("symmetries");    // besides the identity
  QTest::addColumn<int>("seed_triples");  // ordered non-collinear triples, one per class
  // Symmetries that also carry the hull and the LEDs' axes onto themselves: a symmetric image
  // of a pose then predicts the same visibility, so the search scores it once.
  QTest::addColumn<int>("keeping_visibility");
  // Four fins at 90 deg about the axis, the nose on it: rolls of 90, 180 and 270 deg. Of the
  // 60 ordered triples none is collinear (the fins' diagonals pass beside the nose). The rolls
  // turn the hull about its own axis.
  QTest::newRow("five-LED vehicle") << "iver2-5led.json" << 3 << 15 << 3;
  // Eight in a plane ring: 8 turns and 8 half-turns about in-plane axes (the flip is a proper
  // motion in 3-D); opposite LEDs with a third are never collinear: 336 / 16 triples. No hull.
  QTest::newRow("8-LED ring") << "dock-ring-8blue.json" << 15 << 21 << 15;
  // The same ring on a hull along its axis: the flips turn the hull end for end onto itself
  // but point the LEDs backwards, so only the 7 turns keep what an LED shows.
  QTest::newRow("8-LED ring on a hull") << "ring on a hull" << 15 << 21 << 7;
  QTest::newRow("irregular 12") << "irregular" << 0 << 12 * 11 * 10 << 0;
  QTest::newRow("ring with one LED 2 cm off") << "bent ring" << 0 << 336 << 0;
}

void TestLayoutSymmetry::findsLayoutSymmetries() {
  QFETCH(QString, layout);
  QFETCH(int, symmetries);
  QFETCH(int, seed_triples);
  QFETCH(int, keeping_visibility);
  core::UuvModel uuv;
  if (layout == "ring on a hull") {
    uuv = loadModel("dock-ring-8blue.json");
    uuv.hull = core::Hull{1.0, 0.3};
  } else if (layout == "irregular") {
    uuv = irregularLayout(12, 7);
  } else if (layout == "bent ring") {
    uuv = loadModel("dock-ring-8blue.json");
    uuv.leds[3].position_m.y() += 0.02;
  } else {
    uuv = loadModel(layout.toUtf8().constData());
  }
  const auto analysis = geometry::analyseLayout(uuv, 0.005, geometry::kMaxLayoutLeds);
  QVERIFY2(analysis.isOk(), analysis.isOk() ? "" : analysis.error().c_str());
  QCOMPARE(static_cast<int>(analysis->symmetries.size()), symmetries);
  QCOMPARE(static_cast<int>(analysis->seed_triples.size()), seed_triples);
  QCOMPARE(static_cast<int>(std::count_if(analysis->symmetries.begin(), analysis->symmetries.end(),
                                          [](const geometry::LayoutSymmetry& s) { return s.keeps_visibility; })),
           keeping_visibility);
  for (const auto& s : analysis->symmetries) {
    // A permutation, realised by a proper motion that carries each LED onto its image.
    QCOMPARE(std::set<std::size_t>(s.led_image.begin(), s.led_image.end()).size(), uuv.leds.size());
    QVERIFY(std::abs(s.motion.rotation.determinant() - 1.0) < 1e-9);
    for (std::size_t j = 0; j < uuv.leds.size(); ++j) {
      const Eigen::Vector3d moved = s.motion.rotation * uuv.leds[j].position_m + s.motion.position_m;
      QVERIFY((moved - uuv.leds[s.led_image[j]].position_m).norm() < 0.005);
    }
  }
}

void TestLayoutSymmetry::refusesLayoutsItCannotHandle() {
  QVERIFY(!geometry::analyseLayout(irregularLayout(33, 1), 0.005, geometry::kMaxLayoutLeds).isOk());
  QVERIFY(geometry::analyseLayout(irregularLayout(32, 1), 0.005, geometry::kMaxLayoutLeds).isOk());
  core::UuvModel line = irregularLayout(4, 2);
  for (std::size_t j = 0; j < line.leds.size(); ++j) line.leds[j].position_m = {0.3 * static_cast<double>(j), 0.0, 0.0};
  const auto collinear = geometry::analyseLayout(line, 0.005, geometry::kMaxLayoutLeds);
  QVERIFY(!collinear.isOk());
  QVERIFY(collinear.error().find("collinear") != std::string::npos);
  // An analysis of one layout is refused for another.
  const core::UuvModel ring = loadModel("dock-ring-8blue.json");
  const auto analysis = geometry::analyseLayout(ring, 0.005, geometry::kMaxLayoutLeds);
  QVERIFY(analysis.isOk());
  const core::UuvModel vehicle = loadModel("iver2-5led.json");
  const auto wrong = geometry::identifyByLayout(std::vector<core::Detection>(4), vehicle, analysis.value(),
                                                test::pinholeCamera(), unconstrainedOptions());
  QVERIFY(!wrong.isOk());
}

void TestLayoutSymmetry::symmetricViewIsAmbiguousUnlessLimitsDecide_data() {
  QTest::addColumn<QString>("layout");
  // The plugin's defaults with the model's own attitude window (the vehicle's: level, closing
  // nose-on; the ring's: none), or no window at all.
  QTest::addColumn<bool>("limits");
  QTest::addColumn<double>("roll_deg");
  QTest::addColumn<bool>("ambiguous");
  // Nothing tells a ring's LEDs apart but their colours or codes, and the defaults assume no
  // attitude: a rolled ring is ambiguous, never the level guess.
  QTest::newRow("ring, no limits") << "dock-ring-8blue.json" << false << 20.0 << true;
  QTest::newRow("ring rolled 100, no limits") << "dock-ring-8blue.json" << false << 100.0 << true;
  QTest::newRow("ring rolled 40, defaults") << "dock-ring-8blue.json" << true << 40.0 << true;
  // The vehicle's fins form a cross: only "roughly level" tells top from side.
  QTest::newRow("vehicle, no limits") << "iver2-5led.json" << false << 5.0 << true;
  QTest::newRow("vehicle, its model's window") << "iver2-5led.json" << true << 5.0 << false;
}

void TestLayoutSymmetry::symmetricViewIsAmbiguousUnlessLimitsDecide() {
  QFETCH(QString, layout);
  QFETCH(bool, limits);
  QFETCH(double, roll_deg);
  QFETCH(bool, ambiguous);
  core::UuvModel uuv = loadModel(layout.toUtf8().constData());
  if (!limits) uuv.attitude = core::AttitudeWindow{};
  const core::CameraModel camera = test::pinholeCamera();
  const core::Pose truth = makePose(6.0, 3.0, -2.0, roll_deg, 6.0, 172.0);
  const std::vector<std::size_t> seen = unhiddenLeds(camera, uuv, truth);
  const View view = makeView(camera, uuv, truth, seen, 3, 11, false);
  geometry::LedAssignmentOptions options =
      limits ? geometry::geometryParameterBinder().defaults().assignment : unconstrainedOptions();
  const auto analysis = geometry::analyseLayout(uuv, options.symmetry_tolerance_m, geometry::kMaxLayoutLeds);
  QVERIFY(analysis.isOk());
  const auto result = geometry::identifyByLayout(view.detections, uuv, analysis.value(), camera, options);
  QVERIFY2(result.isOk(), result.isOk() ? "" : result.error().c_str());
  QCOMPARE(result->correspondences.size(), seen.size());
  QCOMPARE(result->ambiguous, ambiguous);
  // Ambiguous or not, the assignment is the truth or one of its symmetric images, never a
  // mixture; when not ambiguous it is the truth.
  bool image_of_truth = isImageOfTruth(view, result->correspondences, test::firstLeds(uuv.leds.size()));
  if (!ambiguous) QVERIFY(image_of_truth);
  for (const auto& s : analysis->symmetries)
    image_of_truth = image_of_truth || isImageOfTruth(view, result->correspondences, s.led_image);
  QVERIFY(image_of_truth);
}

// A prior carried from an ambiguous first frame only repeats its guess: the identifier keeps
// the flag for the whole lock, and a reset starts afresh.
void TestLayoutSymmetry::ambiguityLastsThroughTheLock() {
  const core::UuvModel uuv = loadModel("dock-ring-8blue.json");
  const core::CameraModel camera = test::pinholeCamera();
  geometry::GeometryIdentifier identifier;
  const geometry::LedAssignmentOptions options = unconstrainedOptions();
  core::ParameterSet parameters;
  parameters.set("max_roll_deg", options.max_roll_deg);
  parameters.set("max_pitch_deg", options.max_pitch_deg);
  parameters.set("max_yaw_offset_deg", options.max_yaw_offset_deg);
  parameters.set("attitude_sigma_deg", options.attitude_sigma_deg);
  QVERIFY(identifier.setParameters(parameters).isOk());
  // Every LED of the ring seen at `truth`, identified with the given prior.
  const auto identifyRing = [&](const View& view, const std::optional<core::Pose>& prior) {
    core::IdentifierInput input;
    input.detections = &view.detections;
    input.uuv = &uuv;
    input.camera = &camera;
    input.candidates = test::firstLeds(view.detections.size());
    input.prior_pose = prior;
    return identifier.identify(input);
  };
  for (int frame = 0; frame < 3; ++frame) {
    const core::Pose truth = makePose(6.0 - 0.1 * frame, 3.0, -2.0, 20.0 + frame, 6.0, 172.0);
    const View view = makeView(camera, uuv, truth, test::firstLeds(uuv.leds.size()), 0, 5, false);
    const auto identities = identifyRing(view, frame == 0 ? std::nullopt : std::optional<core::Pose>(truth));
    QVERIFY(identities.isOk());
    QCOMPARE(identities->size(), uuv.leds.size());
    for (const auto& identity : identities.value()) QVERIFY2(identity.ambiguous, qPrintable(QString::number(frame)));
  }
  // A fresh lock whose prior came from elsewhere (here: the truth) is decided by it.
  identifier.reset();
  const core::Pose truth = makePose(5.5, 3.0, -2.0, 23.0, 6.0, 172.0);
  const View view = makeView(camera, uuv, truth, test::firstLeds(uuv.leds.size()), 0, 5, false);
  const auto identities = identifyRing(view, truth);
  QVERIFY(identities.isOk());
  QCOMPARE(identities->size(), uuv.leds.size());
  for (const auto& identity : identities.value()) {
    QVERIFY(!identity.ambiguous);
    QCOMPARE(static_cast<int>(identity.led_index), view.truth_led[identity.detection_index]);
  }
}

void TestLayoutSymmetry::identifiesLargeLayoutsInClutter_data() {
  QTest::addColumn<int>("leds");
  QTest::addColumn<int>("clutter");
  QTest::addColumn<double>("range_m");
  QTest::addColumn<bool>("clutter_first");
  // The five-LED vehicle with three candidates per LED, the clutter ranked first or shuffled.
  QTest::newRow("5 LEDs + 10 clutter first") << 5 << 10 << 8.0 << true;
  QTest::newRow("5 LEDs + 10 clutter shuffled") << 5 << 10 << 5.0 << false;
  QTest::newRow("12 LEDs + 12 clutter") << 12 << 12 << 9.0 << false;
  QTest::newRow("20 LEDs + 6 clutter first") << 20 << 6 << 12.0 << true;
}

void TestLayoutSymmetry::identifiesLargeLayoutsInClutter() {
  QFETCH(int, leds);
  QFETCH(int, clutter);
  QFETCH(double, range_m);
  QFETCH(bool, clutter_first);
  core::UuvModel uuv = leds == 5 ? loadModel("iver2-5led.json") : irregularLayout(static_cast<std::size_t>(leds), 3);
  // The large layouts ride a frame that stays level, as the vehicle does: without a window a
  // cold search of 20 LEDs tries every one of their 6840 ordered triples on each detection
  // triple, which is right but slow.
  if (leds != 5) uuv.attitude = core::AttitudeWindow{30.0, 30.0, 90.0, 10.0};
  const core::CameraModel camera = test::pinholeCamera();
  // Nose-on within a few degrees, so that the vehicle shows all five LEDs.
  const core::Pose truth = makePose(range_m, -4.0, 2.0, 4.0, -3.0, 179.0);
  const std::vector<std::size_t> seen = unhiddenLeds(camera, uuv, truth);
  QCOMPARE(seen.size(), uuv.leds.size());
  const View view =
      makeView(camera, uuv, truth, seen, static_cast<std::size_t>(clutter), 17 + static_cast<std::uint64_t>(leds),
               clutter_first);
  geometry::LedAssignmentOptions options = geometry::geometryParameterBinder().defaults().assignment;
  options.max_candidates = view.detections.size();
  const auto analysis = geometry::analyseLayout(uuv, options.symmetry_tolerance_m, geometry::kMaxLayoutLeds);
  QVERIFY(analysis.isOk());
  const auto result = geometry::identifyByLayout(view.detections, uuv, analysis.value(), camera, options);
  QVERIFY2(result.isOk(), result.isOk() ? "" : result.error().c_str());
  QVERIFY(!result->ambiguous);
  QCOMPARE(result->correspondences.size(), seen.size());
  for (const auto& c : result->correspondences) QCOMPARE(truthOf(view, c), static_cast<int>(c.led_index));
  QVERIFY(result->pose.has_value());
  QVERIFY(test::positionError(*result->pose, truth) < 1e-6 * range_m);
}

// The vehicle's cross of fins leaves its roll to the attitude limits; without them a prior near
// the truth (the last frame's pose while tracking) decides, and keeps the identities stable.
void TestLayoutSymmetry::followsThePrior() {
  core::UuvModel uuv = loadModel("iver2-5led.json");
  uuv.attitude = core::AttitudeWindow{};  // no limits from the model either
  const core::CameraModel camera = test::pinholeCamera();
  const core::Pose truth = makePose(7.0, 2.0, 1.0, 3.0, 2.0, 183.0);
  const std::vector<std::size_t> seen = unhiddenLeds(camera, uuv, truth);
  QCOMPARE(seen.size(), std::size_t{5});
  const View view = makeView(camera, uuv, truth, seen, 1, 9, true);
  const geometry::LedAssignmentOptions options = unconstrainedOptions();
  const auto analysis = geometry::analyseLayout(uuv, options.symmetry_tolerance_m, geometry::kMaxLayoutLeds);
  QVERIFY(analysis.isOk());
  core::Pose prior = truth;
  prior.position_m += Eigen::Vector3d(0.05, 0.02, -0.02);
  prior.yaw_rad += 0.02;
  prior.roll_rad -= 0.03;
  const auto result = geometry::identifyByLayout(view.detections, uuv, analysis.value(), camera, options, prior);
  QVERIFY(result.isOk());
  QVERIFY(!result->ambiguous);
  QVERIFY(result->ambiguous_without_prior);
  QCOMPARE(result->correspondences.size(), std::size_t{5});
  for (const auto& c : result->correspondences) QCOMPARE(truthOf(view, c), static_cast<int>(c.led_index));
}

// Close to the dock, nose on: the port fin's LED has just come into view and its track is not
// confirmed yet, so three LEDs are candidates and the fourth is one of the frame's other
// detections. Counted as missing, it made a wrong three-LED pose that predicts it hidden the
// cheaper explanation (a jump of 0.3 m from the prior); seen, it leaves the truth the best.
void TestLayoutSymmetry::anLedSeenButNotACandidateIsNotMissing_data() {
  QTest::addColumn<double>("range_m");
  QTest::addColumn<double>("yaw_deg");
  QTest::newRow("2.4 m") << 2.4 << 177.7;
  QTest::newRow("2.6 m") << 2.6 << 182.0;
  QTest::newRow("3.0 m") << 3.0 << 176.0;
}

void TestLayoutSymmetry::anLedSeenButNotACandidateIsNotMissing() {
  QFETCH(double, range_m);
  QFETCH(double, yaw_deg);
  const core::UuvModel uuv = loadModel("iver2-5led.json");
  auto camera = core::loadCameraModel(std::string(DOCKSIGHT_RESOURCE_DIR) + "/models/camera-696x520.json");
  QVERIFY(camera.isOk());
  const core::Pose truth = makePose(range_m, -1.2, 1.3, 0.0, -1.1, yaw_deg);
  core::Pose prior = truth;  // the last frame's pose, 0.1 s before
  prior.position_m.x() += 0.036;
  prior.yaw_rad -= core::degToRad(0.2);
  const std::size_t nose = 0, top = 1, starboard = 2, port = 4;
  QCOMPARE(uuv.leds[port].id, std::string("fin_port"));
  const View view = makeView(camera.value(), uuv, truth, {nose, top, starboard}, 0, 3, false);
  const auto port_px = camera->project(truth.toCamera(uuv.leds[port].position_m));
  QVERIFY(port_px);
  const geometry::LedAssignmentOptions options = geometry::geometryParameterBinder().defaults().assignment;
  const auto analysis = geometry::analyseLayout(uuv, options.symmetry_tolerance_m, geometry::kMaxLayoutLeds);
  QVERIFY(analysis.isOk());
  const auto result =
      geometry::identifyByLayout(view.detections, uuv, analysis.value(), camera.value(), options, prior, {*port_px});
  QVERIFY(result.isOk());
  QCOMPARE(result->correspondences.size(), std::size_t{3});
  for (const auto& c : result->correspondences) QCOMPARE(truthOf(view, c), static_cast<int>(c.led_index));
  QVERIFY(result->pose);
  QVERIFY(test::positionError(*result->pose, truth) < 0.01 * range_m);
}

// A stray light where the vehicle's nose would be were it pitched 15 deg: the fins alone barely
// see the pitch, so that assignment fits nearly as well as the truth. With a rival margin the
// identification says so; without one the best fit is taken (and it is the truth).
void TestLayoutSymmetry::flagsARivalWhenAsked_data() {
  QTest::addColumn<double>("rival_chi_square");
  QTest::addColumn<bool>("ambiguous");
  QTest::newRow("no rival margin") << 0.0 << false;
  QTest::newRow("rival margin 9") << 9.0 << true;
}

void TestLayoutSymmetry::flagsARivalWhenAsked() {
  QFETCH(double, rival_chi_square);
  QFETCH(bool, ambiguous);
  const core::UuvModel uuv = loadModel("iver2-5led.json");
  const core::CameraModel camera = test::pinholeCamera();
  const core::Pose truth = makePose(8.0, 1.0, 0.0, 2.0, 0.0, 181.0);
  View view = makeView(camera, uuv, truth, test::firstLeds(5), 0, 1, false);
  core::Pose pitched = truth;
  pitched.pitch_rad += core::degToRad(15.0);
  const auto stray = camera.project(pitched.toCamera(uuv.leds[0].position_m));
  QVERIFY(stray.has_value());
  core::Detection d;
  d.centroid_px = {stray->x(), stray->y()};
  view.detections.push_back(d);
  view.truth_led.push_back(-1);
  geometry::LedAssignmentOptions options = geometry::geometryParameterBinder().defaults().assignment;
  options.rival_chi_square = rival_chi_square;
  const auto analysis = geometry::analyseLayout(uuv, options.symmetry_tolerance_m, geometry::kMaxLayoutLeds);
  QVERIFY(analysis.isOk());
  const auto result = geometry::identifyByLayout(view.detections, uuv, analysis.value(), camera, options);
  QVERIFY(result.isOk());
  QCOMPARE(result->ambiguous, ambiguous);
  QCOMPARE(result->correspondences.size(), std::size_t{5});
  for (const auto& c : result->correspondences) QCOMPARE(truthOf(view, c), static_cast<int>(c.led_index));
}

QTEST_GUILESS_MAIN(TestLayoutSymmetry)
#include "tst_layout_symmetry.moc"
