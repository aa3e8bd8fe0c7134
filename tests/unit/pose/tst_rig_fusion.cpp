// RigFusion: each camera's identified LEDs of one instant solved together in the rig's common
// frame (exact synthetic projections through two mounted cameras), a blind camera leaving the
// pose to the other, the fused frame's detections, identities, state, events and timings, the
// refusals (another instant, a single-camera solver), and the common-frame truth.
#include <QtTest>

#include "docksight/pipeline/rig_fusion.hpp"
#include "docksight/plugin_registry.hpp"
#include "pose_test_support.hpp"

using namespace docksight;
using docksight::test::makePose;

namespace {

std::string pluginDirectory() { return std::string(DOCKSIGHT_BINARY_DIR) + "/lib/docksight/plugins"; }

// A camera's result of one instant: one detection per LED of `leds` at its exact projection,
// each identified as that LED.
core::FrameResult cameraResult(const core::CameraModel& camera, const core::UuvModel& uuv, const core::Pose& in_camera,
                               const std::vector<std::size_t>& leds, std::uint64_t sequence = 7,
                               std::int64_t timestamp_ns = 700'000'000) {
  core::FrameResult result;
  result.sequence = sequence;
  result.timestamp_ns = timestamp_ns;
  result.state = core::TrackerState::Tracking;
  for (const core::Correspondence& c : test::project(camera, uuv, in_camera, leds, 0.0)) {
    core::Detection detection;
    detection.centroid_px = {c.pixel.x(), c.pixel.y()};
    detection.area_px = 12.0;
    detection.certainty = 1.0;
    result.identities.push_back({result.detections.size(), c.led_index, 1.0, "layout", false});
    result.detections.push_back(detection);
  }
  return result;
}

// The camera's own pose, as its pipeline would give it: the pose its detections were projected
// from, fitting them exactly.
core::FrameResult withOwnPose(core::FrameResult result, const core::Pose& in_camera) {
  core::PoseSolution own;
  own.valid = true;
  own.pose = in_camera;
  own.n_leds = static_cast<int>(result.identities.size());
  own.reprojection_rms_px = 0.0;
  result.measurement = own;
  return result;
}

}  // namespace

class TestRigFusion final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase();
  void solvesEveryCameraTogether_data();
  void solvesEveryCameraTogether();
  void theFusedFrameKeepsEveryCamera();
  void ambiguousIdentitiesFlagThePose();
  void noIdentityGivesNoPose();
  void refusesAnotherInstant();
  void refusesASingleCameraSolver();
  void truthInTheCommonFrame();
  void filtersTheRigsPoseFromTracking();
  void aCameraWhoseOwnPoseRefusedItsLedsAddsNone();
  void disagreeingCamerasLeaveThePoseToTheBestSupported_data();
  void disagreeingCamerasLeaveThePoseToTheBestSupported();
  void threeSightingsFarFromTheLastPoseAreRefused();

 private:
  std::unique_ptr<core::RigFusion> fusion();
  std::unique_ptr<core::PluginRegistry> registry_;
  core::CameraModel camera_ = test::pinholeCamera();
  core::UuvModel uuv_ = test::fiveLedUuv();
  core::CameraRig rig_;
};

void TestRigFusion::initTestCase() {
  registry_ = std::make_unique<core::PluginRegistry>(core::PluginContext{});
  registry_->loadDirectory(pluginDirectory());
  QVERIFY(registry_->find(core::PluginKind::Solver, "multi-camera") != nullptr);
  // Two cameras 1 m apart across the docking axis, toed in by a degree each.
  rig_.name = "test rig";
  for (const auto& [name, y_m, yaw_deg] : {std::tuple{"port", -0.5, 1.0}, std::tuple{"starboard", 0.5, -1.0}}) {
    core::RigCamera camera;
    camera.name = name;
    camera.camera = camera_;
    camera.mount.position_m = {0.0, y_m, 0.0};
    camera.mount.yaw_rad = core::degToRad(yaw_deg);
    rig_.cameras.push_back(camera);
  }
}

std::unique_ptr<core::RigFusion> TestRigFusion::fusion() {
  auto solver = registry_->createSolver("multi-camera");
  if (!solver) return nullptr;
  core::ParameterSet p;
  p.set("refine", true);
  if (!solver.value()->setParameters(p)) return nullptr;
  auto created = core::RigFusion::create(rig_, uuv_, std::move(solver).value(), "multi-camera");
  return created ? std::move(created).value() : nullptr;
}

void TestRigFusion::solvesEveryCameraTogether_data() {
  QTest::addColumn<QList<int>>("port_leds");
  QTest::addColumn<QList<int>>("starboard_leds");
  QTest::newRow("5 + 5") << QList<int>{0, 1, 2, 3, 4} << QList<int>{0, 1, 2, 3, 4};
  QTest::newRow("3 + 2") << QList<int>{0, 1, 2} << QList<int>{3, 4};
  QTest::newRow("2 + 1") << QList<int>{0, 1} << QList<int>{3};
  QTest::newRow("port covered") << QList<int>{} << QList<int>{0, 1, 2, 3, 4};
  QTest::newRow("starboard covered") << QList<int>{0, 1, 2, 3, 4} << QList<int>{};
}

void TestRigFusion::solvesEveryCameraTogether() {
  QFETCH(QList<int>, port_leds);
  QFETCH(QList<int>, starboard_leds);
  auto fuse = fusion();
  QVERIFY(fuse);
  const core::Pose truth = makePose(9.0, 2.0, -1.0, 3.0, 2.0, 185.0);
  std::vector<core::FrameResult> instant;
  std::size_t sightings = 0;
  for (const auto& [camera, leds] : {std::pair{&rig_.cameras[0], port_leds}, std::pair{&rig_.cameras[1], starboard_leds}}) {
    const std::vector<std::size_t> chosen(leds.begin(), leds.end());
    instant.push_back(cameraResult(camera_, uuv_, core::poseInCamera(camera->mount, truth), chosen));
    QCOMPARE(instant.back().identities.size(), chosen.size());
    sightings += chosen.size();
  }
  const auto fused = fuse->fuse(instant);
  QVERIFY2(fused, fused.isOk() ? "" : fused.error().c_str());
  QVERIFY(fused->measurement);
  QVERIFY2(fused->measurement->valid, fused->measurement->message.c_str());
  QCOMPARE(fused->identities.size(), sightings);
  // Three sightings have several exact solutions: flagged, never passed off as certain.
  QCOMPARE(fused->measurement->ambiguous, sightings == 3);
  if (fused->measurement->ambiguous) return;
  QVERIFY2(test::positionError(fused->measurement->pose, truth) < 1e-9,
           qPrintable(QString::number(test::positionError(fused->measurement->pose, truth))));
  QVERIFY(test::angleError(fused->measurement->pose, truth) < 1e-9);
}

void TestRigFusion::theFusedFrameKeepsEveryCamera() {
  auto fuse = fusion();
  QVERIFY(fuse);
  const core::Pose truth = makePose(8.0, 0.0, 0.0, 0.0, 0.0, 180.0);
  std::vector<core::FrameResult> instant{
      cameraResult(camera_, uuv_, core::poseInCamera(rig_.cameras[0].mount, truth), {0, 1, 2}),
      cameraResult(camera_, uuv_, core::poseInCamera(rig_.cameras[1].mount, truth), {2, 3, 4})};
  instant[0].state = core::TrackerState::Lost;
  instant[0].exposure_us = 1234.0;
  instant[0].events.push_back("Tracking -> Lost");
  instant[0].timings.push_back({"identify", 3.0});
  instant[1].timings.push_back({"identify", 4.0});
  core::Track track;
  track.detection_index = 1;
  instant[1].tracks.push_back(track);
  const auto fused = fuse->fuse(instant);
  QVERIFY2(fused, fused.isOk() ? "" : fused.error().c_str());
  QCOMPARE(fused->sequence, std::uint64_t{7});
  QCOMPARE(fused->timestamp_ns, std::int64_t{700'000'000});
  QCOMPARE(fused->exposure_us, 1234.0);
  QVERIFY(fused->state == core::TrackerState::Tracking);  // the furthest camera's
  QCOMPARE(fused->detections.size(), std::size_t{6});
  QCOMPARE(fused->identities.size(), std::size_t{6});
  // Each identity points at its own camera's detection; LED 2 is seen twice.
  for (std::size_t i = 0; i < fused->identities.size(); ++i) {
    const core::LedIdentity& identity = fused->identities[i];
    const core::FrameResult& from = instant[i < 3 ? 0 : 1];
    const core::Detection& own = from.detections[from.identities[i % 3].detection_index];
    QCOMPARE(identity.led_index, from.identities[i % 3].led_index);
    QCOMPARE(fused->detections[identity.detection_index].centroid_px, own.centroid_px);
  }
  QCOMPARE(fused->tracks.size(), std::size_t{1});
  QCOMPARE(fused->tracks[0].detection_index, 4);
  QCOMPARE(fused->events.size(), std::size_t{1});
  QCOMPARE(QString::fromStdString(fused->events[0]), QString("camera 'port': Tracking -> Lost"));
  QStringList stages;
  for (const auto& timing : fused->timings) stages << QString::fromStdString(timing.stage);
  QCOMPARE(stages, (QStringList{"port.identify", "starboard.identify", "rig.solve"}));
  QVERIFY(fused->measurement && fused->measurement->valid);
  QVERIFY(!fused->estimate);
}

void TestRigFusion::ambiguousIdentitiesFlagThePose() {
  auto fuse = fusion();
  QVERIFY(fuse);
  const core::Pose truth = makePose(8.0, 1.0, 0.0, 0.0, 0.0, 180.0);
  std::vector<core::FrameResult> instant{
      cameraResult(camera_, uuv_, core::poseInCamera(rig_.cameras[0].mount, truth), {0, 1, 2, 3, 4}),
      cameraResult(camera_, uuv_, core::poseInCamera(rig_.cameras[1].mount, truth), {0, 1, 2, 3, 4})};
  instant[1].identities[3].ambiguous = true;
  const auto fused = fuse->fuse(instant);
  QVERIFY(fused && fused->measurement && fused->measurement->valid);
  QVERIFY(fused->measurement->ambiguous);
  QVERIFY(QString::fromStdString(fused->measurement->message).contains("ambiguous"));
}

void TestRigFusion::noIdentityGivesNoPose() {
  auto fuse = fusion();
  QVERIFY(fuse);
  std::vector<core::FrameResult> instant(2);
  instant[0].sequence = instant[1].sequence = 3;
  const auto fused = fuse->fuse(instant);
  QVERIFY(fused);
  QVERIFY(!fused->measurement);
  QVERIFY(fused->identities.empty());
}

void TestRigFusion::refusesAnotherInstant() {
  auto fuse = fusion();
  QVERIFY(fuse);
  const core::Pose truth = makePose(8.0, 0.0, 0.0, 0.0, 0.0, 180.0);
  const core::FrameResult port = cameraResult(camera_, uuv_, core::poseInCamera(rig_.cameras[0].mount, truth), {0, 1, 2});
  for (const auto& [sequence, timestamp_ns] : {std::pair<std::uint64_t, std::int64_t>{8, 700'000'000},
                                               std::pair<std::uint64_t, std::int64_t>{7, 710'000'000}}) {
    const auto refused = fuse->fuse(
        {port, cameraResult(camera_, uuv_, core::poseInCamera(rig_.cameras[1].mount, truth), {2, 3}, sequence, timestamp_ns)});
    QVERIFY(!refused);
    QVERIFY2(QString::fromStdString(refused.error()).contains("camera 'starboard'"), refused.error().c_str());
  }
  const auto one = fuse->fuse({port});
  QVERIFY(!one);
  QVERIFY2(QString::fromStdString(one.error()).contains("2 cameras"), one.error().c_str());
}

void TestRigFusion::refusesASingleCameraSolver() {
  auto watt = registry_->createSolver("watt-lsq");
  QVERIFY(watt);
  const auto refused = core::RigFusion::create(rig_, uuv_, std::move(watt).value(), "watt-lsq");
  QVERIFY(!refused);
  QVERIFY2(QString::fromStdString(refused.error()).contains("multi-camera"), refused.error().c_str());
  core::CameraRig empty;
  QVERIFY(!core::RigFusion::create(empty, uuv_, std::move(registry_->createSolver("multi-camera")).value(), "multi-camera"));
}

void TestRigFusion::truthInTheCommonFrame() {
  const core::Pose truth = makePose(9.0, 3.0, 0.0, 0.0, 0.0, 180.0);
  std::vector<core::GroundTruth> seen(2);
  for (std::size_t c = 0; c < 2; ++c) {
    seen[c].pose = core::poseInCamera(rig_.cameras[c].mount, truth);
    for (std::size_t i = 0; i < uuv_.leds.size(); ++i)
      seen[c].leds.push_back({uuv_.leds[i].id, false, Eigen::Vector2d(10.0 * c + i, 0.0)});
  }
  seen[0].leds[0].visible = true;  // the nose by port only, a fin by starboard only
  seen[1].leds[3].visible = true;
  seen[1].leds[0].visible = true;
  const auto common = core::rigTruth(rig_, {&seen[0], &seen[1]});
  QVERIFY(common);
  QVERIFY(test::positionError(common->pose, truth) < 1e-12);
  QVERIFY(test::angleError(common->pose, truth) < 1e-12);
  QVERIFY(common->leds[0].visible && common->leds[3].visible && !common->leds[1].visible);
  QCOMPARE(common->leds[0].pixel.x(), 0.0);   // the first camera that sees it
  QCOMPARE(common->leds[3].pixel.x(), 13.0);
  // A camera without truth is skipped; none at all gives none.
  const auto starboard_only = core::rigTruth(rig_, {nullptr, &seen[1]});
  QVERIFY(starboard_only && test::positionError(starboard_only->pose, truth) < 1e-12);
  QVERIFY(!core::rigTruth(rig_, {nullptr, nullptr}));
}

void TestRigFusion::filtersTheRigsPoseFromTracking() {
  auto solver = registry_->createSolver("multi-camera");
  auto filter = registry_->createFilter("kalman");
  QVERIFY(solver && filter);
  QVERIFY(filter.value()->setParameters({}));
  auto created = core::RigFusion::create(rig_, uuv_, std::move(solver).value(), "multi-camera", std::move(filter).value());
  QVERIFY2(created, created.isOk() ? "" : created.error().c_str());
  auto fuse = std::move(created).value();
  const auto instantAt = [this](std::uint64_t frame, double range_m, core::TrackerState state) {
    const core::Pose truth = makePose(range_m, 1.0, 0.0, 0.0, 0.0, 180.0);
    std::vector<core::FrameResult> instant;
    for (const core::RigCamera& camera : rig_.cameras) {
      instant.push_back(cameraResult(camera_, uuv_, core::poseInCamera(camera.mount, truth), {0, 1, 2, 3, 4}, frame,
                                     static_cast<std::int64_t>(frame) * 100'000'000));
      instant.back().state = state;
      instant.back().measurement = core::PoseSolution{};
      instant.back().measurement->valid = true;
      instant.back().measurement->pixel_noise_factor = camera.name == "port" ? 0.01 : 0.03;
    }
    return std::pair{instant, truth};
  };
  // Closing at 0.3 m/s: the filter follows once it has a few poses.
  for (std::uint64_t frame = 0; frame < 12; ++frame) {
    const auto [instant, truth] = instantAt(frame, 10.0 - 0.03 * static_cast<double>(frame), core::TrackerState::Tracking);
    const auto fused = fuse->fuse(instant);
    QVERIFY(fused && fused->measurement && fused->measurement->valid && fused->estimate);
    QCOMPARE(fused->measurement->pixel_noise_factor, 0.02);  // the cameras' own, by sightings
    QVERIFY(std::any_of(fused->timings.begin(), fused->timings.end(),
                        [](const core::StageTiming& t) { return t.stage == "rig.filter"; }));
    if (frame >= 4) {
      QVERIFY(fused->estimate->valid);
      QVERIFY2(test::positionError(fused->estimate->pose, truth) < 1e-3,
               qPrintable(QString::number(test::positionError(fused->estimate->pose, truth))));
    }
  }
  // Every camera lost and seeing nothing: the filter coasts on the motion it learned.
  {
    auto [instant, truth] = instantAt(12, 9.64, core::TrackerState::Lost);
    for (auto& result : instant) {
      result.identities.clear();
      result.measurement.reset();
    }
    const auto fused = fuse->fuse(instant);
    QVERIFY(fused && !fused->measurement && fused->estimate && fused->estimate->valid);
    QVERIFY2(test::positionError(fused->estimate->pose, truth) < 1e-2,
             qPrintable(QString::number(test::positionError(fused->estimate->pose, truth))));
  }
  // Every camera back in Initializing: no estimate, and the filter starts again from the next
  // tracked pose.
  {
    const auto [instant, truth] = instantAt(13, 9.61, core::TrackerState::Initializing);
    const auto fused = fuse->fuse(instant);
    QVERIFY(fused && !fused->estimate);
  }
  const auto [instant, truth] = instantAt(14, 5.0, core::TrackerState::Tracking);
  const auto fused = fuse->fuse(instant);
  QVERIFY(fused && fused->estimate && fused->estimate->valid);
  QVERIFY2(test::positionError(fused->estimate->pose, truth) < 1e-6,
           qPrintable(QString::number(test::positionError(fused->estimate->pose, truth))));
}

void TestRigFusion::aCameraWhoseOwnPoseRefusedItsLedsAddsNone() {
  auto fuse = fusion();
  QVERIFY(fuse);
  const core::Pose truth = makePose(9.0, 1.0, 0.0, 0.0, 0.0, 180.0);
  const core::Pose elsewhere = makePose(6.0, -4.0, 1.0, 0.0, 0.0, 170.0);
  // Port's three LEDs are really somewhere else, and its own check said so.
  core::FrameResult port = cameraResult(camera_, uuv_, core::poseInCamera(rig_.cameras[0].mount, elsewhere), {0, 1, 2});
  port.measurement = core::PoseSolution{};
  port.measurement->message = "three-LED pose 3.1 m from the last pose of four or more LEDs";
  const core::FrameResult starboard =
      withOwnPose(cameraResult(camera_, uuv_, core::poseInCamera(rig_.cameras[1].mount, truth), {0, 1, 2, 3, 4}),
                  core::poseInCamera(rig_.cameras[1].mount, truth));
  const auto fused = fuse->fuse({port, starboard});
  QVERIFY(fused && fused->measurement && fused->measurement->valid);
  QCOMPARE(fused->identities.size(), std::size_t{5});
  QCOMPARE(fused->detections.size(), std::size_t{8});  // every camera's detections stay in the frame
  QVERIFY(test::positionError(fused->measurement->pose, truth) < 1e-9);
  QVERIFY(std::any_of(fused->events.begin(), fused->events.end(), [](const std::string& e) {
    return e.find("camera 'port''s 3 LEDs are not used: its own pose refused them") != std::string::npos;
  }));
}

void TestRigFusion::disagreeingCamerasLeaveThePoseToTheBestSupported_data() {
  QTest::addColumn<int>("port_leds");
  QTest::addColumn<bool>("valid");
  // Starboard identified four fins as another UUV (a mirror attitude): its own pose fits them.
  QTest::newRow("five against four") << 5 << true;
  QTest::newRow("four against four") << 4 << false;
}

void TestRigFusion::disagreeingCamerasLeaveThePoseToTheBestSupported() {
  QFETCH(int, port_leds);
  QFETCH(bool, valid);
  auto fuse = fusion();
  QVERIFY(fuse);
  const core::Pose truth = makePose(9.0, 1.0, 0.0, 2.0, 1.0, 180.0);
  const core::Pose mirrored = makePose(9.0, 1.0, 0.0, 2.0, 9.0, 172.0);
  const std::vector<std::size_t> port_set = port_leds == 5 ? std::vector<std::size_t>{0, 1, 2, 3, 4}
                                                           : std::vector<std::size_t>{1, 2, 3, 4};
  const core::Pose port_view = core::poseInCamera(rig_.cameras[0].mount, truth);
  const core::Pose starboard_view = core::poseInCamera(rig_.cameras[1].mount, mirrored);
  const auto fused =
      fuse->fuse({withOwnPose(cameraResult(camera_, uuv_, port_view, port_set), port_view),
                  withOwnPose(cameraResult(camera_, uuv_, starboard_view, {1, 2, 3, 4}), starboard_view)});
  QVERIFY(fused && fused->measurement);
  const auto disagreed = std::any_of(fused->events.begin(), fused->events.end(),
                                     [](const std::string& e) { return e.find("the cameras disagree") != std::string::npos; });
  QVERIFY2(disagreed, fused->measurement->message.c_str());
  QCOMPARE(fused->measurement->valid, valid);
  if (!valid) {
    QVERIFY2(QString::fromStdString(fused->measurement->message).contains("no camera's own pose rests on more LEDs"),
             fused->measurement->message.c_str());
    return;
  }
  // Port alone: its sightings only, and the true pose.
  QCOMPARE(fused->identities.size(), std::size_t{5});
  QVERIFY2(test::positionError(fused->measurement->pose, truth) < 1e-9,
           qPrintable(QString::number(test::positionError(fused->measurement->pose, truth))));
  QVERIFY(test::angleError(fused->measurement->pose, truth) < 1e-9);
}

void TestRigFusion::threeSightingsFarFromTheLastPoseAreRefused() {
  auto fuse = fusion();
  QVERIFY(fuse);
  const core::Pose before = makePose(9.0, 0.0, 0.0, 0.0, 0.0, 180.0);
  const auto anchored = fuse->fuse(
      {cameraResult(camera_, uuv_, core::poseInCamera(rig_.cameras[0].mount, before), {0, 1, 2, 3, 4}, 1, 100'000'000),
       cameraResult(camera_, uuv_, core::poseInCamera(rig_.cameras[1].mount, before), {0, 1, 2, 3, 4}, 1, 100'000'000)});
  QVERIFY(anchored && anchored->measurement && anchored->measurement->valid);
  // A tenth of a second later, three sightings 3 m nearer: at most 0.1 x 9 m + 2 m/s x 0.1 s.
  const core::Pose jumped = makePose(6.0, 0.0, 0.0, 0.0, 0.0, 180.0);
  const auto fused = fuse->fuse(
      {cameraResult(camera_, uuv_, core::poseInCamera(rig_.cameras[0].mount, jumped), {1, 3}, 2, 200'000'000),
       cameraResult(camera_, uuv_, core::poseInCamera(rig_.cameras[1].mount, jumped), {0}, 2, 200'000'000)});
  QVERIFY(fused && fused->measurement);
  QVERIFY(!fused->measurement->valid);
  QVERIFY2(QString::fromStdString(fused->measurement->message).contains("three-sighting pose"),
           fused->measurement->message.c_str());
}

QTEST_GUILESS_MAIN(TestRigFusion)
#include "tst_rig_fusion.moc"
