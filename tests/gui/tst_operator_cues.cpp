// Operator cues in the console: a camera that stops answering (a FrameSource returning
// StatusCode::Disconnected and reporting itself disconnected, as the Aravis source does), the
// tracker going Lost, identification turning ambiguous and the recorder overflowing each raise
// an alarm in the tracker panel's banner and the status bar and an entry in the event log;
// acknowledging hides it, the condition clearing ends it.
#include <QtTest>

#include <QPushButton>

#include "docksight/ui/panels/event_log_panel.hpp"
#include "docksight/ui/panels/tracker_panel.hpp"
#include "docksight/ui/session/event_log.hpp"
#include "docksight/ui/session/result_dispatcher.hpp"
#include "docksight/ui/shell/health_bar.hpp"
#include "docksight/ui/shell/main_window.hpp"
#include "fake_camera.hpp"

using namespace docksight;

namespace {

// The fake camera's frames until the test pulls the cable; then Disconnected (promptly, at the
// frame rate) and a health that says so, until the test plugs it back in.
class UnpluggableCamera final : public core::FrameSource {
 public:
  struct Cable {
    std::atomic<bool> pulled{false};
    std::atomic<int> grabs{0};
  };

  UnpluggableCamera(std::shared_ptr<Cable> cable, std::shared_ptr<tests::FakeCamera::Log> log)
      : cable_(std::move(cable)), camera_(std::move(log), {{80, 120}, {240, 120}}, 50.0) {
    health_.reported = true;  // a camera keeps its own health
  }

  core::Status configure(const core::ParameterSet& p) override { return camera_.configure(p); }
  core::Status open() override { return camera_.open(); }
  core::Status start() override { return camera_.start(); }
  core::Status stop() override { return camera_.stop(); }
  void close() override { camera_.close(); }
  core::Result<core::FramePtr> grab() override {
    ++cable_->grabs;
    auto frame = camera_.grab();  // keeps the pace either way
    const bool pulled = cable_->pulled.load();
    if (pulled) {
      health_.connected = false;
      health_.last_error = "fake camera: the camera stopped answering";
      return core::Status::disconnected(health_.last_error);
    }
    if (!health_.connected) {
      health_.connected = true;
      ++health_.reconnects;
    }
    if (frame) ++health_.frames;
    return frame;
  }
  core::SourceHealth health() const override { return health_; }
  core::SourceCapabilities capabilities() const override { return camera_.capabilities(); }
  core::Status setExposure(double exposure_us) override { return camera_.setExposure(exposure_us); }
  double exposureUs() const override { return camera_.exposureUs(); }
  core::Status setGain(double gain_db) override { return camera_.setGain(gain_db); }
  double gainDb() const override { return camera_.gainDb(); }
  core::CameraModel cameraModel() const override { return camera_.cameraModel(); }

 private:
  std::shared_ptr<Cable> cable_;
  tests::FakeCamera camera_;
  core::SourceHealth health_;
};

core::Result<std::unique_ptr<core::Pipeline>> unpluggablePipeline(core::PluginRegistry& registry,
                                                                 std::shared_ptr<UnpluggableCamera::Cable> cable) {
  return tests::detectorPipeline(
      registry, std::make_unique<UnpluggableCamera>(std::move(cable), std::make_shared<tests::FakeCamera::Log>()));
}

bool logHas(const ui::EventLog& log, ui::EventSeverity severity, ui::EventOrigin origin, const QString& text) {
  for (const auto& entry : log.entries())
    if (entry.severity == severity && entry.origin == origin && QString::fromStdString(entry.text).contains(text))
      return true;
  return false;
}

QPushButton* acknowledgeButton(ui::MainWindow& window) {
  return window.trackerPanel()->findChild<QPushButton*>(QStringLiteral("trackerAlarmAcknowledge"));
}

}  // namespace

Q_DECLARE_METATYPE(docksight::ui::AlarmKind)

class TestOperatorCues : public QObject {
  Q_OBJECT

 private:
  std::shared_ptr<core::PluginRegistry> registry_;

 private Q_SLOTS:
  void initTestCase() { registry_ = ui::makeDefaultRegistry(); }

  void cameraDisconnectShowsInThePanelTheStatusBarAndTheLog() {
    auto cable = std::make_shared<UnpluggableCamera::Cable>();
    auto pipeline = unpluggablePipeline(*registry_, cable);
    QVERIFY2(pipeline.isOk(), pipeline.isOk() ? "" : pipeline.error().c_str());
    ui::MainWindow window(registry_);
    window.resize(1200, 800);
    window.show();
    core::Configuration configuration;
    configuration.source = "fake";
    QVERIFY(window.runSession(ui::PipelineSession::fromPipeline(std::move(pipeline).value(), configuration, registry_)));
    QSignalSpy results(window.dispatcher(), &ui::ResultDispatcher::resultReady);
    QVERIFY(results.wait(5000));
    QVERIFY(!window.alarms().isActive(ui::AlarmKind::SourceDisconnected));

    cable->pulled = true;
    const QString cue = QStringLiteral("CAMERA DISCONNECTED");
    QTRY_VERIFY_WITH_TIMEOUT(window.trackerPanel()->alarmText().contains(cue), 5000);
    QVERIFY(window.trackerPanel()->alarmShown());
    QVERIFY2(window.trackerPanel()->alarmText().contains(QStringLiteral("stopped answering")),
             qPrintable(window.trackerPanel()->alarmText()));
    QTRY_VERIFY_WITH_TIMEOUT(window.healthBar()->alarmText().contains(cue), 5000);
    ui::EventLog& log = *window.eventLog();
    QTRY_VERIFY_WITH_TIMEOUT(logHas(log, ui::EventSeverity::Alarm, ui::EventOrigin::Source,
                                    QStringLiteral("source 'fake' disconnected")),
                             5000);
    QVERIFY(logHas(log, ui::EventSeverity::Alarm, ui::EventOrigin::Source, QStringLiteral("stopped answering")));
    QVERIFY(!window.eventLogPanel()->lines().filter(QStringLiteral("disconnected")).isEmpty());

    // Acknowledged: hidden while the camera is still away.
    acknowledgeButton(window)->click();
    QVERIFY(!window.trackerPanel()->alarmText().contains(cue));
    QVERIFY(!window.healthBar()->alarmText().contains(cue));
    QVERIFY(window.alarms().isActive(ui::AlarmKind::SourceDisconnected));
    QTest::qWait(700);  // a refresh of the counters does not bring it back
    QVERIFY(!window.trackerPanel()->alarmText().contains(cue));

    // Back again: the condition clears and the log says so.
    cable->pulled = false;
    QTRY_VERIFY_WITH_TIMEOUT(!window.alarms().isActive(ui::AlarmKind::SourceDisconnected), 5000);
    QTRY_VERIFY_WITH_TIMEOUT(logHas(log, ui::EventSeverity::Info, ui::EventOrigin::Source, QStringLiteral("reconnected")),
                             5000);
    // Pulled again: shown again.
    cable->pulled = true;
    QTRY_VERIFY_WITH_TIMEOUT(window.trackerPanel()->alarmText().contains(cue), 5000);
    window.close();
  }

  // Results the dispatcher hands to the window: Lost and ambiguous identification raise their
  // alarms with the reason and clear when the state or the identities do.
  void trackerAndIdentifierConditionsAreAlarms_data() {
    QTest::addColumn<ui::AlarmKind>("kind");
    QTest::addColumn<QString>("cue");
    QTest::addColumn<QString>("reason");
    QTest::newRow("lost") << ui::AlarmKind::Lost << "LOST" << "Tracking -> Lost: no LED for 1.0 s";
    QTest::newRow("ambiguous") << ui::AlarmKind::IdentificationAmbiguous << "IDENTIFICATION AMBIGUOUS"
                               << "1 of 2 identities";
  }
  void trackerAndIdentifierConditionsAreAlarms() {
    QFETCH(ui::AlarmKind, kind);
    QFETCH(QString, cue);
    QFETCH(QString, reason);
    ui::MainWindow window(registry_);
    auto raised = std::make_shared<core::FrameResult>();
    raised->sequence = 40;
    raised->timestamp_ns = 4'000'000'000;
    raised->state = core::TrackerState::Tracking;
    if (kind == ui::AlarmKind::Lost) {
      raised->state = core::TrackerState::Lost;
      raised->events = {reason.toStdString()};
    } else {
      raised->identities.resize(2);
      raised->identities[0].ambiguous = true;
    }
    Q_EMIT window.dispatcher()->resultReady(raised);
    QVERIFY(window.alarms().isActive(kind));
    QVERIFY2(window.trackerPanel()->alarmText().contains(cue), qPrintable(window.trackerPanel()->alarmText()));
    QVERIFY(window.trackerPanel()->alarmText().contains(reason.toHtmlEscaped()));
    QVERIFY(window.healthBar()->alarmText().contains(cue));
    const ui::EventOrigin origin = kind == ui::AlarmKind::Lost ? ui::EventOrigin::Tracker : ui::EventOrigin::Identifier;
    QVERIFY(logHas(*window.eventLog(), ui::EventSeverity::Alarm, origin, QString()));
    const auto& entry = window.eventLog()->entries().back();
    QCOMPARE(*entry.sequence, std::uint64_t{40});
    QCOMPARE(*entry.frame_time_s, 4.0);

    auto cleared = std::make_shared<core::FrameResult>();
    cleared->sequence = 41;
    cleared->timestamp_ns = 4'100'000'000;
    cleared->state = core::TrackerState::Tracking;
    cleared->events = {"Lost -> Tracking: pose from 5 LEDs"};
    Q_EMIT window.dispatcher()->resultReady(cleared);
    QVERIFY(!window.alarms().isActive(kind));
    QVERIFY(!window.trackerPanel()->alarmShown());
    QVERIFY(window.healthBar()->alarmText().isEmpty());
  }

  // The recorder's entry point: an alarm until acknowledged, and an entry in the log.
  void recorderOverflowIsAnAlarmUntilAcknowledged() {
    ui::MainWindow window(registry_);
    window.reportRecorderOverflow(4);
    QVERIFY(window.trackerPanel()->alarmText().contains(QStringLiteral("RECORDER OVERFLOW: 4 frames not written")));
    QVERIFY(window.healthBar()->alarmText().contains(QStringLiteral("RECORDER OVERFLOW")));
    QVERIFY(logHas(*window.eventLog(), ui::EventSeverity::Alarm, ui::EventOrigin::Recorder,
                   QStringLiteral("recorder overflow: 4 frames not written")));
    QVERIFY(window.eventLogPanel()->lines().front().contains(QStringLiteral("recorder overflow")));
    acknowledgeButton(window)->click();
    QVERIFY(!window.trackerPanel()->alarmShown());
    QVERIFY(window.healthBar()->alarmText().isEmpty());
    QVERIFY(logHas(*window.eventLog(), ui::EventSeverity::Info, ui::EventOrigin::Command,
                   QStringLiteral("alarms acknowledged")));
    window.reportRecorderOverflow(2);
    QVERIFY(window.trackerPanel()->alarmShown());
  }
};

QTEST_MAIN(TestOperatorCues)
#include "tst_operator_cues.moc"
