// The whole pipeline in closed loop with the simulator: the tracker's exposure commands change
// the frames it sees next (issue: tracker). Each test runs a scenario end to end.
#include <QtTest>

#include <algorithm>
#include <cmath>

#include "docksight/io/model_files.hpp"
#include "docksight/pipeline/pipeline.hpp"
#include "docksight/plugin_registry.hpp"
#include "docksight/tracking/tracker.hpp"
#include "scripted_simulator_source.hpp"
#include "shipped_configuration.hpp"

using namespace docksight::core;
using docksight::fixtures::ScriptedSimulatorSource;

namespace {

struct Run {
  std::vector<FrameResult> results;
  double target_low_px = 0.0;
  double target_high_px = 0.0;
};

struct RunOptions {
  std::string scenario = "docking";
  ScenarioOptions scenario_options;
  ScriptedSimulatorSource::Script script;
  QJsonObject tracker{{"exposure_controller", "band"}};
};

Run runClosedLoop(const RunOptions& options) {
  Run run;
  PluginRegistry registry(PluginContext{DOCKSIGHT_RESOURCE_DIR, {}});
  registry.loadDirectory(PluginRegistry::defaultPluginDirectory());
  auto camera = loadCameraModel(DOCKSIGHT_RESOURCE_DIR "/models/camera-696x520.json");
  auto uuv = loadUuvModel(DOCKSIGHT_RESOURCE_DIR "/models/iver2-5led.json");
  auto scenario = makeScenario(options.scenario, options.scenario_options);
  if (!camera || !uuv || !scenario) qFatal("closed-loop fixture: models or scenario failed to load");

  PipelineComponents components;
  components.source = {"scripted-simulator",
                       std::make_unique<ScriptedSimulatorSource>(camera.value(), uuv.value(), std::move(scenario).value(),
                                                                 options.scenario_options.seed, options.script),
                       {}};
  for (const char* id : {"threshold", "gradient"}) {
    auto detector = registry.createDetector(id);
    if (!detector) qFatal("closed-loop fixture: %s", detector.error().c_str());
    components.detectors.push_back({id, std::move(detector).value(), registry.find(PluginKind::Detector, id)->schema});
  }
  auto identifier = registry.createIdentifier("geometry");
  if (!identifier) qFatal("closed-loop fixture: %s", identifier.error().c_str());
  components.identifier = {"geometry", std::move(identifier).value(),
                           registry.find(PluginKind::Identifier, "geometry")->schema};
  auto solver = registry.createSolver("watt-lsq");
  if (!solver) qFatal("closed-loop fixture: %s", solver.error().c_str());
  components.solver = {"watt-lsq", std::move(solver).value(), registry.find(PluginKind::Solver, "watt-lsq")->schema};
  components.camera = camera.value();
  components.uuv = uuv.value();
  // The shipped defaults (stage schedule, tracker settings), the case's tracker values over them.
  Configuration configuration = docksight::fixtures::shippedConfiguration();
  configuration.parameters["tracker"] = options.tracker;
  auto pipeline = Pipeline::fromComponents(std::move(components), configuration);
  if (!pipeline) qFatal("closed-loop fixture: %s", pipeline.error().c_str());
  run.target_low_px = pipeline.value()->tracker().exposureController().targetLowAreaPx();
  run.target_high_px = pipeline.value()->tracker().exposureController().targetHighAreaPx();
  while (true) {
    auto result = pipeline.value()->step();
    if (!result) {
      if (result.status().code() != StatusCode::EndOfStream) qFatal("closed loop: %s", result.error().c_str());
      break;
    }
    run.results.push_back(std::move(result).value());
  }
  return run;
}

std::optional<std::size_t> firstFrameIn(const Run& run, TrackerState state, std::size_t from = 0) {
  for (std::size_t i = from; i < run.results.size(); ++i)
    if (run.results[i].state == state) return i;
  return std::nullopt;
}

QString stateTrace(const Run& run) {
  QString trace;
  for (const auto& r : run.results)
    for (const auto& e : r.events)
      if (QString::fromStdString(e).contains("->")) trace += QString("[%1] %2\n").arg(r.sequence).arg(QString::fromStdString(e));
  return trace;
}

// Every confirmed track's detection lies near a visible LED's true pixel.
int tracksAwayFromLeds(const FrameResult& result, double radius_px) {
  int away = 0;
  for (const auto& track : result.tracks) {
    if (track.detection_index < 0) continue;
    const auto& d = result.detections[static_cast<std::size_t>(track.detection_index)];
    bool near = false;
    for (const auto& led : result.frame->truth->leds)
      near = near || std::hypot(d.centroid_px.x - led.pixel.x(), d.centroid_px.y - led.pixel.y()) <= radius_px;
    away += !near;
  }
  return away;
}

// Identities whose detection is not within `radius_px` of the true pixel of the LED they name,
// and how many identities there were.
std::pair<int, int> wrongIdentities(const FrameResult& result, double radius_px) {
  int wrong = 0;
  for (const auto& identity : result.identities) {
    const auto& d = result.detections[identity.detection_index];
    const auto& led = result.frame->truth->leds[identity.led_index];
    wrong += !(led.visible && std::hypot(d.centroid_px.x - led.pixel.x(), d.centroid_px.y - led.pixel.y()) <= radius_px);
  }
  return {wrong, static_cast<int>(result.identities.size())};
}

}  // namespace

class TestClosedLoop final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void dockingApproachAt20mDepth();
  void hiddenLedsGoLostThenTrackAgain();
  void hiddenPastTimeoutGoesToInitializing();
  void distractorNeverBecomesATrack();
  void dimLedsTrackWithLongerExposure();
  void smallestBlobKeepsTheFinLedsNearTheUuv();
  void activeSearchKeepsTheVisibleLedsInThePose_data();
  void activeSearchKeepsTheVisibleLedsInThePose();
};

void TestClosedLoop::dockingApproachAt20mDepth() {
  RunOptions options;
  options.scenario_options.depth_m = 20.0;
  options.scenario_options.start_range_m = 13.0;
  options.scenario_options.end_range_m = 2.0;
  options.scenario_options.seed = 7;
  // The band controller alone on the report's watched blob, the largest (the shipped
  // configuration watches the smallest, with active search; smallestBlobKeepsTheFinLedsNearTheUuv
  // and activeSearchKeepsTheVisibleLedsInThePose measure those).
  options.tracker.insert(QStringLiteral("exposure_blob"), QStringLiteral("largest"));
  options.tracker.insert(QStringLiteral("search_radius_px"), 0.0);
  const Run run = runClosedLoop(options);
  const auto initializing = firstFrameIn(run, TrackerState::Initializing);
  const auto acquiring = firstFrameIn(run, TrackerState::Acquiring);
  const auto tracking = firstFrameIn(run, TrackerState::Tracking);
  // The report's order; Acquiring is skipped when the UUV already fits its layout while
  // Initializing shortens the exposure (the model-vouched fit runs there too).
  QVERIFY2(initializing && tracking, qPrintable(stateTrace(run)));
  QVERIFY(*initializing < *tracking);
  if (acquiring) QVERIFY(*initializing < *acquiring && *acquiring < *tracking);

  std::size_t tracking_frames = 0, in_band = 0;
  int identities = 0, wrong = 0, wrong_three = 0;
  std::size_t checked_frames = 0;
  QString outside, misnamed;
  for (std::size_t i = *tracking; i < run.results.size(); ++i) {
    const FrameResult& r = run.results[i];
    QVERIFY2(r.state == TrackerState::Tracking, qPrintable(QString("left Tracking at frame %1\n").arg(i) + stateTrace(run)));
    ++tracking_frames;
    // Identities name the right LEDs: each identified detection lies on its LED's true pixel
    // whenever four or more are identified. Three LEDs can be fitted by a wrong assignment;
    // those are counted, not yet refused.
    const auto [frame_wrong, frame_identities] = wrongIdentities(r, 3.0);
    identities += frame_identities;
    if (frame_identities >= 4) {
      ++checked_frames;
      wrong += frame_wrong;
      if (frame_wrong > 0) misnamed += QString(" %1").arg(i);
    } else {
      wrong_three += frame_wrong;
    }
    const bool inside = r.blob_area_px >= run.target_low_px && r.blob_area_px <= run.target_high_px;
    in_band += inside;
    if (!inside) outside += QString(" %1:%2px@%3us").arg(i).arg(r.blob_area_px).arg(r.exposure_us);
  }
  qInfo("outside the band (frame:area@exposure):%s", qPrintable(outside));
  qInfo("identities: %d in %zu tracking frames, %zu of them with 4+ LEDs; wrong: %d with 4+ LEDs, %d with fewer",
        identities, tracking_frames, checked_frames, wrong, wrong_three);
  QVERIFY2(wrong == 0, qPrintable("frames with 4+ LEDs and a wrong identity:" + misnamed));
  QVERIFY(checked_frames > 0);  // the check saw frames to check
  const double band_fraction = static_cast<double>(in_band) / static_cast<double>(tracking_frames);
  qInfo("tracking frames %zu, blob in band [%.0f, %.0f] px: %.1f %%", tracking_frames, run.target_low_px,
        run.target_high_px, 100.0 * band_fraction);
  QVERIFY2(band_fraction >= 0.9, qPrintable(QString::number(band_fraction)));

  const double exposure_start_us = run.results[*tracking].exposure_us;
  const double exposure_end_us = run.results.back().exposure_us;
  qInfo("exposure %.0f us at the first tracking frame, %.0f us at the end: %.0fx", exposure_start_us, exposure_end_us,
        exposure_start_us / exposure_end_us);
  QVERIFY(exposure_start_us / exposure_end_us >= 50.0);

  int reversals = 0, last_sign = 0;
  for (std::size_t i = *tracking + 1; i < run.results.size(); ++i) {
    const double change = run.results[i].exposure_us - run.results[i - 1].exposure_us;
    const int sign = change > 0 ? 1 : (change < 0 ? -1 : 0);
    if (sign != 0 && last_sign != 0 && sign != last_sign) ++reversals;
    if (sign != 0) last_sign = sign;
  }
  const double per_100 = 100.0 * reversals / static_cast<double>(tracking_frames);
  qInfo("exposure direction changes: %d in %zu tracking frames (%.1f per 100)", reversals, tracking_frames, per_100);
  QVERIFY(per_100 <= 4.0);
}

void TestClosedLoop::hiddenLedsGoLostThenTrackAgain() {
  RunOptions options;
  options.scenario = "static";
  options.scenario_options.range_m = 8.0;
  options.scenario_options.frames = 200;
  options.scenario_options.seed = 3;
  const double hide_from_s = 12.0, hide_to_s = 14.0;
  options.script = [=](std::size_t, double t_s, SceneConditions& conditions) {
    if (t_s >= hide_from_s && t_s < hide_to_s) conditions.leds_enabled = false;
  };
  const Run run = runClosedLoop(options);
  const auto tracking = firstFrameIn(run, TrackerState::Tracking);
  QVERIFY2(tracking, qPrintable(stateTrace(run)));
  QVERIFY2(run.results[*tracking].timestamp_ns * 1e-9 < hide_from_s, qPrintable(stateTrace(run)));
  const auto lost = firstFrameIn(run, TrackerState::Lost, *tracking);
  QVERIFY2(lost, qPrintable(stateTrace(run)));
  const double lost_s = run.results[*lost].timestamp_ns * 1e-9;
  QVERIFY2(lost_s >= hide_from_s && lost_s < hide_to_s, qPrintable(stateTrace(run)));
  const auto again = firstFrameIn(run, TrackerState::Tracking, *lost);
  QVERIFY2(again, qPrintable(stateTrace(run)));
  for (std::size_t i = *lost; i < *again; ++i) QVERIFY(run.results[i].state != TrackerState::Initializing);
  QVERIFY(run.results.back().state == TrackerState::Tracking);
}

void TestClosedLoop::hiddenPastTimeoutGoesToInitializing() {
  RunOptions options;
  options.scenario = "static";
  options.scenario_options.range_m = 8.0;
  options.scenario_options.frames = 260;
  options.scenario_options.seed = 4;
  const double hide_from_s = 10.0;
  options.script = [=](std::size_t, double t_s, SceneConditions& conditions) {
    if (t_s >= hide_from_s) conditions.leds_enabled = false;
  };
  const Run run = runClosedLoop(options);
  const auto tracking = firstFrameIn(run, TrackerState::Tracking);
  QVERIFY2(tracking, qPrintable(stateTrace(run)));
  const auto lost = firstFrameIn(run, TrackerState::Lost, *tracking);
  QVERIFY2(lost, qPrintable(stateTrace(run)));
  const auto initializing = firstFrameIn(run, TrackerState::Initializing, *lost);
  QVERIFY2(initializing, qPrintable(stateTrace(run)));
}

void TestClosedLoop::distractorNeverBecomesATrack() {
  RunOptions options;
  options.scenario = "static";
  options.scenario_options.range_m = 8.0;
  options.scenario_options.frames = 220;
  options.scenario_options.seed = 5;
  // A bright fish swims across the whole image during tracking, 12 s to 20 s.
  options.script = [](std::size_t, double t_s, SceneConditions& conditions) {
    if (t_s < 12.0 || t_s > 20.0) return;
    const double x_px = -20.0 + (t_s - 12.0) * 90.0;
    conditions.distractors.push_back(Distractor::inImage({x_px, 150.0}, 6.0, 400.0));
  };
  const Run run = runClosedLoop(options);
  const auto tracking = firstFrameIn(run, TrackerState::Tracking);
  QVERIFY2(tracking, qPrintable(stateTrace(run)));
  QVERIFY(run.results[*tracking].timestamp_ns * 1e-9 < 12.0);
  for (const auto& r : run.results) {
    if (r.state != TrackerState::Tracking) continue;
    QVERIFY2(tracksAwayFromLeds(r, 4.0) == 0, qPrintable(QString("frame %1 tracks something that is no LED").arg(r.sequence)));
  }
}

void TestClosedLoop::dimLedsTrackWithLongerExposure() {
  const auto medianTrackingExposure = [](const Run& run) {
    std::vector<double> exposures;
    for (const auto& r : run.results)
      if (r.state == TrackerState::Tracking) exposures.push_back(r.exposure_us);
    if (exposures.empty()) return 0.0;
    std::nth_element(exposures.begin(), exposures.begin() + exposures.size() / 2, exposures.end());
    return exposures[exposures.size() / 2];
  };
  RunOptions bright;
  bright.scenario = "docking";
  bright.scenario_options.seed = 9;
  RunOptions dim = bright;
  dim.scenario = "docking-5ma";
  const double bright_us = medianTrackingExposure(runClosedLoop(bright));
  const double dim_us = medianTrackingExposure(runClosedLoop(dim));
  qInfo("median tracking exposure: 750 mA %.0f us, 5 mA %.0f us", bright_us, dim_us);
  QVERIFY(bright_us > 0.0 && dim_us > 0.0);
  QVERIFY(dim_us > bright_us);
}

// Near the UUV the nose LED outshines the fins: an exposure held for the largest blob lets the
// fins fade, one held for the smallest keeps three or more LEDs tracked, and with them a pose.
void TestClosedLoop::smallestBlobKeepsTheFinLedsNearTheUuv() {
  struct Near {
    std::size_t frames = 0, three_or_more = 0, poses = 0;
  };
  const auto nearHalf = [](const Run& run) {
    Near near;
    for (std::size_t i = run.results.size() / 2; i < run.results.size(); ++i) {
      const FrameResult& r = run.results[i];
      ++near.frames;
      near.three_or_more += r.tracks.size() >= 3;
      near.poses += r.measurement.has_value() && !r.measurement->homing_only;
    }
    return near;
  };
  RunOptions largest;
  largest.scenario_options.seed = 1;
  largest.tracker.insert(QStringLiteral("exposure_blob"), QStringLiteral("largest"));
  RunOptions smallest = largest;
  smallest.tracker.insert(QStringLiteral("exposure_blob"), QStringLiteral("smallest"));
  const Near l = nearHalf(runClosedLoop(largest));
  const Near s = nearHalf(runClosedLoop(smallest));
  qInfo("second half of the approach, %zu frames: 3+ LEDs tracked %zu (largest) / %zu (smallest), poses %zu / %zu",
        l.frames, l.three_or_more, s.three_or_more, l.poses, s.poses);
  QVERIFY(s.three_or_more > l.three_or_more);
  QVERIFY(s.poses > l.poses);
  // Still most of the way in: the watched fin LED does not hand over to the nose.
  QVERIFY(2 * s.three_or_more >= s.frames);
}

namespace {

// What a docking controller needs from an approach, scored against the simulator's truth.
struct ApproachFigures {
  std::size_t after_first_pose = 0, poses_after_first = 0;  // frames from the first 6-DOF pose on
  std::size_t four_visible = 0, four_used = 0;              // of those, with 4+ LEDs visible
  std::size_t poses = 0, wrong_poses = 0;                   // wrong: position off by over 5 % of range
  double coverage() const { return after_first_pose ? double(poses_after_first) / double(after_first_pose) : 0.0; }
  double fourUsed() const { return four_visible ? double(four_used) / double(four_visible) : 0.0; }
  double wrong() const { return poses ? double(wrong_poses) / double(poses) : 1.0; }
};

ApproachFigures scoreApproach(const Run& run) {
  ApproachFigures figures;
  bool posed = false;
  for (const FrameResult& r : run.results) {
    const bool pose = r.measurement && r.measurement->valid && !r.measurement->homing_only;
    posed = posed || pose;
    if (!posed) continue;
    ++figures.after_first_pose;
    figures.poses_after_first += pose;
    const auto& truth = *r.frame->truth;
    const auto visible = std::count_if(truth.leds.begin(), truth.leds.end(), [](const auto& led) { return led.visible; });
    if (visible >= 4) {
      ++figures.four_visible;
      figures.four_used += pose && r.measurement->n_leds >= 4;
    }
    if (pose) {
      ++figures.poses;
      const double error_m = (r.measurement->pose.position_m - truth.pose.position_m).norm();
      figures.wrong_poses += error_m > 0.05 * truth.pose.range_m();
    }
  }
  return figures;
}

}  // namespace

// Active search: the last pose says where every visible LED is; a fin the exposure leaves dim
// beside the bright nose stays tracked, and one coming out from behind the hull joins at once.
// With it the pose uses the LEDs there are, all the way in; without it the same approach loses
// the fins near the dock.
void TestClosedLoop::activeSearchKeepsTheVisibleLedsInThePose_data() {
  QTest::addColumn<double>("depth_m");
  QTest::addColumn<unsigned>("seed");
  QTest::newRow("3 m depth") << 3.0 << 11u;
  QTest::newRow("20 m depth") << 20.0 << 12u;
}

void TestClosedLoop::activeSearchKeepsTheVisibleLedsInThePose() {
  QFETCH(double, depth_m);
  QFETCH(unsigned, seed);
  RunOptions on;
  on.scenario_options.depth_m = depth_m;
  on.scenario_options.seed = seed;
  on.tracker = QJsonObject{};  // the shipped configuration's tracker as it is
  RunOptions off = on;
  off.tracker.insert(QStringLiteral("search_radius_px"), 0.0);
  const ApproachFigures with = scoreApproach(runClosedLoop(on));
  const ApproachFigures without = scoreApproach(runClosedLoop(off));
  for (const auto& [name, f] : {std::pair{"search on", with}, {"search off", without}})
    qInfo("%s: pose in %.1f %% of %zu frames after the first; 4+ LEDs used in %.1f %% of %zu frames with 4+ visible; "
          "%zu of %zu poses off by over 5 %% of range",
          name, 100.0 * f.coverage(), f.after_first_pose, 100.0 * f.fourUsed(), f.four_visible, f.wrong_poses, f.poses);
  QVERIFY(with.after_first_pose > 50 && with.four_visible > 50);  // the approach reached the dock
  // Never wrong first, then more of the approach with a pose, and with the LEDs there are.
  QVERIFY(with.wrong() <= 0.01);
  QVERIFY(with.coverage() > without.coverage());
  QVERIFY(with.fourUsed() > without.fourUsed());
  QVERIFY(with.coverage() >= 0.85);
  QVERIFY(with.fourUsed() >= 0.75);
}

QTEST_GUILESS_MAIN(TestClosedLoop)
#include "tst_closed_loop.moc"
