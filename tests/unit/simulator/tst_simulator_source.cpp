// The `simulator` source plugin, loaded as the host loads it: metadata, lifecycle, frames with
// truth, exposure/gain commands clamped, quantised and read back.
#include <QPluginLoader>
#include <QtTest>

#include "docksight/interfaces/frame_source.hpp"
#include "docksight/plugin_registry.hpp"

using namespace docksight::core;

namespace {
const char* kPluginPath = DOCKSIGHT_BINARY_DIR "/lib/docksight/plugins/libdocksight_source_simulator.so";
}

class TestSimulatorSource final : public QObject {
  Q_OBJECT

 private:
  QPluginLoader loader_{QString::fromUtf8(kPluginPath)};
  ParameterSchema schema_;

  std::unique_ptr<FrameSource> makeSource(const ParameterSet& overrides) {
    auto* factory = qobject_cast<FrameSourceFactory*>(loader_.instance());
    if (factory == nullptr) return nullptr;
    auto source = factory->createSource(PluginContext{DOCKSIGHT_RESOURCE_DIR, {}});
    ParameterSet parameters = defaults(schema_);
    parameters.merge(overrides);
    auto checked = validate(schema_, parameters);
    if (!checked) qFatal("%s", checked.error().c_str());
    if (!source->configure(checked.value())) return nullptr;
    return source;
  }

 private Q_SLOTS:
  void initTestCase() {
    auto info = pluginInfoFromMetadata(loader_.metaData(), kPluginPath);
    QVERIFY2(info.isOk(), info.error().c_str());
    QCOMPARE(info->id, std::string("simulator"));
    QVERIFY(info->kind == PluginKind::Source);
    schema_ = info->schema;
    for (const char* name : {"scenario", "seed", "frames", "real_time", "frame_rate_hz", "depth_m", "turbidity",
                             "led_current_ma", "ambient", "distractors", "sun_glare", "flashing", "camera", "uuv_model"}) {
      QVERIFY2(findSpec(schema_, name) != nullptr, name);
    }
  }

  void grabsFramesWithTruth() {
    ParameterSet overrides;
    overrides.set("frames", std::int64_t{3});
    overrides.set("scenario", std::string("static"));
    auto source = makeSource(overrides);
    QVERIFY(source);
    QVERIFY(!source->grab().isOk());  // not open yet
    QVERIFY(source->open());
    QVERIFY(source->start());
    const SourceCapabilities caps = source->capabilities();
    QVERIFY(caps.exposure_control && caps.gain_control && caps.ground_truth && !caps.live);
    QCOMPARE(caps.exposure_min_us, 1.0);
    QCOMPARE(caps.exposure_max_us, 2.0e6);
    QVERIFY(source->uuvModel().has_value());
    QCOMPARE(source->cameraModel().width_px, 696);
    for (int i = 0; i < 3; ++i) {
      auto frame = source->grab();
      QVERIFY2(frame.isOk(), frame.status().message().c_str());
      QVERIFY(frame.value()->truth);
      QCOMPARE(frame.value()->sequence, static_cast<std::uint64_t>(i));
      QCOMPARE(frame.value()->truth->leds.size(), std::size_t{5});
    }
    QVERIFY(source->grab().status().code() == StatusCode::EndOfStream);
    QVERIFY(source->stop());
    source->close();
  }

  void exposureAndGainCommandsApplyToLaterFrames_data() {
    QTest::addColumn<double>("requested_us");
    QTest::addColumn<double>("applied_us");
    QTest::newRow("quantised") << 1234.4 << 1234.0;
    QTest::newRow("below minimum") << 0.2 << 1.0;
    QTest::newRow("above maximum") << 5.0e6 << 2.0e6;
  }
  void exposureAndGainCommandsApplyToLaterFrames() {
    QFETCH(double, requested_us);
    QFETCH(double, applied_us);
    auto source = makeSource({});
    QVERIFY(source && source->open() && source->start());
    QVERIFY(source->setExposure(requested_us));
    QCOMPARE(source->exposureUs(), applied_us);
    QVERIFY(source->setGain(30.0));
    QCOMPARE(source->gainDb(), 24.0);
    auto frame = source->grab();
    QVERIFY(frame.isOk());
    QCOMPARE(frame.value()->exposure_us, applied_us);
    QCOMPARE(frame.value()->gain_db, 24.0);
    QVERIFY(!source->setExposure(std::numeric_limits<double>::quiet_NaN()));
  }

  void liveConditionChangesAreAccepted() {
    auto source = makeSource({});
    QVERIFY(source && source->open() && source->start());
    ParameterSet change;
    change.set("depth_m", 20.0);
    change.set("led_current_ma", 100.0);
    QVERIFY(source->configure(change));
    ParameterSet camera;
    camera.set("camera", std::string("camera-1392x1040"));
    QVERIFY(!source->configure(camera));  // the camera cannot change while open
    QVERIFY(source->grab().isOk());
  }

  // Scenario manual: every frame advances the pilot by one frame period of frame time, so the
  // truth moves by rate x period; a live rate or condition change keeps the pose, a new start
  // range restarts the run; timestamps keep increasing across both.
  void manualScenarioFliesByFrameTime() {
    ParameterSet overrides;
    overrides.set("scenario", std::string("manual"));
    overrides.set("start_range_m", 6.0);
    overrides.set("pilot_surge_mps", 0.5);
    overrides.set("frame_rate_hz", 10.0);
    auto source = makeSource(overrides);
    QVERIFY(source && source->open() && source->start());
    const auto grabTruth = [&source](std::int64_t* timestamp_ns = nullptr) -> Pose {
      auto frame = source->grab();
      if (!frame || !frame.value()->truth) qFatal("manual frame: %s", frame.status().message().c_str());
      if (timestamp_ns) *timestamp_ns = frame.value()->timestamp_ns;
      return frame.value()->truth->pose;
    };
    std::int64_t t = -1;
    const Pose first = grabTruth(&t);
    QCOMPARE(t, std::int64_t{0});
    QVERIFY((first.position_m - Eigen::Vector3d(6.0, 0.0, 0.0)).norm() < 1e-12);
    QVERIFY(std::abs(first.yaw_rad - M_PI) < 1e-12);
    Pose pose;
    for (int i = 0; i < 10; ++i) pose = grabTruth(&t);
    QCOMPARE(t, std::int64_t{1'000'000'000});
    QVERIFY2(std::abs(pose.position_m.x() - 5.5) < 1e-9, qPrintable(QString::number(pose.position_m.x())));

    ParameterSet rates;
    rates.set("pilot_surge_mps", 0.0);
    rates.set("pilot_sway_mps", 0.2);
    rates.set("depth_m", 10.0);
    QVERIFY(source->configure(rates));
    for (int i = 0; i < 5; ++i) pose = grabTruth(&t);
    QVERIFY(std::abs(pose.position_m.x() - 5.5) < 1e-9);   // not back at the start
    QVERIFY(std::abs(pose.position_m.y() + 0.1) < 1e-9);   // starboard is camera-left nose-on
    QCOMPARE(t, std::int64_t{1'500'000'000});

    ParameterSet restart;
    restart.set("start_range_m", 4.0);
    QVERIFY(source->configure(restart));
    pose = grabTruth(&t);
    QVERIFY((pose.position_m - Eigen::Vector3d(4.0, 0.0, 0.0)).norm() < 1e-12);
    QCOMPARE(t, std::int64_t{1'600'000'000});
  }

  void manualScenarioEndsAfterItsFramesAndRestartsOnSwitch() {
    ParameterSet overrides;
    overrides.set("scenario", std::string("manual"));
    overrides.set("frames", std::int64_t{3});
    overrides.set("pilot_heave_mps", 1.0);
    auto source = makeSource(overrides);
    QVERIFY(source && source->open() && source->start());
    for (int i = 0; i < 3; ++i) QVERIFY(source->grab());
    QVERIFY(source->grab().status().code() == StatusCode::EndOfStream);
    ParameterSet other;
    other.set("scenario", std::string("static"));
    QVERIFY(source->configure(other));
    QVERIFY(source->grab());
    ParameterSet back;
    back.set("scenario", std::string("manual"));
    QVERIFY(source->configure(back));
    auto frame = source->grab();
    QVERIFY(frame && frame.value()->truth);
    // Back at the default start (8 m, on the axis) under the docking scenario's conditions.
    QVERIFY((frame.value()->truth->pose.position_m - Eigen::Vector3d(8.0, 0.0, 0.0)).norm() < 1e-12);
  }

  // A model that cannot be loaded is refused when it is configured: the host reads the models
  // before it opens the source.
  void badModelIsReported() {
    auto* factory = qobject_cast<FrameSourceFactory*>(loader_.instance());
    QVERIFY(factory);
    auto source = factory->createSource(PluginContext{DOCKSIGHT_RESOURCE_DIR, {}});
    ParameterSet parameters = defaults(schema_);
    parameters.set("uuv_model", std::string("models/no-such-uuv.json"));
    const Status configured = source->configure(validate(schema_, parameters).value());
    QVERIFY(!configured);
    QVERIFY2(configured.message().find("no-such-uuv") != std::string::npos, configured.message().c_str());
    QVERIFY(source->open());  // the refused change lost nothing: the earlier settings hold
  }

  // The camera the parameters name is the model the host reads, before the source opens.
  void cameraModelFollowsTheParameterBeforeOpen() {
    ParameterSet overrides;
    overrides.set("camera", std::string("camera-1392x1040"));
    auto source = makeSource(overrides);
    QVERIFY(source);
    QCOMPARE(source->cameraModel().width_px, 1392);
    QCOMPARE(source->cameraModel().height_px, 1040);
    QVERIFY(source->uuvModel().has_value());
    QVERIFY(source->open() && source->start());
    auto frame = source->grab();
    QVERIFY(frame);
    QCOMPARE(frame.value()->image.cols, 1392);
  }
};

QTEST_GUILESS_MAIN(TestSimulatorSource)
#include "tst_simulator_source.moc"
