// The `simulator` source plugin, loaded as the host loads it: metadata, lifecycle, frames with
// truth, exposure/gain commands clamped, quantised, read back and (with a latency) applied
// frames later; the image effects' parameters reaching the frames.
#include <QPluginLoader>
#include <QtTest>

#include <opencv2/core.hpp>

#include "docksight/interfaces/frame_source.hpp"
#include "docksight/plugin_registry.hpp"
#include "rendered_measures.hpp"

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
                             "led_current_ma", "ambient", "distractors", "stray_lights", "sun_glare", "flashing", "camera", "uuv_model",
                             "motion_blur", "prnu_fraction", "dsnu_e", "hot_pixel_fraction",
                             "hot_pixel_dark_current_e_per_s", "edge_psf_growth", "camera_seed",
                             "exposure_latency_frames"}) {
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

  // An exposure command reaches the frames `exposure_latency_frames` frames after the next one;
  // each frame carries the exposure it was taken with, and its pixels follow that exposure.
  void exposureCommandsWaitTheirLatency_data() {
    QTest::addColumn<int>("latency_frames");
    QTest::newRow("0") << 0;
    QTest::newRow("1") << 1;
    QTest::newRow("2") << 2;
  }
  void exposureCommandsWaitTheirLatency() {
    QFETCH(int, latency_frames);
    ParameterSet overrides;
    overrides.set("scenario", std::string("static"));
    overrides.set("exposure_us", 40000.0);
    overrides.set("exposure_latency_frames", std::int64_t{latency_frames});
    auto source = makeSource(overrides);
    QVERIFY(source && source->open() && source->start());
    const auto grab = [&source]() {
      auto frame = source->grab();
      if (!frame) qFatal("grab: %s", frame.status().message().c_str());
      return frame.value();
    };
    const FramePtr before = grab();
    QCOMPARE(before->exposure_us, 40000.0);
    QVERIFY(source->setExposure(5000.0));
    QCOMPARE(source->exposureUs(), 5000.0);  // read back at once, as the camera's setting
    for (int k = 1; k <= 3; ++k) {
      const FramePtr frame = grab();
      const double expected_us = k > latency_frames ? 5000.0 : 40000.0;
      QVERIFY2(frame->exposure_us == expected_us,
               qPrintable(QString("frame %1 after the command: %2 us").arg(k).arg(frame->exposure_us)));
      // The pixels were exposed with it: the scene is dimmer at the shorter exposure.
      const double mean = cv::mean(frame->image)[0], mean_before = cv::mean(before->image)[0];
      if (expected_us < 40000.0) {
        QVERIFY2(mean < 0.5 * mean_before, qPrintable(QString("mean %1 against %2 before").arg(mean).arg(mean_before)));
      } else {
        QVERIFY2(std::abs(mean - mean_before) < 0.02 * mean_before, qPrintable(QString("mean %1 against %2").arg(mean).arg(mean_before)));
      }
    }
  }

  // Commands in consecutive frames with latency 1 form a pipeline: each frame has the command of
  // two frames before; two commands for the same frame: the later wins.
  void exposureCommandsPipeline() {
    ParameterSet overrides;
    overrides.set("scenario", std::string("static"));
    overrides.set("exposure_us", 1000.0);
    overrides.set("exposure_latency_frames", std::int64_t{1});
    auto source = makeSource(overrides);
    QVERIFY(source && source->open() && source->start());
    std::vector<double> seen;
    for (const double command : {2000.0, 3000.0, 4000.0}) {
      QVERIFY(source->setExposure(command));
      auto frame = source->grab();
      QVERIFY(frame);
      seen.push_back(frame.value()->exposure_us);
    }
    QVERIFY(source->setExposure(7000.0));
    QVERIFY(source->setExposure(8000.0));
    for (int i = 0; i < 2; ++i) {
      auto frame = source->grab();
      QVERIFY(frame);
      seen.push_back(frame.value()->exposure_us);
    }
    QCOMPARE(seen, (std::vector<double>{1000.0, 2000.0, 3000.0, 4000.0, 8000.0}));
  }

  // The fixed pattern is the camera's: the same in every frame of one camera seed, another for
  // another seed.
  void fixedPatternFollowsTheCameraSeed() {
    const auto frames = [this](std::int64_t camera_seed, double dsnu_e) {
      ParameterSet overrides;
      overrides.set("scenario", std::string("static"));
      overrides.set("exposure_us", 100000.0);
      overrides.set("dsnu_e", dsnu_e);
      overrides.set("camera_seed", camera_seed);
      auto source = makeSource(overrides);
      if (!source || !source->open() || !source->start()) qFatal("source");
      std::vector<cv::Mat> images;
      for (int i = 0; i < 2; ++i) {
        auto frame = source->grab();
        if (!frame) qFatal("grab: %s", frame.status().message().c_str());
        cv::Mat values;
        frame.value()->image.convertTo(values, CV_64F);
        images.push_back(values);
      }
      return images;
    };
    const auto correlation = [](const cv::Mat& a, const cv::Mat& b) {
      cv::Scalar mean_a, sd_a, mean_b, sd_b;
      cv::meanStdDev(a, mean_a, sd_a);
      cv::meanStdDev(b, mean_b, sd_b);
      return cv::mean((a - mean_a[0]).mul(b - mean_b[0]))[0] / (sd_a[0] * sd_b[0]);
    };
    const std::vector<cv::Mat> uniform = frames(1, 0.0);
    const std::vector<cv::Mat> camera_a = frames(5, 500.0);  // 500 e-: 7 grey levels at 8 bits
    const std::vector<cv::Mat> camera_b = frames(6, 500.0);
    const cv::Mat pattern_0 = camera_a[0] - uniform[0], pattern_1 = camera_a[1] - uniform[1];
    QVERIFY2(correlation(pattern_0, pattern_1) > 0.9, qPrintable(QString::number(correlation(pattern_0, pattern_1))));
    QVERIFY(std::abs(correlation(pattern_0, camera_b[0] - uniform[0])) < 0.05);
  }

  // An error budget renders a drawn true world: the LEDs land elsewhere than the believed
  // models put them, the truth stays the scenario's pose, the pipeline's models stay the
  // believed ones, and `none` gives the plain frames bit for bit.
  void errorBudgetRendersADrawnWorld() {
    const auto first_frame = [this](const std::string& budget, std::int64_t world_seed) {
      ParameterSet overrides;
      overrides.set("scenario", std::string("static"));
      overrides.set("frames", std::int64_t{1});
      overrides.set("error_budget", budget);
      overrides.set("world_seed", world_seed);
      auto source = makeSource(overrides);
      if (!source || !source->open() || !source->start()) qFatal("source");
      auto frame = source->grab();
      if (!frame) qFatal("grab: %s", frame.status().message().c_str());
      return std::pair{frame.value(), source->cameraModel()};
    };
    const auto [plain, plain_camera] = first_frame("none", 1);
    const auto [none_again, none_camera] = first_frame("none", 7);
    const auto [drawn, drawn_camera] = first_frame("report-2018", 3);
    QCOMPARE(cv::norm(plain->image, none_again->image, cv::NORM_INF), 0.0);
    QVERIFY(cv::norm(plain->image, drawn->image, cv::NORM_L1) > 0.0);
    QCOMPARE(drawn_camera.fx_px, plain_camera.fx_px);  // the believed camera
    QCOMPARE(drawn->truth->pose.position_m, plain->truth->pose.position_m);
    double moved_px = 0.0;
    for (std::size_t i = 0; i < plain->truth->leds.size(); ++i)
      moved_px = std::max(moved_px, (drawn->truth->leds[i].pixel - plain->truth->leds[i].pixel).norm());
    QVERIFY2(moved_px > 0.05, qPrintable(QString::number(moved_px)));

    ParameterSet bad;
    bad.set("error_budget", std::string("no-such-budget"));
    auto source = makeSource(bad);
    QVERIFY(source);
    const Status opened = source->open();
    QVERIFY(!opened);
    QVERIFY2(opened.message().find("error_budget") != std::string::npos, opened.message().c_str());
  }

  // The docking approach at a given speed lasts until it reaches 2 m.
  void approachSpeedSetsTheRunLength() {
    ParameterSet overrides;
    overrides.set("scenario", std::string("docking"));
    overrides.set("start_range_m", 5.0);
    overrides.set("approach_speed_mps", 1.5);  // 3 m in 2 s: 21 frames at 10 Hz
    auto source = makeSource(overrides);
    QVERIFY(source && source->open() && source->start());
    int frames = 0;
    double last_range_m = 0.0;
    for (;;) {
      auto frame = source->grab();
      if (!frame) {
        QVERIFY(frame.status().code() == StatusCode::EndOfStream);
        break;
      }
      last_range_m = frame.value()->truth->pose.position_m.x();
      ++frames;
    }
    QCOMPARE(frames, 21);
    QCOMPARE(last_range_m, 2.0);
  }

  // Manual flight with motion blur: a UUV carried across the view by the current leaves a
  // streak along its motion, as long as its travel during the exposure.
  void motionBlurStreaksTheManualFlight() {
    const auto noseBlob = [this](bool motion_blur, Eigen::Vector2d* start_px) {
      ParameterSet overrides;
      overrides.set("scenario", std::string("manual"));
      overrides.set("current_drift_mps", 2.0);
      overrides.set("exposure_us", 20000.0);
      overrides.set("led_current_ma", 2.0);  // the nose LED below saturation, to see its shape
      overrides.set("turbidity", 0.05);     // clear water: the core, not the glow, makes the blob
      overrides.set("motion_blur", motion_blur);
      auto source = makeSource(overrides);
      if (!source || !source->open() || !source->start()) qFatal("source");
      auto frame = source->grab();
      if (!frame || !frame.value()->truth) qFatal("grab: %s", frame.status().message().c_str());
      const Eigen::Vector2d start = frame.value()->truth->leds[0].pixel;  // nose, at the exposure's start
      *start_px = start;
      // 2 m/s for 20 ms is 4 cm to the right: at 7.25 m, 956 x 0.04 / 7.25 = 5.3 px.
      const Eigen::Vector2d middle = start + Eigen::Vector2d(motion_blur ? 2.64 : 0.0, 0.0);
      const double background = cv::mean(frame.value()->image(cv::Rect(static_cast<int>(start.x()) - 60,
                                                                       static_cast<int>(start.y()) - 10, 20, 20)))[0];
      return docksight::simtest::blobMoments(frame.value()->image, middle, 6, background);
    };
    Eigen::Vector2d start_sharp, start_blurred;
    const docksight::simtest::BlobMoments sharp = noseBlob(false, &start_sharp);
    const docksight::simtest::BlobMoments streak = noseBlob(true, &start_blurred);
    QVERIFY((start_sharp - start_blurred).norm() < 1e-9);  // the same truth
    const double travel_px = 956.0 * 0.04 / 7.25;
    const double added_x = streak.covariance(0, 0) - sharp.covariance(0, 0);
    const double added_y = streak.covariance(1, 1) - sharp.covariance(1, 1);
    qInfo("nose LED streak: x variance +%.2f px^2 (L^2/12 = %.2f), y %+.2f px^2; centroid moved %.2f px", added_x,
          travel_px * travel_px / 12.0, added_y, streak.centroid.x() - sharp.centroid.x());
    // Noise and 8-bit steps blur the measure a little.
    QVERIFY(std::abs(added_x / (travel_px * travel_px / 12.0) - 1.0) < 0.2);
    QVERIFY(std::abs(added_y) < 0.2);
    QVERIFY(std::abs(streak.centroid.x() - sharp.centroid.x() - 0.5 * travel_px) < 0.3);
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
