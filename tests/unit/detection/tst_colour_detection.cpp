// Colour-aware detection on synthetic pool frames: a blue LED's saturated core in its halo on
// green-brown water is one detection at the core's centre; lit white surfaces, their edges and
// the LEDs' reflections on them are refused by shape and colour; `auto` picks the channel from
// the UUV model's LED colours; mono frames detect as before; 16-bit colour frames work; and the
// default parameters, scaled by the camera's focal length, work at 720 x 576 and 1280 x 960.
#include <QtTest>

#include <cmath>

#include "colour_scene.hpp"
#include "docksight/config.hpp"
#include "docksight/detection/colour_contrast.hpp"
#include "docksight/detection/fusion.hpp"
#include "docksight/detection/led_shape.hpp"
#include "docksight/detection/scene_scale.hpp"
#include "gradient_detector.hpp"
#include "shipped_configuration.hpp"
#include "synthetic_scene.hpp"
#include "threshold_detector.hpp"

using namespace docksight::core;
using namespace docksight::testing;
using docksight::plugins::gradient::GradientDetector;
using docksight::plugins::gradient::gradientParameterBinder;
using docksight::plugins::threshold::ThresholdDetector;
using docksight::plugins::threshold::thresholdParameterBinder;

namespace {

// The pool camera: 720 x 576 with strong barrel distortion.
constexpr double kPoolFocal_px = 700.0;

CameraModel camera(cv::Size size, double focal_px, double k1 = 0.0) {
  CameraModel model(size.width, size.height, size.width / 2.0, size.height / 2.0, focal_px, focal_px);
  if (k1 != 0.0) {
    BrownDistortion distortion;
    distortion.k[0] = k1;
    model.distortion = distortion;
  }
  model.pixel_format = PixelFormat::Bgr8;
  return model;
}

UuvModel uuvWith(const std::vector<LedColour>& colours) {
  UuvModel uuv;
  uuv.name = "ring";
  for (std::size_t i = 0; i < colours.size(); ++i) {
    Led led;
    led.id = "led" + std::to_string(i);
    led.position_m = Eigen::Vector3d(0.0, std::cos(static_cast<double>(i)), std::sin(static_cast<double>(i)));
    led.colour = colours[i];
    uuv.leds.push_back(led);
  }
  return uuv;
}

UuvModel blueRing() { return uuvWith(std::vector<LedColour>(8, LedColour::Blue)); }

Frame frameOf(cv::Mat image, int bits = 8) {
  Frame frame;
  frame.image = std::move(image);
  frame.significant_bits = bits;
  return frame;
}

struct Found {
  std::vector<Detection> threshold, gradient, fused;
};

// The values the shipped configuration (resources/config/default.json) gives an owner.
ParameterSet shippedValues(const std::string& owner, const ParameterSchema& schema) {
  auto values = ownerValues(docksight::fixtures::shippedConfiguration(), owner, schema);
  if (!values) qFatal("%s", values.error().c_str());
  return std::move(values).value();
}

FusionParameters shippedFusion() {
  auto fusion = fusionParameterBinder().apply(shippedValues("fusion", fusionParameterBinder().schema()),
                                              fusionParameterBinder().defaults());
  if (!fusion) qFatal("%s", fusion.error().c_str());
  return fusion.value();
}

// Both detectors and fusion with the default configuration, as the pipeline runs them.
Found detectAll(const Frame& frame, const CameraModel* cam, const UuvModel* uuv) {
  ThresholdDetector threshold;
  GradientDetector gradient;
  if (!threshold.setParameters(shippedValues("threshold", thresholdParameterBinder().schema())).isOk() ||
      !gradient.setParameters(shippedValues("gradient", gradientParameterBinder().schema())).isOk())
    qFatal("the shipped detector parameters are refused");
  DetectorInput input;
  input.frame = &frame;
  input.camera = cam;
  input.uuv = uuv;
  Found found;
  auto t = threshold.detect(input);
  auto g = gradient.detect(input);
  if (!t.isOk() || !g.isOk()) return found;
  found.threshold = t.value();
  found.gradient = g.value();
  std::vector<Detection> all = found.threshold;
  all.insert(all.end(), found.gradient.begin(), found.gradient.end());
  found.fused = fuseDetections(all, shippedFusion(), sceneScale(cam));
  return found;
}

// For each LED, the fused detections within `radius_px` of it; and the detections near none.
struct Matching {
  std::vector<int> per_led;
  int unmatched = 0;
  double worst_error_px = 0.0;
};
Matching match(const std::vector<Detection>& detections, const std::vector<HaloLed>& leds, double radius_px) {
  Matching m;
  m.per_led.assign(leds.size(), 0);
  for (const Detection& d : detections) {
    bool near_one = false;
    for (std::size_t i = 0; i < leds.size(); ++i) {
      const double error = cv::norm(d.centroid_px - leds[i].centre_px);
      if (error < radius_px) {
        ++m.per_led[i];
        m.worst_error_px = std::max(m.worst_error_px, error);
        near_one = true;
      }
    }
    if (!near_one) ++m.unmatched;
  }
  return m;
}

QString describe(const std::vector<Detection>& detections) {
  QString text;
  for (const Detection& d : detections)
    text += QString("(%1, %2) a %3 c %4 %5; ").arg(d.centroid_px.x, 0, 'f', 2).arg(d.centroid_px.y, 0, 'f', 2)
                .arg(d.area_px).arg(d.certainty, 0, 'f', 2).arg(QString::fromStdString(d.detectors.front()));
  return text;
}

}  // namespace

class TestColourDetection final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  // One blue LED, its saturated white core inside a wide blue halo, on green-brown water:
  // exactly one fused detection, at the core's centre within 0.5 px; the halo's gradient ring
  // merges into it.
  void haloLedIsOneDetectionAtTheCore_data() {
    QTest::addColumn<int>("depth");
    QTest::addColumn<double>("halo_sigma_px");
    QTest::addColumn<double>("k1");
    QTest::addColumn<QPointF>("centre");
    QTest::newRow("8-bit, halo sigma 7") << CV_8U << 7.0 << 0.0 << QPointF(300.37, 250.71);
    QTest::newRow("8-bit, halo sigma 10") << CV_8U << 10.0 << 0.0 << QPointF(300.37, 250.71);
    QTest::newRow("8-bit, wide halo sigma 14") << CV_8U << 14.0 << 0.0 << QPointF(400.12, 300.55);
    QTest::newRow("8-bit, distorted camera, near the corner") << CV_8U << 8.0 << -0.44 << QPointF(90.6, 80.3);
    QTest::newRow("16-bit (12 significant)") << CV_16U << 7.0 << 0.0 << QPointF(300.37, 250.71);
    QTest::newRow("16-bit, wide halo") << CV_16U << 14.0 << -0.44 << QPointF(500.8, 200.4);
  }
  void haloLedIsOneDetectionAtTheCore() {
    QFETCH(int, depth);
    QFETCH(double, halo_sigma_px);
    QFETCH(double, k1);
    QFETCH(QPointF, centre);
    ColourScene scene;
    scene.full_scale = depth == CV_16U ? 4095.0 : 255.0;
    HaloLed led;
    led.centre_px = {centre.x(), centre.y()};
    led.halo_sigma_px = halo_sigma_px;
    scene.leds = {led};
    const Frame frame = frameOf(renderColour(scene, depth), depth == CV_16U ? 12 : 8);
    const CameraModel cam = camera(scene.size, kPoolFocal_px, k1);
    const UuvModel uuv = blueRing();
    const Found found = detectAll(frame, &cam, &uuv);
    QVERIFY2(found.fused.size() == 1, qPrintable(describe(found.fused)));
    const double error = cv::norm(found.fused.front().centroid_px - led.centre_px);
    QVERIFY2(error < 0.5, qPrintable(QString("%1 px from the core: %2").arg(error).arg(describe(found.fused))));
    QCOMPARE(found.threshold.size(), std::size_t{1});
  }

  // A lit white rectangle and a lit white disc with straight edges, alone on the water: no
  // detection, for a blue LED model (the contrast channel) and a white one (brightness).
  void litWhiteSurfacesAreNotLeds_data() {
    QTest::addColumn<bool>("blue_model");
    QTest::addColumn<bool>("saturated");
    QTest::addColumn<bool>("with_disc");
    for (bool blue : {true, false}) {
      for (bool saturated : {true, false}) {
        for (bool disc : {false, true}) {
          QTest::addRow("%s model, %s, %s", blue ? "blue" : "white", saturated ? "saturated" : "lit 230",
                        disc ? "rectangle and disc" : "rectangle")
              << blue << saturated << disc;
        }
      }
    }
  }
  void litWhiteSurfacesAreNotLeds() {
    QFETCH(bool, blue_model);
    QFETCH(bool, saturated);
    QFETCH(bool, with_disc);
    ColourScene scene;
    scene.surfaces = {{cv::Rect(200, 180, 220, 120), saturated ? 320.0 : 230.0}};
    if (with_disc) scene.discs = {{{560.0, 420.0}, 50.0, saturated ? 320.0 : 230.0}};
    const Frame frame = frameOf(renderColour(scene));
    const CameraModel cam = camera(scene.size, kPoolFocal_px, -0.44);
    const UuvModel uuv = blue_model ? blueRing() : uuvWith(std::vector<LedColour>(8, LedColour::White));
    const Found found = detectAll(frame, &cam, &uuv);
    QVERIFY2(found.threshold.empty(), qPrintable("threshold: " + describe(found.threshold)));
    QVERIFY2(found.gradient.empty(), qPrintable("gradient (the edges): " + describe(found.gradient)));
  }

  // LEDs in front of a lit white surface, their soft reflections on it: every LED once at its
  // core; a reflection is refused or far less certain than the LEDs.
  void reflectionsOnAWhiteSurface_data() {
    QTest::addColumn<double>("surface_level");
    QTest::newRow("surface lit 200") << 200.0;
    QTest::newRow("surface saturated") << 320.0;
  }
  void reflectionsOnAWhiteSurface() {
    QFETCH(double, surface_level);
    ColourScene scene;
    scene.surfaces = {{cv::Rect(250, 330, 260, 150), surface_level}};
    HaloLed a, b;
    a.centre_px = {300.4, 200.6};
    b.centre_px = {450.7, 210.2};
    scene.leds = {a, b};
    scene.reflections = {{{310.0, 400.0}, 10.0, 100.0, {1.0, 0.45, 0.3}}, {{455.0, 410.0}, 12.0, 80.0, {1.0, 0.45, 0.3}}};
    const Frame frame = frameOf(renderColour(scene));
    const CameraModel cam = camera(scene.size, kPoolFocal_px, -0.44);
    const UuvModel uuv = blueRing();
    const Found found = detectAll(frame, &cam, &uuv);
    const Matching m = match(found.fused, scene.leds, 3.0);
    QVERIFY2(m.per_led == std::vector<int>({1, 1}), qPrintable(describe(found.fused)));
    QVERIFY(m.worst_error_px < 0.5);
    double weakest_led = 1.0;
    for (const Detection& d : found.fused)
      if (d.centroid_px.y < 300.0) weakest_led = std::min(weakest_led, d.certainty);
    for (const Detection& d : found.fused) {
      if (d.centroid_px.y < 300.0) continue;
      QVERIFY2(d.certainty < 0.5 * weakest_led, qPrintable("reflection kept: " + describe(found.fused)));
    }
  }

  // `auto` resolves from the model's LED colours and the frame's channels.
  void autoChannelFromTheModel_data() {
    QTest::addColumn<QString>("colours");
    QTest::addColumn<bool>("colour_frame");
    QTest::addColumn<int>("expected");
    QTest::newRow("white LEDs, colour frame: brightness") << "wwww" << true << int(ChannelChoice::Luminance);
    QTest::newRow("blue LEDs, colour frame") << "bbbb" << true << int(ChannelChoice::BlueContrast);
    QTest::newRow("green LEDs, colour frame") << "gggg" << true << int(ChannelChoice::GreenContrast);
    QTest::newRow("red LEDs, colour frame") << "rrrr" << true << int(ChannelChoice::RedContrast);
    QTest::newRow("mixed colours: brightness") << "bgbw" << true << int(ChannelChoice::Luminance);
    QTest::newRow("no model: brightness") << "" << true << int(ChannelChoice::Luminance);
    QTest::newRow("blue LEDs, mono frame: the frame itself") << "bbbb" << false << int(ChannelChoice::Luminance);
  }
  void autoChannelFromTheModel() {
    QFETCH(QString, colours);
    QFETCH(bool, colour_frame);
    QFETCH(int, expected);
    std::vector<LedColour> list;
    for (QChar c : colours) {
      list.push_back(c == 'b' ? LedColour::Blue : c == 'g' ? LedColour::Green : c == 'r' ? LedColour::Red : LedColour::White);
    }
    const UuvModel uuv = uuvWith(list);
    const cv::Mat image(64, 64, colour_frame ? CV_8UC3 : CV_8UC1, cv::Scalar::all(20));
    const Frame frame = frameOf(image);
    DetectorInput input;
    input.frame = &frame;
    input.uuv = colours.isEmpty() ? nullptr : &uuv;
    ThresholdDetector threshold;
    GradientDetector gradient;
    QVERIFY(threshold.setParameters(shippedValues("threshold", thresholdParameterBinder().schema())).isOk());
    QVERIFY(gradient.setParameters(shippedValues("gradient", gradientParameterBinder().schema())).isOk());
    QVERIFY(threshold.detect(input).isOk());
    QVERIFY(gradient.detect(input).isOk());
    QCOMPARE(int(threshold.lastChannel()), expected);
    QCOMPARE(int(gradient.lastChannel()), expected);
  }

  // A white LED model on a colour frame: the bright white LED is found by brightness.
  void whiteLedsByBrightness() {
    ColourScene scene;
    HaloLed led;
    led.centre_px = {200.3, 150.8};
    led.halo_bgr = {1.0, 1.0, 1.0};
    led.halo_peak = 120.0;
    scene.leds = {led};
    const Frame frame = frameOf(renderColour(scene));
    const CameraModel cam = camera(scene.size, kPoolFocal_px);
    const UuvModel uuv = uuvWith(std::vector<LedColour>(5, LedColour::White));
    const Found found = detectAll(frame, &cam, &uuv);
    QVERIFY2(found.fused.size() == 1, qPrintable(describe(found.fused)));
    QVERIFY(cv::norm(found.fused.front().centroid_px - led.centre_px) < 0.5);
  }

  // Mono frames at the reference camera: the models change nothing.
  void monoFramesUnchanged_data() {
    QTest::addColumn<int>("depth");
    QTest::newRow("8-bit") << CV_8U;
    QTest::newRow("16-bit") << CV_16U;
  }
  void monoFramesUnchanged() {
    QFETCH(int, depth);
    SyntheticScene scene;
    scene.size = {696, 520};
    scene.spots = {{{100.3, 80.6}, 1.8, 230.0}, {{300.5, 240.25}, 2.5, 250.0}, {{500.8, 120.1}, 1.2, 180.0}};
    scene.discs.push_back({{420.0, 400.0}, 15.0});
    if (depth == CV_16U) {
      scene.full_scale = 4095.0;
      for (Spot& s : scene.spots) s.peak *= 16.0;
      scene.background *= 16.0;
      scene.noise_sigma *= 16.0;
    }
    const Frame frame = frameOf(render(scene, depth), depth == CV_16U ? 12 : 8);
    const CameraModel reference;  // the default camera, 696 x 520, focal length 956 px
    const UuvModel uuv = blueRing();
    const Found plain = detectAll(frame, nullptr, nullptr);
    const Found with_models = detectAll(frame, &reference, &uuv);
    QCOMPARE(with_models.fused.size(), plain.fused.size());
    QVERIFY(plain.fused.size() >= 4);
    for (std::size_t i = 0; i < plain.fused.size(); ++i) {
      QCOMPARE(with_models.fused[i].centroid_px, plain.fused[i].centroid_px);
      QCOMPARE(with_models.fused[i].certainty, plain.fused[i].certainty);
    }
  }

  // The same ring of eight blue LEDs seen by three cameras of one field of view: LEDs image in
  // proportion to the focal length, and the default parameters find each LED once.
  void defaultsScaleWithTheCamera_data() {
    QTest::addColumn<QSize>("size");
    QTest::addColumn<double>("k1");
    QTest::addColumn<int>("depth");
    QTest::newRow("720 x 576, k1 -0.44") << QSize(720, 576) << -0.44 << CV_8U;
    QTest::newRow("696 x 520") << QSize(696, 520) << 0.0 << CV_8U;
    QTest::newRow("1280 x 960") << QSize(1280, 960) << 0.0 << CV_8U;
    QTest::newRow("1280 x 960, 16-bit") << QSize(1280, 960) << -0.2 << CV_16U;
  }
  void defaultsScaleWithTheCamera() {
    QFETCH(QSize, size);
    QFETCH(double, k1);
    QFETCH(int, depth);
    ColourScene scene;
    scene.size = {size.width(), size.height()};
    scene.full_scale = depth == CV_16U ? 4095.0 : 255.0;
    const double focal_px = kPoolFocal_px * size.width() / 720.0;
    scene.leds = ledRing(scene.size, 8, focal_px / kPoolFocal_px);
    const Frame frame = frameOf(renderColour(scene, depth), depth == CV_16U ? 12 : 8);
    const CameraModel cam = camera(scene.size, focal_px, k1);
    const UuvModel uuv = blueRing();
    const Found found = detectAll(frame, &cam, &uuv);
    const Matching m = match(found.fused, scene.leds, 4.0);
    QVERIFY2(m.per_led == std::vector<int>(8, 1) && m.unmatched == 0, qPrintable(describe(found.fused)));
    QVERIFY2(m.worst_error_px < 0.5, qPrintable(QString::number(m.worst_error_px)));
  }

  // The contrast channel fills a clipped region from its ring: ringed by the LED's colour it is
  // an LED core (full scale), ringed by white or water it takes the ring's low contrast.
  void clippedRegionsFilledFromTheirRing_data() {
    QTest::addColumn<double>("ring_blue");
    QTest::addColumn<double>("ring_green");
    QTest::addColumn<bool>("core");
    QTest::newRow("blue ring: LED core") << 250.0 << 120.0 << true;
    QTest::newRow("white ring: surface") << 240.0 << 238.0 << false;
    QTest::newRow("water ring: surface") << 55.0 << 85.0 << false;
    QTest::newRow("faintly blue ring: surface") << 240.0 << 215.0 << false;
  }
  void clippedRegionsFilledFromTheirRing() {
    QFETCH(double, ring_blue);
    QFETCH(double, ring_green);
    QFETCH(bool, core);
    cv::Mat image(60, 60, CV_8UC3, cv::Scalar(55, 85, 70));
    cv::circle(image, {30, 30}, 10, cv::Scalar(ring_blue, ring_green, ring_green * 0.8), cv::FILLED);
    cv::circle(image, {30, 30}, 6, cv::Scalar(255, 255, 255), cv::FILLED);
    ColourContrast contrast;
    cv::Mat out;
    contrast.compute(image, 0, 255.0, 0.2, out);
    QCOMPARE(contrast.lastClippedRegions().size(), std::size_t{1});
    QCOMPARE(contrast.lastClippedRegions().front().led_core, core);
    QCOMPARE(int(out.at<std::uint8_t>(30, 30)), core ? 255 : int(std::lround(contrast.lastClippedRegions().front().ring_contrast)));
    QCOMPARE(int(out.at<std::uint8_t>(2, 2)), 0);  // water: no blue contrast
  }

  // Green LEDs in green water beside a white surface lit through that water: the surface clips
  // in green as an LED's halo does. Clipped pixels that show the LED's colour keep their
  // contrast, so an LED whose halo touches the surface keeps its core and halo and the surface
  // its own lower contrast; a free LED's clipped disc is filled; a speck of white noise on the
  // surface is no core.
  void aSurfaceClippedInTheLedsColourStaysApart() {
    const cv::Scalar water(33, 107, 36), surface(126, 255, 171);
    cv::Mat image(90, 120, CV_8UC3, water);
    cv::circle(image, {45, 45}, 25, surface, cv::FILLED);
    // Light adds: where the glow overlaps the surface, the brighter of the two shows.
    const auto drawLed = [&](cv::Point centre) {
      cv::Mat light(image.size(), image.type(), cv::Scalar::all(0));
      cv::circle(light, centre, 10, cv::Scalar(50, 200, 45), cv::FILLED);   // glow
      cv::circle(light, centre, 6, cv::Scalar(60, 255, 50), cv::FILLED);    // halo clipped in green
      cv::circle(light, centre, 4, cv::Scalar(200, 255, 190), cv::FILLED);  // the blend into the core
      cv::circle(light, centre, 3, cv::Scalar(255, 255, 255), cv::FILLED);  // white core
      image = cv::max(image, light);
    };
    const cv::Point free_led(92, 45), touching_led(16, 45);
    drawLed(free_led);
    drawLed(touching_led);  // its clipped halo overlaps the surface's edge
    image.at<cv::Vec3b>(40, 40) = cv::Vec3b(255, 255, 255);  // a speck on the surface
    image.at<cv::Vec3b>(free_led.y + 5, free_led.x) = cv::Vec3b(60, 249, 50);  // noise in the clipped halo
    ColourContrast contrast;
    cv::Mat out;
    contrast.compute(image, 1, 255.0, 0.2, out);
    const auto at = [&](int x, int y) { return int(out.at<std::uint8_t>(y, x)); };
    // The free LED: its white core saturated, its clipped disc (blend, halo, a pixel noise left
    // short of clipping) one level below, so that the blob is a core in its halo.
    QCOMPARE(at(free_led.x, free_led.y), 255);
    QCOMPARE(at(free_led.x - 4, free_led.y), 254);
    QCOMPARE(at(free_led.x, free_led.y - 6), 254);
    QCOMPARE(at(free_led.x, free_led.y + 5), 254);
    QCOMPARE(at(touching_led.x, touching_led.y), 255);
    QCOMPARE(at(touching_led.x, touching_led.y - 6), 255 - 60);  // its halo, as measured
    QCOMPARE(at(45, 45), 255 - 171);                             // the surface keeps its contrast
    QVERIFY2(at(40, 40) < 255 - 171 + 10, "a speck of noise became a core");
    QCOMPARE(at(5, 85), 107 - 36);  // the water
  }

  // A round blob near the corner of a strongly distorted image is squashed; undone around the
  // blob, it is round again.
  void roundnessAfterUndistortion_data() {
    QTest::addColumn<QPointF>("centre");
    QTest::newRow("centre") << QPointF(360.0, 288.0);
    QTest::newRow("edge") << QPointF(40.0, 288.0);
    QTest::newRow("corner") << QPointF(60.0, 50.0);
  }
  void roundnessAfterUndistortion() {
    QFETCH(QPointF, centre);
    const CameraModel cam = camera({720, 576}, kPoolFocal_px, -0.44);
    // The pixels whose undistorted direction lies within a small circle of the centre's.
    const auto n0 = cam.normalised({centre.x(), centre.y()});
    QVERIFY(n0.has_value());
    const double radius = 12.0 / kPoolFocal_px;
    BlobMeasurement blob;
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    int count = 0;
    for (int y = static_cast<int>(centre.y()) - 40; y <= static_cast<int>(centre.y()) + 40; ++y) {
      for (int x = static_cast<int>(centre.x()) - 40; x <= static_cast<int>(centre.x()) + 40; ++x) {
        const auto n = cam.normalised({double(x), double(y)});
        if (!n || (*n - *n0).norm() > radius) continue;
        ++count;
        sx += x; sy += y; sxx += double(x) * x; syy += double(y) * y; sxy += double(x) * y;
      }
    }
    QVERIFY(count > 50);
    blob.area_px = count;
    blob.centroid_px = {sx / count, sy / count};
    blob.moment_xx_px2 = sxx / count - blob.centroid_px.x * blob.centroid_px.x;
    blob.moment_yy_px2 = syy / count - blob.centroid_px.y * blob.centroid_px.y;
    blob.moment_xy_px2 = sxy / count - blob.centroid_px.x * blob.centroid_px.y;
    const double raw = undistortedElongation(blob, nullptr);
    const double undone = undistortedElongation(blob, &cam);
    QVERIFY2(undone < 1.15, qPrintable(QString("raw %1, undistorted %2").arg(raw).arg(undone)));
    if (centre.x() < 100.0) QVERIFY2(raw > undone + 0.1, qPrintable(QString("raw %1, undistorted %2").arg(raw).arg(undone)));
  }
};

QTEST_GUILESS_MAIN(TestColourDetection)
#include "tst_colour_detection.moc"
