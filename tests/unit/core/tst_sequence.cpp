// Sequence directories: what SequenceWriter writes, SequenceReader reads back exactly, and
// damaged directories are refused with the reason.
#include <QtTest>

#include <QTemporaryDir>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "docksight/io/model_files.hpp"
#include "docksight/io/sequence.hpp"
#include "docksight/units.hpp"

using namespace docksight::core;

namespace {

UuvModel twoLedModel() {
  UuvModel uuv;
  uuv.name = "test";
  Led nose;
  nose.id = "nose";
  nose.position_m = {0.75, 0.0, 0.0};
  Led tail;
  tail.id = "tail";
  tail.position_m = {-0.6, 0.0, 0.2};
  uuv.leds = {nose, tail};
  return uuv;
}

FramePtr makeFrame(std::uint64_t index, int cv_type, int bits, bool with_truth) {
  auto frame = std::make_shared<Frame>();
  frame->image = cv::Mat(40, 60, cv_type);
  cv::randu(frame->image, 0, bits == 8 ? 255 : (1 << bits) - 1);
  frame->sequence = index;
  frame->timestamp_ns = static_cast<std::int64_t>(index) * 40'000'000 + 123;
  frame->exposure_us = 1000.0 + static_cast<double>(index);
  frame->gain_db = 3.5;
  frame->significant_bits = bits;
  if (with_truth) {
    auto truth = std::make_shared<GroundTruth>();
    truth->pose.position_m = {5.0 + static_cast<double>(index), 0.1, -0.2};
    truth->pose.yaw_rad = degToRad(170.0);
    truth->leds = {{"nose", true, {30.25, 20.5}}, {"tail", false, {10.0, 5.0}}};
    frame->truth = truth;
  }
  return frame;
}

CameraModel smallCamera() { return CameraModel(60, 40, 30.0, 20.0, 80.0, 80.0); }

}  // namespace

class TestSequence final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void roundTrip_data();
  void roundTrip();
  void refusesToOverwrite();
  void damagedDirectories_data();
  void damagedDirectories();
  void pngHeaderIsCheckedFirst();
  void readPastEndIsEndOfStream();
};

void TestSequence::roundTrip_data() {
  QTest::addColumn<int>("cv_type");
  QTest::addColumn<int>("bits");
  QTest::addColumn<bool>("with_truth");
  QTest::newRow("mono8 with truth") << CV_8UC1 << 8 << true;
  QTest::newRow("mono16 12-bit") << CV_16UC1 << 12 << false;
  QTest::newRow("bgr8") << CV_8UC3 << 8 << true;
}

void TestSequence::roundTrip() {
  QFETCH(int, cv_type);
  QFETCH(int, bits);
  QFETCH(bool, with_truth);
  QTemporaryDir dir;
  const std::string path = dir.filePath("seq").toStdString();
  auto writer = SequenceWriter::create(path, smallCamera(), twoLedModel());
  QVERIFY2(writer, writer.isOk() ? "" : writer.error().c_str());
  std::vector<FramePtr> written;
  for (std::uint64_t i = 0; i < 3; ++i) {
    written.push_back(makeFrame(i, cv_type, bits, with_truth));
    QVERIFY(writer.value()->write(*written.back()));
  }
  QVERIFY(writer.value()->finish());

  auto reader = SequenceReader::open(path);
  QVERIFY2(reader, reader.isOk() ? "" : reader.error().c_str());
  QCOMPARE(reader.value()->frameCount(), std::size_t{3});
  QCOMPARE(reader.value()->hasTruth(), with_truth);
  QCOMPARE(reader.value()->uuv().leds.size(), std::size_t{2});
  for (std::size_t i = 0; i < 3; ++i) {
    auto frame = reader.value()->read(i);
    QVERIFY(frame);
    const FramePtr& f = frame.value();
    QCOMPARE(f->image.type(), cv_type);
    QCOMPARE(cv::norm(f->image, written[i]->image, cv::NORM_INF), 0.0);
    QCOMPARE(f->exposure_us, written[i]->exposure_us);
    QCOMPARE(f->gain_db, 3.5);
    QCOMPARE(f->significant_bits, bits);
    QVERIFY(std::llabs(f->timestamp_ns - written[i]->timestamp_ns) <= 1);
    if (with_truth) {
      QVERIFY(f->truth);
      QVERIFY((f->truth->pose.position_m - written[i]->truth->pose.position_m).norm() < 1e-6);
      QVERIFY(std::abs(f->truth->pose.yaw_rad - written[i]->truth->pose.yaw_rad) < 1e-6);
      QCOMPARE(f->truth->leds[0].visible, true);
      QCOMPARE(f->truth->leds[1].visible, false);
      QVERIFY((f->truth->leds[0].pixel - Eigen::Vector2d(30.25, 20.5)).norm() < 1e-4);
    } else {
      QVERIFY(!f->truth);
    }
  }
}

void TestSequence::refusesToOverwrite() {
  QTemporaryDir dir;
  const std::string path = dir.filePath("seq").toStdString();
  auto first = SequenceWriter::create(path, smallCamera(), twoLedModel());
  QVERIFY(first);
  QVERIFY(first.value()->write(*makeFrame(0, CV_8UC1, 8, false)));
  QVERIFY(first.value()->finish());
  // A sequence is never written over, not even when asked to write into a full directory.
  for (const bool into_non_empty : {false, true}) {
    const auto again = SequenceWriter::create(path, smallCamera(), twoLedModel(), into_non_empty);
    QVERIFY(!again);
    QVERIFY(QString::fromStdString(again.error()).contains("already holds a sequence"));
  }
  // Another directory with files in it: only when asked.
  const std::string other = dir.filePath("other").toStdString();
  QVERIFY(QDir().mkpath(QString::fromStdString(other)));
  QFile note(QString::fromStdString(other + "/camera.json"));
  QVERIFY(note.open(QIODevice::WriteOnly));
  note.write("{\"keep\": true}");
  note.close();
  const auto refused = SequenceWriter::create(other, smallCamera(), twoLedModel());
  QVERIFY(!refused);
  QVERIFY2(QString::fromStdString(refused.error()).contains("not empty"), refused.error().c_str());
  QVERIFY(note.open(QIODevice::ReadOnly));
  QCOMPARE(note.readAll(), QByteArray("{\"keep\": true}"));  // untouched
  note.close();
  QVERIFY(SequenceWriter::create(other, smallCamera(), twoLedModel(), true));
  // A dropped writer (a failed run) leaves no frames.csv: no half sequence.
  QVERIFY(!QFile::exists(QString::fromStdString(other + "/frames.csv")));
}

void TestSequence::damagedDirectories_data() {
  QTest::addColumn<QString>("damage");
  QTest::addColumn<QString>("expected");
  QTest::newRow("no camera.json") << "rm camera.json" << "camera.json: no such file";
  QTest::newRow("bad frames.csv number") << "frames.csv=frame,timestamp_s,exposure_us,gain_db\n0,abc,1,0\n" << "invalid number";
  QTest::newRow("frames.csv missing column") << "frames.csv=frame,timestamp_s,gain_db\n0,0,0\n" << "missing column 'exposure_us'";
  QTest::newRow("truth header mismatch") << "truth.csv=frame,x_m\n0,1\n" << "header does not match";
  QTest::newRow("truth row missing") << "truth.csv=frame,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg,nose_visible,nose_u_px,nose_v_px,tail_visible,tail_u_px,tail_v_px\n"
                                     << "no row for frame 0";
  QTest::newRow("ragged row") << "frames.csv=frame,timestamp_s,exposure_us,gain_db\n0,0,1\n" << "has 3 fields";
  // Found by fuzzing: frame numbers past 2^64 once reached an undefined cast.
  QTest::newRow("frame number 1e20") << "frames.csv=frame,timestamp_s,exposure_us,gain_db\n1e20,0,0,0\n"
                                     << "'frame' must be a whole number from 0 to";
  QTest::newRow("truth frame number 1e20")
      << "truth.csv=frame,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg,nose_visible,nose_u_px,nose_v_px,tail_visible,tail_u_px,tail_v_px\n"
         "1e20,5,0,0,0,0,170,1,30,20,0,10,5\n"
      << "'frame' must be a whole number from 0 to";
}

void TestSequence::damagedDirectories() {
  QFETCH(QString, damage);
  QFETCH(QString, expected);
  QTemporaryDir dir;
  const std::string path = dir.filePath("seq").toStdString();
  {
    auto writer = SequenceWriter::create(path, smallCamera(), twoLedModel());
    QVERIFY(writer);
    QVERIFY(writer.value()->write(*makeFrame(0, CV_8UC1, 8, true)));
    QVERIFY(writer.value()->finish());
  }
  if (damage.startsWith("rm ")) {
    QVERIFY(QFile::remove(QString::fromStdString(path) + "/" + damage.mid(3)));
  } else {
    const QString name = damage.section('=', 0, 0);
    QFile file(QString::fromStdString(path) + "/" + name);
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write(damage.section('=', 1).toUtf8());
  }
  const auto reader = SequenceReader::open(path);
  QVERIFY(!reader);
  QVERIFY2(QString::fromStdString(reader.error()).contains(expected), reader.error().c_str());
}

// The PNG header is read before any pixel: a header claiming a huge image (found by fuzzing:
// 45 bytes asking for 3 GiB) or another size than the camera's is refused as it stands.
void TestSequence::pngHeaderIsCheckedFirst() {
  const auto header = [](std::uint32_t width, std::uint32_t height) {
    std::vector<std::uint8_t> bytes{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
    for (std::uint32_t v : {width, height})
      for (int shift : {24, 16, 8, 0}) bytes.push_back(static_cast<std::uint8_t>(v >> shift));
    for (std::uint8_t b : {8, 2, 0, 0, 0, 0, 0, 0, 0}) bytes.push_back(b);  // depth, colour type, ..., CRC
    return bytes;
  };
  const auto huge = decodeFrameImage(header(32768, 32768), "huge.png");
  QVERIFY(!huge);
  QVERIFY2(QString::fromStdString(huge.error()).contains("more than DockSight handles"), huge.error().c_str());
  const auto other_size = decodeFrameImage(header(640, 480), "other.png", cv::Size(60, 40));
  QVERIFY(!other_size);
  QVERIFY2(QString::fromStdString(other_size.error()).contains("image is 640x480, camera.json says 60x40"),
           other_size.error().c_str());
  const std::vector<std::uint8_t> text{'n', 'o', 't', ' ', 'a', ' ', 'P', 'N', 'G'};
  QVERIFY(!decodeFrameImage(text, "text.png"));
  std::vector<std::uint8_t> encoded;
  QVERIFY(cv::imencode(".png", cv::Mat(40, 60, CV_16UC1, cv::Scalar(1234)), encoded));
  const auto decoded = decodeFrameImage(encoded, "good.png", cv::Size(60, 40));
  QVERIFY2(decoded, decoded.isOk() ? "" : decoded.error().c_str());
  QCOMPARE(decoded->type(), CV_16UC1);
  QCOMPARE(decoded->at<std::uint16_t>(3, 4), std::uint16_t{1234});
}

void TestSequence::readPastEndIsEndOfStream() {
  QTemporaryDir dir;
  const std::string path = dir.filePath("seq").toStdString();
  auto writer = SequenceWriter::create(path, smallCamera(), twoLedModel());
  QVERIFY(writer);
  QVERIFY(writer.value()->write(*makeFrame(0, CV_8UC1, 8, false)));
  QVERIFY(writer.value()->finish());
  auto reader = SequenceReader::open(path);
  QVERIFY(reader);
  const auto past = reader.value()->read(1);
  QVERIFY(!past);
  QCOMPARE(past.status().code(), StatusCode::EndOfStream);
}

QTEST_GUILESS_MAIN(TestSequence)
#include "tst_sequence.moc"
