// PipelineRunner on its threads: results arrive through the coalesced signal, the source's end
// is reported, every frame's events are kept for views that skipped frames, and stop() joins.
#include <QtTest>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>

#include <QJsonObject>
#include <QSignalSpy>

#include "docksight/io/model_files.hpp"
#include "docksight/pipeline/pipeline_runner.hpp"
#include "docksight/plugin_registry.hpp"
#include "scripted_simulator_source.hpp"
#include "shipped_configuration.hpp"

using namespace docksight::core;

class TestPipelineRunner final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void runsToTheEndAndKeepsEveryEvent();
  void sourceParametersChangeWhileRunning();
  void pauseStopsResultsAndStepGivesOne();
  void sinkReceivesEveryResultInOrder();
};

namespace {

// The shipped pipeline on the simulator's static scenario, running free (not live): the runner
// drops nothing of a source that is not live.
std::unique_ptr<PipelineRunner> freeRunningSimulator(PluginRegistry& registry, int frames) {
  registry.loadDirectory(PluginRegistry::defaultPluginDirectory());
  Configuration configuration = docksight::fixtures::shippedConfiguration();
  configuration.detectors = {"threshold"};
  configuration.parameters["simulator"] =
      QJsonObject{{"scenario", "static"}, {"frames", frames}, {"real_time", false}, {"loop", false}};
  auto pipeline = Pipeline::create(registry, configuration);
  if (!pipeline) qFatal("pipeline: %s", pipeline.error().c_str());
  return std::make_unique<PipelineRunner>(std::move(pipeline).value());
}

}  // namespace

// Paused, the runner grabs nothing (and reports no missing frame: the tracker does not go Lost
// for a pause); step() gives exactly one result; resuming goes on.
void TestPipelineRunner::pauseStopsResultsAndStepGivesOne() {
  PluginRegistry registry(PluginContext{DOCKSIGHT_RESOURCE_DIR, {}});
  auto runner = freeRunningSimulator(registry, 100000);
  std::atomic<int> sunk{0};
  (void)runner->addResultSink([&](std::shared_ptr<const FrameResult>) { ++sunk; });
  runner->setPaused(true);  // before start: not one frame is grabbed
  QSignalSpy results(runner.get(), &PipelineRunner::resultAvailable);
  QVERIFY(runner->start());
  QTest::qWait(300);
  QCOMPARE(results.count(), 0);
  QCOMPARE(sunk.load(), 0);
  QCOMPARE(runner->counters().frames_acquired, std::uint64_t{0});

  runner->step();
  QTRY_COMPARE_WITH_TIMEOUT(results.count(), 1, 30000);
  QTest::qWait(300);  // nothing more comes
  QCOMPARE(results.count(), 1);
  QCOMPARE(sunk.load(), 1);
  auto first = runner->latestResult();  // re-arms the notification
  QVERIFY(first && first->frame);
  QCOMPARE(runner->counters().frames_missing, std::uint64_t{0});

  runner->step();
  runner->step();  // steps accumulate: two more frames, in order
  QTRY_COMPARE_WITH_TIMEOUT(sunk.load(), 3, 30000);
  QTest::qWait(300);
  QCOMPARE(sunk.load(), 3);
  QCOMPARE(runner->counters().frames_acquired, std::uint64_t{3});
  QVERIFY(runner->isPaused());
  QTRY_VERIFY_WITH_TIMEOUT(runner->latestResult() && runner->latestResult()->sequence == first->sequence + 2, 30000);

  runner->setPaused(false);
  QTRY_VERIFY_WITH_TIMEOUT(sunk.load() > 10, 30000);
  runner->setPaused(true);
  runner->step();  // a step while paused after running still gives frames one at a time
  runner->stop();  // stop wakes a paused acquisition thread
  QVERIFY(!runner->isRunning());
}

// The sink sees every processed result, in order, even when the views read only the newest.
void TestPipelineRunner::sinkReceivesEveryResultInOrder() {
  PluginRegistry registry(PluginContext{DOCKSIGHT_RESOURCE_DIR, {}});
  constexpr int kFrames = 60;
  auto runner = freeRunningSimulator(registry, kFrames);
  std::mutex mutex;
  std::vector<std::uint64_t> sequences;
  (void)runner->addResultSink([&](std::shared_ptr<const FrameResult> result) {
    std::lock_guard lock(mutex);
    sequences.push_back(result->sequence);
  });
  QSignalSpy finished(runner.get(), &PipelineRunner::sourceFinished);
  QVERIFY(runner->start());
  QTRY_VERIFY_WITH_TIMEOUT(finished.count() >= 1, 120000);
  QTRY_COMPARE_WITH_TIMEOUT(runner->counters().frames_processed, std::uint64_t{kFrames}, 30000);
  runner->stop();
  QCOMPARE(runner->counters().frames_dropped, std::uint64_t{0});  // not live: nothing dropped
  std::lock_guard lock(mutex);
  QCOMPARE(sequences.size(), std::size_t{kFrames});
  for (std::size_t i = 1; i < sequences.size(); ++i) QCOMPARE(sequences[i], sequences[i - 1] + 1);
}

// A live change of a source parameter is validated on the processing side and applied by the
// acquisition thread between grabs; the values in force show it.
void TestPipelineRunner::sourceParametersChangeWhileRunning() {
  PluginRegistry registry(PluginContext{DOCKSIGHT_RESOURCE_DIR, {}});
  registry.loadDirectory(PluginRegistry::defaultPluginDirectory());
  // The shipped defaults with one detector: the default schedule keeps the stages it can apply.
  Configuration configuration = docksight::fixtures::shippedConfiguration();
  configuration.detectors = {"threshold"};
  configuration.parameters["simulator"] = QJsonObject{{"scenario", "static"}, {"frames", 400}};
  auto pipeline = Pipeline::create(registry, configuration);
  QVERIFY2(pipeline, pipeline.isOk() ? "" : pipeline.error().c_str());
  PipelineRunner runner(std::move(pipeline).value());
  QSignalSpy failures(&runner, &PipelineRunner::commandFailed);
  QSignalSpy results(&runner, &PipelineRunner::resultAvailable);
  QVERIFY(runner.start());
  // The notification is coalesced until a reader takes the result: count, do not wait for more.
  QTRY_VERIFY_WITH_TIMEOUT(results.count() >= 1, 30000);
  runner.setParameter("simulator", "depth_m", 5.0);
  runner.setParameter("simulator", "depth_m", std::string("deep"));  // refused, reported
  QTRY_COMPARE_WITH_TIMEOUT(runner.valuesOf("simulator").getDouble("depth_m", -1.0), 5.0, 30000);
  QTRY_VERIFY_WITH_TIMEOUT(failures.count() >= 1, 30000);
  QVERIFY(failures.first().first().toString().contains("depth_m"));
  const auto processed = runner.counters().frames_processed;
  QTRY_VERIFY_WITH_TIMEOUT(runner.counters().frames_processed > processed + 3, 30000);  // still running
  runner.stop();
  QVERIFY(!runner.isRunning());
}

void TestPipelineRunner::runsToTheEndAndKeepsEveryEvent() {
  PluginRegistry registry(PluginContext{DOCKSIGHT_RESOURCE_DIR, {}});
  registry.loadDirectory(PluginRegistry::defaultPluginDirectory());
  auto camera = loadCameraModel(DOCKSIGHT_RESOURCE_DIR "/models/camera-696x520.json");
  auto uuv = loadUuvModel(DOCKSIGHT_RESOURCE_DIR "/models/iver2-5led.json");
  QVERIFY(camera && uuv);
  ScenarioOptions options;
  options.range_m = 8.0;
  options.frames = 80;
  options.seed = 11;
  auto scenario = makeScenario("static", options);
  QVERIFY(scenario);

  // Lockstep: a frame is rendered only once the previous one is processed. The runner drops
  // frames whenever processing falls behind, and on a slow (sanitizer) build it would otherwise
  // process too few of the 80 frames for the tracker to leave Initializing at all. The source
  // waits for the runner's own signal that a result is ready, not on a timer.
  std::mutex processed_mutex;
  std::condition_variable processed;
  std::atomic<PipelineRunner*> running{nullptr};
  const auto lockstep = [&](std::size_t frame_index, double, SceneConditions&) {
    std::unique_lock lock(processed_mutex);
    processed.wait_for(lock, std::chrono::seconds(60), [&] {
      PipelineRunner* runner = running.load();
      return !runner || !runner->isRunning() || runner->counters().frames_processed >= frame_index;
    });
  };
  PipelineComponents components;
  components.source = {"scripted-simulator",
                       std::make_unique<docksight::fixtures::ScriptedSimulatorSource>(
                           camera.value(), uuv.value(), std::move(scenario).value(), options.seed, lockstep),
                       {}};
  for (const char* id : {"threshold", "gradient"}) {
    auto detector = registry.createDetector(id);
    QVERIFY2(detector, detector.isOk() ? "" : detector.error().c_str());
    components.detectors.push_back({id, std::move(detector).value(), registry.find(PluginKind::Detector, id)->schema});
  }
  components.camera = camera.value();
  components.uuv = uuv.value();
  auto pipeline = Pipeline::fromComponents(std::move(components), docksight::fixtures::shippedConfiguration());
  QVERIFY2(pipeline, pipeline.isOk() ? "" : pipeline.error().c_str());

  PipelineRunner runner(std::move(pipeline).value());
  QSignalSpy results(&runner, &PipelineRunner::resultAvailable);
  QSignalSpy finished(&runner, &PipelineRunner::sourceFinished);
  // On the processing thread: take the result (which re-arms the notification for the next
  // one) and wake the source.
  QObject::connect(
      &runner, &PipelineRunner::resultAvailable, &runner,
      [&] {
        (void)runner.latestResult();
        std::lock_guard lock(processed_mutex);
        processed.notify_all();
      },
      Qt::DirectConnection);
  running = &runner;
  QVERIFY(runner.start());
  // The source may end before this line; count the signal rather than wait for another.
  QTRY_VERIFY_WITH_TIMEOUT(finished.count() >= 1, 120000);
  QVERIFY(results.count() >= 1);
  // The last frame is processed before the processing thread ends.
  QTRY_COMPARE_WITH_TIMEOUT(runner.counters().frames_processed + runner.counters().frames_dropped,
                            runner.counters().frames_acquired, 10000);
  {
    std::lock_guard lock(processed_mutex);
    running = nullptr;
  }
  processed.notify_all();
  runner.stop();
  QVERIFY(!runner.isRunning());
  const RunnerCounters counters = runner.counters();
  QCOMPARE(counters.frames_acquired, std::uint64_t{80});
  QCOMPARE(counters.frames_dropped, std::uint64_t{0});

  std::uint64_t cursor = 0;
  const auto events = runner.eventsSince(cursor);
  QVERIFY(!events.empty());
  bool initialized = false;
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (i > 0) {
      QVERIFY(events[i].index > events[i - 1].index);
      QVERIFY(events[i].sequence >= events[i - 1].sequence);
    }
    initialized = initialized || QString::fromStdString(events[i].text).startsWith("Initializing -> Acquiring");
  }
  QVERIFY2(initialized, "the Initializing -> Acquiring transition is kept with its reason");
  QCOMPARE(cursor, events.back().index + 1);
  QVERIFY(runner.eventsSince(cursor).empty());  // nothing new past the cursor
  const auto latest = runner.latestResult();
  QVERIFY(latest);
  QCOMPARE(latest->sequence, std::uint64_t{79});  // nothing dropped: the newest result is the last frame
}

QTEST_GUILESS_MAIN(TestPipelineRunner)
#include "tst_pipeline_runner.moc"
