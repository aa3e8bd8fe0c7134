// Scenarios: names, lengths, the docking path, the barge matrix, the static pose, options and
// determinism.
#include <QtTest>

#include <set>

#include "docksight/io/model_files.hpp"
#include "docksight/simulator/scenario.hpp"
#include "docksight/units.hpp"

using namespace docksight::core;

class TestScenario final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void everyNamedScenarioIsMade() {
    for (const std::string& name : scenarioNames()) {
      auto scenario = makeScenario(name, {});
      QVERIFY2(scenario.isOk(), scenario.error().c_str());
      QCOMPARE(scenario.value()->name(), name);
      QVERIFY(scenario.value()->frameCount() > 0);
      QVERIFY(scenario.value()->sample(0).has_value());
      QVERIFY(!scenario.value()->sample(scenario.value()->frameCount()).has_value());
    }
  }

  void unknownNameAndBadOptionsFail() {
    auto unknown = makeScenario("regatta", {});
    QVERIFY(!unknown.isOk());
    QVERIFY(unknown.error().find("docking") != std::string::npos);  // lists the known ones
    ScenarioOptions options;
    options.frame_rate_hz = 0.0;
    QVERIFY(!makeScenario("docking", options).isOk());
    options = {};
    options.led_current_ma = 2000.0;
    QVERIFY(!makeScenario("static", options).isOk());
    options = {};
    options.horizontal_positions = 11;
    QVERIFY(!makeScenario("barge", options).isOk());
    options = {};
    options.stray_light_count = 51;
    const auto too_many = makeScenario("docking", options);
    QVERIFY(!too_many.isOk());
    QVERIFY(too_many.error().find("stray_light_count") != std::string::npos);
  }

  void dockingApproachesFromStartToEnd_data() {
    QTest::addColumn<double>("depth_m");
    QTest::addColumn<double>("start_m");
    QTest::addColumn<double>("end_m");
    QTest::addColumn<int>("frames");
    QTest::newRow("report") << -1.0 << 11.0 << 2.0 << 0;
    QTest::newRow("deep closed loop") << 20.0 << 13.0 << 2.0 << 300;
  }
  void dockingApproachesFromStartToEnd() {
    QFETCH(double, depth_m);
    QFETCH(double, start_m);
    QFETCH(double, end_m);
    QFETCH(int, frames);
    ScenarioOptions options;
    if (depth_m > 0.0) options.depth_m = depth_m;
    options.start_range_m = start_m;
    options.end_range_m = end_m;
    options.frames = static_cast<std::size_t>(frames);
    auto scenario = makeScenario("docking", options);
    QVERIFY(scenario.isOk());
    const std::size_t count = scenario.value()->frameCount();
    if (frames > 0) QCOMPARE(count, static_cast<std::size_t>(frames));
    const ScenarioSample first = *scenario.value()->sample(0);
    const ScenarioSample last = *scenario.value()->sample(count - 1);
    QCOMPARE(first.pose.position_m.x(), start_m);
    QVERIFY(std::abs(last.pose.position_m.x() - end_m) < 1e-9);
    QCOMPARE(first.conditions.depth_m, depth_m > 0.0 ? depth_m : 3.0);
    QCOMPARE(first.conditions.led_current_ma, 750.0);
    double previous_x = 1e9;
    std::int64_t previous_t = -1;
    double max_sway = 0.0;
    for (std::size_t i = 0; i < count; ++i) {
      const ScenarioSample s = *scenario.value()->sample(i);
      QVERIFY(s.pose.position_m.x() <= previous_x);
      QVERIFY(s.timestamp_ns > previous_t);
      // Roughly nose-on throughout.
      QVERIFY(std::abs(wrapAngle(s.pose.yaw_rad - std::numbers::pi)) < degToRad(15.0));
      max_sway = std::max(max_sway, std::abs(s.pose.position_m.y()));
      previous_x = s.pose.position_m.x();
      previous_t = s.timestamp_ns;
    }
    QVERIFY(max_sway > 0.05);  // it sways
  }

  // Motion follows time, not frames: a faster camera samples the same approach more densely, so
  // the run lasts as long and the UUV is at the same pose at the same moment.
  void movingScenariosLastTheSameTimeAtAnyFrameRate_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<double>("duration_s");
    QTest::newRow("docking") << "docking" << 24.9;
    QTest::newRow("ring") << "ring" << 29.9;
    QTest::newRow("pool") << "pool" << 29.9;
  }
  void movingScenariosLastTheSameTimeAtAnyFrameRate() {
    QFETCH(QString, name);
    QFETCH(double, duration_s);
    ScenarioOptions slow;
    slow.frame_rate_hz = 10.0;
    ScenarioOptions fast = slow;
    fast.frame_rate_hz = 25.0;
    auto at10 = makeScenario(name.toStdString(), slow);
    auto at25 = makeScenario(name.toStdString(), fast);
    QVERIFY(at10.isOk() && at25.isOk());
    // Every frame time within the duration, the last at or just before its end.
    QCOMPARE(at10.value()->frameCount(), static_cast<std::size_t>(std::floor(duration_s * 10.0 + 1e-6)) + 1);
    QCOMPARE(at25.value()->frameCount(), static_cast<std::size_t>(std::floor(duration_s * 25.0 + 1e-6)) + 1);
    const auto last25 = at25.value()->sample(at25.value()->frameCount() - 1);
    const double last_s = static_cast<double>(last25->timestamp_ns) * 1e-9;
    QVERIFY(last_s <= duration_s + 1e-9 && last_s > duration_s - 1.0 / 25.0);
    // 2 s in: frame 20 at 10 Hz, frame 50 at 25 Hz.
    const auto a = at10.value()->sample(20);
    const auto b = at25.value()->sample(50);
    QCOMPARE(a->timestamp_ns, b->timestamp_ns);
    QVERIFY((a->pose.position_m - b->pose.position_m).norm() < 1e-9);
    QVERIFY(std::abs(a->pose.yaw_rad - b->pose.yaw_rad) < 1e-12);
    // An explicit frame count is still exact.
    fast.frames = 40;
    QCOMPARE(makeScenario(name.toStdString(), fast).value()->frameCount(), std::size_t{40});
  }

  void lowPowerVariantDiffersOnlyInCurrent() {
    auto bright = makeScenario("docking", {});
    auto dim = makeScenario("docking-5ma", {});
    QVERIFY(bright.isOk() && dim.isOk());
    const ScenarioSample a = *bright.value()->sample(10);
    const ScenarioSample b = *dim.value()->sample(10);
    QCOMPARE(b.conditions.led_current_ma, 5.0);
    QVERIFY((a.pose.position_m - b.pose.position_m).norm() < 1e-12);
  }

  void bargeCoversTheReportMatrix() {
    auto scenario = makeScenario("barge", {});
    QVERIFY(scenario.isOk());
    std::set<long> ranges, depths, yaws, verticals_at_13;
    for (std::size_t i = 0; i < scenario.value()->frameCount(); ++i) {
      const ScenarioSample s = *scenario.value()->sample(i);
      const double horizontal = std::hypot(s.pose.position_m.x(), s.pose.position_m.y());
      ranges.insert(std::lround(horizontal));
      depths.insert(std::lround(s.conditions.depth_m));
      const double bearing = std::atan2(s.pose.position_m.y(), s.pose.position_m.x());
      yaws.insert(std::lround(radToDeg(wrapAngle(s.pose.yaw_rad - std::numbers::pi - bearing))));
      if (std::lround(horizontal) == 13) verticals_at_13.insert(std::lround(-10.0 * s.pose.position_m.z()));
      QVERIFY(std::abs(radToDeg(s.pose.roll_rad) - 5.4) < 1e-9);
      QCOMPARE(s.conditions.led_current_ma, 100.0);
    }
    QCOMPARE(ranges, (std::set<long>{2, 5, 8, 11, 13}));
    QCOMPARE(depths, (std::set<long>{5, 20}));
    QCOMPARE(*yaws.begin(), 0L);
    QCOMPARE(*yaws.rbegin(), 85L);
    QCOMPARE(verticals_at_13, (std::set<long>{0, 22}));
    // Several frames per pose.
    QVERIFY((scenario.value()->sample(0)->pose.position_m - scenario.value()->sample(1)->pose.position_m).norm() < 1e-12);
  }

  void staticHoldsOnePose() {
    ScenarioOptions options;
    options.frames = 50;
    auto scenario = makeScenario("static", options);
    QVERIFY(scenario.isOk());
    QCOMPARE(scenario.value()->frameCount(), std::size_t{50});
    const ScenarioSample first = *scenario.value()->sample(0);
    QCOMPARE(first.pose.position_m.x(), 11.0);
    QCOMPARE(first.conditions.depth_m, 20.0);
    for (std::size_t i = 1; i < 50; ++i) {
      const ScenarioSample s = *scenario.value()->sample(i);
      QVERIFY((s.pose.position_m - first.pose.position_m).norm() == 0.0);
      QCOMPARE(s.timestamp_ns, static_cast<std::int64_t>(i) * 100'000'000);
    }
  }

  void sameSeedSameSamples() {
    ScenarioOptions options;
    options.seed = 9;
    options.distractor_count = 3;
    auto a = makeScenario("docking", options);
    auto b = makeScenario("docking", options);
    options.seed = 10;
    auto c = makeScenario("docking", options);
    const ScenarioSample sa = *a.value()->sample(40), sb = *b.value()->sample(40), sc = *c.value()->sample(40);
    QCOMPARE(sa.pose.position_m.y(), sb.pose.position_m.y());
    QCOMPARE(sa.conditions.distractors.size(), std::size_t{3});
    QCOMPARE(sa.conditions.distractors[0].position_m.x(), sb.conditions.distractors[0].position_m.x());
    QVERIFY(sa.pose.position_m.y() != sc.pose.position_m.y());
  }

  // The camera on the vehicle homes on the docking ring: 15 m to 1 m, seen obliquely at first and
  // nearly square on at the end, rolling through more than the ring's 45 deg symmetry, in view
  // all the way in.
  void ringApproachesOffAxisAndRolling_data() {
    QTest::addColumn<int>("seed");
    QTest::newRow("seed 1") << 1;
    QTest::newRow("seed 2") << 2;
    QTest::newRow("seed 7") << 7;
  }
  void ringApproachesOffAxisAndRolling() {
    QFETCH(int, seed);
    const auto models = scenarioModels("ring");
    QVERIFY(models);
    auto camera = loadCameraModel(std::string(DOCKSIGHT_RESOURCE_DIR) + "/" + models->camera);
    auto ring = loadUuvModel(std::string(DOCKSIGHT_RESOURCE_DIR) + "/" + models->uuv);
    QVERIFY(camera.isOk() && ring.isOk());
    QCOMPARE(ring->leds.size(), std::size_t{8});
    ScenarioOptions options;
    options.seed = static_cast<std::uint64_t>(seed);
    auto scenario = makeScenario("ring", options);
    QVERIFY2(scenario.isOk(), scenario.isOk() ? "" : scenario.error().c_str());
    const std::size_t frames = scenario.value()->frameCount();
    QVERIFY(frames >= 100);
    const ScenarioSample first = *scenario.value()->sample(0), last = *scenario.value()->sample(frames - 1);
    QVERIFY(std::abs(first.pose.range_m() - 15.0) < 1.0);
    QVERIFY(std::abs(last.pose.range_m() - 1.0) < 0.1);
    // Obliquity: the ring's axis against the line of sight.
    const auto obliquity_deg = [](const Pose& pose) {
      const Eigen::Vector3d axis = pose.rotation() * Eigen::Vector3d::UnitX();
      return radToDeg(std::acos(std::clamp(-axis.dot(pose.position_m.normalized()), -1.0, 1.0)));
    };
    QVERIFY2(obliquity_deg(first.pose) > 20.0, qPrintable(QString::number(obliquity_deg(first.pose))));
    QVERIFY2(obliquity_deg(last.pose) < 10.0, qPrintable(QString::number(obliquity_deg(last.pose))));
    double swept_rad = 0.0;
    for (std::size_t i = 0; i < frames; ++i) {
      const ScenarioSample s = *scenario.value()->sample(i);
      if (i > 0) swept_rad += std::abs(wrapAngle(s.pose.roll_rad - scenario.value()->sample(i - 1)->pose.roll_rad));
      std::size_t in_view = 0;
      for (const Led& led : ring->leds) {
        const auto pixel = camera->project(s.pose.toCamera(led.position_m));
        if (pixel && pixel->x() >= 0.0 && pixel->x() < camera->width_px && pixel->y() >= 0.0 &&
            pixel->y() < camera->height_px)
          ++in_view;
      }
      // The wide camera keeps the whole ring in view to about 1.3 m, three or more LEDs to the end.
      const std::size_t needed = s.pose.range_m() >= 1.5 ? ring->leds.size() : 3;
      QVERIFY2(in_view >= needed, qPrintable(QStringLiteral("frame %1 at %2 m: %3 LEDs in view")
                                                 .arg(i).arg(s.pose.range_m()).arg(in_view)));
    }
    QVERIFY2(radToDeg(swept_rad) > 90.0, qPrintable(QString::number(radToDeg(swept_rad))));
    // At 1 m/s the run ends on arrival: 14 s at 10 Hz and the frame at 1 m.
    options.approach_speed_mps = 1.0;
    QCOMPARE(makeScenario("ring", options).value()->frameCount(), std::size_t{141});
  }

  void strayLightsJoinTheFishEachMovingItsOwnWay_data() {
    QTest::addColumn<QString>("scenario");
    QTest::newRow("docking") << "docking";
    QTest::newRow("barge") << "barge";
    QTest::newRow("static") << "static";
    QTest::newRow("pool") << "pool";
    QTest::newRow("ring") << "ring";
  }
  void strayLightsJoinTheFishEachMovingItsOwnWay() {
    QFETCH(QString, scenario);
    ScenarioOptions options;
    options.seed = 4;
    options.distractor_count = 2;
    options.stray_light_count = 4;
    auto made = makeScenario(scenario.toStdString(), options);
    QVERIFY2(made.isOk(), made.isOk() ? "" : made.error().c_str());
    const ScenarioSample sample = *made.value()->sample(0);
    QCOMPARE(sample.conditions.distractors.size(), std::size_t{6});
    std::set<double> speeds;
    for (std::size_t i = 2; i < 6; ++i) {
      const Distractor& light = sample.conditions.distractors[i];
      QVERIFY(light.space == DistractorSpace::World);
      QVERIFY(light.position_m.x() >= 1.0 && light.position_m.x() <= 15.0);  // in front of the camera
      QVERIFY(light.intensity_cd > 0.0 || light.radiance_nit > 0.0);
      speeds.insert(light.velocity_m_per_s.norm());
      QVERIFY(light.velocity_m_per_s.norm() > 0.0);
    }
    QCOMPARE(speeds.size(), std::size_t{4});  // each its own motion
    // A lamp is a point light; the reflection after it a broader, diffuse patch.
    const Distractor& lamp = sample.conditions.distractors[2];
    const Distractor& reflection = sample.conditions.distractors[3];
    QVERIFY(lamp.intensity_cd > 0.0);
    QCOMPARE(reflection.intensity_cd, 0.0);
    QVERIFY(reflection.radius_m > lamp.radius_m);
    // Another seed puts them elsewhere.
    options.seed = 5;
    const ScenarioSample other = *makeScenario(scenario.toStdString(), options).value()->sample(0);
    QVERIFY(other.conditions.distractors[2].position_m != lamp.position_m);
  }
};

QTEST_GUILESS_MAIN(TestScenario)
#include "tst_scenario.moc"
