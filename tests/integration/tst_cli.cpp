// docksight-cli as a user scripts it: help, plugin listing as JSON, errors and exit codes.
#include <QtTest>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <map>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "cli_run.hpp"

namespace {

using docksight::fixtures::runCli;
using Run = docksight::fixtures::CliRun;

}  // namespace

class TestCli final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void helpListsCommands();
  void unknownCommandFails();
  void pluginsJsonIsValid();
  void pluginsTable();
  void processRunsWithEitherDetectorAlone_data();
  void processRunsWithEitherDetectorAlone();
  void pluginsJsonCarriesSchemasAndHints();
  void simulateWritesASequence();
  void evalScoresASequence();
  void singleFrameCarriesNothingBetweenFrames();
  void sourceShortcutsAreChecked_data();
  void sourceShortcutsAreChecked();
  void inputChoosesTheSourceByWhatItIs();

 private:
  // A short simulated sequence, written once for the tests that read one.
  QString sequence();
  QTemporaryDir work_;
  QString sequence_;
};

namespace {

// Results rows by frame number, without the wall-time column latency_us.
std::map<QString, QByteArray> rowsByFrame(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  const QList<QByteArray> lines = file.readAll().split('\n');
  const int latency = lines.first().split(',').indexOf("latency_us");
  std::map<QString, QByteArray> rows;
  for (qsizetype i = 1; i < lines.size(); ++i) {
    if (lines[i].isEmpty()) continue;
    QList<QByteArray> fields = lines[i].split(',');
    if (latency >= 0 && latency < fields.size()) fields.removeAt(latency);
    rows[QString::fromLatin1(fields.first())] = fields.join(',');
  }
  return rows;
}

}  // namespace

QString TestCli::sequence() {
  if (!sequence_.isEmpty()) return sequence_;
  const QString directory = work_.filePath("static-seq");
  const Run run = runCli({"simulate", "--scenario", "static", "--frames", "12", "--seed", "3", "--out", directory});
  if (run.exit_code != 0) qWarning("simulate failed: %s", run.err.constData());
  sequence_ = directory;
  return sequence_;
}

void TestCli::simulateWritesASequence() {
  const QString directory = sequence();
  for (const char* name : {"camera.json", "uuv.json", "frames.csv", "truth.csv", "frames/000000.png", "frames/000011.png"})
    QVERIFY2(QFile::exists(directory + "/" + name), name);
  QVERIFY(!QFile::exists(directory + "/frames/000012.png"));
  QFile truth(directory + "/truth.csv");
  QVERIFY(truth.open(QIODevice::ReadOnly));
  QVERIFY(truth.readLine().startsWith("frame,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg"));
  // A directory that already holds a sequence is not written over; bad options are refused.
  const Run again = runCli({"simulate", "--scenario", "static", "--frames", "2", "--out", directory});
  QVERIFY(again.exit_code != 0);
  QVERIFY2(!again.err.isEmpty(), "no reason given");
  const Run no_out = runCli({"simulate", "--scenario", "static"});
  QCOMPARE(no_out.exit_code, 2);
  const Run bad_seed = runCli({"simulate", "--seed", "minus one", "--out", work_.filePath("x")});
  QCOMPARE(bad_seed.exit_code, 2);
  QVERIFY(bad_seed.err.contains("--seed"));
}

void TestCli::evalScoresASequence() {
  const QString json = work_.filePath("eval.json");
  const Run run = runCli({"eval", "--input", sequence(), "--json", json});
  QVERIFY2(run.exit_code == 0, run.err.constData());
  QVERIFY(run.out.contains("single frame"));
  QVERIFY(run.out.contains("Table 1"));
  QFile file(json);
  QVERIFY(file.open(QIODevice::ReadOnly));
  const QJsonObject root = QJsonDocument::fromJson(file.readAll()).object();
  QCOMPARE(root.value("solver").toString(), QStringLiteral("watt-lsq"));
  QVERIFY(root.value("detection").toObject().contains("identification_accuracy"));
  QCOMPARE(root.value("detection").toObject().value("frames").toInt(), 12);
  const Run tracking = runCli({"eval", "--input", sequence(), "--tracking"});
  QVERIFY2(tracking.exit_code == 0, tracking.err.constData());
  QVERIFY(tracking.out.contains("tracking"));
  const Run both = runCli({"eval", "--input", sequence(), "--tracking", "--single-frame"});
  QCOMPARE(both.exit_code, 2);
  const Run no_truth = runCli({"eval", "--input", work_.path()});
  QVERIFY(no_truth.exit_code != 0);
}

// --single-frame solves every frame alone: the rows of frames 6-11 are the same whether the
// run starts at frame 0 or at frame 6.
void TestCli::singleFrameCarriesNothingBetweenFrames() {
  const QString whole = work_.filePath("whole.csv");
  const QString tail = work_.filePath("tail.csv");
  const QString config = work_.filePath("start6.json");
  QFile file(config);
  QVERIFY(file.open(QIODevice::WriteOnly));
  file.write(R"({"parameters": {"sequence": {"start_frame": 6}}})");
  file.close();
  const Run first = runCli({"process", "--input", sequence(), "--single-frame", "--out", whole});
  QVERIFY2(first.exit_code == 0, first.err.constData());
  const Run second = runCli({"process", "--input", sequence(), "--config", config, "--single-frame", "--out", tail});
  QVERIFY2(second.exit_code == 0, second.err.constData());
  const auto a = rowsByFrame(whole);
  const auto b = rowsByFrame(tail);
  QCOMPARE(a.size(), std::size_t{12});
  QCOMPARE(b.size(), std::size_t{6});
  int posed = 0;
  for (const auto& [frame, row] : b) {
    QVERIFY2(a.count(frame) == 1, qPrintable(frame));
    QCOMPARE(row, a.at(frame));
    QVERIFY(row.contains(",single_frame,"));
    posed += row.split(',').at(4) != "nan";
  }
  QVERIFY2(posed > 0, "no frame of the static scene was posed");
}

void TestCli::sourceShortcutsAreChecked_data() {
  QTest::addColumn<QStringList>("arguments");
  QTest::addColumn<QString>("reason");
  QTest::newRow("missing input") << QStringList{"--input", "/nonexistent/recording"} << "no such file or directory";
  QTest::newRow("scenario on a recording") << QStringList{"--input", "@sequence", "--scenario", "barge"}
                                           << "--scenario applies to sources that take it (simulator)";
  QTest::newRow("input with a live source") << QStringList{"--input", "@sequence", "--source", "simulator"}
                                            << "not opened from a path";
  QTest::newRow("seed not a number") << QStringList{"--source", "simulator", "--seed", "abc"} << "whole number";
  QTest::newRow("seed below the schema's minimum") << QStringList{"--source", "simulator", "--seed", "-4"}
                                                   << "below the minimum";
}

void TestCli::sourceShortcutsAreChecked() {
  QFETCH(QStringList, arguments);
  QFETCH(QString, reason);
  arguments.replaceInStrings("@sequence", sequence());
  const Run run = runCli(QStringList{"process", "--out", work_.filePath("refused.csv")} + arguments);
  QVERIFY(run.exit_code != 0);
  QVERIFY2(QString::fromUtf8(run.err).contains(reason), run.err.constData());
}

namespace {

// A results column's values, row by row.
QList<QByteArray> column(const QString& path, const QByteArray& name) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  const QList<QByteArray> lines = file.readAll().split('\n');
  const qsizetype index = lines.first().split(',').indexOf(name);
  QList<QByteArray> values;
  for (qsizetype i = 1; i < lines.size(); ++i)
    if (!lines[i].isEmpty() && index >= 0) values << lines[i].split(',').value(index);
  return values;
}

void writeText(const QString& path, const QByteArray& text) {
  QFile file(path);
  if (file.open(QIODevice::WriteOnly)) file.write(text);
}

}  // namespace

// --input picks the source from what the path is: a video file and a plain folder of PNG
// frames go to the video source (exposure unknown: nan in the results), a sequence directory
// (it holds frames.csv) still to the sequence source although it is a folder too.
void TestCli::inputChoosesTheSourceByWhatItIs() {
  const QString recorded = sequence();
  const QDir frames(recorded + "/frames");
  const QStringList names = frames.entryList({"*.png"}, QDir::Files, QDir::Name);
  QCOMPARE(names.size(), 12);
  // The same frames as a plain folder, renamed so that only natural order plays them right.
  const QString folder = work_.filePath("png-folder");
  QVERIFY(QDir().mkpath(folder));
  for (qsizetype i = 0; i < names.size(); ++i)
    QVERIFY(QFile::copy(frames.filePath(names[i]), QString("%1/shot%2.png").arg(folder).arg(i + 1)));
  // And as a lossless video.
  const QString clip = work_.filePath("clip.mkv");
  {
    const cv::Mat first = cv::imread(frames.filePath(names.first()).toStdString(), cv::IMREAD_GRAYSCALE);
    QVERIFY(!first.empty());
    cv::VideoWriter writer(clip.toStdString(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 10.0,
                           first.size(), true);
    if (!writer.isOpened()) QSKIP("OpenCV's FFmpeg backend cannot write FFV1 here");
    for (const QString& name : names) {
      cv::Mat bgr;
      cv::cvtColor(cv::imread(frames.filePath(name).toStdString(), cv::IMREAD_GRAYSCALE), bgr, cv::COLOR_GRAY2BGR);
      writer.write(bgr);
    }
  }
  // The recording's camera, and grey frames to match it.
  const QString config = work_.filePath("video-config.json");
  writeText(config, QString(R"({"parameters": {"video": {"pixel_format": "mono8", "camera_model": "%1"}}})")
                        .arg(recorded + "/camera.json")
                        .toUtf8());

  struct Case {
    QString input;
    QStringList extra;
    bool exposure_known;
  };
  const std::vector<Case> cases{{clip, {"--config", config}, false},
                                {folder, {"--config", config}, false},
                                {folder + "/", {}, false},
                                {recorded, {}, true}};
  for (const Case& c : cases) {
    const QString results = work_.filePath("input-choice.csv");
    QFile::remove(results);
    const Run run = runCli(QStringList{"process", "--input", c.input, "--summary", "--out", results} + c.extra);
    QVERIFY2(run.exit_code == 0, qPrintable(c.input + ": " + QString::fromUtf8(run.err)));
    const QList<QByteArray> frame_numbers = column(results, "frame");
    QCOMPARE(frame_numbers.size(), 12);
    for (qsizetype i = 0; i < frame_numbers.size(); ++i) QCOMPARE(frame_numbers[i], QByteArray::number(i));
    for (const QByteArray& exposure : column(results, "exposure_us"))
      QVERIFY2((exposure == "nan") != c.exposure_known, qPrintable(c.input + ": exposure_us " + exposure));
    for (const QByteArray& gain : column(results, "gain_db"))
      QVERIFY2((gain == "nan") != c.exposure_known, qPrintable(c.input + ": gain_db " + gain));
    if (!c.exposure_known) QVERIFY2(run.out.contains("exposure unknown"), run.out.constData());
  }
  // The recording's frames as a video are the recording's pixels: the same LEDs are found.
  const QString from_video = work_.filePath("from-video.csv");
  const QString from_sequence = work_.filePath("from-sequence.csv");
  QCOMPARE(runCli({"process", "--input", clip, "--config", config, "--single-frame", "--out", from_video}).exit_code, 0);
  QCOMPARE(runCli({"process", "--input", recorded, "--single-frame", "--out", from_sequence}).exit_code, 0);
  QCOMPARE(column(from_video, "n_detections"), column(from_sequence, "n_detections"));
  QCOMPARE(column(from_video, "x_m"), column(from_sequence, "x_m"));

  // A file that is no video, and a folder that holds no frames, are refused with the reason.
  writeText(work_.filePath("notes.avi"), "not a video\n");
  const Run not_video = runCli({"process", "--input", work_.filePath("notes.avi"), "--out", work_.filePath("x.csv")});
  QVERIFY(not_video.exit_code != 0);
  QVERIFY2(not_video.err.contains("notes.avi: not a video file"), not_video.err.constData());
  QVERIFY(QDir().mkpath(work_.filePath("empty-folder")));
  const Run empty = runCli({"process", "--input", work_.filePath("empty-folder"), "--out", work_.filePath("x.csv")});
  QVERIFY(empty.exit_code != 0);
  QVERIFY2(empty.err.contains("holds no PNG or TIFF frames"), empty.err.constData());
}

// Every plugin's whole schema and its hints are listed; a parameter the fixture declares only
// in its metadata is among them.
void TestCli::pluginsJsonCarriesSchemasAndHints() {
  const Run run = runCli({"plugins", "--json"});
  QCOMPARE(run.exit_code, 0);
  const QJsonArray plugins = QJsonDocument::fromJson(run.out).object().value("plugins").toArray();
  QStringList with_input;
  for (const auto& plugin : plugins) {
    const QJsonObject object = plugin.toObject();
    QVERIFY(object.value("hints").isObject());
    for (const auto& parameter : object.value("parameters").toArray()) {
      const QJsonObject spec = parameter.toObject();
      QVERIFY(!spec.value("name").toString().isEmpty());
      QVERIFY(!spec.value("type").toString().isEmpty());
      QVERIFY(spec.contains("default"));
      QVERIFY2(!spec.value("help").toString().isEmpty(), qPrintable(spec.value("name").toString()));
      if (spec.value("type").toString() == "choice") QVERIFY(!spec.value("choices").toArray().isEmpty());
    }
    if (object.value("hints").toObject().contains("input")) with_input << object.value("id").toString();
  }
  with_input.sort();
  QCOMPARE(with_input, (QStringList{"sequence", "video"}));
  const Run fixtures = runCli({"plugins", "--json", "--plugin-dir", DOCKSIGHT_BINARY_DIR "/tests/fixture-plugins"});
  const QJsonObject fixture = QJsonDocument::fromJson(fixtures.out).object().value("plugins").toArray().first().toObject();
  bool found = false;
  for (const auto& parameter : fixture.value("parameters").toArray())
    found = found || parameter.toObject().value("name").toString() == "report_gain";
  QVERIFY(found);
  QCOMPARE(fixture.value("hints").toObject().value("colour").toString(), QStringLiteral("#ff00ff"));
}

void TestCli::processRunsWithEitherDetectorAlone_data() {
  QTest::addColumn<QString>("detectors");
  QTest::newRow("threshold") << "threshold";
  QTest::newRow("gradient") << "gradient";
  QTest::newRow("both") << "threshold,gradient";
}

// The built-in stage schedule names both detectors; a pipeline with one of them still runs.
void TestCli::processRunsWithEitherDetectorAlone() {
  QFETCH(QString, detectors);
  QTemporaryDir directory;
  const QString results = directory.filePath("results.csv");
  const Run run = runCli({"process", "--source", "simulator", "--scenario", "static", "--frames", "12", "--detectors",
                          detectors, "--out", results});
  QVERIFY2(run.exit_code == 0, run.err.constData());
  QFile file(results);
  QVERIFY(file.open(QIODevice::ReadOnly));
  const QList<QByteArray> lines = file.readAll().split('\n');
  QVERIFY(lines.first().startsWith("frame,timestamp_s,state,n_leds,x_m,y_m,z_m,range_m,bearing_deg"));
  QCOMPARE(lines.size(), 14);  // header, 12 rows, the empty piece after the last newline
}

void TestCli::helpListsCommands() {
  const Run run = runCli({"--help"});
  QCOMPARE(run.exit_code, 0);
  QVERIFY(run.out.contains("plugins"));
  QVERIFY(run.out.contains("calibrate"));
  QVERIFY(run.out.contains("Usage: docksight-cli"));
  const Run none = runCli({});
  QCOMPARE(none.exit_code, 2);
}

void TestCli::unknownCommandFails() {
  const Run run = runCli({"frobnicate"});
  QCOMPARE(run.exit_code, 2);
  QVERIFY(run.err.contains("unknown command 'frobnicate'"));
}

void TestCli::pluginsJsonIsValid() {
  const Run run = runCli({"plugins", "--json"});
  QCOMPARE(run.exit_code, 0);
  QJsonParseError error;
  const QJsonDocument document = QJsonDocument::fromJson(run.out, &error);
  QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
  const QJsonObject root = document.object();
  QVERIFY(root.value("plugins").isArray());
  QVERIFY(root.value("rejected").isArray());
  QVERIFY(root.value("plugin_directory").toString().endsWith("lib/docksight/plugins"));
  for (const auto& plugin : root.value("plugins").toArray()) {
    const QJsonObject object = plugin.toObject();
    QVERIFY(!object.value("id").toString().isEmpty());
    QVERIFY(!object.value("kind").toString().isEmpty());
    QVERIFY(!object.value("version").toString().isEmpty());
    // Fixture plugins live in their own directory and are never installed as real plugins.
    QVERIFY(!object.value("id").toString().startsWith("fixture-"));
  }
  // The fixture directory, scanned on request, shows rejected plugins with reasons.
  const Run fixtures = runCli({"plugins", "--json", "--plugin-dir", DOCKSIGHT_BINARY_DIR "/tests/fixture-plugins"});
  QCOMPARE(fixtures.exit_code, 0);
  const QJsonObject fixture_root = QJsonDocument::fromJson(fixtures.out).object();
  QCOMPARE(fixture_root.value("plugins").toArray().size(), 1);
  QVERIFY(fixture_root.value("rejected").toArray().size() >= 4);
  for (const auto& rejected : fixture_root.value("rejected").toArray())
    QVERIFY(!rejected.toObject().value("reason").toString().isEmpty());
}

void TestCli::pluginsTable() {
  const Run run = runCli({"plugins"});
  QCOMPARE(run.exit_code, 0);
  QVERIFY(run.out.contains("KIND"));
}

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
