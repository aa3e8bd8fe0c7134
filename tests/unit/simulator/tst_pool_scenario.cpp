// The pool scenario and the colour camera path: LED colours per channel, saturated cores in wide
// halos, the lit dock interior, the distorted truth, determinism, the 16-bit colour format and
// --clutter-structures in another scenario. Expected channel shares and water factors are the
// model's documented values (README, The simulator, Colour camera).
#include <QtTest>

#include <cmath>
#include <numbers>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "docksight/io/model_files.hpp"
#include "docksight/io/sequence.hpp"
#include "docksight/simulator/scenario.hpp"
#include "docksight/simulator/simulator.hpp"

using namespace docksight::core;

namespace {

struct PoolWorld final {
  CameraModel camera;
  UuvModel uuv;
  std::unique_ptr<Scenario> scenario;
};

PoolWorld poolWorld(const std::string& name, ScenarioOptions options = {}) {
  const auto models = scenarioModels(name);
  if (!models) qFatal("no models for %s", name.c_str());
  PoolWorld world;
  auto camera = loadCameraModel(std::string(DOCKSIGHT_RESOURCE_DIR) + "/" + models->camera);
  auto uuv = loadUuvModel(std::string(DOCKSIGHT_RESOURCE_DIR) + "/" + models->uuv);
  auto scenario = makeScenario(name, options);
  if (!camera || !uuv || !scenario) qFatal("cannot load the %s world", name.c_str());
  world.camera = camera.value();
  world.uuv = uuv.value();
  world.scenario = std::move(scenario).value();
  return world;
}

RenderRequest requestOf(const Scenario& scenario, std::size_t frame_index) {
  const ScenarioSample sample = *scenario.sample(frame_index);
  RenderRequest request;
  request.pose = sample.pose;
  request.conditions = sample.conditions;
  request.exposure_us = scenario.cameraExposure_us().value_or(10000.0);
  request.frame_index = frame_index;
  request.timestamp_ns = sample.timestamp_ns;
  return request;
}

// The LEDs' own light: the frame with the LEDs lit minus the same frame with them dark (no noise).
struct LedLight final {
  cv::Mat lit;      // CV_8UC3
  cv::Mat dark;     // CV_8UC3
  cv::Mat3f added;  // lit - dark
  GroundTruth truth;
};

LedLight ledLight(SceneRenderer& renderer, RenderRequest request) {
  request.conditions.noise = false;
  LedLight light;
  auto lit = renderer.render(request);
  request.conditions.leds_enabled = false;
  auto dark = renderer.render(request);
  if (!lit || !dark) qFatal("render failed");
  light.lit = lit.value().image;
  light.dark = dark.value().image;
  light.truth = *lit.value().truth;
  cv::Mat a, b;
  light.lit.convertTo(a, CV_32FC3);
  light.dark.convertTo(b, CV_32FC3);
  light.added = a - b;
  return light;
}

// Whether (x, y) is nearer LED `index` than any other LED.
bool nearestTo(const GroundTruth& truth, std::size_t index, int x, int y) {
  const Eigen::Vector2d p(x, y);
  const double own = (truth.leds[index].pixel - p).norm();
  for (std::size_t k = 0; k < truth.leds.size(); ++k)
    if (k != index && (truth.leds[k].pixel - p).norm() < own) return false;
  return true;
}

// Documented model values: share of each LED colour's signal in B, G, R; the pool's channel
// attenuation (c = 0.12 /m times 1.9, 1.0, 1.6).
std::array<double, 3> ledShare(const std::string& colour) {
  if (colour == "blue") return {0.80, 0.17, 0.03};
  if (colour == "green") return {0.12, 0.83, 0.05};
  return {0.36, 0.34, 0.30};
}
constexpr std::array<double, 3> kPoolAttenuation_per_m{0.12 * 1.9, 0.12 * 1.0, 0.12 * 1.6};

}  // namespace

class TestPoolScenario final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void shipsItsModels_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<QString>("colour");
    QTest::newRow("pool") << "pool" << "blue";
    QTest::newRow("pool-white") << "pool-white" << "white";
    QTest::newRow("pool-green") << "pool-green" << "green";
  }
  void shipsItsModels() {
    QFETCH(QString, scenario);
    QFETCH(QString, colour);
    const PoolWorld world = poolWorld(scenario.toStdString());
    QCOMPARE(world.camera.width_px, 720);
    QCOMPARE(world.camera.height_px, 576);
    QCOMPARE(toString(world.camera.pixel_format), std::string("bgr8"));
    QVERIFY(world.camera.distortion);
    QCOMPARE(world.camera.distortion->k[0], -0.44);
    QCOMPARE(world.uuv.leds.size(), std::size_t{8});
    for (const Led& led : world.uuv.leds) {
      QCOMPARE(toString(led.colour), colour.toStdString());
      QVERIFY(std::abs(std::hypot(led.position_m.y(), led.position_m.z()) - 0.5) < 1e-3);  // 1 m across
    }
    // An approach from 8 m to 1 m.
    const std::size_t last = world.scenario->frameCount() - 1;
    QVERIFY(std::abs(world.scenario->sample(0)->pose.position_m.x() - 8.0) < 1e-9);
    QVERIFY(std::abs(world.scenario->sample(last)->pose.position_m.x() - 1.0) < 1e-9);
    QVERIFY(world.scenario->sample(0)->conditions.structures.enabled);
  }

  void colourFramesHaveTheLedColour_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<QString>("colour");
    QTest::newRow("blue") << "pool" << "blue";
    QTest::newRow("white") << "pool-white" << "white";
    QTest::newRow("green") << "pool-green" << "green";
  }
  void colourFramesHaveTheLedColour() {
    QFETCH(QString, scenario);
    QFETCH(QString, colour);
    PoolWorld world = poolWorld(scenario.toStdString());
    SceneRenderer renderer(world.camera, world.uuv);
    const RenderRequest request = requestOf(*world.scenario, 220);
    const LedLight light = ledLight(renderer, request);
    QCOMPARE(light.lit.type(), CV_8UC3);
    // The halo's unsaturated part: each channel's share of the LED's added light is the LED's
    // channel share times that channel's water transmission, normalised.
    const double range_m = request.pose.position_m.norm();
    std::array<double, 3> expected{};
    double total = 0.0;
    for (std::size_t k = 0; k < 3; ++k) {
      expected[k] = ledShare(colour.toStdString())[k] * std::exp(-kPoolAttenuation_per_m[k] * range_m);
      total += expected[k];
    }
    int checked = 0;
    for (std::size_t i = 0; i < light.truth.leds.size(); ++i) {
      if (!light.truth.leds[i].visible) continue;
      const Eigen::Vector2d centre = light.truth.leds[i].pixel;
      std::array<double, 3> sum{0.0, 0.0, 0.0};
      for (int y = static_cast<int>(centre.y()) - 30; y <= static_cast<int>(centre.y()) + 30; ++y) {
        for (int x = static_cast<int>(centre.x()) - 30; x <= static_cast<int>(centre.x()) + 30; ++x) {
          if (x < 0 || y < 0 || x >= light.lit.cols || y >= light.lit.rows) continue;
          const double d = std::hypot(x - centre.x(), y - centre.y());
          if (d < 15.0 || d > 30.0 || !nearestTo(light.truth, i, x, y)) continue;
          const cv::Vec3b lit = light.lit.at<cv::Vec3b>(y, x), dark = light.dark.at<cv::Vec3b>(y, x);
          if (lit[0] >= 250 || lit[1] >= 250 || lit[2] >= 250 || dark[0] >= 250 || dark[1] >= 250 || dark[2] >= 250) continue;
          for (int k = 0; k < 3; ++k) sum[static_cast<std::size_t>(k)] += light.added(y, x)[k];
        }
      }
      const double measured_total = sum[0] + sum[1] + sum[2];
      QVERIFY2(measured_total > 500.0, "no unsaturated halo around the LED");
      for (std::size_t k = 0; k < 3; ++k) {
        const double share = sum[k] / measured_total, model = expected[k] / total;
        QVERIFY2(std::abs(share - model) < 0.08, qPrintable(QString("LED %1 channel %2: share %3, the model's %4")
                                                                  .arg(i).arg(k).arg(share).arg(model)));
      }
      ++checked;
    }
    QVERIFY(checked >= 6);
    if (colour == "blue") {
      // In the noisy frame the blob is bluer than its surroundings: B - max(G, R) near the LED
      // (6-12 px) well above that 40-50 px away.
      auto frame = renderer.render(request);
      QVERIFY(frame.isOk());
      const cv::Mat& image = frame.value().image;
      const auto chroma = [&](const Eigen::Vector2d& c, double from, double to) {
        double sum = 0.0;
        int count = 0;
        for (int y = static_cast<int>(c.y() - to); y <= static_cast<int>(c.y() + to); ++y)
          for (int x = static_cast<int>(c.x() - to); x <= static_cast<int>(c.x() + to); ++x) {
            const double d = std::hypot(x - c.x(), y - c.y());
            if (d < from || d > to || x < 0 || y < 0 || x >= image.cols || y >= image.rows) continue;
            const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
            sum += p[0] - std::max(p[1], p[2]);
            ++count;
          }
        return count > 0 ? sum / count : 0.0;
      };
      for (const LedTruth& led : frame.value().truth->leds) {
        if (!led.visible) continue;
        QVERIFY2(chroma(led.pixel, 6.0, 12.0) > chroma(led.pixel, 40.0, 50.0) + 40.0, led.led_id.c_str());
      }
    }
  }

  void nearLedHasSaturatedCoreAndWideHalo_data() {
    QTest::addColumn<int>("frame");
    QTest::newRow("1.9 m") << 260;
    QTest::newRow("1.2 m") << 290;
  }
  void nearLedHasSaturatedCoreAndWideHalo() {
    QFETCH(int, frame);
    PoolWorld world = poolWorld("pool");
    SceneRenderer renderer(world.camera, world.uuv);
    const LedLight light = ledLight(renderer, requestOf(*world.scenario, static_cast<std::size_t>(frame)));
    double radius_sum = 0.0, area_sum = 0.0;
    int leds = 0;
    for (std::size_t i = 0; i < light.truth.leds.size(); ++i) {
      const LedTruth& led = light.truth.leds[i];
      if (!led.visible) continue;
      // The core: white (every channel clipped) at the LED's truth pixel.
      const cv::Vec3b core = light.lit.at<cv::Vec3b>(static_cast<int>(std::lround(led.pixel.y())),
                                                     static_cast<int>(std::lround(led.pixel.x())));
      QCOMPARE(int(core[0]), 255);
      QCOMPARE(int(core[1]), 255);
      QCOMPARE(int(core[2]), 255);
      // The halo: pixels the LED clips in B (its saturated blue disc), and the blob it raises
      // more than 20 DN above the background in B.
      int saturated = 0, blob = 0;
      for (int y = static_cast<int>(led.pixel.y()) - 60; y <= static_cast<int>(led.pixel.y()) + 60; ++y)
        for (int x = static_cast<int>(led.pixel.x()) - 60; x <= static_cast<int>(led.pixel.x()) + 60; ++x) {
          if (x < 0 || y < 0 || x >= light.lit.cols || y >= light.lit.rows || !nearestTo(light.truth, i, x, y)) continue;
          if (std::hypot(x - led.pixel.x(), y - led.pixel.y()) > 60.0) continue;
          if (light.lit.at<cv::Vec3b>(y, x)[0] >= 250 && light.dark.at<cv::Vec3b>(y, x)[0] < 250) ++saturated;
          if (light.added(y, x)[0] > 20.0f) ++blob;
        }
      radius_sum += std::sqrt(saturated / std::numbers::pi);
      area_sum += blob;
      ++leds;
    }
    QVERIFY(leds >= 6);
    const double radius = radius_sum / leds, area = area_sum / leds;
    qInfo("pool frame %d: halo radius %.1f px, blob %.0f px (mean of %d LEDs)", frame, radius, area, leds);
    QVERIFY2(radius >= 10.0 && radius <= 20.0, qPrintable(QString("halo radius %1 px").arg(radius)));
    QVERIFY2(area >= 1000.0 && area <= 4000.0, qPrintable(QString("blob %1 px").arg(area)));
  }

  void farLedHaloIsSmaller() {
    PoolWorld world = poolWorld("pool");
    SceneRenderer renderer(world.camera, world.uuv);
    const LedLight far = ledLight(renderer, requestOf(*world.scenario, 0));
    int saturated = 0;
    const LedTruth& led = far.truth.leds[0];
    for (int y = static_cast<int>(led.pixel.y()) - 20; y <= static_cast<int>(led.pixel.y()) + 20; ++y)
      for (int x = static_cast<int>(led.pixel.x()) - 20; x <= static_cast<int>(led.pixel.x()) + 20; ++x)
        if (nearestTo(far.truth, 0, x, y) && far.lit.at<cv::Vec3b>(y, x)[0] >= 250 && far.dark.at<cv::Vec3b>(y, x)[0] < 250)
          ++saturated;
    QVERIFY(saturated > 0);                                     // still over-exposed at 8 m
    QVERIFY(std::sqrt(saturated / std::numbers::pi) < 8.0);    // but a small disc
  }

  void dockInteriorNearSaturationAndApartFromTheLeds() {
    PoolWorld world = poolWorld("pool");
    SceneRenderer renderer(world.camera, world.uuv);
    const RenderRequest request = requestOf(*world.scenario, 220);
    const LedLight light = ledLight(renderer, request);
    // The interior's rim (0.42 m radius in the mouth plane) as the camera sees it.
    std::vector<cv::Point2f> rim;
    for (int k = 0; k < 72; ++k) {
      const double a = 2.0 * std::numbers::pi * k / 72.0;
      const auto pixel = world.camera.project(request.pose.toCamera(Eigen::Vector3d(0.0, 0.42 * std::cos(a), 0.42 * std::sin(a))));
      QVERIFY(pixel);
      rim.emplace_back(static_cast<float>(pixel->x()), static_cast<float>(pixel->y()));
    }
    std::vector<int> brightest;
    for (int y = 0; y < light.dark.rows; ++y)
      for (int x = 0; x < light.dark.cols; ++x)
        if (cv::pointPolygonTest(rim, cv::Point2f(static_cast<float>(x), static_cast<float>(y)), true) > 4.0) {
          const cv::Vec3b p = light.dark.at<cv::Vec3b>(y, x);
          brightest.push_back(std::max({p[0], p[1], p[2]}));
        }
    QVERIFY(brightest.size() > 5000u);  // a large structure, not a blob
    std::nth_element(brightest.begin(), brightest.begin() + brightest.size() / 2, brightest.end());
    const int median = brightest[brightest.size() / 2];
    qInfo("pool frame 220: the interior's median brightest channel %d of 255", median);
    QVERIFY(median >= 230);
    // Far brighter than the water and walls around the dock.
    const cv::Scalar corner = cv::mean(light.dark(cv::Rect(0, 200, 80, 200)));
    QVERIFY(std::max({corner[0], corner[1], corner[2]}) < 0.5 * median);
    // The LEDs sit outside it, on the face plate.
    for (const LedTruth& led : light.truth.leds)
      QVERIFY(cv::pointPolygonTest(rim, cv::Point2f(static_cast<float>(led.pixel.x()), static_cast<float>(led.pixel.y())), true) < -5.0);
    // The tiled wall has texture: grout lines and tiles of their own brightness.
    cv::Scalar mean, deviation;
    cv::meanStdDev(light.dark(cv::Rect(20, 250, 120, 60)), mean, deviation);
    QVERIFY(deviation[1] > 2.0);
  }

  void truthIsTheDistortedProjection() {
    PoolWorld world = poolWorld("pool");
    SceneRenderer renderer(world.camera, world.uuv);
    double largest_distortion_px = 0.0;
    for (std::size_t index : {std::size_t{0}, std::size_t{100}, std::size_t{200}, std::size_t{250}, std::size_t{299}}) {
      const RenderRequest request = requestOf(*world.scenario, index);
      const GroundTruth truth = renderer.groundTruth(request);
      CameraModel pinhole = world.camera;
      pinhole.distortion.reset();
      for (std::size_t i = 0; i < truth.leds.size(); ++i) {
        const Eigen::Vector3d point = request.pose.toCamera(world.uuv.leds[i].position_m);
        const auto projected = world.camera.project(point);
        QVERIFY(projected);
        QVERIFY((truth.leds[i].pixel - *projected).norm() < 1e-9);
        largest_distortion_px = std::max(largest_distortion_px, (*pinhole.project(point) - *projected).norm());
      }
    }
    QVERIFY(largest_distortion_px > 15.0);  // strong barrel distortion: the ring at 1 m, 230 px out
    // The rendered core is where the truth says: the centroid of the clipped core at 4.5 m.
    const LedLight light = ledLight(renderer, requestOf(*world.scenario, 150));
    for (const LedTruth& led : light.truth.leds) {
      double sx = 0.0, sy = 0.0, sw = 0.0;
      for (int y = static_cast<int>(led.pixel.y()) - 6; y <= static_cast<int>(led.pixel.y()) + 6; ++y)
        for (int x = static_cast<int>(led.pixel.x()) - 6; x <= static_cast<int>(led.pixel.x()) + 6; ++x) {
          const cv::Vec3b p = light.lit.at<cv::Vec3b>(y, x);
          if (p[1] < 250 || p[2] < 250) continue;  // white: G and R clipped too
          sx += x;
          sy += y;
          sw += 1.0;
        }
      QVERIFY(sw > 0.0);
      QVERIFY2((Eigen::Vector2d(sx / sw, sy / sw) - led.pixel).norm() < 1.0, led.led_id.c_str());
    }
  }

  void sameSeedSameFrames() {
    PoolWorld world = poolWorld("pool");
    SceneRenderer first(world.camera, world.uuv), second(world.camera, world.uuv);
    RenderRequest request = requestOf(*world.scenario, 100);
    request.seed = 3;
    const cv::Mat a = first.render(request).value().image;
    const cv::Mat b = second.render(request).value().image;
    QCOMPARE(cv::norm(a, b, cv::NORM_INF), 0.0);
    request.seed = 4;
    QVERIFY(cv::norm(a, first.render(request).value().image, cv::NORM_INF) > 0.0);
    // The scenario's poses depend on the seed too.
    ScenarioOptions other;
    other.seed = 2;
    QVERIFY(poolWorld("pool", other).scenario->sample(100)->pose.position_m != world.scenario->sample(100)->pose.position_m);
  }

  void bgr16FramesRoundTripThroughASequence() {
    PoolWorld world = poolWorld("pool");
    world.camera.pixel_format = PixelFormat::Bgr16;
    SceneRenderer renderer(world.camera, world.uuv);
    auto frame = renderer.render(requestOf(*world.scenario, 250));
    QVERIFY(frame.isOk());
    QCOMPARE(frame.value().image.type(), CV_16UC3);
    QCOMPARE(frame.value().significant_bits, 12);
    double largest = 0.0;
    cv::minMaxLoc(frame.value().image.reshape(1), nullptr, &largest);
    QCOMPARE(largest, 4095.0);  // the cores clip at the 12-bit full scale
    QVERIFY(pixelFormatFromString("bgr16") == PixelFormat::Bgr16);
    QTemporaryDir directory;
    const std::string path = directory.filePath("sequence").toStdString();
    auto writer = SequenceWriter::create(path, world.camera, world.uuv);
    QVERIFY(writer.isOk());
    QVERIFY(writer.value()->write(frame.value()).isOk());
    QVERIFY(writer.value()->finish().isOk());
    auto reader = SequenceReader::open(path);
    QVERIFY2(reader.isOk(), reader.isOk() ? "" : reader.error().c_str());
    QCOMPARE(toString(reader.value()->camera().pixel_format), std::string("bgr16"));
    auto read = reader.value()->read(0);
    QVERIFY2(read.isOk(), read.isOk() ? "" : read.error().c_str());
    QCOMPARE(cv::norm(read.value()->image, frame.value().image, cv::NORM_INF), 0.0);
  }

  void clutterStructuresSwitchOnInDocking() {
    ScenarioOptions options;
    options.clutter_structures = true;
    auto with = makeScenario("docking", options);
    auto without = makeScenario("docking", {});
    QVERIFY(with.isOk() && without.isOk());
    QVERIFY(with.value()->sample(200)->conditions.structures.enabled);
    QVERIFY(!without.value()->sample(200)->conditions.structures.enabled);
    auto camera = loadCameraModel(std::string(DOCKSIGHT_RESOURCE_DIR) + "/models/camera-696x520.json");
    auto uuv = loadUuvModel(std::string(DOCKSIGHT_RESOURCE_DIR) + "/models/iver2-5led.json");
    SceneRenderer renderer(camera.value(), uuv.value());
    RenderRequest request = requestOf(*without.value(), 240);
    request.exposure_us = 3000.0;
    const cv::Mat plain = renderer.render(request).value().image;
    request.conditions = with.value()->sample(240)->conditions;
    const cv::Mat lit = renderer.render(request).value().image;
    QCOMPARE(lit.type(), CV_8UC1);  // the mono camera stays mono
    // The lit dock behind the UUV: many near-saturated pixels that are no LED.
    const int bright_plain = cv::countNonZero(plain > 180), bright_lit = cv::countNonZero(lit > 180);
    QVERIFY2(bright_lit > bright_plain + 10000, qPrintable(QString("%1 vs %2").arg(bright_lit).arg(bright_plain)));
  }
};

QTEST_GUILESS_MAIN(TestPoolScenario)
#include "tst_pool_scenario.moc"
