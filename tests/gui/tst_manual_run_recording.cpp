// A manual docking run in the console, recorded: the operator's keys move the simulated UUV
// while the recorder writes every frame; the recording holds the session's event log and, at
// End run, the run summary; replayed and recorded again it gives the same results. A recorder
// the disk cannot keep up with raises the overflow alarm in the tracker panel and the status
// bar and goes into the event log.
#include <QtTest>

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTemporaryDir>

#include "docksight/ui/panels/manual_docking_panel.hpp"
#include "docksight/ui/panels/tracker_panel.hpp"
#include "docksight/ui/session/event_log.hpp"
#include "docksight/ui/session/recording_controller.hpp"
#include "docksight/ui/session/replay_controller.hpp"
#include "docksight/ui/shell/console_options.hpp"
#include "docksight/ui/shell/health_bar.hpp"
#include "docksight/ui/shell/main_window.hpp"
#include "fake_camera.hpp"
#include "replay_check.hpp"

using namespace docksight;

namespace {

constexpr int kFrames = 120;
constexpr double kStartRange_m = 7.0;

// The console's pipeline on the manual scenario running free (not live): the runner processes
// and the recorder records every frame, whenever the keys come.
core::Configuration manualRun() {
  auto configuration = ui::consoleDefaultConfiguration();
  if (!configuration) qFatal("defaults: %s", configuration.error().c_str());
  configuration->source = "simulator";
  configuration->parameters["simulator"] = QJsonObject{{"scenario", "manual"},   {"frames", kFrames},
                                                       {"real_time", false},     {"loop", false},
                                                       {"seed", 7},              {"start_range_m", kStartRange_m}};
  return configuration.value();
}

bool logHas(const ui::EventLog& log, ui::EventOrigin origin, ui::EventSeverity severity, const QString& words) {
  for (const auto& entry : log.entries())
    if (entry.origin == origin && entry.severity == severity && QString::fromStdString(entry.text).contains(words))
      return true;
  return false;
}

}  // namespace

class TestManualRunRecording : public QObject {
  Q_OBJECT

 private:
  std::shared_ptr<core::PluginRegistry> registry_;
  QTemporaryDir scratch_;

 private Q_SLOTS:
  void initTestCase() {
    registry_ = ui::makeDefaultRegistry();
    QVERIFY(scratch_.isValid());
  }

  void manualRunRecordedAndReplayedGivesTheSameResults() {
    ui::MainWindow window(registry_);
    window.resize(1400, 900);
    window.show();
    auto session = ui::PipelineSession::create(registry_, manualRun());
    QVERIFY2(session, session.isOk() ? "" : session.error().c_str());
    session.value()->runner().setPaused(true);  // nothing is grabbed before the recorder is on
    QVERIFY(window.runSession(std::move(session).value()));
    ui::ManualDockingPanel* panel = window.manualDockingPanel();
    QVERIFY2(panel->runActive(), "a session on the manual scenario is a manual run");
    core::PipelineRunner& runner = window.session()->runner();
    QSignalSpy finished(&runner, &core::PipelineRunner::sourceFinished);

    ui::RecordingController* recorder = window.recordingController();
    const QString recorded = scratch_.filePath("manual");
    QVERIFY(recorder->start(*window.session(), recorded));
    // Surge towards the camera from the first frame, then sway once a third of the run is in.
    panel->setFocus();
    for (int press = 0; press < 5; ++press) QTest::keyClick(panel, Qt::Key_W);
    runner.setPaused(false);
    QVERIFY(QTest::qWaitFor([&] { return runner.counters().frames_processed >= kFrames / 3; }, 120000));
    for (int press = 0; press < 3; ++press) QTest::keyClick(panel, Qt::Key_D);
    QVERIFY(tests::waitForEnd(runner, finished, kFrames));
    QVERIFY(recorder->stop());
    QCOMPARE(recorder->stats().frames_written, std::uint64_t{kFrames});

    // The keys flew the UUV: the last frame's truth is nearer and to starboard of the start.
    const auto last = runner.latestResult();
    QVERIFY(last && last->frame && last->frame->truth);
    const Eigen::Vector3d end_m = last->frame->truth->pose.position_m;
    QVERIFY2(end_m.x() < kStartRange_m - 0.2, qPrintable(QString::number(end_m.x())));
    QVERIFY2(std::abs(end_m.y()) > 0.01, qPrintable(QString::number(end_m.y())));

    // Beside the recording: the session's event log, and at End run the summary.
    QVERIFY(QFile::exists(QDir(recorded).filePath("events.csv")));
    auto events = ui::EventLog::readCsv(QDir(recorded).filePath("events.csv").toStdString());
    QVERIFY2(events, events.isOk() ? "" : events.error().c_str());
    QVERIFY(!events->empty());
    const QJsonObject summary = panel->endRun();
    QVERIFY(!summary.isEmpty());
    QFile saved(QDir(recorded).filePath(QLatin1String(core::kRunSummaryFileName)));
    QVERIFY2(saved.open(QIODevice::ReadOnly), qPrintable(saved.fileName()));
    const QJsonObject summary_file = QJsonDocument::fromJson(saved.readAll()).object();
    QCOMPARE(summary_file, summary);

    // Replayed as fast as possible and recorded again: the same results.
    const auto comparison = tests::replayAndCompare(window, recorded, scratch_.filePath("replayed"));
    QVERIFY2(comparison, comparison.isOk() ? "" : comparison.error().c_str());
    QCOMPARE(comparison->frames_common, std::size_t{kFrames});
    QVERIFY2(comparison->identical(), qPrintable(tests::describeDifference(comparison.value())));
  }

  // A live camera faster than the disk, a one-frame queue: the refused frames raise the
  // recorder-overflow alarm and go into the event log, and the log is saved with the recording.
  void recorderOverflowShowsInThePanelAndTheEventLog() {
    auto pipeline = tests::fakeCameraPipeline(*registry_, std::make_shared<tests::FakeCamera::Log>(),
                                              {cv::Point(80, 120), cv::Point(240, 120)}, 2000.0);
    QVERIFY2(pipeline, pipeline.isOk() ? "" : pipeline.error().c_str());
    ui::MainWindow window(registry_);
    window.show();
    core::Configuration configuration;
    configuration.source = "fake";
    QVERIFY(window.runSession(ui::PipelineSession::fromPipeline(std::move(pipeline).value(), configuration, registry_)));
    ui::RecordingController* recorder = window.recordingController();
    core::RecordingOptions options;
    options.queue_frames = 1;
    options.png_compression = 9;
    const QString directory = scratch_.filePath("overflow");
    QVERIFY(recorder->start(*window.session(), directory, options));
    QTRY_VERIFY_WITH_TIMEOUT(window.alarms().isActive(ui::AlarmKind::RecorderOverflow), 60000);
    const QString cue = QString::fromStdString(ui::toString(ui::AlarmKind::RecorderOverflow));
    QTRY_VERIFY_WITH_TIMEOUT(window.trackerPanel()->alarmText().contains(cue), 5000);
    QVERIFY(window.trackerPanel()->alarmShown());
    QTRY_VERIFY_WITH_TIMEOUT(window.healthBar()->alarmText().contains(cue), 5000);
    QVERIFY(logHas(*window.eventLog(), ui::EventOrigin::Recorder, ui::EventSeverity::Alarm, QString()));
    QVERIFY(logHas(*window.eventLog(), ui::EventOrigin::Recorder, ui::EventSeverity::Info, QStringLiteral("recording to")));
    window.stopSession();  // the recording ends with its session
    QVERIFY(!recorder->isRecording());
    auto saved = ui::EventLog::readCsv(QDir(directory).filePath("events.csv").toStdString());
    QVERIFY2(saved, saved.isOk() ? "" : saved.error().c_str());
    const bool overflow_saved = std::any_of(saved->begin(), saved->end(), [](const ui::EventEntry& entry) {
      return entry.origin == ui::EventOrigin::Recorder && entry.severity == ui::EventSeverity::Alarm;
    });
    QVERIFY2(overflow_saved, "the overflow is in the events.csv saved with the recording");
  }
};

QTEST_MAIN(TestManualRunRecording)
#include "tst_manual_run_recording.moc"
