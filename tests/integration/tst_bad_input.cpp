// docksight-cli given what a hostile user gives it: symbolic-link loops, implausible files,
// outputs that are inputs, a full disk, a run cut short by a damaged frame or a signal. Every
// case ends in a clear message and a non-zero exit (never a crash), and no existing output
// is destroyed.
#include <QtTest>

#include <csignal>

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>

#include "cli_run.hpp"

namespace {

using docksight::fixtures::runCli;
using Run = docksight::fixtures::CliRun;

QByteArray readAll(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

void writeAll(const QString& path, const QByteArray& bytes) {
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate)) qFatal("cannot write %s", qPrintable(path));
  file.write(bytes);
}

bool copyDirectory(const QString& from, const QString& to) {
  if (!QDir().mkpath(to)) return false;
  for (const QFileInfo& entry : QDir(from).entryInfoList(QDir::NoDotAndDotDot | QDir::AllEntries)) {
    const QString target = to + "/" + entry.fileName();
    if (entry.isDir() ? !copyDirectory(entry.filePath(), target) : !QFile::copy(entry.filePath(), target)) return false;
  }
  return true;
}

// Replaces row `row` (1-based, after the header) column `column` of a CSV file.
void setCsvField(const QString& path, int row, int column, const QByteArray& value) {
  QList<QByteArray> lines = readAll(path).split('\n');
  QList<QByteArray> fields = lines[row].split(',');
  fields[column] = value;
  lines[row] = fields.join(',');
  writeAll(path, lines.join('\n'));
}

QByteArray sha1(const QString& path) { return QCryptographicHash::hash(readAll(path), QCryptographicHash::Sha1); }

}  // namespace

class TestBadInput final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase();
  void refusedWithAClearMessage_data();
  void refusedWithAClearMessage();
  void aFailedRunLeavesTheOldResults_data();
  void aFailedRunLeavesTheOldResults();
  void writeErrorsAreReported();
  void simulateWritesOnlyWhereItMay();
  void signalsStopAfterACompleteRow_data();
  void signalsStopAfterACompleteRow();
  void relativePluginDirectory();

 private:
  // A copy of the clean sequence to damage.
  QString copyOfSequence(const QString& name);

  QTemporaryDir work_;
  QString sequence_;
};

void TestBadInput::initTestCase() {
  QVERIFY(work_.isValid());
  sequence_ = work_.filePath("clean");
  const Run run = runCli({"simulate", "--scenario", "static", "--frames", "30", "--seed", "5", "--out", sequence_});
  QVERIFY2(run.exit_code == 0, run.err.constData());
  QVERIFY(QFile::link(work_.filePath("loop"), work_.filePath("loop")));  // a link to itself
}

QString TestBadInput::copyOfSequence(const QString& name) {
  const QString copy = work_.filePath(name);
  if (!QDir(copy).exists() && !copyDirectory(sequence_, copy)) qFatal("cannot copy the sequence");
  return copy;
}

void TestBadInput::refusedWithAClearMessage_data() {
  QTest::addColumn<QString>("damage");   // what the row does to a copy of the sequence
  QTest::addColumn<QStringList>("arguments");
  QTest::addColumn<QString>("reason");
  const auto process = [](QStringList more) { return QStringList{"process", "--out", "@work/out.csv"} + more; };
  // Crashes that are errors now.
  QTest::newRow("input is a link loop") << "" << process({"--input", "@work/loop"}) << "Too many levels of symbolic links";
  QTest::newRow("truth.csv is a link loop") << "truth-loop" << process({"--input", "@seq"})
                                            << "truth.csv: cannot open: Too many levels";
  QTest::newRow("simulate into a link loop") << "" << QStringList{"simulate", "--frames", "2", "--out", "@work/loop"}
                                             << "Too many levels of symbolic links";
  QTest::newRow("a camera too large to allocate")
      << "huge-camera" << QStringList{"simulate", "--frames", "2", "--camera", "@seq/camera.json", "--out", "@work/huge"}
      << "larger than DockSight handles";
  // Implausible data.
  QTest::newRow("camera size differs from the frames") << "camera-1392" << process({"--input", "@seq", "--config", "@seq/run.json"})
                                                       << "the image is 696x520, the camera model 1392x1040";
  QTest::newRow("pixel format differs from the PNGs") << "mono16" << process({"--input", "@seq"})
                                                      << "the image is mono8, camera.json says mono16";
  QTest::newRow("significant bits below the data") << "bits-4" << process({"--input", "@seq"})
                                                   << "significant bits allow";
  QTest::newRow("significant bits above the PNG") << "bits-12" << process({"--input", "@seq"}) << "for a 8-bit image";
  QTest::newRow("exposure 1e308") << "exposure-1e308" << process({"--input", "@seq"}) << "'exposure_us' 1e+308 is outside";
  QTest::newRow("gain -1e6 dB") << "gain-minus-1e6" << process({"--input", "@seq"}) << "'gain_db' -1000000 is outside";
  QTest::newRow("timestamp 1e300") << "time-1e300" << process({"--input", "@seq"}) << "'timestamp_s' 1e+300 is outside";
  QTest::newRow("timestamp going back") << "time-back" << process({"--input", "@seq"}) << "goes back in time";
  QTest::newRow("a truth row twice") << "truth-twice" << process({"--input", "@seq"}) << "has two rows";
  QTest::newRow("distortion 1e300") << "distortion" << process({"--input", "@seq"}) << "is outside [-100, 100]";
  QTest::newRow("--frames -1") << "" << process({"--input", "@seq", "--frames", "-1"}) << "--frames must be a whole number";
  QTest::newRow("--frames abc") << "" << process({"--input", "@seq", "--frames", "abc"}) << "--frames must be";
  QTest::newRow("--frames 1e20") << "" << process({"--input", "@seq", "--frames", "1e20"}) << "--frames must be";
  // Outputs that are inputs, or each other.
  QTest::newRow("--out is the input's frames.csv")
      << "" << QStringList{"process", "--input", "@seq", "--out", "@seq/frames.csv"} << "is a file of the input sequence";
  QTest::newRow("--out is --detections-out")
      << "" << QStringList{"process", "--input", "@seq", "--out", "@work/same.csv", "--detections-out", "@work/./same.csv"}
      << "is the file --out writes too";
  QTest::newRow("--truth-out is --config") << "camera-config"
                                           << QStringList{"process", "--input", "@seq", "--config", "@seq/run.json",
                                                          "--out", "@work/r.csv", "--truth-out", "@seq/run.json"}
                                           << "is the input --config";
}

void TestBadInput::refusedWithAClearMessage() {
  QFETCH(QString, damage);
  QFETCH(QStringList, arguments);
  QFETCH(QString, reason);
  const QString seq = copyOfSequence(damage.isEmpty() ? QStringLiteral("clean-copy") : damage);
  if (damage == "truth-loop") {
    QVERIFY(QFile::remove(seq + "/truth.csv"));
    QVERIFY(QFile::link(seq + "/truth.csv", seq + "/truth.csv"));
  } else if (damage == "huge-camera") {
    writeAll(seq + "/camera.json", R"({"width": 60000, "height": 60000, "principal_point_px": [30000, 30000], "focal_px": 50000})");
  } else if (damage == "camera-1392" || damage == "camera-config") {
    QVERIFY(QFile::copy(DOCKSIGHT_RESOURCE_DIR "/models/camera-1392x1040.json", seq + "/camera-1392.json"));
    writeAll(seq + "/run.json", R"({"camera": "camera-1392.json"})");
  } else if (damage == "mono16") {
    writeAll(seq + "/camera.json", readAll(seq + "/camera.json").replace("\"mono8\"", "\"mono16\""));
  } else if (damage == "bits-4" || damage == "bits-12") {
    setCsvField(seq + "/frames.csv", 1, 4, damage == "bits-4" ? "4" : "12");
  } else if (damage == "exposure-1e308") {
    setCsvField(seq + "/frames.csv", 4, 2, "1e308");
  } else if (damage == "gain-minus-1e6") {
    setCsvField(seq + "/frames.csv", 4, 3, "-1000000");
  } else if (damage == "time-1e300") {
    setCsvField(seq + "/frames.csv", 4, 1, "1e300");
  } else if (damage == "time-back") {
    setCsvField(seq + "/frames.csv", 4, 1, "0.1");
  } else if (damage == "truth-twice") {
    const QList<QByteArray> lines = readAll(seq + "/truth.csv").split('\n');
    writeAll(seq + "/truth.csv", readAll(seq + "/truth.csv") + lines[3] + "\n");
  } else if (damage == "distortion") {
    writeAll(seq + "/camera.json", readAll(seq + "/camera.json")
                                       .replace("\"focal_px\"", R"("distortion": {"model": "brown", "k": [1e300, 0, 0, 0, 0]}, "focal_px")"));
  }
  arguments.replaceInStrings("@seq", seq);
  arguments.replaceInStrings("@work", work_.path());
  const Run run = runCli(arguments);
  QVERIFY2(run.exited, "the command crashed or hung");
  QVERIFY2(run.exit_code != 0, run.out.constData());
  QVERIFY2(QString::fromUtf8(run.err).contains(reason), run.err.constData());
  QVERIFY(!QFile::exists(work_.filePath("out.csv")));  // nothing half written
}

void TestBadInput::aFailedRunLeavesTheOldResults_data() {
  QTest::addColumn<int>("damaged_frame");
  QTest::newRow("at frame 0") << 0;
  QTest::newRow("at frame 20") << 20;
}

// A damaged frame ends the run with an error; the results of the run before stay byte for
// byte, and no temporary file is left beside them.
void TestBadInput::aFailedRunLeavesTheOldResults() {
  QFETCH(int, damaged_frame);
  const QString results = work_.filePath(QStringLiteral("kept-%1.csv").arg(damaged_frame));
  const QString detections = work_.filePath(QStringLiteral("kept-detections-%1.csv").arg(damaged_frame));
  const Run good = runCli({"process", "--input", sequence_, "--out", results, "--detections-out", detections});
  QVERIFY2(good.exit_code == 0, good.err.constData());
  const QByteArray before = sha1(results);
  const QByteArray detections_before = sha1(detections);
  const QString seq = copyOfSequence(QStringLiteral("damaged-%1").arg(damaged_frame));
  writeAll(seq + QStringLiteral("/frames/%1.png").arg(damaged_frame, 6, 10, QLatin1Char('0')), "not a PNG");
  const Run bad = runCli({"process", "--input", seq, "--out", results, "--detections-out", detections});
  QVERIFY(bad.exited);
  QCOMPARE(bad.exit_code, 1);
  QVERIFY2(bad.err.contains("not a PNG image"), bad.err.constData());
  QCOMPARE(sha1(results), before);
  QCOMPARE(sha1(detections), detections_before);
  QCOMPARE(QDir(work_.path()).entryList({"*partial*"}, QDir::Files | QDir::Hidden).size(), 0);
}

void TestBadInput::writeErrorsAreReported() {
  if (!QFile::exists("/dev/full")) QSKIP("no /dev/full on this system");
  const Run run = runCli({"process", "--input", sequence_, "--out", "/dev/full"});
  QVERIFY(run.exited);
  QCOMPARE(run.exit_code, 1);
  QVERIFY2(run.err.contains("No space left on device"), run.err.constData());
}

// simulate writes a new or empty directory; one with other files only with --force; a sequence
// never.
void TestBadInput::simulateWritesOnlyWhereItMay() {
  const QString full = work_.filePath("notes");
  QVERIFY(QDir().mkpath(full));
  writeAll(full + "/camera.json", "my own notes");
  const Run refused = runCli({"simulate", "--scenario", "static", "--frames", "2", "--out", full});
  QVERIFY(refused.exited);
  QVERIFY(refused.exit_code != 0);
  QVERIFY2(refused.err.contains("not empty") && refused.err.contains("--force"), refused.err.constData());
  QCOMPARE(readAll(full + "/camera.json"), QByteArray("my own notes"));
  const Run forced = runCli({"simulate", "--scenario", "static", "--frames", "2", "--out", full, "--force"});
  QVERIFY2(forced.exit_code == 0, forced.err.constData());
  QVERIFY(QFile::exists(full + "/frames.csv"));
  const Run over = runCli({"simulate", "--scenario", "static", "--frames", "2", "--out", sequence_, "--force"});
  QVERIFY(over.exit_code != 0);
  QVERIFY2(over.err.contains("already holds a sequence"), over.err.constData());
}

void TestBadInput::signalsStopAfterACompleteRow_data() {
  QTest::addColumn<int>("signal_number");
  QTest::newRow("SIGINT") << SIGINT;
  QTest::newRow("SIGTERM") << SIGTERM;
}

// A stop asked for by a signal finishes the frame in hand: the results are every processed
// frame's complete row, and the exit code says which signal it was.
void TestBadInput::signalsStopAfterACompleteRow() {
  QFETCH(int, signal_number);
  const QString config = work_.filePath("looping.json");
  writeAll(config, R"({"parameters": {"simulator": {"loop": true}}})");
  const QString results = work_.filePath(QStringLiteral("stopped-%1.csv").arg(signal_number));
  QProcess process;
  process.start(DOCKSIGHT_BINARY_DIR "/bin/docksight-cli",
                {"process", "--config", config, "--source", "simulator", "--scenario", "static", "--out", results});
  QVERIFY(process.waitForStarted());
  // Until some frames are done: the temporary file beside the target grows.
  QTRY_VERIFY_WITH_TIMEOUT(QDir(work_.path()).entryList({"*partial*"}, QDir::Files | QDir::Hidden).size() == 1, 30000);
  QTest::qWait(500);
  QCOMPARE(::kill(static_cast<pid_t>(process.processId()), signal_number), 0);
  QVERIFY(process.waitForFinished(30000));
  QCOMPARE(process.exitStatus(), QProcess::NormalExit);
  QCOMPARE(process.exitCode(), 128 + signal_number);
  const QList<QByteArray> lines = readAll(results).split('\n');
  QVERIFY(lines.size() > 3);
  QVERIFY(lines.last().isEmpty());  // ends with a newline: the last row is whole
  const auto columns = lines.first().count(',');
  for (qsizetype i = 1; i + 1 < lines.size(); ++i) QCOMPARE(lines[i].count(','), columns);
}

// A relative --plugin-dir is found from the working directory, not Qt's library path.
void TestBadInput::relativePluginDirectory() {
  const Run run = runCli({"plugins", "--plugin-dir", "lib/docksight/plugins"}, DOCKSIGHT_BINARY_DIR);
  QCOMPARE(run.exit_code, 0);
  QVERIFY2(run.out.contains("threshold") && !run.out.contains("rejected"), run.out.constData());
}

QTEST_GUILESS_MAIN(TestBadInput)
#include "tst_bad_input.moc"
