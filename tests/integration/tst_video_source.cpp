// The video source plugin: lossless videos made here with OpenCV's writer and folders of PNG
// and TIFF frames play back with their pixels, order and timestamps; exposure is marked
// unknown; bad inputs give errors that name the file.
#include <QtTest>

#include <QFile>
#include <QTemporaryDir>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "docksight/plugin_registry.hpp"

using namespace docksight::core;

namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 48;

// Frame i of a test input: noise that differs from frame to frame (so that order and
// pixel equality are both checked), with i itself in the first pixel for readable failures.
cv::Mat testImage(int index, int type) {
  cv::Mat image(kHeight, kWidth, type);
  cv::RNG rng(static_cast<std::uint64_t>(1000 + index));
  const double top = CV_MAT_DEPTH(type) == CV_16U ? 65535.0 : 255.0;
  rng.fill(image, cv::RNG::UNIFORM, 0.0, top);
  if (image.channels() == 1) {
    if (image.depth() == CV_16U) image.at<std::uint16_t>(0, 0) = static_cast<std::uint16_t>(index);
    else image.at<std::uint8_t>(0, 0) = static_cast<std::uint8_t>(index);
  }
  return image;
}

bool identical(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

// The first lossless codec OpenCV's FFmpeg backend writes here, as (fourcc, extension).
std::optional<std::pair<int, QString>> losslessCodec(const QString& directory) {
  for (const auto& [fourcc, extension] :
       {std::pair{cv::VideoWriter::fourcc('F', 'F', 'V', '1'), QStringLiteral(".mkv")},
        {cv::VideoWriter::fourcc('H', 'F', 'Y', 'U'), QStringLiteral(".avi")}}) {
    const std::string probe = (directory + "/probe" + extension).toStdString();
    cv::VideoWriter writer(probe, cv::CAP_FFMPEG, fourcc, 25.0, cv::Size(kWidth, kHeight), true);
    if (writer.isOpened()) return std::pair{fourcc, extension};
  }
  return std::nullopt;
}

struct Clip final {
  QString path;
  std::vector<cv::Mat> frames;  // BGR, as written
};

std::optional<Clip> writeClip(const QString& directory, int frames, double fps) {
  const auto codec = losslessCodec(directory);
  if (!codec) return std::nullopt;
  Clip clip;
  clip.path = directory + "/clip" + codec->second;
  cv::VideoWriter writer(clip.path.toStdString(), cv::CAP_FFMPEG, codec->first, fps, cv::Size(kWidth, kHeight), true);
  if (!writer.isOpened()) return std::nullopt;
  for (int i = 0; i < frames; ++i) {
    clip.frames.push_back(testImage(i, CV_8UC3));
    writer.write(clip.frames.back());
  }
  writer.release();
  return clip;
}

class Player final {
 public:
  Player() : registry_(PluginContext{DOCKSIGHT_RESOURCE_DIR, {}}) {
    registry_.loadDirectory(PluginRegistry::defaultPluginDirectory());
  }

  // Configures, opens and starts the source; the first failure's message otherwise.
  Result<std::unique_ptr<FrameSource>> start(const ParameterSet& parameters) {
    auto source = registry_.createSource("video");
    if (!source) return source.status();
    if (auto s = source.value()->configure(parameters); !s) return s;
    if (auto s = source.value()->open(); !s) return s;
    if (auto s = source.value()->start(); !s) return s;
    return source;
  }

 private:
  PluginRegistry registry_;
};

ParameterSet parametersFor(const QString& path) {
  ParameterSet parameters;
  parameters.set("path", path.toStdString());
  return parameters;
}

void writeFile(const QString& path, const QByteArray& contents) {
  QFile file(path);
  QVERIFY(file.open(QIODevice::WriteOnly));
  file.write(contents);
}

}  // namespace

class TestVideoSource final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    QVERIFY(work_.isValid());
    clip_ = writeClip(work_.path(), 6, 25.0);
    if (!clip_) qWarning("no lossless video writer in this OpenCV build:\n%s", cv::getBuildInformation().c_str());
  }

  void videoPlaysEveryFrame_data() {
    QTest::addColumn<QString>("pixel_format");
    QTest::addColumn<int>("type");
    QTest::newRow("keep: colour stays BGR") << "keep" << CV_8UC3;
    QTest::newRow("bgr8") << "bgr8" << CV_8UC3;
    QTest::newRow("mono8") << "mono8" << CV_8UC1;
    QTest::newRow("mono") << "mono" << CV_8UC1;
  }

  void videoPlaysEveryFrame() {
    QFETCH(QString, pixel_format);
    QFETCH(int, type);
    if (!clip_) QSKIP("OpenCV's FFmpeg backend writes neither FFV1 nor HuffYUV here");
    ParameterSet parameters = parametersFor(clip_->path);
    parameters.set("pixel_format", pixel_format.toStdString());
    auto source = player_.start(parameters);
    QVERIFY2(source, source.isOk() ? "" : source.error().c_str());
    const CameraModel camera = source.value()->cameraModel();
    QCOMPARE(camera.width_px, kWidth);
    QCOMPARE(camera.height_px, kHeight);
    QCOMPARE(toString(camera.pixel_format), toString(type == CV_8UC3 ? PixelFormat::Bgr8 : PixelFormat::Mono8));
    QVERIFY(!camera.validate());
    const SourceCapabilities capabilities = source.value()->capabilities();
    QVERIFY(!capabilities.live);
    QVERIFY(!capabilities.exposure_control);
    QVERIFY(!capabilities.gain_control);
    QCOMPARE(capabilities.frame_rate_hz, 25.0);
    QVERIFY(!source.value()->setExposure(1000.0));
    for (std::size_t i = 0; i < clip_->frames.size(); ++i) {
      auto frame = source.value()->grab();
      QVERIFY2(frame, frame.isOk() ? "" : frame.error().c_str());
      const Frame& f = *frame.value();
      cv::Mat expected = clip_->frames[i];
      if (type == CV_8UC1) cv::cvtColor(clip_->frames[i], expected, cv::COLOR_BGR2GRAY);
      QVERIFY2(identical(f.image, expected), qPrintable(QString("frame %1").arg(i)));
      QCOMPARE(f.sequence, static_cast<std::uint64_t>(i));
      QCOMPARE(f.timestamp_ns, static_cast<std::int64_t>(i) * 40'000'000);  // the container's, 25 fps
      QVERIFY(!f.exposure_known);
      QCOMPARE(f.significant_bits, 8);
      QVERIFY(frameProblem(f).empty());
    }
    QCOMPARE(source.value()->grab().status().code(), StatusCode::EndOfStream);
    QCOMPARE(source.value()->grab().status().code(), StatusCode::EndOfStream);
    (void)source.value()->stop();
    source.value()->close();
  }

  // start_frame skips the first frames; loop starts again at frame 0 with sequence numbers and
  // timestamps still increasing (one frame period after the last).
  void videoLoopsFromStartFrame_data() {
    QTest::addColumn<bool>("real_time");
    QTest::newRow("as fast as possible") << false;
    QTest::newRow("real time") << true;
  }

  void videoLoopsFromStartFrame() {
    QFETCH(bool, real_time);
    if (!clip_) QSKIP("OpenCV's FFmpeg backend writes neither FFV1 nor HuffYUV here");
    ParameterSet parameters = parametersFor(clip_->path);
    parameters.set("start_frame", 4);
    parameters.set("loop", true);
    parameters.set("real_time", real_time);
    auto source = player_.start(parameters);
    QVERIFY2(source, source.isOk() ? "" : source.error().c_str());
    const std::vector<int> expected_index{4, 5, 0, 1, 2, 3, 4, 5, 0};
    for (std::size_t n = 0; n < expected_index.size(); ++n) {
      auto frame = source.value()->grab();
      QVERIFY2(frame, frame.isOk() ? "" : frame.error().c_str());
      QVERIFY2(identical(frame.value()->image, clip_->frames[expected_index[n]]), qPrintable(QString::number(n)));
      QCOMPARE(frame.value()->sequence, static_cast<std::uint64_t>(4 + n));
      QCOMPARE(frame.value()->timestamp_ns, static_cast<std::int64_t>(4 + n) * 40'000'000);
    }
  }

  void startFramePastTheEndIsRefused() {
    if (!clip_) QSKIP("OpenCV's FFmpeg backend writes neither FFV1 nor HuffYUV here");
    ParameterSet parameters = parametersFor(clip_->path);
    parameters.set("start_frame", 6);
    auto source = player_.start(parameters);
    QVERIFY(!source);
    QVERIFY2(source.error().find("start_frame 6 is past the last frame (6 frames)") != std::string::npos,
             source.error().c_str());
  }

  // Folders: natural name order, 8/16-bit, mono/colour, PNG/TIFF, timestamps from frame_rate_hz.
  void folderPlaysInNaturalOrder_data() {
    QTest::addColumn<QString>("extension");
    QTest::addColumn<int>("stored_type");
    QTest::addColumn<QString>("pixel_format");
    QTest::addColumn<int>("delivered_type");
    QTest::newRow("png mono8") << ".png" << CV_8UC1 << "keep" << CV_8UC1;
    QTest::newRow("png mono16") << ".png" << CV_16UC1 << "keep" << CV_16UC1;
    QTest::newRow("png bgr8") << ".png" << CV_8UC3 << "keep" << CV_8UC3;
    QTest::newRow("png bgr16 as mono16") << ".png" << CV_16UC3 << "mono" << CV_16UC1;
    QTest::newRow("png bgr16 as bgr8") << ".png" << CV_16UC3 << "bgr8" << CV_8UC3;
    QTest::newRow("tiff mono8") << ".tif" << CV_8UC1 << "keep" << CV_8UC1;
    QTest::newRow("tiff mono16") << ".tiff" << CV_16UC1 << "keep" << CV_16UC1;
    QTest::newRow("tiff bgr8") << ".tif" << CV_8UC3 << "keep" << CV_8UC3;
    QTest::newRow("tiff mono16 as mono8") << ".tif" << CV_16UC1 << "mono8" << CV_8UC1;
    QTest::newRow("png mono8 as bgr8") << ".png" << CV_8UC1 << "bgr8" << CV_8UC3;
  }

  void folderPlaysInNaturalOrder() {
    QFETCH(QString, extension);
    QFETCH(int, stored_type);
    QFETCH(QString, pixel_format);
    QFETCH(int, delivered_type);
    QTemporaryDir folder;
    // Written out of order; names whose plain byte order differs from their number's.
    const std::vector<int> numbers{10, 2, 1, 11, 3, 20, 100};
    std::map<int, cv::Mat> stored;
    for (int number : numbers) {
      stored[number] = testImage(number, stored_type);
      const QString name = folder.filePath(QString("frame%1%2").arg(number).arg(extension));
      QVERIFY(cv::imwrite(name.toStdString(), stored[number]));
    }
    writeFile(folder.filePath("notes.txt"), "not a frame\n");
    ParameterSet parameters = parametersFor(folder.path());
    parameters.set("pixel_format", pixel_format.toStdString());
    parameters.set("frame_rate_hz", 10.0);
    auto source = player_.start(parameters);
    QVERIFY2(source, source.isOk() ? "" : source.error().c_str());
    QCOMPARE(source.value()->capabilities().frame_rate_hz, 10.0);
    const PixelFormat format = delivered_type == CV_16UC1  ? PixelFormat::Mono16
                               : delivered_type == CV_8UC3 ? PixelFormat::Bgr8
                                                           : PixelFormat::Mono8;
    QCOMPARE(toString(source.value()->cameraModel().pixel_format), toString(format));
    std::size_t index = 0;
    for (const auto& [number, image] : stored) {  // std::map: ascending numbers
      auto frame = source.value()->grab();
      QVERIFY2(frame, frame.isOk() ? "" : frame.error().c_str());
      const Frame& f = *frame.value();
      QCOMPARE(f.image.type(), delivered_type);
      cv::Mat expected = image;
      if (pixel_format == "mono" && image.channels() == 3) cv::cvtColor(image, expected, cv::COLOR_BGR2GRAY);
      if (pixel_format == "mono8") image.convertTo(expected, CV_8U, 1.0 / 257.0);
      if (pixel_format == "bgr8") {
        cv::Mat narrow = image;
        if (image.depth() == CV_16U) image.convertTo(narrow, CV_8U, 1.0 / 257.0);
        if (narrow.channels() == 1) cv::cvtColor(narrow, expected, cv::COLOR_GRAY2BGR);
        else expected = narrow;
      }
      QVERIFY2(identical(f.image, expected), qPrintable(QString("frame%1").arg(number)));
      QCOMPARE(f.sequence, static_cast<std::uint64_t>(index));
      QCOMPARE(f.timestamp_ns, static_cast<std::int64_t>(index) * 100'000'000);
      QCOMPARE(f.significant_bits, f.image.depth() == CV_16U ? 16 : 8);
      QVERIFY(!f.exposure_known);
      QVERIFY(frameProblem(f).empty());
      ++index;
    }
    QCOMPARE(source.value()->grab().status().code(), StatusCode::EndOfStream);
  }

  // Bad inputs: each error names the file and says what is wrong, at open or at the frame.
  void badInputsAreNamed_data() {
    QTest::addColumn<QString>("case_name");
    QTest::addColumn<QStringList>("expected");  // "@" stands for the test directory
    QTest::newRow("missing file") << "missing" << QStringList{"@/missing.avi", "no such file or directory"};
    QTest::newRow("not a video") << "text" << QStringList{"@/notes.avi", "not a video file"};
    QTest::newRow("empty folder") << "empty" << QStringList{"@/empty", "holds no PNG or TIFF frames"};
    QTest::newRow("mixed sizes") << "mixed"
                                 << QStringList{"@/mixed/frame2.png", "32x24 mono8", "@/mixed/frame1.png",
                                                "64x48 mono8", "first one's size and type"};
    QTest::newRow("mixed types") << "types"
                                 << QStringList{"@/types/frame2.png", "64x48 mono16", "first one's size and type"};
    QTest::newRow("unreadable image") << "unreadable"
                                      << QStringList{"@/unreadable/frame2.png", "not a readable PNG or TIFF image"};
    QTest::newRow("16-bit colour kept") << "bgr16" << QStringList{"@/bgr16/frame1.png", "16-bit colour"};
    QTest::newRow("camera model of another size")
        << "camera size" << QStringList{"@/camera-100x80.json", "describes 100x80", "64x48"};
    QTest::newRow("camera model of another pixel format")
        << "camera format" << QStringList{"@/camera-bgr8.json", "states pixel_format bgr8", "delivers mono8"};
    QTest::newRow("broken camera model") << "camera broken" << QStringList{"@/camera-broken.json"};
  }

  void badInputsAreNamed() {
    QFETCH(QString, case_name);
    QFETCH(QStringList, expected);
    QTemporaryDir dir;
    const QString root = dir.path();
    auto folderOf = [&](const QString& name, const std::vector<cv::Mat>& images) {
      QDir(root).mkpath(name);
      for (std::size_t i = 0; i < images.size(); ++i)
        cv::imwrite(QString("%1/%2/frame%3.png").arg(root, name).arg(i + 1).toStdString(), images[i]);
      return root + "/" + name;
    };
    auto cameraFile = [&](const QString& name, int width, int height, const char* format) {
      const QString path = root + "/" + name;
      writeFile(path, QString(R"({"width": %1, "height": %2, "principal_point_px": [10, 10], "focal_px": 100,)"
                              R"( "pixel_format": "%3"})")
                          .arg(width)
                          .arg(height)
                          .arg(format)
                          .toUtf8());
      return path;
    };
    ParameterSet parameters;
    const cv::Mat mono8 = testImage(1, CV_8UC1);
    if (case_name == "missing") {
      parameters = parametersFor(root + "/missing.avi");
    } else if (case_name == "text") {
      writeFile(root + "/notes.avi", "this is not a video\n");
      parameters = parametersFor(root + "/notes.avi");
    } else if (case_name == "empty") {
      QDir(root).mkpath("empty");
      writeFile(root + "/empty/frames.txt", "no frames here\n");
      parameters = parametersFor(root + "/empty");
    } else if (case_name == "mixed") {
      parameters = parametersFor(folderOf("mixed", {mono8, cv::Mat(24, 32, CV_8UC1, cv::Scalar(7)), mono8}));
    } else if (case_name == "types") {
      parameters = parametersFor(folderOf("types", {mono8, testImage(2, CV_16UC1)}));
    } else if (case_name == "unreadable") {
      const QString folder = folderOf("unreadable", {mono8});
      writeFile(folder + "/frame2.png", "\x89PNG\r\n\x1a\n but then nothing an image decoder wants");
      parameters = parametersFor(folder);
    } else if (case_name == "bgr16") {
      parameters = parametersFor(folderOf("bgr16", {testImage(1, CV_16UC3)}));
    } else if (case_name == "camera size") {
      parameters = parametersFor(folderOf("frames", {mono8}));
      parameters.set("camera_model", cameraFile("camera-100x80.json", 100, 80, "mono8").toStdString());
    } else if (case_name == "camera format") {
      parameters = parametersFor(folderOf("frames", {mono8}));
      parameters.set("camera_model", cameraFile("camera-bgr8.json", kWidth, kHeight, "bgr8").toStdString());
    } else if (case_name == "camera broken") {
      parameters = parametersFor(folderOf("frames", {mono8}));
      writeFile(root + "/camera-broken.json", "{\"width\": ");
      parameters.set("camera_model", (root + "/camera-broken.json").toStdString());
    }
    std::string error;
    auto source = player_.start(parameters);
    if (!source) {
      error = source.error();
    } else {
      for (int i = 0; i < 5 && error.empty(); ++i) {
        auto frame = source.value()->grab();
        if (frame.status().code() == StatusCode::EndOfStream) break;
        if (!frame) error = frame.error();
      }
    }
    QVERIFY2(!error.empty(), "the bad input was accepted");
    for (QString part : expected) {
      part.replace("@", root);
      QVERIFY2(QString::fromStdString(error).contains(part), (error + "\n  lacks: " + part.toStdString()).c_str());
    }
  }

  // A camera.json that fits is taken as it is; none gives a pinhole from the field of view.
  void cameraModelIsTheFileOrAPinhole() {
    QTemporaryDir dir;
    QDir(dir.path()).mkpath("frames");
    QVERIFY(cv::imwrite(dir.filePath("frames/a.png").toStdString(), testImage(0, CV_8UC1)));
    writeFile(dir.filePath("camera.json"), R"({"width": 64, "height": 48, "principal_point_px": [31, 23],
                                               "focal_px": [77, 78], "pixel_format": "mono8"})");
    ParameterSet parameters = parametersFor(dir.filePath("frames"));
    parameters.set("camera_model", dir.filePath("camera.json").toStdString());
    auto calibrated = player_.start(parameters);
    QVERIFY2(calibrated, calibrated.isOk() ? "" : calibrated.error().c_str());
    QCOMPARE(calibrated.value()->cameraModel().fx_px, 77.0);
    QCOMPARE(calibrated.value()->cameraModel().fy_px, 78.0);

    ParameterSet pinhole = parametersFor(dir.filePath("frames"));
    pinhole.set("horizontal_fov_deg", 90.0);
    auto assumed = player_.start(pinhole);
    QVERIFY2(assumed, assumed.isOk() ? "" : assumed.error().c_str());
    const CameraModel camera = assumed.value()->cameraModel();
    QVERIFY(std::abs(camera.fx_px - 32.0) < 1e-9);  // half the width at 45 degrees
    QCOMPARE(camera.fy_px, camera.fx_px);
    QCOMPARE(camera.p0_px, 31.5);
    QCOMPARE(camera.q0_px, 23.5);
    // What shapes the frames cannot change while the input is open.
    ParameterSet change = pinhole;
    change.set("pixel_format", "bgr8");
    QVERIFY(!assumed.value()->configure(change));
  }

 private:
  QTemporaryDir work_;
  std::optional<Clip> clip_;
  Player player_;
};

QTEST_GUILESS_MAIN(TestVideoSource)
#include "tst_video_source.moc"
