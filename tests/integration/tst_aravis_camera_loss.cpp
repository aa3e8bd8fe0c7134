// The aravis source survives losing its camera. Aravis's fake GigE Vision camera runs as a
// child process (arv-fake-gv-camera-0.8 on 127.0.0.1), is killed by its PID mid-stream and
// started again on the same address: grab() reports the camera disconnected within a bound,
// the health says so, a runner fed by the source goes on (the tracker hears that time passes)
// and shows it, and frames resume after the restart with increasing sequence numbers.
//
// Every process the test starts is killed by its PID when the test function ends, passed or
// not (CameraProcess's destructor).
#include <signal.h>

#include <QtTest>

#include <QElapsedTimer>
#include <QJsonObject>
#include <QProcess>
#include <QSignalSpy>
#include <QStandardPaths>

#include "docksight/io/model_files.hpp"
#include "docksight/pipeline/pipeline_runner.hpp"
#include "docksight/plugin_registry.hpp"
#include "shipped_configuration.hpp"

using namespace docksight::core;

namespace {

constexpr const char* kAddress = "127.0.0.1";
constexpr const char* kSerial = "LOSS01";
// Bounds, not speed assertions: generous for a loaded 2-core machine.
constexpr int kDisconnectBoundMs = 10000;
constexpr int kResumeBoundMs = 30000;

// The fake camera as a child process, stopped by its PID on destruction.
class CameraProcess final {
 public:
  ~CameraProcess() { kill(); }

  bool start() {
    const QString program = QStandardPaths::findExecutable(QStringLiteral("arv-fake-gv-camera-0.8"));
    if (program.isEmpty()) return false;
    process_.setProgram(program);
    process_.setArguments({QStringLiteral("-i"), QString::fromLatin1(kAddress), QStringLiteral("-s"),
                           QString::fromLatin1(kSerial)});
    process_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    process_.setStandardOutputFile(QProcess::nullDevice());
    process_.start();
    return process_.waitForStarted(10000);
  }

  // SIGKILL, as a camera that loses power or its cable gives no notice.
  void kill() {
    if (process_.state() == QProcess::NotRunning) return;
    const qint64 pid = process_.processId();
    if (pid > 0) ::kill(static_cast<pid_t>(pid), SIGKILL);
    process_.waitForFinished(10000);
  }

  bool running() const { return process_.state() == QProcess::Running; }

 private:
  QProcess process_;
};

ParameterSet sourceParameters() {
  ParameterSet parameters;
  parameters.set("device", std::string(kAddress));
  parameters.set("exposure_us", 2000.0);
  parameters.set("timeout_ms", 1000);
  parameters.set("reconnect_interval_ms", 300);
  return parameters;
}

// open() until the freshly started camera answers (it needs a moment to bind its socket).
Status openWhenReady(FrameSource& source) {
  QElapsedTimer timer;
  timer.start();
  Status opened = Status::error("not tried");
  while (timer.elapsed() < kResumeBoundMs) {
    opened = source.open();
    if (opened) return opened;
    QTest::qWait(200);
  }
  return opened;
}

}  // namespace

class TestAravisCameraLoss final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase();
  void cleanupTestCase();
  void grabReportsTheLossAndResumes();
  void runnerShowsTheLossAndResumes();

 private:
  std::unique_ptr<PluginRegistry> registry_;
};

void TestAravisCameraLoss::initTestCase() {
  QVERIFY2(!QStandardPaths::findExecutable(QStringLiteral("arv-fake-gv-camera-0.8")).isEmpty(),
           "arv-fake-gv-camera-0.8 (package aravis-tools) is needed");
  registry_ = std::make_unique<PluginRegistry>(PluginContext{DOCKSIGHT_RESOURCE_DIR, {}});
  registry_->loadDirectory(PluginRegistry::defaultPluginDirectory());
  QVERIFY(registry_->find(PluginKind::Source, "aravis"));
}

void TestAravisCameraLoss::cleanupTestCase() { registry_.reset(); }

void TestAravisCameraLoss::grabReportsTheLossAndResumes() {
  CameraProcess camera;
  QVERIFY(camera.start());
  auto created = registry_->createSource("aravis");
  QVERIFY(created);
  std::unique_ptr<FrameSource> source = std::move(created).value();
  QVERIFY(source->configure(sourceParameters()));
  const Status opened = openWhenReady(*source);
  QVERIFY2(opened, opened.message().c_str());
  QVERIFY(source->start());

  std::uint64_t last_sequence = 0;
  for (int i = 0; i < 3; ++i) {
    auto frame = source->grab();
    QVERIFY2(frame, frame.isOk() ? "" : frame.error().c_str());
    last_sequence = frame.value()->sequence;
  }
  SourceHealth health = source->health();
  QVERIFY(health.reported);
  QVERIFY(health.connected);
  QCOMPARE(health.frames, std::uint64_t{3});
  QCOMPARE(health.reconnects, std::uint64_t{0});

  camera.kill();
  QVERIFY(!camera.running());
  QElapsedTimer timer;
  timer.start();
  Status last = Status::ok();
  while (timer.elapsed() < kDisconnectBoundMs) {
    auto frame = source->grab();
    if (frame) {  // frames already on their way before the kill
      last_sequence = frame.value()->sequence;
      continue;
    }
    last = frame.status();
    if (last.code() == StatusCode::Disconnected) break;
    QCOMPARE(last.code(), StatusCode::Timeout);  // nothing else on the way there
  }
  QVERIFY2(last.code() == StatusCode::Disconnected,
           qPrintable(QString("no disconnection within %1 ms; last: %2").arg(kDisconnectBoundMs).arg(last.message().c_str())));
  qInfo("disconnection reported %lld ms after the kill: %s", static_cast<long long>(timer.elapsed()),
        last.message().c_str());
  health = source->health();
  QVERIFY(!health.connected);
  QVERIFY(!health.last_error.empty());
  QVERIFY(health.timeouts >= 1);
  // While disconnected, grab() keeps answering promptly (bounded by timeout_ms and the interval).
  timer.restart();
  auto again = source->grab();
  QVERIFY(!again);
  QCOMPARE(again.status().code(), StatusCode::Disconnected);
  QVERIFY(timer.elapsed() < kDisconnectBoundMs);
  // Commands while disconnected are kept for the reconnection.
  QVERIFY(source->setExposure(3000.0));

  QVERIFY(camera.start());
  timer.restart();
  std::optional<std::uint64_t> resumed;
  while (timer.elapsed() < kResumeBoundMs && !resumed) {
    auto frame = source->grab();
    if (frame) resumed = frame.value()->sequence;
    else QVERIFY2(frame.status().code() == StatusCode::Disconnected || frame.status().code() == StatusCode::Timeout,
                  frame.error().c_str());
  }
  QVERIFY2(resumed, "no frame after the camera came back");
  qInfo("frames resumed %lld ms after the restart", static_cast<long long>(timer.elapsed()));
  QVERIFY(*resumed > last_sequence);
  health = source->health();
  QVERIFY(health.connected);
  QCOMPARE(health.reconnects, std::uint64_t{1});
  QVERIFY(std::abs(source->exposureUs() - 3000.0) <= 0.01 * 3000.0);  // re-applied to the new session
  auto next = source->grab();
  QVERIFY2(next, next.isOk() ? "" : next.error().c_str());
  QVERIFY(next.value()->sequence > *resumed);
  source->close();
}

void TestAravisCameraLoss::runnerShowsTheLossAndResumes() {
  CameraProcess camera;
  QVERIFY(camera.start());
  auto created = registry_->createSource("aravis");
  QVERIFY(created);
  std::unique_ptr<FrameSource> source = std::move(created).value();
  QVERIFY(source->configure(sourceParameters()));
  const Status opened = openWhenReady(*source);
  QVERIFY2(opened, opened.message().c_str());
  auto uuv = loadUuvModel(DOCKSIGHT_RESOURCE_DIR "/models/iver2-5led.json");
  QVERIFY(uuv);
  PipelineComponents components;
  components.camera = source->cameraModel();
  components.uuv = uuv.value();
  components.source = {"aravis", std::move(source), registry_->find(PluginKind::Source, "aravis")->schema};
  auto detector = registry_->createDetector("threshold");
  QVERIFY(detector);
  components.detectors.push_back(
      {"threshold", std::move(detector).value(), registry_->find(PluginKind::Detector, "threshold")->schema});
  Configuration configuration = docksight::fixtures::shippedConfiguration();
  configuration.detectors = {"threshold"};
  // The values the source was opened with: the device cannot change once open.
  configuration.parameters["aravis"] = QJsonObject{
      {"device", kAddress}, {"exposure_us", 2000.0}, {"timeout_ms", 1000}, {"reconnect_interval_ms", 300}};
  auto pipeline = Pipeline::fromComponents(std::move(components), configuration);
  QVERIFY2(pipeline, pipeline.isOk() ? "" : pipeline.error().c_str());
  PipelineRunner runner(std::move(pipeline).value());
  QSignalSpy finished(&runner, &PipelineRunner::sourceFinished);
  QVERIFY(runner.start());
  QTRY_VERIFY_WITH_TIMEOUT(runner.counters().frames_processed >= 3, kResumeBoundMs);
  QVERIFY(runner.counters().source.connected);
  QTRY_VERIFY_WITH_TIMEOUT(runner.latestResult() && runner.latestResult()->frame, kResumeBoundMs);
  const std::int64_t frame_time_before_ns = runner.latestResult()->timestamp_ns;

  camera.kill();
  QTRY_VERIFY_WITH_TIMEOUT(!runner.counters().source.connected, kDisconnectBoundMs);
  // The runner goes on: results without a frame tell the tracker that time passes.
  QTRY_VERIFY_WITH_TIMEOUT(runner.counters().frames_missing >= 1, kDisconnectBoundMs);
  QTRY_VERIFY_WITH_TIMEOUT(runner.latestResult() && !runner.latestResult()->frame, kDisconnectBoundMs);
  const auto during = runner.latestResult();
  const std::uint64_t sequence_before = during->sequence;
  // The fake camera's test pattern holds no LEDs: the tracker never leaves Initializing, so
  // Lost cannot be reached here (tst_pipeline checks that missing frames take it there). The
  // missing frame's time carries on from the frames' clock.
  QVERIFY(during->timestamp_ns >= frame_time_before_ns);
  QVERIFY(finished.isEmpty());  // a disconnection does not end acquisition
  std::uint64_t cursor = 0;
  bool disconnected_event = false;
  QTRY_VERIFY_WITH_TIMEOUT(([&] {
                             for (const auto& event : runner.eventsSince(cursor))
                               disconnected_event = disconnected_event ||
                                                    QString::fromStdString(event.text).contains("disconnected");
                             return disconnected_event;
                           }()),
                           kDisconnectBoundMs);

  QVERIFY(camera.start());
  bool reconnected_event = false;
  QTRY_VERIFY_WITH_TIMEOUT(([&] {
                             for (const auto& event : runner.eventsSince(cursor))
                               reconnected_event = reconnected_event ||
                                                   QString::fromStdString(event.text).contains("reconnected");
                             return reconnected_event;
                           }()),
                           kResumeBoundMs);
  QTRY_VERIFY_WITH_TIMEOUT(runner.latestResult() && runner.latestResult()->frame &&
                               runner.latestResult()->sequence > sequence_before,
                           kResumeBoundMs);
  const RunnerCounters counters = runner.counters();
  QVERIFY(counters.source.connected);
  QCOMPARE(counters.source.reconnects, std::uint64_t{1});
  QVERIFY(finished.isEmpty());
  runner.stop();
}

QTEST_GUILESS_MAIN(TestAravisCameraLoss)
#include "tst_aravis_camera_loss.moc"
