// EventLog: how pipeline event texts are classified, the entries a result, a source failure and
// a recorder overflow make, and events.csv written and read back unchanged.
#include <QtTest>

#include <QTemporaryDir>

#include "docksight/ui/session/event_log.hpp"

using namespace docksight;

Q_DECLARE_METATYPE(docksight::ui::EventSeverity)
Q_DECLARE_METATYPE(docksight::ui::EventOrigin)

class TestEventLog : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  // Texts as the tracker (core/src/tracking/tracker.cpp), the pipeline
  // (core/src/pipeline/pipeline.cpp) and the source health (core/src/source_health.cpp) word them.
  void pipelineEventsAreClassified_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<ui::EventSeverity>("severity");
    QTest::addColumn<ui::EventOrigin>("origin");
    QTest::newRow("lost") << "Tracking -> Lost: no LED for 1.0 s" << ui::EventSeverity::Alarm << ui::EventOrigin::Tracker;
    QTest::newRow("acquiring") << "Initializing -> Acquiring: 3 tracks" << ui::EventSeverity::Info
                               << ui::EventOrigin::Tracker;
    QTest::newRow("tracking") << "Acquiring -> Tracking: pose from 5 LEDs" << ui::EventSeverity::Info
                              << ui::EventOrigin::Tracker;
    QTest::newRow("disconnected") << "source 'aravis' disconnected: no answer" << ui::EventSeverity::Alarm
                                  << ui::EventOrigin::Source;
    QTest::newRow("reconnected") << "source 'aravis' reconnected (reconnection 1)" << ui::EventSeverity::Info
                                 << ui::EventOrigin::Source;
    QTest::newRow("no frame") << "no frame after frame 41: camera timeout" << ui::EventSeverity::Warning
                              << ui::EventOrigin::Source;
    QTest::newRow("frame skipped") << "frame 12 skipped: 640 x 480, not the camera model's 696 x 520"
                                   << ui::EventSeverity::Warning << ui::EventOrigin::Source;
    QTest::newRow("output failed") << "frame 9: output failed: udp: unreachable" << ui::EventSeverity::Warning
                                   << ui::EventOrigin::Pipeline;
    QTest::newRow("track confirmed") << "track 4 confirmed: persisted 5 frames" << ui::EventSeverity::Info
                                     << ui::EventOrigin::Tracker;
    QTest::newRow("time backwards") << "frame time went backwards (2.000 s -> 1.500 s): tracker reset"
                                    << ui::EventSeverity::Warning << ui::EventOrigin::Tracker;
    QTest::newRow("schedule") << "schedule: tracker overrides not applied: bad value" << ui::EventSeverity::Warning
                              << ui::EventOrigin::Tracker;
  }
  void pipelineEventsAreClassified() {
    QFETCH(QString, text);
    QFETCH(ui::EventSeverity, severity);
    QFETCH(ui::EventOrigin, origin);
    const ui::EventClass kind = ui::classifyPipelineEvent(text.toStdString());
    QCOMPARE(ui::toString(kind.severity), ui::toString(severity));
    QCOMPARE(ui::toString(kind.origin), ui::toString(origin));
  }

  void aResultsEventsAndAmbiguityAreLogged() {
    ui::EventLog log;
    QSignalSpy added(&log, &ui::EventLog::entryAdded);
    core::FrameResult result;
    result.sequence = 17;
    result.timestamp_ns = 2'500'000'000;
    result.events = {"Tracking -> Lost: no LED for 1.0 s"};
    result.identities.resize(3);
    result.identities[1].ambiguous = true;
    log.addResult(result);
    QCOMPARE(added.count(), 2);
    QCOMPARE(log.entries().size(), std::size_t{2});
    const ui::EventEntry& lost = log.entries()[0];
    QCOMPARE(ui::toString(lost.severity), ui::toString(ui::EventSeverity::Alarm));
    QCOMPARE(*lost.sequence, std::uint64_t{17});
    QCOMPARE(*lost.frame_time_s, 2.5);
    QVERIFY(lost.wall_time.isValid());
    const ui::EventEntry& ambiguous = log.entries()[1];
    QCOMPARE(ui::toString(ambiguous.origin), ui::toString(ui::EventOrigin::Identifier));
    QCOMPARE(ui::toString(ambiguous.severity), ui::toString(ui::EventSeverity::Alarm));
    QVERIFY(QString::fromStdString(ambiguous.text).startsWith(QStringLiteral("identification ambiguous: 1 of 3")));
    // Still ambiguous: no new entry; resolved: one info entry.
    result.events.clear();
    log.addResult(result);
    QCOMPARE(log.entries().size(), std::size_t{2});
    result.identities[1].ambiguous = false;
    log.addResult(result);
    QCOMPARE(log.entries().size(), std::size_t{3});
    QCOMPARE(ui::toString(log.entries()[2].severity), ui::toString(ui::EventSeverity::Info));
    QCOMPARE(log.entries()[2].text, std::string("identification no longer ambiguous"));
  }

  void sourceFailuresCommandsAndTheRecorderAreLogged_data() {
    QTest::addColumn<int>("which");
    QTest::addColumn<QString>("text");
    QTest::addColumn<ui::EventSeverity>("severity");
    QTest::addColumn<ui::EventOrigin>("origin");
    QTest::newRow("disconnected") << 0 << "aravis: the camera does not answer" << ui::EventSeverity::Alarm
                                  << ui::EventOrigin::Source;
    QTest::newRow("timeout") << 0 << "fake camera: no frame in time" << ui::EventSeverity::Warning
                             << ui::EventOrigin::Source;
    QTest::newRow("command") << 1 << "threshold.erode_px: 99 is above the maximum 15" << ui::EventSeverity::Warning
                             << ui::EventOrigin::Command;
    QTest::newRow("recorder") << 2 << "" << ui::EventSeverity::Alarm << ui::EventOrigin::Recorder;
  }
  void sourceFailuresCommandsAndTheRecorderAreLogged() {
    QFETCH(int, which);
    QFETCH(QString, text);
    QFETCH(ui::EventSeverity, severity);
    QFETCH(ui::EventOrigin, origin);
    ui::EventLog log;
    if (which == 0) log.addSourceFailure(text.toStdString());
    if (which == 1) log.addCommandFailure(text.toStdString());
    if (which == 2) log.addRecorderOverflow(12);
    QCOMPARE(log.entries().size(), std::size_t{1});
    QCOMPARE(ui::toString(log.entries()[0].severity), ui::toString(severity));
    QCOMPARE(ui::toString(log.entries()[0].origin), ui::toString(origin));
    QVERIFY(!log.entries()[0].frame_time_s);
    if (which == 2) QCOMPARE(log.entries()[0].text, std::string("recorder overflow: 12 frames not written"));
    else QVERIFY(QString::fromStdString(log.entries()[0].text).contains(text));
  }

  void csvRoundTrip() {
    ui::EventLog log;
    const QDateTime at = QDateTime(QDate(2026, 12, 17), QTime(5, 30, 1, 250), Qt::UTC);
    log.add(ui::EventEntry{at, 12.48, 312, ui::EventSeverity::Alarm, ui::EventOrigin::Tracker,
                           "Tracking -> Lost: no LED, for \"1.0 s\""});
    log.add(ui::EventEntry{at.addMSecs(40), std::nullopt, std::nullopt, ui::EventSeverity::Warning,
                           ui::EventOrigin::Source, "source: a, b\nand a second line"});
    log.add(ui::EventEntry{at.addSecs(2), 0.0, 0, ui::EventSeverity::Info, ui::EventOrigin::Recorder, ""});
    log.addRecorderOverflow(3);
    QTemporaryDir directory;
    const std::string path = directory.filePath(QStringLiteral("events.csv")).toStdString();
    QVERIFY(log.writeCsv(path));
    QFile file(QString::fromStdString(path));
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray text = file.readAll();
    QVERIFY(text.startsWith("wall_time,frame_time_s,sequence,severity,source,text\n"));
    QVERIFY(text.contains("2026-12-17T05:30:01.250Z,12.480000,312,alarm,tracker,"));
    const auto read = ui::EventLog::readCsv(path);
    QVERIFY2(read.isOk(), read.isOk() ? "" : read.error().c_str());
    QCOMPARE(read.value().size(), log.entries().size());
    for (std::size_t i = 0; i < read.value().size(); ++i) {
      const auto& a = read.value()[i];
      const auto& b = log.entries()[i];
      QCOMPARE(a.wall_time.toMSecsSinceEpoch(), b.wall_time.toMSecsSinceEpoch());
      QCOMPARE(a.frame_time_s, b.frame_time_s);
      QCOMPARE(a.sequence, b.sequence);
      QCOMPARE(ui::toString(a.severity), ui::toString(b.severity));
      QCOMPARE(ui::toString(a.origin), ui::toString(b.origin));
      QCOMPARE(a.text, b.text);
    }
  }

  void badCsvIsRefusedWithTheRecord_data() {
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QString>("message");
    QTest::newRow("no header") << QByteArray("a,b\n") << "first line";
    QTest::newRow("bad severity") << QByteArray("wall_time,frame_time_s,sequence,severity,source,text\n"
                                                "2026-12-17T05:30:01.250Z,,,fatal,tracker,x\n")
                                  << "record 2: severity 'fatal'";
    QTest::newRow("open quote") << QByteArray("wall_time,frame_time_s,sequence,severity,source,text\n"
                                              "2026-12-17T05:30:01.250Z,,,info,tracker,\"x\n")
                                << "not closed";
    QTest::newRow("too few fields") << QByteArray("wall_time,frame_time_s,sequence,severity,source,text\n"
                                                  "2026-12-17T05:30:01.250Z,,info,tracker,x\n")
                                    << "5 fields";
  }
  void badCsvIsRefusedWithTheRecord() {
    QFETCH(QByteArray, content);
    QFETCH(QString, message);
    QTemporaryDir directory;
    const QString path = directory.filePath(QStringLiteral("events.csv"));
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(content);
    file.close();
    const auto read = ui::EventLog::readCsv(path.toStdString());
    QVERIFY(!read.isOk());
    QVERIFY2(QString::fromStdString(read.error()).contains(message), read.error().c_str());
    QVERIFY(QString::fromStdString(read.error()).contains(path));
  }
};

QTEST_GUILESS_MAIN(TestEventLog)
#include "tst_event_log.moc"
