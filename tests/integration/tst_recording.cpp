// Recordings as a user makes and replays them with docksight-cli: a closed-loop simulator run
// recorded and processed again gives the same results frame for frame; a recording whose
// writer is SIGKILLed mid-run opens and processes; damaged recordings fail with the file and
// frame named, never a crash.
#include <QtTest>

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <csignal>

#include <sys/types.h>

#include "docksight/io/csv.hpp"
#include "docksight/io/sequence.hpp"

#include "cli_run.hpp"

namespace {

using docksight::fixtures::runCli;
using Run = docksight::fixtures::CliRun;

std::size_t csvRows(const QString& path) {
  auto table = docksight::core::readCsv(path.toStdString());
  return table ? table->rows.size() : 0;
}

bool copyDirectory(const QString& from, const QString& to) {
  QDir source(from);
  if (!QDir().mkpath(to)) return false;
  for (const QFileInfo& entry : source.entryInfoList(QDir::Files | QDir::Dirs | QDir::NoDotAndDotDot | QDir::Hidden)) {
    const QString target = to + "/" + entry.fileName();
    if (entry.isDir() ? !copyDirectory(entry.filePath(), target) : !QFile::copy(entry.filePath(), target)) return false;
  }
  return true;
}

bool truncateFile(const QString& path, qint64 keep_bytes) {
  QFile file(path);
  return file.open(QIODevice::ReadWrite) && file.resize(keep_bytes);
}

}  // namespace

class TestRecording final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase();
  void replayGivesTheSameResults();
  void killedRecordingOpensAndProcesses();
  void damagedRecordingsNameTheFileAndFrame_data();
  void damagedRecordingsNameTheFileAndFrame();
  void recordRefusesBadOptions_data();
  void recordRefusesBadOptions();

 private:
  QTemporaryDir work_;
  QString recording_;  // a complete closed-loop recording, made once
};

void TestRecording::initTestCase() {
  QVERIFY(work_.isValid());
  recording_ = work_.filePath("docking");
  const Run run = runCli({"record", "--source", "simulator", "--scenario", "docking", "--seed", "4", "--frames", "140",
                          "--out", recording_});
  QVERIFY2(run.exit_code == 0, run.err.constData());
  QVERIFY2(run.out.contains("140 frames"), run.out.constData());
  QVERIFY(run.out.contains("refused (queue full) 0"));
}

// The simulator ran closed loop (its exposure followed the tracker's commands); played back,
// the recorded frames carry those exposures and the tracker sees what it saw live.
void TestRecording::replayGivesTheSameResults() {
  QCOMPARE(csvRows(recording_ + "/frames.csv"), std::size_t{140});
  QCOMPARE(csvRows(recording_ + "/results.csv"), std::size_t{140});
  QFile manifest_file(recording_ + "/recording.json");
  QVERIFY(manifest_file.open(QIODevice::ReadOnly));
  const QJsonObject manifest = QJsonDocument::fromJson(manifest_file.readAll()).object();
  QCOMPARE(manifest.value("status").toString(), QString("complete"));
  QCOMPARE(manifest.value("source").toString(), QString("simulator"));
  QVERIFY(manifest.value("source_capabilities").toObject().value("exposure_control").toBool());
  QVERIFY(!manifest.value("plugins").toArray().isEmpty());

  const QString replayed = work_.filePath("replayed.csv");
  // The recording's own configuration.json re-processes it with the settings that made it.
  const Run process = runCli({"process", "--input", recording_, "--config", recording_ + "/configuration.json",
                              "--out", replayed});
  QVERIFY2(process.exit_code == 0, process.err.constData());
  const Run compare = runCli({"compare", recording_ + "/results.csv", replayed});
  QVERIFY2(compare.exit_code == 0, compare.out.constData());
  QVERIFY(compare.out.contains("state disagreements: 0"));
  QVERIFY(compare.out.contains("identical"));
  // Some poses were solved, so "identical" compared poses and not only empty rows.
  QVERIFY2(!compare.out.contains("pose: both valid 0"), compare.out.constData());

  // With other settings the replay differs, and compare says how.
  const QString other = work_.filePath("other.csv");
  const QString config = work_.filePath("other-acquisition.json");
  QFile config_file(config);
  QVERIFY(config_file.open(QIODevice::WriteOnly));
  config_file.write(R"({"parameters": {"tracker": {"persistence_s": 1.0, "model_fit_min_leds": 0}}})");
  config_file.close();
  const Run changed = runCli({"process", "--input", recording_, "--out", other, "--config", config});
  QVERIFY2(changed.exit_code == 0, changed.err.constData());
  const Run differs = runCli({"compare", recording_ + "/results.csv", other});
  QCOMPARE(differs.exit_code, 1);
  QVERIFY2(differs.out.contains("different"), differs.out.constData());
}

void TestRecording::killedRecordingOpensAndProcesses() {
  const QString directory = work_.filePath("killed");
  QProcess recorder;
  recorder.start(DOCKSIGHT_BINARY_DIR "/bin/docksight-cli",
                 {"record", "--source", "simulator", "--scenario", "docking", "--seed", "5", "--out", directory});
  QVERIFY(recorder.waitForStarted());
  const qint64 pid = recorder.processId();
  QVERIFY(pid > 0);
  // Mid-run: once some frames are on disk, well before the 250-frame scenario ends.
  QTRY_VERIFY_WITH_TIMEOUT(csvRows(directory + "/frames.csv") >= 40, 120000);
  QCOMPARE(::kill(static_cast<pid_t>(pid), SIGKILL), 0);
  QVERIFY(recorder.waitForFinished(30000));
  QCOMPARE(recorder.exitStatus(), QProcess::CrashExit);

  auto reader = docksight::core::SequenceReader::open(directory.toStdString());
  QVERIFY2(reader, reader.isOk() ? "" : reader.error().c_str());
  const std::size_t frames = reader.value()->frameCount();
  QVERIFY(frames >= 40 && frames < 250);
  for (std::size_t i = 0; i < frames; ++i) {
    auto frame = reader.value()->read(i);
    QVERIFY2(frame, frame.isOk() ? "" : frame.error().c_str());
  }
  // results.csv is at most one row behind frames.csv (the kill may fall between the two).
  const std::size_t results = csvRows(directory + "/results.csv");
  QVERIFY2(results + 1 >= frames && results <= frames, qPrintable(QString("%1 results, %2 frames").arg(results).arg(frames)));
  const Run process = runCli({"process", "--input", directory, "--out", work_.filePath("killed.csv")});
  QVERIFY2(process.exit_code == 0, process.err.constData());
  QCOMPARE(csvRows(work_.filePath("killed.csv")), frames);
}

void TestRecording::damagedRecordingsNameTheFileAndFrame_data() {
  QTest::addColumn<QString>("damage");
  QTest::addColumn<QString>("message");
  QTest::newRow("a frame cut short") << "truncate-frame" << "frames/000050.png";
  QTest::newRow("a frame overwritten with junk") << "junk-frame" << "frames/000050.png";
  QTest::newRow("a frame missing") << "remove-frame" << "frames/000050.png";
  QTest::newRow("frames.csv cut mid-row") << "truncate-frames-csv" << "frames.csv: row 140";
  QTest::newRow("recording.json not JSON") << "junk-manifest" << "recording.json";
  QTest::newRow("camera.json missing") << "remove-camera" << "camera.json";
}

void TestRecording::damagedRecordingsNameTheFileAndFrame() {
  QFETCH(QString, damage);
  QFETCH(QString, message);
  const QString copy = work_.filePath("damaged-" + damage);
  QVERIFY(copyDirectory(recording_, copy));
  const QString frame = copy + "/frames/000050.png";
  if (damage == "truncate-frame") {
    QVERIFY(truncateFile(frame, QFileInfo(frame).size() / 2));
  } else if (damage == "junk-frame") {
    QFile file(frame);
    QVERIFY(file.open(QIODevice::ReadWrite));
    file.seek(40);
    file.write(QByteArray(2000, '\x5a'));
  } else if (damage == "remove-frame") {
    QVERIFY(QFile::remove(frame));
  } else if (damage == "truncate-frames-csv") {
    const QString csv = copy + "/frames.csv";
    QVERIFY(truncateFile(csv, QFileInfo(csv).size() - 7));
  } else if (damage == "junk-manifest") {
    QFile file(copy + "/recording.json");
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write("{\"format\": \"docksight-rec");
  } else if (damage == "remove-camera") {
    QVERIFY(QFile::remove(copy + "/camera.json"));
  }
  const Run run = runCli({"process", "--input", copy, "--out", work_.filePath(damage + ".csv")});
  QVERIFY2(run.exit_code == 1 || run.exit_code == 2, qPrintable(QString("exit %1: %2").arg(run.exit_code).arg(run.err)));
  QVERIFY2(run.err.contains(message.toUtf8()), run.err.constData());
  QVERIFY(!QFile::exists(work_.filePath(damage + ".csv")));  // a failed run leaves no results
}

void TestRecording::recordRefusesBadOptions_data() {
  QTest::addColumn<QStringList>("arguments");
  QTest::addColumn<QString>("message");
  QTest::newRow("no --out") << QStringList{"--source", "simulator"} << "--out DIR is required";
  QTest::newRow("frames and seconds") << QStringList{"--source", "simulator", "--frames", "3", "--seconds", "1", "--out", "@/x"}
                                      << "not both";
  QTest::newRow("bad seconds") << QStringList{"--source", "simulator", "--seconds", "-1", "--out", "@/x"} << "--seconds";
  QTest::newRow("bad compression") << QStringList{"--source", "simulator", "--png-compression", "12", "--out", "@/x"}
                                   << "--png-compression";
  QTest::newRow("into a non-empty directory") << QStringList{"--source", "simulator", "--frames", "2", "--out", "@docking"}
                                              << "is not empty";
}

void TestRecording::recordRefusesBadOptions() {
  QFETCH(QStringList, arguments);
  QFETCH(QString, message);
  for (QString& argument : arguments) {
    argument.replace("@docking", recording_);
    argument.replace("@", work_.path());
  }
  const Run run = runCli(QStringList{"record"} + arguments);
  QVERIFY2(run.exit_code == 1 || run.exit_code == 2, run.err.constData());
  QVERIFY2(run.err.contains(message.toUtf8()), run.err.constData());
  QCOMPARE(csvRows(recording_ + "/frames.csv"), std::size_t{140});  // the earlier recording is untouched
}

QTEST_GUILESS_MAIN(TestRecording)
#include "tst_recording.moc"
