// The whole chain through a GenICam camera that loses power: Aravis's fake GigE Vision camera,
// run in this process on 127.0.0.1, shows the simulator's UUV (its images are rendered at the
// exposure the camera was commanded to, so the tracker's exposure control acts through Aravis).
// The default pipeline reaches Tracking; the camera then disappears (its GVCP and stream stop
// answering), and the source reports it disconnected and the tracker goes Lost within a bound;
// a camera on the same address comes back, and tracking resumes.
#include <arv.h>

#include <QtTest>

#include <QElapsedTimer>
#include <QJsonObject>
#include <QTemporaryDir>

#include <cstring>
#include <deque>
#include <opencv2/core.hpp>
#include <mutex>
#include <numbers>

#include "docksight/io/model_files.hpp"
#include "docksight/pipeline/pipeline.hpp"
#include "docksight/plugin_registry.hpp"
#include "docksight/simulator/simulator.hpp"
#include "shipped_configuration.hpp"

using namespace docksight::core;

namespace {

constexpr const char* kAddress = "127.0.0.1";
// Bounds, not speed assertions: generous for a loaded 2-core machine.
constexpr qint64 kTrackingBoundMs = 120000;
constexpr qint64 kLostBoundMs = 60000;
constexpr std::size_t kReportedEvents = 12;

// What the fake camera's sensor sees: the UUV 7 m off, nose on, in dark water.
class UuvScene final {
 public:
  UuvScene(const CameraModel& camera, const UuvModel& uuv) : renderer_(camera, uuv) {
    request_.pose.position_m = {7.0, 0.15, -0.1};
    request_.pose.yaw_rad = std::numbers::pi + 0.1;
    request_.conditions.depth_m = 20.0;
  }

  // Aravis's fill-pattern callback: the image the fake camera sends, at the exposure and gain it
  // was commanded to.
  static void fill(ArvBuffer* buffer, void* scene, guint32 exposure_us, guint32 gain, ArvPixelFormat format) {
    static_cast<UuvScene*>(scene)->render(buffer, exposure_us, gain, format);
  }

 private:
  void render(ArvBuffer* buffer, guint32 exposure_us, guint32 /*gain*/, ArvPixelFormat format) {
    if (format != ARV_PIXEL_FORMAT_MONO_8) return;
    std::lock_guard lock(mutex_);
    request_.exposure_us = std::max<guint32>(exposure_us, 1);
    request_.frame_index = frame_++;
    auto frame = renderer_.render(request_);
    // The fake camera's buffer holds its payload (width x height bytes for mono8); while it is
    // being filled Aravis may report its received size as 0.
    size_t size = 0;
    auto* data = static_cast<std::uint8_t*>(const_cast<void*>(arv_buffer_get_data(buffer, &size)));
    if (!frame || !data) return;
    const cv::Mat& image = frame->image;
    if (image.type() != CV_8UC1 || image.cols != arv_buffer_get_image_width(buffer) ||
        image.rows != arv_buffer_get_image_height(buffer) || (size != 0 && size < image.total()))
      return;
    for (int row = 0; row < image.rows; ++row)
      std::memcpy(data + static_cast<std::size_t>(row) * image.cols, image.ptr(row), static_cast<std::size_t>(image.cols));
  }

  std::mutex mutex_;
  SceneRenderer renderer_;
  RenderRequest request_;
  std::uint64_t frame_ = 0;
};

}  // namespace

class TestAravisTracking final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase();
  void cleanupTestCase();
  void tracksLosesAndRecoversThroughACamera();

 private:
  bool startCamera();
  void stopCamera() { g_clear_object(&fake_); }
  // Steps the pipeline until `done` or the bound; false on timeout or a failed step, with the
  // last events (timed from the call) in `last_events`.
  bool stepUntil(Pipeline& pipeline, qint64 bound_ms, const std::function<bool(const FrameResult&)>& done,
                 std::string& last_events);

  QTemporaryDir work_;
  CameraModel camera_;
  UuvModel uuv_;
  std::unique_ptr<UuvScene> scene_;
  ArvGvFakeCamera* fake_ = nullptr;
};

void TestAravisTracking::initTestCase() {
  // The fake camera's default sensor: 512 x 512 mono8. A 40 degree field of view.
  camera_ = CameraModel(512, 512, 256.0, 256.0, 703.0, 703.0);
  camera_.pixel_format = PixelFormat::Mono8;
  QVERIFY(saveCameraModel(work_.filePath("camera.json").toStdString(), camera_));
  auto uuv = loadUuvModel(DOCKSIGHT_RESOURCE_DIR "/models/iver2-5led.json");
  QVERIFY(uuv);
  uuv_ = uuv.value();
  scene_ = std::make_unique<UuvScene>(camera_, uuv_);
}

void TestAravisTracking::cleanupTestCase() {
  stopCamera();
  arv_shutdown();
}

bool TestAravisTracking::startCamera() {
  fake_ = arv_gv_fake_camera_new(kAddress, "TRACK01");
  if (!fake_ || !arv_gv_fake_camera_is_running(fake_)) return false;
  arv_fake_camera_set_fill_pattern(arv_gv_fake_camera_get_fake_camera(fake_), &UuvScene::fill, scene_.get());
  return true;
}

bool TestAravisTracking::stepUntil(Pipeline& pipeline, qint64 bound_ms,
                                   const std::function<bool(const FrameResult&)>& done, std::string& last_events) {
  QElapsedTimer timer;
  timer.start();
  std::deque<std::string> history;
  const auto report = [&] {
    last_events.clear();
    for (const auto& line : history) last_events += "\n  " + line;
  };
  while (timer.elapsed() < bound_ms) {
    auto result = pipeline.step();
    if (!result) {
      history.push_back(result.error());
      report();
      return false;
    }
    for (const auto& event : result->events) {
      // The last few events, timed, are what a failure reports.
      history.push_back(QString::asprintf("%.2f s: ", timer.elapsed() * 1e-3).toStdString() + event);
      if (history.size() > kReportedEvents) history.pop_front();
    }
    if (done(result.value())) return true;
  }
  report();
  return false;
}

void TestAravisTracking::tracksLosesAndRecoversThroughACamera() {
  QVERIFY(startCamera());
  PluginRegistry registry(PluginContext{DOCKSIGHT_RESOURCE_DIR, {}});
  registry.loadDirectory(PluginRegistry::defaultPluginDirectory());
  Configuration configuration = docksight::fixtures::shippedConfiguration();
  configuration.source = "aravis";
  configuration.parameters["aravis"] = QJsonObject{{"device", kAddress},
                                                   {"camera_model", work_.filePath("camera.json")},
                                                   {"exposure_us", 2000},
                                                   {"timeout_ms", 1000},
                                                   {"reconnect_interval_ms", 300}};
  auto created = Pipeline::create(registry, configuration);
  QVERIFY2(created, created.isOk() ? "" : created.error().c_str());
  Pipeline& pipeline = *created.value();
  QVERIFY(pipeline.start());
  std::string events;
  QElapsedTimer phase;  // reported, not asserted: what an operator would wait
  phase.start();

  QVERIFY2(stepUntil(pipeline, kTrackingBoundMs,
                     [](const FrameResult& r) { return r.state == TrackerState::Tracking && r.measurement &&
                                                       r.measurement->valid; },
                     events),
           events.c_str());
  qInfo("Tracking after %.1f s", phase.restart() * 1e-3);

  // The camera loses power: no frame, no register answers.
  stopCamera();
  std::uint64_t missing = 0;
  QVERIFY2(stepUntil(pipeline, kLostBoundMs,
                     [&](const FrameResult& r) {
                       if (!r.frame) ++missing;
                       return !r.frame && r.state == TrackerState::Lost && !pipeline.source()->health().connected;
                     },
                     events),
           events.c_str());
  QVERIFY(missing > 0);
  qInfo("disconnected and Lost %.1f s after the camera went", phase.restart() * 1e-3);

  // It comes back on the same address: frames resume and the UUV is tracked again.
  QVERIFY(startCamera());
  QVERIFY2(stepUntil(pipeline, kTrackingBoundMs,
                     [](const FrameResult& r) { return r.frame && r.state == TrackerState::Tracking && r.measurement &&
                                                       r.measurement->valid; },
                     events),
           events.c_str());
  qInfo("Tracking again %.1f s after the camera came back", phase.restart() * 1e-3);
  QVERIFY(pipeline.source()->health().connected);
  QVERIFY(pipeline.source()->health().reconnects >= 1);
  pipeline.stop();
}

QTEST_GUILESS_MAIN(TestAravisTracking)
#include "tst_aravis_tracking.moc"
