// RecordingWriter: a recording is a sequence directory that reads back frame for frame (pixels,
// timestamps, exposures exact), with its results and manifest; a full queue is counted, a full
// disk stops the recording with the reason while the caller goes on, and nothing is overwritten.
#include <QtTest>

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <opencv2/core.hpp>

#include "docksight/io/csv.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/io/recording_writer.hpp"
#include "docksight/io/sequence.hpp"
#include "file_size_limit.hpp"

using namespace docksight::core;

namespace {

CameraModel cameraFor(int width, int height, PixelFormat format) {
  CameraModel camera;
  camera.width_px = width;
  camera.height_px = height;
  camera.fx_px = camera.fy_px = 800.0;
  camera.p0_px = width / 2.0;
  camera.q0_px = height / 2.0;
  camera.pixel_format = format;
  return camera;
}

UuvModel testUuv() {
  auto uuv = loadUuvModel(DOCKSIGHT_RESOURCE_DIR "/models/iver2-5led.json");
  return uuv ? uuv.value() : UuvModel{};
}

// A frame of noise (which compresses badly, as a camera's does) with exact, awkward metadata.
std::shared_ptr<const FrameResult> resultFor(std::uint64_t sequence, int cv_type, int significant_bits, int width,
                                             int height, const UuvModel* truth_for, bool exposure_known = true) {
  auto frame = std::make_shared<Frame>();
  frame->image = cv::Mat(height, width, cv_type);
  cv::RNG rng(static_cast<std::uint64_t>(sequence) + 17);
  const double top = std::ldexp(1.0, significant_bits);
  rng.fill(frame->image, cv::RNG::UNIFORM, 0.0, top);
  frame->sequence = sequence;
  frame->timestamp_ns = 1'700'000'000'123'456'789LL + static_cast<std::int64_t>(sequence) * 33'333'333LL;
  frame->exposure_us = 1234.5678901234567 + static_cast<double>(sequence) / 3.0;
  frame->gain_db = 0.1 * static_cast<double>(sequence);
  frame->significant_bits = significant_bits;
  frame->exposure_known = exposure_known;
  if (truth_for) {
    auto truth = std::make_shared<GroundTruth>();
    truth->pose.position_m = Eigen::Vector3d(0.1, -0.2, 9.0 - 0.01 * static_cast<double>(sequence));
    for (const auto& led : truth_for->leds) truth->leds.push_back({led.id, true, Eigen::Vector2d(100.5, 80.25)});
    frame->truth = truth;
  }
  auto result = std::make_shared<FrameResult>();
  result->frame = frame;
  result->sequence = frame->sequence;
  result->timestamp_ns = frame->timestamp_ns;
  result->exposure_us = frame->exposure_us;
  Detection detection;
  detection.centroid_px = {12.5, 7.25};
  detection.area_px = 9.0;
  detection.certainty = 0.8;
  detection.detectors = {"threshold"};
  result->detections = {detection};
  return result;
}

QJsonObject manifestOf(const QString& directory) {
  QFile file(directory + "/recording.json");
  if (!file.open(QIODevice::ReadOnly)) return {};
  return QJsonDocument::fromJson(file.readAll()).object();
}

std::size_t csvRows(const QString& path) {
  auto table = readCsv(path.toStdString());
  return table ? table->rows.size() : 0;
}

}  // namespace

class TestRecordingWriter final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void readsBackFrameForFrame_data();
  void readsBackFrameForFrame();
  void fullQueueIsCountedNeverSilent();
  void waitingForRoomRecordsEverything();
  void fullDiskStopsTheRecordingWithTheReason();
  void refusesToRecordOverAnything_data();
  void refusesToRecordOverAnything();
  void framesMustKeepTheirFormatAndOrder();
};

void TestRecordingWriter::readsBackFrameForFrame_data() {
  QTest::addColumn<int>("cv_type");
  QTest::addColumn<int>("significant_bits");
  QTest::addColumn<bool>("with_truth");
  QTest::addColumn<bool>("exposure_known");
  QTest::newRow("mono8 with truth") << CV_8UC1 << 8 << true << true;
  QTest::newRow("mono 12 of 16 bits") << CV_16UC1 << 12 << false << true;
  QTest::newRow("mono16") << CV_16UC1 << 16 << true << true;
  QTest::newRow("colour bgr8") << CV_8UC3 << 8 << false << true;
  QTest::newRow("colour, exposure unknown (a video file)") << CV_8UC3 << 8 << false << false;
}

void TestRecordingWriter::readsBackFrameForFrame() {
  QFETCH(int, cv_type);
  QFETCH(int, significant_bits);
  QFETCH(bool, with_truth);
  QFETCH(bool, exposure_known);
  QTemporaryDir dir;
  const QString directory = dir.filePath("recording");
  const UuvModel uuv = testUuv();
  QVERIFY(!uuv.leds.empty());
  // The believed camera says mono8; the writer states what the frames are.
  QJsonObject description;
  description["source"] = "test";
  QJsonObject configuration;
  configuration["source"] = "simulator";
  auto writer = RecordingWriter::start(directory.toStdString(), cameraFor(64, 48, PixelFormat::Mono8), uuv,
                                       description, configuration);
  QVERIFY2(writer, writer.isOk() ? "" : writer.error().c_str());
  std::vector<std::shared_ptr<const FrameResult>> submitted;
  for (std::uint64_t sequence : {3u, 4u, 7u, 8u, 20u}) {  // gaps stay visible in the frame numbers
    submitted.push_back(
        resultFor(sequence, cv_type, significant_bits, 64, 48, with_truth ? &uuv : nullptr, exposure_known));
    QVERIFY(writer.value()->submit(submitted.back(), RecordingWriter::Submit::WaitForRoom));
  }
  const Status finished = writer.value()->finish();
  QVERIFY2(finished, finished.message().c_str());
  const RecordingStats stats = writer.value()->stats();
  QCOMPARE(stats.frames_written, std::uint64_t{5});
  QCOMPARE(stats.frames_overflowed, std::uint64_t{0});
  QVERIFY(stats.bytes_written > 0);

  auto reader = SequenceReader::open(directory.toStdString());
  QVERIFY2(reader, reader.isOk() ? "" : reader.error().c_str());
  QCOMPARE(reader.value()->frameCount(), std::size_t{5});
  QCOMPARE(reader.value()->hasTruth(), with_truth);
  for (std::size_t i = 0; i < submitted.size(); ++i) {
    auto frame = reader.value()->read(i);
    QVERIFY2(frame, frame.isOk() ? "" : frame.error().c_str());
    const Frame& original = *submitted[i]->frame;
    const Frame& read = *frame.value();
    QCOMPARE(read.sequence, original.sequence);
    QCOMPARE(read.timestamp_ns, original.timestamp_ns);
    QCOMPARE(read.exposure_known, exposure_known);
    if (exposure_known) {
      QCOMPARE(read.exposure_us, original.exposure_us);  // exactly, not to the written decimals
      QCOMPARE(read.gain_db, original.gain_db);
    }
    QCOMPARE(read.significant_bits, original.significant_bits);
    QCOMPARE(read.image.type(), original.image.type());
    QCOMPARE(cv::norm(read.image, original.image, cv::NORM_INF), 0.0);  // lossless
    if (with_truth) QVERIFY(std::abs(read.truth->pose.position_m.z() - original.truth->pose.position_m.z()) < 1e-6);
  }
  QCOMPARE(csvRows(directory + "/results.csv"), std::size_t{5});
  QCOMPARE(csvRows(directory + "/detections.csv"), std::size_t{5});
  QVERIFY(QFile::exists(directory + "/configuration.json"));
  const QJsonObject manifest = manifestOf(directory);
  QCOMPARE(manifest.value("format").toString(), QString("docksight-recording"));
  QCOMPARE(manifest.value("version").toInt(), 1);
  QCOMPARE(manifest.value("status").toString(), QString("complete"));
  QCOMPARE(manifest.value("source").toString(), QString("test"));
  QCOMPARE(manifest.value("frames").toObject().value("written").toInt(), 5);
  QCOMPARE(manifest.value("frames").toObject().value("refused_queue_full").toInt(), 0);
  QCOMPARE(manifest.value("files").toObject().contains("truth"), with_truth);
}

// Frames submitted faster than the disk takes them are refused and counted, never lost
// silently: every submitted frame is either in frames.csv or in a count.
void TestRecordingWriter::fullQueueIsCountedNeverSilent() {
  QTemporaryDir dir;
  const QString directory = dir.filePath("recording");
  RecordingOptions options;
  options.queue_frames = 2;
  options.png_compression = 9;  // slow on purpose: the writer falls behind at once
  auto writer = RecordingWriter::start(directory.toStdString(), cameraFor(1392, 1040, PixelFormat::Mono8), testUuv(),
                                       {}, {}, options);
  QVERIFY(writer);
  std::uint64_t taken = 0;
  for (std::uint64_t sequence = 0; sequence < 12; ++sequence)
    if (writer.value()->submit(resultFor(sequence, CV_8UC1, 8, 1392, 1040, nullptr))) ++taken;
  QVERIFY(writer.value()->finish());
  const RecordingStats stats = writer.value()->stats();
  QCOMPARE(stats.frames_submitted, std::uint64_t{12});
  QCOMPARE(stats.frames_written, taken);
  QCOMPARE(stats.frames_written + stats.frames_overflowed, std::uint64_t{12});
  QVERIFY(stats.frames_overflowed > 0);
  QCOMPARE(stats.queue_high_water, std::size_t{2});
  QCOMPARE(csvRows(directory + "/frames.csv"), static_cast<std::size_t>(taken));
  const QJsonObject frames = manifestOf(directory).value("frames").toObject();
  QCOMPARE(frames.value("refused_queue_full").toInteger(), static_cast<qint64>(stats.frames_overflowed));
  QCOMPARE(frames.value("written").toInteger(), static_cast<qint64>(taken));
}

void TestRecordingWriter::waitingForRoomRecordsEverything() {
  QTemporaryDir dir;
  RecordingOptions options;
  options.queue_frames = 1;
  auto writer = RecordingWriter::start(dir.filePath("recording").toStdString(), cameraFor(320, 240, PixelFormat::Mono8),
                                       testUuv(), {}, {}, options);
  QVERIFY(writer);
  for (std::uint64_t sequence = 0; sequence < 20; ++sequence)
    QVERIFY(writer.value()->submit(resultFor(sequence, CV_8UC1, 8, 320, 240, nullptr),
                                   RecordingWriter::Submit::WaitForRoom));
  QVERIFY(writer.value()->finish());
  QCOMPARE(writer.value()->stats().frames_written, std::uint64_t{20});
  QCOMPARE(writer.value()->stats().frames_overflowed, std::uint64_t{0});
}

// The disk fills part-way: the recording stops and says why; later submits return at once and
// are counted; what was recorded before still opens and reads.
void TestRecordingWriter::fullDiskStopsTheRecordingWithTheReason() {
  QTemporaryDir dir;
  const QString directory = dir.filePath("recording");
  auto writer = RecordingWriter::start(directory.toStdString(), cameraFor(320, 240, PixelFormat::Mono8), testUuv(),
                                       {}, {});
  QVERIFY(writer);
  for (std::uint64_t sequence = 0; sequence < 3; ++sequence)
    QVERIFY(writer.value()->submit(resultFor(sequence, CV_8UC1, 8, 320, 240, nullptr),
                                   RecordingWriter::Submit::WaitForRoom));
  QTRY_COMPARE_WITH_TIMEOUT(writer.value()->stats().frames_written, std::uint64_t{3}, 60000);
  {
    FileSizeLimit full(20'000);  // a frame of noise is about 77 kB
    QVERIFY(full.active());
    QVERIFY(writer.value()->submit(resultFor(3, CV_8UC1, 8, 320, 240, nullptr), RecordingWriter::Submit::WaitForRoom));
    QTRY_VERIFY_WITH_TIMEOUT(writer.value()->stats().failed, 60000);
  }
  const RecordingStats failed = writer.value()->stats();
  QVERIFY2(QString::fromStdString(failed.error).contains("000003.png"), failed.error.c_str());
  QVERIFY2(QString::fromStdString(failed.error).contains("write failed"), failed.error.c_str());
  QVERIFY(!writer.value()->submit(resultFor(4, CV_8UC1, 8, 320, 240, nullptr)));
  QVERIFY(!writer.value()->submit(resultFor(5, CV_8UC1, 8, 320, 240, nullptr), RecordingWriter::Submit::WaitForRoom));
  const Status finished = writer.value()->finish();
  QVERIFY(!finished);
  QCOMPARE(writer.value()->stats().frames_after_failure, std::uint64_t{2});
  QCOMPARE(manifestOf(directory).value("status").toString(), QString("failed"));
  QVERIFY(manifestOf(directory).value("error").toString().contains("000003.png"));
  auto reader = SequenceReader::open(directory.toStdString());
  QVERIFY2(reader, reader.isOk() ? "" : reader.error().c_str());
  QCOMPARE(reader.value()->frameCount(), std::size_t{3});
  for (std::size_t i = 0; i < 3; ++i) QVERIFY(reader.value()->read(i));
  QVERIFY(!QFile::exists(directory + "/frames/000003.png"));
}

void TestRecordingWriter::refusesToRecordOverAnything_data() {
  QTest::addColumn<QString>("setup");
  QTest::addColumn<QString>("reason");
  QTest::newRow("a directory with files") << "nonempty" << "is not empty";
  QTest::newRow("a regular file") << "file" << "is not a directory";
  QTest::newRow("below a regular file") << "below-file" << "cannot";
}

void TestRecordingWriter::refusesToRecordOverAnything() {
  QFETCH(QString, setup);
  QFETCH(QString, reason);
  QTemporaryDir dir;
  QString target = dir.filePath("recording");
  if (setup == "nonempty") {
    QVERIFY(QDir().mkpath(target));
    QFile keep(target + "/notes.txt");
    QVERIFY(keep.open(QIODevice::WriteOnly));
    keep.write("trial notes\n");
  } else {
    QFile file(target);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("x");
    if (setup == "below-file") target += "/inside";
  }
  auto writer = RecordingWriter::start(target.toStdString(), cameraFor(64, 48, PixelFormat::Mono8), testUuv(), {}, {});
  QVERIFY(!writer);
  QVERIFY2(QString::fromStdString(writer.error()).contains(reason), writer.error().c_str());
  if (setup == "nonempty") QVERIFY(QFile::exists(dir.filePath("recording/notes.txt")));
}

void TestRecordingWriter::framesMustKeepTheirFormatAndOrder() {
  QTemporaryDir dir;
  for (const char* change : {"format", "order"}) {
    const QString directory = dir.filePath(change);
    auto writer = RecordingWriter::start(directory.toStdString(), cameraFor(64, 48, PixelFormat::Mono8), testUuv(),
                                         {}, {});
    QVERIFY(writer);
    QVERIFY(writer.value()->submit(resultFor(5, CV_8UC1, 8, 64, 48, nullptr), RecordingWriter::Submit::WaitForRoom));
    if (std::string(change) == "format")
      QVERIFY(writer.value()->submit(resultFor(6, CV_16UC1, 16, 64, 48, nullptr), RecordingWriter::Submit::WaitForRoom));
    else
      QVERIFY(writer.value()->submit(resultFor(5, CV_8UC1, 8, 64, 48, nullptr), RecordingWriter::Submit::WaitForRoom));
    const Status finished = writer.value()->finish();
    QVERIFY(!finished);
    QVERIFY2(QString::fromStdString(finished.message()).contains(std::string(change) == "format" ? "mono16" : "follow"),
             finished.message().c_str());
    auto reader = SequenceReader::open(directory.toStdString());
    QVERIFY(reader);
    QCOMPARE(reader.value()->frameCount(), std::size_t{1});
  }
}

QTEST_GUILESS_MAIN(TestRecordingWriter)
#include "tst_recording_writer.moc"
