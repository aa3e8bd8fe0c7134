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
  void simulateWithAnErrorBudget();
  void simulateTakesImageEffects();
  void simulateAddsStrayLightsAndFish();
  void ringIsAmbiguousByGeometryAndNamedByFlashCodes();
  void simulateRefusesBadImageEffects_data();
  void simulateRefusesBadImageEffects();
  void evalScoresASequence();
  void evalWithTruthIdentities();
  void evalScoresTheFiltersPose();
  void simulateExposureIsChosen();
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

// A file's whole content (empty when it cannot be read).
QByteArray bytes(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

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

void TestCli::simulateWithAnErrorBudget() {
  // The sequence holds the believed models and, beside them, what was rendered and how it was drawn.
  const QString directory = work_.filePath("budget-seq");
  const Run run = runCli({"simulate", "--scenario", "barge", "--frames", "4", "--error-budget", "report-2018",
                          "--world-seed", "2", "--out", directory});
  QVERIFY2(run.exit_code == 0, run.err.constData());
  for (const char* name : {"camera.json", "uuv.json", "truth-camera.json", "truth-uuv.json", "error-budget.json", "truth.csv"})
    QVERIFY2(QFile::exists(directory + "/" + name), name);
  const auto json = [&directory](const char* name) {
    QFile file(directory + "/" + name);
    if (!file.open(QIODevice::ReadOnly)) return QJsonObject{};
    return QJsonDocument::fromJson(file.readAll()).object();
  };
  QVERIFY(json("truth-camera.json") != json("camera.json"));
  QVERIFY(json("truth-uuv.json") != json("uuv.json"));
  QCOMPARE(json("error-budget.json").value("world_seed").toInteger(), 2);
  QCOMPARE(json("error-budget.json").value("source").toString(), QStringLiteral("report-2018"));
  // The directory is still a sequence: eval reads it.
  const Run eval = runCli({"eval", "--input", directory});
  QVERIFY2(eval.exit_code == 0, eval.err.constData());

  // A bad budget file is refused with the field named; nothing is written.
  const QString bad = work_.filePath("bad-budget.json");
  QFile file(bad);
  QVERIFY(file.open(QIODevice::WriteOnly));
  file.write(R"({"camera": {"focal_fraction": -0.1, "principal_point_px": 0, "k1": 0, "k2": 0, "port_distance_m": 0,
                "port_tilt_deg": 0}, "leds": {"position_mm": 0, "apparent_centre_mm_per_rad": 0},
                "camera_vibration_deg": 0, "reference_truth": {"range_fraction": 0, "bearing_deg": 0,
                "elevation_deg": 0, "roll_deg": 0, "pitch_deg": 0, "yaw_deg": 0}})");
  file.close();
  const QString refused_dir = work_.filePath("refused-seq");
  const Run refused = runCli({"simulate", "--scenario", "static", "--frames", "2", "--error-budget", bad, "--out", refused_dir});
  QCOMPARE(refused.exit_code, 1);
  QVERIFY2(refused.err.contains("camera.focal_fraction: must be >= 0, got -0.1"), refused.err.constData());
  QVERIFY(!QFile::exists(refused_dir + "/frames.csv"));
  const Run unknown = runCli({"simulate", "--scenario", "static", "--error-budget", "sloppy", "--out", refused_dir});
  QCOMPARE(unknown.exit_code, 1);
  QVERIFY2(unknown.err.contains("report-2018"), unknown.err.constData());
  const Run seed_alone = runCli({"simulate", "--scenario", "static", "--world-seed", "3", "--out", refused_dir});
  QCOMPARE(seed_alone.exit_code, 2);
  QVERIFY(seed_alone.err.contains("--error-budget"));
}


// The image-effect options change the frames, never the truth; the same camera seed gives the
// same hot pixels in every frame; motion blur changes the moving docking UUV's frames.
void TestCli::simulateTakesImageEffects() {
  const auto image = [](const QString& directory, const char* name) {
    return cv::imread((directory + "/frames/" + name).toStdString(), cv::IMREAD_UNCHANGED);
  };
  const QString plain = work_.filePath("effects-plain");
  const QString effects = work_.filePath("effects-on");
  const QStringList common{"simulate", "--scenario", "static", "--frames", "3", "--seed", "2", "--exposure-us", "5000"};
  const Run a = runCli(common + QStringList{"--out", plain});
  QVERIFY2(a.exit_code == 0, a.err.constData());
  const Run b = runCli(common + QStringList{"--out", effects, "--motion-blur", "--fixed-pattern-noise", "0.01,5",
                                            "--hot-pixels", "0.001,10000000", "--edge-psf-growth", "0.5", "--camera-seed", "4"});
  QVERIFY2(b.exit_code == 0, b.err.constData());
  QCOMPARE(bytes(effects + "/truth.csv"), bytes(plain + "/truth.csv"));
  cv::Mat first;
  for (const char* name : {"000000.png", "000001.png", "000002.png"}) {
    const cv::Mat without = image(plain, name), with = image(effects, name);
    QVERIFY(!without.empty() && !with.empty());
    // 1e7 e-/s hot pixels fill their wells in 5 ms, far above the dark water at 20 m depth.
    const cv::Mat hot = (with - without) > 40;
    if (first.empty()) first = hot;
    QCOMPARE(cv::countNonZero(hot != first), 0);
  }
  QVERIFY(cv::countNonZero(first) > 340);  // 362 pixels are hot; the LEDs may hide a few

  const QStringList docking{"simulate", "--scenario", "docking", "--frames", "2", "--seed", "2"};
  const Run sharp = runCli(docking + QStringList{"--out", work_.filePath("docking-sharp")});
  const Run blurred = runCli(docking + QStringList{"--out", work_.filePath("docking-blurred"), "--motion-blur"});
  QVERIFY2(sharp.exit_code == 0 && blurred.exit_code == 0, blurred.err.constData());
  QCOMPARE(bytes(work_.filePath("docking-blurred/truth.csv")), bytes(work_.filePath("docking-sharp/truth.csv")));
  QVERIFY(cv::norm(image(work_.filePath("docking-sharp"), "000000.png"), image(work_.filePath("docking-blurred"), "000000.png"),
                   cv::NORM_INF) > 0.0);
}

void TestCli::simulateAddsStrayLightsAndFish() {
  const QStringList common{"simulate", "--scenario", "static", "--frames", "2", "--seed", "5", "--exposure-us", "20000"};
  const QString plain = work_.filePath("lights-none"), lit = work_.filePath("lights-four");
  const Run a = runCli(common + QStringList{"--out", plain});
  const Run b = runCli(common + QStringList{"--out", lit, "--distractors", "4", "--fish", "3"});
  QVERIFY2(a.exit_code == 0 && b.exit_code == 0, b.err.constData());
  // The UUV is where it was; the frames carry the lights.
  QCOMPARE(bytes(lit + "/truth.csv"), bytes(plain + "/truth.csv"));
  const cv::Mat without = cv::imread((plain + "/frames/000000.png").toStdString(), cv::IMREAD_UNCHANGED);
  const cv::Mat with = cv::imread((lit + "/frames/000000.png").toStdString(), cv::IMREAD_UNCHANGED);
  QVERIFY(!without.empty() && with.size() == without.size());
  QVERIFY(cv::countNonZero(cv::abs(with - without) > 20) > 4);
}

// A ring of LEDs looks the same rolled by any multiple of 45 deg: geometry, which by default
// assumes no attitude, reports every identified frame ambiguous; the same frames with bright/dim flash codes
// are named by the "flashing" identifier, right and unambiguous, once a code's window is full.
void TestCli::ringIsAmbiguousByGeometryAndNamedByFlashCodes() {
  const QString dir = work_.filePath("flashing-ring");
  const Run simulated = runCli({"simulate", "--scenario", "static", "--frames", "70", "--seed", "3", "--uuv",
                                DOCKSIGHT_RESOURCE_DIR "/models/dock-ring-8white-flashing.json", "--flashing",
                                "bright-dim", "--out", dir});
  QVERIFY2(simulated.exit_code == 0, simulated.err.constData());
  const auto identification = [&](const QStringList& options) {
    const QString json = work_.filePath("flashing-ring-eval.json");
    const Run run = runCli(QStringList{"eval", "--input", dir, "--tracking", "--json", json} + options);
    if (run.exit_code != 0) qWarning("%s", run.err.constData());
    QFile file(json);
    if (!file.open(QIODevice::ReadOnly)) return QJsonObject{};
    return QJsonDocument::fromJson(file.readAll()).object().value("detection").toObject();
  };
  // The defaults: the ring's model declares no attitude window and the identifier assumes none.
  const QJsonObject geometry = identification({"--identifier", "geometry"});
  QVERIFY(!geometry.isEmpty());
  QVERIFY2(geometry.value("frames_ambiguous").toDouble() > 0.2, "the symmetric ring was not reported ambiguous");
  QCOMPARE(geometry.value("frames_all_identities_right").toDouble(), 0.0);
  QCOMPARE(geometry.value("frames_wrong_identity_valid_pose").toDouble(), 0.0);

  const QJsonObject flashing = identification({"--identifier", "flashing"});
  QVERIFY(!flashing.isEmpty());
  QVERIFY2(flashing.value("frames_all_identities_right").toDouble() > 0.2, "the codes named no frame's LEDs");
  QCOMPARE(flashing.value("frames_ambiguous").toDouble(), 0.0);
  QCOMPARE(flashing.value("frames_wrong_identity_valid_pose").toDouble(), 0.0);
  QCOMPARE(flashing.value("frames_wrong_identity_invalid_pose").toDouble(), 0.0);
  QVERIFY(flashing.contains("frames_to_first_flash_lock"));
}

void TestCli::simulateRefusesBadImageEffects_data() {
  QTest::addColumn<QStringList>("options");
  QTest::addColumn<QString>("reason");
  QTest::newRow("one number for two") << QStringList{"--fixed-pattern-noise", "0.01"} << "--fixed-pattern-noise needs PRNU,DSNU_E";
  QTest::newRow("PRNU of 2") << QStringList{"--fixed-pattern-noise", "2,5"} << "--fixed-pattern-noise: prnu_fraction must be";
  QTest::newRow("negative DSNU") << QStringList{"--fixed-pattern-noise", "0,-1"} << "dsnu_e must be";
  QTest::newRow("half the pixels hot") << QStringList{"--hot-pixels", "0.5"} << "--hot-pixels: hot_pixel_fraction must be";
  QTest::newRow("hot pixels nan") << QStringList{"--hot-pixels", "nan"} << "--hot-pixels needs";
  QTest::newRow("growth abc") << QStringList{"--edge-psf-growth", "abc"} << "--edge-psf-growth needs a number";
  QTest::newRow("camera seed -3") << QStringList{"--camera-seed", "-3"} << "--camera-seed needs a non-negative integer";
  QTest::newRow("51 distractors") << QStringList{"--distractors", "51"} << "--distractors must be a whole number from 0 to 50";
  QTest::newRow("distractors abc") << QStringList{"--distractors", "abc"} << "--distractors must be a whole number";
  QTest::newRow("fish -1") << QStringList{"--fish", "-1"} << "--fish must be a whole number from 0 to 1000";
  QTest::newRow("flashing blink") << QStringList{"--flashing", "blink"} << "--flashing must be off, on-off or bright-dim";
  QTest::newRow("flash dim 1") << QStringList{"--flashing", "bright-dim", "--flash-dim", "1"} << "--flash-dim must be a number from 0.05 to 0.9";
  QTest::newRow("flash dim on-off") << QStringList{"--flashing", "on-off", "--flash-dim", "0.5"} << "--flash-dim applies to --flashing bright-dim only";
}

void TestCli::simulateRefusesBadImageEffects() {
  QFETCH(QStringList, options);
  QFETCH(QString, reason);
  const QString out = work_.filePath("never-written");
  const Run run = runCli(QStringList{"simulate", "--scenario", "static", "--frames", "1", "--out", out} + options);
  QCOMPARE(run.exit_code, 2);
  QVERIFY2(run.err.contains(reason.toUtf8()), run.err.constData());
  QVERIFY(!QFile::exists(out + "/frames.csv"));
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
  QVERIFY(run.out.contains("NEES"));
  const QJsonObject nees = root.value("nees").toObject().value("3+").toObject();
  QVERIFY(nees.contains("mean") && nees.contains("band_low") && nees.contains("band_high"));
  QVERIFY(nees.value("band_low").toDouble() < 6.0 && nees.value("band_high").toDouble() > 6.0);
  const Run tracking = runCli({"eval", "--input", sequence(), "--tracking"});
  QVERIFY2(tracking.exit_code == 0, tracking.err.constData());
  QVERIFY(tracking.out.contains("tracking"));
  const Run both = runCli({"eval", "--input", sequence(), "--tracking", "--single-frame"});
  QCOMPARE(both.exit_code, 2);
  const Run no_truth = runCli({"eval", "--input", work_.path()});
  QVERIFY(no_truth.exit_code != 0);
}

// The "ground-truth" identifier names the LEDs from truth.csv (the report's identification taken as
// solved): every identified frame is right, none wrong or ambiguous.
void TestCli::evalWithTruthIdentities() {
  const QString json = work_.filePath("eval-truth.json");
  const Run run = runCli({"eval", "--input", sequence(), "--identifier", "ground-truth", "--json", json});
  QVERIFY2(run.exit_code == 0, run.err.constData());
  QFile file(json);
  QVERIFY(file.open(QIODevice::ReadOnly));
  const QJsonObject root = QJsonDocument::fromJson(file.readAll()).object();
  const QJsonObject detection = root.value("detection").toObject();
  QCOMPARE(detection.value("frames").toInt(), 12);
  QVERIFY2(detection.value("frames_all_identities_right").toDouble() > 0.9, run.out.constData());
  QCOMPARE(detection.value("frames_wrong_identity_valid_pose").toDouble(), 0.0);
  QCOMPARE(detection.value("frames_wrong_identity_invalid_pose").toDouble(), 0.0);
  QCOMPARE(detection.value("frames_ambiguous").toDouble(), 0.0);
  QVERIFY(root.value("table1").toObject().value("5+").toObject().value("count").toInt() > 0);
}

// With a filter, eval scores the filter's pose beside the solver's: its own Table 1 and NEES
// (key "filtered"); without one there is no such block.
void TestCli::evalScoresTheFiltersPose() {
  const QString json = work_.filePath("eval-kalman.json");
  const Run run = runCli({"eval", "--input", sequence(), "--tracking", "--filter", "kalman", "--json", json});
  QVERIFY2(run.exit_code == 0, run.err.constData());
  QVERIFY(run.out.contains("The filter's pose"));
  QFile file(json);
  QVERIFY(file.open(QIODevice::ReadOnly));
  const QJsonObject root = QJsonDocument::fromJson(file.readAll()).object();
  const QJsonObject filtered = root.value("filtered").toObject();
  QVERIFY(filtered.value("table1").toObject().value("3+").toObject().value("count").toInt() > 0);
  const QJsonObject nees = filtered.value("nees").toObject().value("3+").toObject();
  QVERIFY(nees.value("count").toInt() > 0 && nees.contains("mean") && nees.contains("band_low"));

  const QString plain = work_.filePath("eval-no-filter.json");
  const Run unfiltered = runCli({"eval", "--input", sequence(), "--tracking", "--json", plain});
  QVERIFY2(unfiltered.exit_code == 0, unfiltered.err.constData());
  QFile plain_file(plain);
  QVERIFY(plain_file.open(QIODevice::ReadOnly));
  QVERIFY(!QJsonDocument::fromJson(plain_file.readAll()).object().contains("filtered"));
}

// --single-frame solves every frame alone: the rows of frames 6-11 are the same whether the
// run starts at frame 0 or at frame 6.
// The exposure of a simulated run: an operator's schedule file is followed frame by frame; the
// oracle only when asked; contradictory or bad choices are refused with the option named.
void TestCli::simulateExposureIsChosen() {
  const QString schedule = work_.filePath("exposure-schedule.csv");
  {
    QFile file(schedule);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("from_frame,exposure_us\n0,250\n2,4000\n");
  }
  const QString directory = work_.filePath("scheduled-seq");
  const Run run = runCli({"simulate", "--scenario", "static", "--frames", "3", "--exposure-schedule", schedule, "--out",
                          directory});
  QVERIFY2(run.exit_code == 0, run.err.constData());
  QFile frames(directory + "/frames.csv");
  QVERIFY(frames.open(QIODevice::ReadOnly));
  const QList<QByteArray> lines = frames.readAll().split('\n');
  QVERIFY(lines.size() >= 4);
  QCOMPARE(lines[1].split(',').value(2).toDouble(), 250.0);
  QCOMPARE(lines[3].split(',').value(2).toDouble(), 4000.0);
  const Run truth = runCli({"simulate", "--scenario", "static", "--frames", "1", "--exposure", "truth", "--out",
                            work_.filePath("truth-seq")});
  QVERIFY2(truth.exit_code == 0, truth.err.constData());
  const Run bad_mode = runCli({"simulate", "--exposure", "guess", "--out", work_.filePath("y")});
  QCOMPARE(bad_mode.exit_code, 2);
  QVERIFY(bad_mode.err.contains("--exposure"));
  const Run both = runCli({"simulate", "--exposure-us", "100", "--exposure-schedule", schedule, "--out", work_.filePath("z")});
  QCOMPARE(both.exit_code, 2);
  const Run no_operator = runCli({"simulate", "--scenario", "docking", "--frames", "1", "--exposure", "operator", "--out",
                                  work_.filePath("w")});
  QVERIFY(no_operator.exit_code != 0);
  QVERIFY2(no_operator.err.contains("no operator"), no_operator.err.constData());
}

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
