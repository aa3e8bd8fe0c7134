// Recording and replay through the console: a simulator run recorded with the console's
// recorder, replayed with File > Open recording's path and recorded again gives the same
// results.csv (core::compareResults, latency_us aside); the saved configuration holds the values
// in force; a paused seek lands on its frame and a step gives the next; the recorded series
// reaches the pose plots and the difference readout; a recorder the disk cannot keep up with
// counts and signals the frames it refused.
#include <QtTest>

#include <QDir>
#include <QJsonDocument>
#include <QLabel>
#include <QSignalSpy>
#include <QTemporaryDir>

#include "docksight/io/csv.hpp"
#include "docksight/io/results_comparison.hpp"
#include "docksight/ui/panels/pose_plot_panel.hpp"
#include "docksight/ui/panels/recording_panel.hpp"
#include "docksight/ui/panels/replay_panel.hpp"
#include "docksight/ui/session/recording_controller.hpp"
#include "docksight/ui/session/replay_controller.hpp"
#include "docksight/ui/shell/console_options.hpp"
#include "docksight/ui/shell/main_window.hpp"
#include "fake_camera.hpp"
#include "replay_check.hpp"

using namespace docksight;

namespace {

constexpr int kFrames = 150;  // the tracker is Tracking from about frame 80

// The console's configuration on the simulator's docking approach, running free: not live, so
// the runner processes and the recorder records every frame.
core::Configuration simulatorRun() {
  auto configuration = ui::consoleDefaultConfiguration();
  if (!configuration) qFatal("defaults: %s", configuration.error().c_str());
  configuration->source = "simulator";
  configuration->parameters["simulator"] =
      QJsonObject{{"scenario", "docking"}, {"frames", kFrames}, {"real_time", false}, {"loop", false}, {"seed", 5}};
  return configuration.value();
}

}  // namespace

class TestRecordingReplay : public QObject {
  Q_OBJECT

 private:
  std::shared_ptr<core::PluginRegistry> registry_;
  QTemporaryDir scratch_;
  QString recorded_;  // the simulator run, recorded once for the tests that replay it

 private Q_SLOTS:
  void initTestCase() {
    registry_ = ui::makeDefaultRegistry();
    QVERIFY(ui::ReplayController::replaySource(*registry_) != nullptr);
    QVERIFY(scratch_.isValid());
  }

  // A simulator run recorded through the controller; replayed through the console's path
  // and recorded again, the new results.csv is the recorded one.
  void recordedAndReplayedGiveTheSameResults() {
    ui::MainWindow window(registry_);
    window.resize(1400, 900);
    window.show();
    auto session = ui::PipelineSession::create(registry_, simulatorRun());
    QVERIFY2(session, session.isOk() ? "" : session.error().c_str());
    // A live edit before the first frame: the saved configuration must hold it.
    session.value()->runner().setParameter("threshold", "bright_min_area_px", 12.0);
    session.value()->runner().setPaused(true);  // nothing is grabbed before the recorder is on
    QVERIFY(window.runSession(std::move(session).value()));
    core::PipelineRunner& runner = window.session()->runner();
    QSignalSpy finished(&runner, &core::PipelineRunner::sourceFinished);

    ui::RecordingController* recorder = window.recordingController();
    QSignalSpy stopped(recorder, &ui::RecordingController::stopped);
    recorded_ = scratch_.filePath("simulated");
    QVERIFY(recorder->start(*window.session(), recorded_));
    QVERIFY(recorder->isRecording());
    QVERIFY(!recorder->start(*window.session(), scratch_.filePath("other")));  // one at a time
    runner.setPaused(false);
    QVERIFY(tests::waitForEnd(runner, finished, kFrames));
    QVERIFY(recorder->stop());
    QCOMPARE(stopped.count(), 1);
    QCOMPARE(stopped.first().first().toString(), recorded_);
    QCOMPARE(recorder->directory(), recorded_);  // for files saved beside the recording
    QCOMPARE(recorder->stats().frames_written, std::uint64_t{kFrames});
    QCOMPARE(recorder->stats().frames_overflowed, std::uint64_t{0});

    QFile saved(QDir(recorded_).filePath("configuration.json"));
    QVERIFY(saved.open(QIODevice::ReadOnly));
    const QJsonObject configuration = QJsonDocument::fromJson(saved.readAll()).object();
    QCOMPARE(configuration.value("parameters").toObject().value("threshold").toObject().value("bright_min_area_px").toDouble(),
             12.0);
    QVERIFY2(!configuration.contains("source"), "a replay supplies the source");

    // Replay as fast as possible (every frame processed), recorded again from its first frame.
    ui::ReplayController* replay = window.replayController();
    const auto comparison = tests::replayAndCompare(window, recorded_, scratch_.filePath("replayed"));
    QVERIFY2(comparison, comparison.isOk() ? "" : comparison.error().c_str());
    QVERIFY(replay->isActive());
    QCOMPARE(replay->frameCount(), kFrames);
    QVERIFY(replay->recorded() && replay->recorded()->size() == std::size_t{kFrames});
    QCOMPARE(comparison->frames_common, std::size_t{kFrames});
    QVERIFY2(comparison->identical(), qPrintable(tests::describeDifference(comparison.value())));

    // The readout compared every frame: the states agree, the poses differ only by the
    // recording's rounding of them (4 decimals).
    const auto difference = replay->difference();
    QCOMPARE(difference.run.frames_compared, std::uint64_t{kFrames});
    QCOMPARE(difference.run.state_disagreements, std::uint64_t{0});
    QVERIFY(difference.run.frames_with_both_poses > 0);
    QVERIFY2(difference.run.max_position_m < 1e-3, qPrintable(QString::number(difference.run.max_position_m)));
    window.replayPanel()->refresh();
    QVERIFY2(window.replayPanel()->differenceLabel()->text().contains(QStringLiteral("%1 frames compared").arg(kFrames)),
             qPrintable(window.replayPanel()->differenceLabel()->text()));
    // The pose plots show the recorded series beside the new estimate.
    QTRY_VERIFY_WITH_TIMEOUT(window.posePlotPanel()->pointCount(0, ui::PosePlotPanel::Series::Recorded) > 0, 10000);
    QVERIFY(window.posePlotPanel()->pointCount(0, ui::PosePlotPanel::Series::Estimate) > 0);
  }

  // A paused replay that seeks shows the frame it landed on, and a step the one after it.
  void seekLandsOnTheFrame() {
    QVERIFY2(!recorded_.isEmpty(), "needs the recording of the test before");
    ui::MainWindow window(registry_);
    window.show();
    ui::ReplayController* replay = window.replayController();
    auto base = ui::consoleDefaultConfiguration();
    QVERIFY(base);
    QVERIFY(replay->open(recorded_, base.value(), true));
    QVERIFY(replay->isPaused());
    QVERIFY(!replay->seek(kFrames));  // past the end: refused, the replay goes on
    QVERIFY(!replay->seek(-1));
    constexpr int kTarget = 40;
    QVERIFY(replay->seek(kTarget));
    QVERIFY(replay->isPaused());
    core::PipelineRunner& runner = window.session()->runner();
    QTRY_VERIFY_WITH_TIMEOUT(runner.counters().frames_processed == 1, 30000);
    QCOMPARE(runner.latestResult()->sequence, replay->frameNumberAt(kTarget));
    QTRY_COMPARE_WITH_TIMEOUT(replay->currentIndex(), kTarget, 10000);
    QTest::qWait(200);
    QCOMPARE(runner.counters().frames_processed, std::uint64_t{1});  // paused: nothing more
    replay->stepFrame();
    QTRY_VERIFY_WITH_TIMEOUT(runner.counters().frames_processed == 2, 30000);
    QCOMPARE(runner.latestResult()->sequence, replay->frameNumberAt(kTarget + 1));
    QTRY_COMPARE_WITH_TIMEOUT(replay->currentIndex(), kTarget + 1, 10000);

    // Speed is the source's parameter, changed live; 0 plays as fast as possible.
    replay->setSpeed(4.0);
    replay->stepFrame();
    QTRY_COMPARE_WITH_TIMEOUT(runner.valuesOf(registry_ && ui::ReplayController::replaySource(*registry_)
                                                  ? ui::ReplayController::replaySource(*registry_)->id
                                                  : std::string())
                                  .getDouble("speed", 0.0),
                              4.0, 30000);
    // Re-process starts again at the first frame.
    QVERIFY(replay->reprocess());
    core::PipelineRunner& again = window.session()->runner();
    QTRY_VERIFY_WITH_TIMEOUT(again.latestResult() != nullptr, 30000);
    QCOMPARE(again.latestResult()->sequence, replay->frameNumberAt(0));
    QCOMPARE(replay->speed(), 4.0);
  }

  // A live source faster than the disk: with a queue of one frame and the slowest PNG level,
  // the recorder refuses frames, counts them and signals it; the panel shows the count in red.
  void overflowIsCountedAndSignalled() {
    auto pipeline = tests::fakeCameraPipeline(*registry_, std::make_shared<tests::FakeCamera::Log>(),
                                              {cv::Point(80, 120), cv::Point(240, 120)}, 2000.0);
    QVERIFY2(pipeline, pipeline.isOk() ? "" : pipeline.error().c_str());
    ui::MainWindow window(registry_);
    window.show();
    core::Configuration configuration;
    configuration.source = "fake";
    QVERIFY(window.runSession(ui::PipelineSession::fromPipeline(std::move(pipeline).value(), configuration, registry_)));
    ui::RecordingController* recorder = window.recordingController();
    QSignalSpy overflowed(recorder, &ui::RecordingController::overflowed);
    core::RecordingOptions options;
    options.queue_frames = 1;
    options.png_compression = 9;
    QVERIFY(recorder->start(*window.session(), scratch_.filePath("overflow"), options));
    QTRY_VERIFY_WITH_TIMEOUT(overflowed.count() > 0, 60000);
    QVERIFY(overflowed.last().first().toULongLong() > 0);
    QTRY_VERIFY_WITH_TIMEOUT(window.recordingPanel()->overflowLabel()->text().toULongLong() > 0, 10000);
    QVERIFY(window.recordingPanel()->overflowLabel()->styleSheet().contains("#d03030"));
    window.stopSession();  // the recording ends with its session
    QVERIFY(!recorder->isRecording());
    const core::RecordingStats stats = recorder->stats();
    QVERIFY(stats.frames_overflowed > 0);
    QCOMPARE(stats.queue_high_water, std::size_t{1});
    // recording.json says how many were refused.
    QFile manifest(QDir(scratch_.filePath("overflow")).filePath("recording.json"));
    QVERIFY(manifest.open(QIODevice::ReadOnly));
    QVERIFY(manifest.readAll().contains("refused_queue_full"));
  }

  void refusesADirectoryInUse() {
    ui::MainWindow window(registry_);
    QVERIFY2(!recorded_.isEmpty(), "needs the recording of the first test");
    auto session = ui::PipelineSession::create(registry_, simulatorRun());
    QVERIFY(session);
    ui::RecordingController recorder;
    const core::Status refused = recorder.start(*session.value(), recorded_);
    QVERIFY(!refused);
    QVERIFY(!recorder.isRecording());
    QVERIFY(ui::RecordingController::timestampedDirectory("/r", QDateTime(QDate(2026, 12, 17), QTime(5, 4, 3)))
                .endsWith("/r/recording-20261217-050403"));
  }
};

QTEST_MAIN(TestRecordingReplay)
#include "tst_recording_replay.moc"
