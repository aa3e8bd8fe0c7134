// The aravis source against Aravis's fake GigE Vision camera on 127.0.0.1, run in this process:
// frames arrive with the camera's size and format (Bayer demosaiced to BGR), exposure and gain
// commands are applied and read back, the GigE packet size is negotiated or fixed, the
// lifecycle can be repeated, and errors end with Aravis's own message. Frames exposed before an
// exposure change (queued, on the wire) are labelled with the exposure they were taken at.
#include <arv.h>

#include <QtTest>

#include <chrono>
#include <thread>

#include "docksight/plugin_registry.hpp"

using namespace docksight::core;

class TestAravisSource final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase();
  void cleanupTestCase();
  void grabsFramesFromTheFakeCamera();
  void exposureAndGainAreReadBack();
  void framesCarryTheExposureTheyWereTakenAt();
  void missingCameraIsAClearError();
  void bayerFramesAreDemosaicedToBgr();
  void packetSizeIsNegotiatedOrFixed();
  void healthCountsTheFrames();

 private:
  std::unique_ptr<FrameSource> openSource(const std::string& device, ParameterSet extra = {});
  std::uint32_t cameraPacketSize() const;
  ArvGvFakeCamera* fake_ = nullptr;
  std::unique_ptr<PluginRegistry> registry_;
};

void TestAravisSource::initTestCase() {
  fake_ = arv_gv_fake_camera_new("127.0.0.1", "GV01");
  QVERIFY(fake_);
  QVERIFY(arv_gv_fake_camera_is_running(fake_));
  registry_ = std::make_unique<PluginRegistry>(PluginContext{});
  registry_->loadDirectory(PluginRegistry::defaultPluginDirectory());
  QVERIFY(registry_->find(PluginKind::Source, "aravis"));
}

void TestAravisSource::cleanupTestCase() {
  registry_.reset();
  g_clear_object(&fake_);
  arv_shutdown();
}

std::unique_ptr<FrameSource> TestAravisSource::openSource(const std::string& device, ParameterSet extra) {
  auto source = registry_->createSource("aravis");
  if (!source) return nullptr;
  ParameterSet parameters;
  parameters.set("device", device);
  parameters.set("exposure_us", 2000.0);
  parameters.merge(extra);
  if (!source.value()->configure(parameters)) return nullptr;
  return std::move(source).value();
}

void TestAravisSource::grabsFramesFromTheFakeCamera() {
  auto source = openSource("127.0.0.1");
  QVERIFY(source);
  const Status opened = source->open();
  QVERIFY2(opened, opened.message().c_str());
  const CameraModel camera = source->cameraModel();
  QVERIFY(camera.width_px >= 2 && camera.height_px >= 2);
  QVERIFY(source->capabilities().live);
  for (int round = 0; round < 2; ++round) {  // start/stop twice: the lifecycle repeats
    QVERIFY(source->start());
    std::uint64_t last = 0;
    for (int i = 0; i < 3; ++i) {
      auto frame = source->grab();
      QVERIFY2(frame, frame.isOk() ? "" : frame.error().c_str());
      QCOMPARE(frame.value()->image.cols, camera.width_px);
      QCOMPARE(frame.value()->image.rows, camera.height_px);
      QCOMPARE(frame.value()->image.type(), CV_8UC1);
      QVERIFY(frameProblem(*frame.value()).empty());
      if (i > 0) QVERIFY(frame.value()->sequence > last);
      last = frame.value()->sequence;
    }
    QVERIFY(source->stop());
  }
  source->close();
}

void TestAravisSource::exposureAndGainAreReadBack() {
  auto source = openSource("127.0.0.1");
  QVERIFY(source);
  QVERIFY(source->open());
  const SourceCapabilities capabilities = source->capabilities();
  QVERIFY(capabilities.exposure_control);
  QVERIFY(source->setExposure(5000.0));
  QVERIFY(std::abs(source->exposureUs() - 5000.0) <= 0.01 * 5000.0);
  // Out-of-range requests are clamped to the camera's limits, and the applied value is reported.
  QVERIFY(source->setExposure(capabilities.exposure_max_us * 10.0));
  QVERIFY(source->exposureUs() <= capabilities.exposure_max_us);
  if (capabilities.gain_control) {
    QVERIFY(source->setGain(capabilities.gain_min_db + 1.0));
    QVERIFY(source->gainDb() >= capabilities.gain_min_db);
  }
  QVERIFY(source->start());
  auto frame = source->grab();
  QVERIFY(frame);
  QCOMPARE(frame.value()->exposure_us, source->exposureUs());
  source->close();
}

namespace {
// The fake camera writes the exposure it takes each frame at into the frame's first four pixels.
void stampExposure(ArvBuffer* buffer, void*, guint32 exposure_us, guint32, ArvPixelFormat format) {
  if (format != ARV_PIXEL_FORMAT_MONO_8) return;
  size_t size = 0;
  auto* data = static_cast<std::uint8_t*>(const_cast<void*>(arv_buffer_get_data(buffer, &size)));
  if (!data || (size != 0 && size < 4)) return;
  for (int i = 0; i < 4; ++i) data[i] = static_cast<std::uint8_t>(exposure_us >> (8 * i));
}

std::uint32_t stampedExposure(const Frame& frame) {
  std::uint32_t exposure_us = 0;
  for (int i = 0; i < 4; ++i) exposure_us |= static_cast<std::uint32_t>(frame.image.data[i]) << (8 * i);
  return exposure_us;
}
}  // namespace

void TestAravisSource::framesCarryTheExposureTheyWereTakenAt() {
  ArvFakeCamera* camera = arv_gv_fake_camera_get_fake_camera(fake_);
  arv_fake_camera_set_fill_pattern(camera, &stampExposure, nullptr);
  auto source = openSource("127.0.0.1", [] {
    ParameterSet extra;
    extra.set("exposure_us", 1000.0);
    extra.set("frame_rate_hz", 25.0);
    return extra;
  }());
  QVERIFY(source);
  QVERIFY(source->open());
  QVERIFY(source->start());
  double previous_us = source->exposureUs();
  int conservative = 0;
  for (const double next_us : {2000.0, 3000.0, 1500.0, 4000.0}) {
    // A slow consumer: frames pile up in the stream while the exposure changes.
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    QVERIFY(source->setExposure(next_us));
    const double commanded_us = source->exposureUs();
    int old_labels = 0;
    for (int i = 0; i < 8; ++i) {
      auto frame = source->grab();
      QVERIFY2(frame, frame.isOk() ? "" : frame.error().c_str());
      const double taken_us = stampedExposure(*frame.value());
      const double label_us = frame.value()->exposure_us;
      if (std::abs(label_us - taken_us) <= 1.0) {
        if (std::abs(label_us - previous_us) <= 1.0) ++old_labels;
        continue;
      }
      // The only mislabel allowed is the safe one: taken at the new exposure just after the
      // change but still labelled with the old one.
      QVERIFY2(std::abs(label_us - previous_us) <= 1.0 && std::abs(taken_us - commanded_us) <= 1.0,
               qPrintable(QStringLiteral("frame %1 after the change to %2 us taken at %3 us, labelled %4 us")
                              .arg(i).arg(commanded_us).arg(taken_us).arg(label_us)));
      ++conservative;
      ++old_labels;
    }
    QVERIFY2(old_labels < 8, "the new exposure never reached the frames' labels");
    previous_us = commanded_us;
  }
  // At most a frame or two per change is labelled late.
  QVERIFY2(conservative <= 8, qPrintable(QStringLiteral("%1 frames labelled late").arg(conservative)));
  source->close();
  arv_fake_camera_set_fill_pattern(camera, nullptr, nullptr);
}

void TestAravisSource::missingCameraIsAClearError() {
  auto source = openSource("no-such-camera-serial");
  QVERIFY(source);
  const Status opened = source->open();
  QVERIFY(!opened);
  QVERIFY2(QString::fromStdString(opened.message()).contains("no-such-camera-serial"), opened.message().c_str());
  // Our context, then Aravis's own message after it ("...: Device '...' not found").
  const QString message = QString::fromStdString(opened.message());
  QVERIFY2(message.startsWith("cannot open camera 'no-such-camera-serial': "), opened.message().c_str());
  QVERIFY2(message.section(": ", 1).contains("not found", Qt::CaseInsensitive), opened.message().c_str());
  QVERIFY(!source->start());
  QVERIFY(!source->grab());
}

// The fake camera offers BayerRG8 (and the other three): frames come as BGR, 8 significant
// bits, the camera model says Bgr8, and every stage can take them.
void TestAravisSource::bayerFramesAreDemosaicedToBgr() {
  ParameterSet bayer;
  bayer.set("pixel_format", std::string("bayer_rg8"));
  auto source = openSource("127.0.0.1", bayer);
  QVERIFY(source);
  const Status opened = source->open();
  QVERIFY2(opened, opened.message().c_str());
  QVERIFY(source->cameraModel().pixel_format == PixelFormat::Bgr8);
  QVERIFY(source->start());
  auto frame = source->grab();
  QVERIFY2(frame, frame.isOk() ? "" : frame.error().c_str());
  QCOMPARE(frame.value()->image.type(), CV_8UC3);
  QCOMPARE(frame.value()->significant_bits, 8);
  QCOMPARE(frame.value()->image.cols, source->cameraModel().width_px);
  QVERIFY(frameProblem(*frame.value()).empty());
  source->close();
}

// GigE Vision's stream channel 0 packet size register (GVBS SCPS0, low 16 bits), as the camera
// holds it.
std::uint32_t TestAravisSource::cameraPacketSize() const {
  guint32 value = 0;
  if (!arv_fake_camera_read_register(arv_gv_fake_camera_get_fake_camera(fake_), 0x0d04, &value)) return 0;
  return value & 0xffffu;
}

void TestAravisSource::packetSizeIsNegotiatedOrFixed() {
  {
    auto source = openSource("127.0.0.1");
    QVERIFY(source);
    const Status opened = source->open();
    QVERIFY2(opened, opened.message().c_str());
    const std::uint32_t negotiated = cameraPacketSize();
    qInfo("negotiated packet size: %u bytes", negotiated);
    // Sane: at least GigE Vision's minimum datagram and at most a jumbo frame.
    QVERIFY2(negotiated >= 576 && negotiated <= 16384, qPrintable(QString::number(negotiated)));
    QVERIFY(source->start());
    QVERIFY(source->grab());  // and frames still arrive with it
    source->close();
  }
  ParameterSet fixed;
  fixed.set("packet_size_bytes", 1400);
  auto source = openSource("127.0.0.1", fixed);
  QVERIFY(source);
  const Status opened = source->open();
  QVERIFY2(opened, opened.message().c_str());
  QCOMPARE(cameraPacketSize(), std::uint32_t{1400});
  QVERIFY(source->start());
  QVERIFY(source->grab());
  // Fixed at open: not changed live.
  ParameterSet other;
  other.set("packet_size_bytes", 1500);
  QVERIFY(!source->configure(other));
  source->close();
}

void TestAravisSource::healthCountsTheFrames() {
  auto source = openSource("127.0.0.1");
  QVERIFY(source);
  QVERIFY(source->open());
  QVERIFY(source->start());
  for (int i = 0; i < 4; ++i) QVERIFY(source->grab());
  const SourceHealth health = source->health();
  QVERIFY(health.reported);
  QVERIFY(health.connected);
  QCOMPARE(health.frames, std::uint64_t{4});
  QCOMPARE(health.reconnects, std::uint64_t{0});
  source->close();
}

QTEST_GUILESS_MAIN(TestAravisSource)
#include "tst_aravis_source.moc"
