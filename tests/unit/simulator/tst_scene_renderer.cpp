// SceneRenderer: truth equals projection, exposure/gain response, occlusion, determinism,
// flashing, switches, bit depths, distractors and bad input.
#include <QtTest>

#include <numbers>

#include <opencv2/core.hpp>

#include "docksight/simulator/simulator.hpp"
#include "simulator_test_support.hpp"

using namespace docksight;
using namespace docksight::core;

namespace {

double windowMean(const cv::Mat& image, const Eigen::Vector2d& centre, int half) {
  const cv::Rect box(static_cast<int>(std::lround(centre.x())) - half, static_cast<int>(std::lround(centre.y())) - half,
                     2 * half + 1, 2 * half + 1);
  return cv::mean(image(box & cv::Rect(0, 0, image.cols, image.rows)))[0];
}

}  // namespace

class TestSceneRenderer final : public QObject {
  Q_OBJECT

 private:
  SceneRenderer renderer_{simtest::shippedCamera(), simtest::shippedUuv()};

 private Q_SLOTS:
  void truthIsProjectionOfTruePose_data() {
    QTest::addColumn<double>("range_m");
    QTest::addColumn<double>("bearing_deg");
    QTest::addColumn<double>("yaw_off_deg");
    QTest::addColumn<double>("roll_deg");
    QTest::newRow("2 m nose-on") << 2.0 << 0.0 << 0.0 << 0.0;
    QTest::newRow("8 m bearing 10") << 8.0 << 10.0 << 30.0 << 5.4;
    QTest::newRow("13 m bearing -12") << 13.0 << -12.0 << 60.0 << -3.0;
    QTest::newRow("5 m yaw 85") << 5.0 << 4.0 << 85.0 << 0.0;
  }
  void truthIsProjectionOfTruePose() {
    QFETCH(double, range_m);
    QFETCH(double, bearing_deg);
    QFETCH(double, yaw_off_deg);
    QFETCH(double, roll_deg);
    RenderRequest request;
    const double bearing = degToRad(bearing_deg);
    request.pose.position_m = Pose::positionFromSpherical(range_m, bearing, 0.0);
    request.pose.yaw_rad = wrapAngle(degToRad(180.0 + yaw_off_deg) + bearing);
    request.pose.roll_rad = degToRad(roll_deg);
    request.exposure_us = renderer_.autoExposure_us(request);
    auto frame = renderer_.render(request);
    QVERIFY2(frame.isOk(), frame.error().c_str());
    QVERIFY(frame->truth);
    QCOMPARE(frame->truth->leds.size(), renderer_.uuv().leds.size());
    for (std::size_t i = 0; i < renderer_.uuv().leds.size(); ++i) {
      const auto expected = renderer_.camera().project(request.pose.toCamera(renderer_.uuv().leds[i].position_m));
      QVERIFY(expected.has_value());
      QVERIFY((frame->truth->leds[i].pixel - *expected).norm() < 1e-9);
      QCOMPARE(frame->truth->leds[i].led_id, renderer_.uuv().leds[i].id);
    }
    QVERIFY((frame->truth->pose.position_m - request.pose.position_m).norm() < 1e-12);
  }

  void renderedCentroidIsTruth_data() {
    QTest::addColumn<double>("range_m");
    QTest::newRow("5 m") << 5.0;
    QTest::newRow("11 m") << 11.0;
  }
  void renderedCentroidIsTruth() {
    QFETCH(double, range_m);
    RenderRequest request = simtest::noseOnRequest(range_m);
    request.pose.position_m.y() = 0.137;  // off the pixel grid
    request.conditions.noise = false;
    request.conditions.led_enabled = {true, false, false, false, false};
    request.exposure_us = renderer_.autoExposure_us(request, 0.5);
    auto frame = renderer_.render(request);
    QVERIFY(frame.isOk());
    const Eigen::Vector2d truth = frame->truth->leds[0].pixel;
    const double background = windowMean(frame->image, truth + Eigen::Vector2d(60, 0), 5);
    double sum = 0.0, sx = 0.0, sy = 0.0;
    const int cx = static_cast<int>(std::lround(truth.x())), cy = static_cast<int>(std::lround(truth.y()));
    for (int y = cy - 4; y <= cy + 4; ++y)
      for (int x = cx - 4; x <= cx + 4; ++x) {
        const double w = std::max(0.0, frame->image.at<std::uint8_t>(y, x) - background);
        sum += w;
        sx += w * x;
        sy += w * y;
      }
    QVERIFY(sum > 0.0);
    const Eigen::Vector2d centroid(sx / sum, sy / sum);
    QVERIFY2((centroid - truth).norm() < 0.25, qPrintable(QString("centroid off by %1 px").arg((centroid - truth).norm())));
  }

  void brightnessRisesWithExposureAndSaturates() {
    RenderRequest request = simtest::noseOnRequest(8.0);
    request.conditions.noise = false;
    const double base_us = renderer_.autoExposure_us(request, 0.2);
    double previous = -1.0;
    for (double factor : {1.0, 2.0, 4.0}) {
      request.exposure_us = std::round(base_us * factor);
      auto frame = renderer_.render(request);
      QVERIFY(frame.isOk());
      const double mean = windowMean(frame->image, frame->truth->leds[0].pixel, 1);
      QVERIFY2(mean > previous, "brightness must rise with exposure");
      previous = mean;
    }
    request.exposure_us = std::min(base_us * 1000.0, SceneRenderer::kMaxExposure_us);
    auto saturated = renderer_.render(request);
    QVERIFY(saturated.isOk());
    QCOMPARE(saturated->image.at<std::uint8_t>(static_cast<int>(std::lround(saturated->truth->leds[0].pixel.y())),
                                                static_cast<int>(std::lround(saturated->truth->leds[0].pixel.x()))),
             std::uint8_t{255});
  }

  void brightnessRisesWithGain_data() {
    QTest::addColumn<double>("gain_db");
    QTest::newRow("6 dB") << 6.0;
    QTest::newRow("12 dB") << 12.0;
  }
  void brightnessRisesWithGain() {
    QFETCH(double, gain_db);
    RenderRequest request = simtest::noseOnRequest(8.0);
    request.conditions.noise = false;
    request.exposure_us = renderer_.autoExposure_us(request, 0.1);
    auto plain = renderer_.render(request);
    request.gain_db = gain_db;
    auto gained = renderer_.render(request);
    QVERIFY(plain.isOk() && gained.isOk());
    const Eigen::Vector2d at = plain->truth->leds[0].pixel;
    const double ratio = windowMean(gained->image, at, 0) / windowMean(plain->image, at, 0);
    const double expected = std::pow(10.0, gain_db / 20.0);
    QVERIFY2(std::abs(ratio - expected) < 0.15 * expected, qPrintable(QString("gain ratio %1").arg(ratio)));
  }

  void occlusionHidesFarSideLedsAtHighYaw() {
    // Nose-on: all five visible.
    auto front = renderer_.groundTruth(simtest::noseOnRequest(5.0));
    for (const auto& led : front.leds) QVERIFY2(led.visible, led.led_id.c_str());
    // 85 deg off nose-on: the hull hides the fin LED on the far side.
    for (double yaw_off : {85.0, -85.0}) {
      const RenderRequest request = simtest::noseOnRequest(5.0, yaw_off);
      const auto truth = renderer_.groundTruth(request);
      const auto looks = renderer_.appearance(request);
      const std::size_t port = *renderer_.uuv().indexOf("fin_port");
      const std::size_t starboard = *renderer_.uuv().indexOf("fin_starboard");
      const bool port_hidden = looks[port].occlusion_depth_m > 0.0;
      const bool starboard_hidden = looks[starboard].occlusion_depth_m > 0.0;
      QVERIFY2(port_hidden != starboard_hidden, "exactly one side fin LED is behind the hull");
      QCOMPARE(truth.leds[port].visible, !port_hidden);
      QCOMPARE(truth.leds[starboard].visible, !starboard_hidden);
    }
    // The nose LED, on the hull's tip, still shows well off nose-on.
    QVERIFY(renderer_.groundTruth(simtest::noseOnRequest(5.0, 70.0)).leds[*renderer_.uuv().indexOf("nose")].visible);
    // Tail-on: the nose is behind the hull and faces away.
    const auto tail_on = renderer_.groundTruth(simtest::noseOnRequest(5.0, 180.0));
    QVERIFY(!tail_on.leds[*renderer_.uuv().indexOf("nose")].visible);
  }

  void glowShowsBeforeCentreBehindHullEdge() {
    // Turn the UUV until the port fin LED is just behind the hull edge.
    const std::size_t port = *renderer_.uuv().indexOf("fin_port");
    bool found = false;
    for (double yaw_off = 0.0; yaw_off <= 90.0 && !found; yaw_off += 0.05) {
      for (double sign : {1.0, -1.0}) {
        RenderRequest request = simtest::noseOnRequest(4.0, sign * yaw_off);
        const auto looks = renderer_.appearance(request);
        if (!(looks[port].occlusion_depth_m > 0.0 && looks[port].halo_fraction > 0.5)) continue;
        request.conditions.noise = false;
        request.conditions.led_enabled = {false, false, false, false, true};
        request.conditions.led_current_ma = 750.0;
        request.exposure_us = 100000.0;
        auto glowing = renderer_.render(request);
        request.conditions.led_enabled = {false, false, false, false, false};
        auto dark = renderer_.render(request);
        QVERIFY(glowing.isOk() && dark.isOk());
        QVERIFY(!glowing->truth->leds[port].visible);
        const Eigen::Vector2d at = glowing->truth->leds[port].pixel;
        QVERIFY2(windowMean(glowing->image, at, 2) > windowMean(dark->image, at, 2) + 1.0,
                 "the glow of an LED just behind the edge reaches the camera");
        found = true;
        break;
      }
    }
    QVERIFY2(found, "some yaw puts the port fin LED just behind the hull edge");
  }

  void sameSeedSameFrames() {
    RenderRequest request = simtest::noseOnRequest(8.0);
    request.exposure_us = 20000.0;
    request.seed = 42;
    request.frame_index = 7;
    auto a = renderer_.render(request);
    auto b = renderer_.render(request);
    QVERIFY(a.isOk() && b.isOk());
    QCOMPARE(cv::norm(a->image, b->image, cv::NORM_INF), 0.0);
    request.seed = 43;
    auto c = renderer_.render(request);
    QVERIFY(cv::norm(a->image, c->image, cv::NORM_INF) > 0.0);
    request.seed = 42;
    request.frame_index = 8;
    auto d = renderer_.render(request);
    QVERIFY(cv::norm(a->image, d->image, cv::NORM_INF) > 0.0);
    // A fresh renderer gives the same pixels: nothing depends on what was rendered before.
    SceneRenderer other(simtest::shippedCamera(), simtest::shippedUuv());
    request.frame_index = 7;
    auto e = other.render(request);
    QCOMPARE(cv::norm(a->image, e->image, cv::NORM_INF), 0.0);
  }

  void flashingFollowsFlashCodes() {
    RenderRequest request = simtest::noseOnRequest(6.0);
    request.conditions.flashing = true;
    for (std::uint64_t frame = 0; frame < 10; ++frame) {
      request.frame_index = frame;
      const auto truth = renderer_.groundTruth(request);
      for (std::size_t i = 0; i < truth.leds.size(); ++i) {
        QCOMPARE(truth.leds[i].visible, renderer_.uuv().leds[i].isOnInFrame(static_cast<long long>(frame)));
      }
    }
  }

  // Bright/dim keying: every LED stays visible and a '0' bit carries the dim share of the light.
  void brightDimFlashingDimsTheZeroBits() {
    RenderRequest request = simtest::noseOnRequest(6.0);
    request.conditions.noise = false;
    request.conditions.flashing = true;
    request.conditions.flash_dim_fraction = 0.3;
    const Led& nose = renderer_.uuv().leds[0];
    const std::string& code = nose.flash_code;
    QVERIFY(code.find('0') != std::string::npos && code.find('1') != std::string::npos);
    request.exposure_us = 0.5 * renderer_.autoExposure_us(request);
    std::optional<double> lit_sum;
    std::optional<double> dim_sum;
    for (std::uint64_t frame = 0; frame < code.size() && (!lit_sum || !dim_sum); ++frame) {
      request.frame_index = frame;
      const auto rendered = renderer_.render(request);
      QVERIFY(rendered.isOk());
      QVERIFY(rendered->truth->leds[0].visible);
      const double sum = windowMean(rendered->image, rendered->truth->leds[0].pixel, 3);
      (nose.isOnInFrame(static_cast<long long>(frame)) ? lit_sum : dim_sum) = sum;
    }
    QVERIFY(lit_sum && dim_sum);
    QVERIFY2(*dim_sum < 0.7 * *lit_sum && *dim_sum > 0.05 * *lit_sum,
             qPrintable(QString("lit %1, dim %2").arg(*lit_sum).arg(*dim_sum)));
  }

  void switchesHideLeds() {
    RenderRequest request = simtest::noseOnRequest(6.0);
    request.conditions.noise = false;
    request.exposure_us = renderer_.autoExposure_us(request);
    auto lit = renderer_.render(request);
    request.conditions.leds_enabled = false;
    auto dark = renderer_.render(request);
    QVERIFY(lit.isOk() && dark.isOk());
    for (const auto& led : dark->truth->leds) QVERIFY(!led.visible);
    const Eigen::Vector2d nose = lit->truth->leds[0].pixel;
    QVERIFY(windowMean(lit->image, nose, 1) > windowMean(dark->image, nose, 1) + 50.0);
    request.conditions.leds_enabled = true;
    request.conditions.led_enabled = {true, true, false, true, true};
    const auto truth = renderer_.groundTruth(request);
    QVERIFY(!truth.leds[2].visible);
    QVERIFY(truth.leds[0].visible);
  }

  void bitDepths_data() {
    QTest::addColumn<int>("bits");
    QTest::addColumn<int>("type");
    QTest::newRow("8") << 8 << CV_8UC1;
    QTest::newRow("12") << 12 << CV_16UC1;
    QTest::newRow("16") << 16 << CV_16UC1;
  }
  void bitDepths() {
    QFETCH(int, bits);
    QFETCH(int, type);
    RenderRequest request = simtest::noseOnRequest(5.0);
    request.conditions.bit_depth = bits;
    request.exposure_us = SceneRenderer::kMaxExposure_us;
    auto frame = renderer_.render(request);
    QVERIFY(frame.isOk());
    QCOMPARE(frame->image.type(), type);
    QCOMPARE(frame->significant_bits, bits);
    double max = 0.0;
    cv::minMaxLoc(frame->image, nullptr, &max);
    QCOMPARE(max, frame->fullScale());  // saturated LED, and never above full scale
  }

  void analogueModeIsEightBitAndNoisier() {
    RenderRequest request = simtest::noseOnRequest(8.0);
    request.exposure_us = 20000.0;
    auto digital = renderer_.render(request);
    request.conditions.analogue_interlaced = true;
    request.conditions.bit_depth = 12;
    auto analogue = renderer_.render(request);
    QVERIFY(digital.isOk() && analogue.isOk());
    QCOMPARE(analogue->image.type(), CV_8UC1);
    QCOMPARE(analogue->significant_bits, 8);
    const cv::Rect corner(10, 400, 100, 100);
    cv::Scalar mean_d, sd_d, mean_a, sd_a;
    cv::meanStdDev(digital->image(corner), mean_d, sd_d);
    cv::meanStdDev(analogue->image(corner), mean_a, sd_a);
    QVERIFY(sd_a[0] > sd_d[0]);
  }

  void distractorAppearsWhereItIsPlaced() {
    RenderRequest request = simtest::noseOnRequest(8.0);
    request.conditions.noise = false;
    request.exposure_us = 20000.0;
    const double background = renderer_.backgroundRadiance_nit(request.conditions, 100.0);
    auto clean = renderer_.render(request);
    request.conditions.distractors.push_back(Distractor::inImage({100.0, 100.0}, 6.0, 50.0 * background + 1.0, {20.0, 0.0}));
    request.timestamp_ns = 1'000'000'000;  // one second later it has moved 20 px right
    auto fishy = renderer_.render(request);
    QVERIFY(clean.isOk() && fishy.isOk());
    QVERIFY(windowMean(fishy->image, {120.0, 100.0}, 1) > windowMean(clean->image, {120.0, 100.0}, 1) + 5.0);
    QCOMPARE(windowMean(fishy->image, {400.0, 450.0}, 1), windowMean(clean->image, {400.0, 450.0}, 1));
  }

  // A lamp is drawn as an LED is: in turbid water its glow carries it where a diffuse blob of the
  // same intensity fades into the water.
  void lampGlowsThroughTurbidWater_data() {
    QTest::addColumn<double>("attenuation_per_m");
    QTest::newRow("clear") << 0.1;
    QTest::newRow("turbid") << 0.8;
  }
  void lampGlowsThroughTurbidWater() {
    QFETCH(double, attenuation_per_m);
    RenderRequest request = simtest::noseOnRequest(20.0);  // the UUV far off, out of the way
    request.conditions.noise = false;
    request.conditions.attenuation_per_m = attenuation_per_m;
    request.exposure_us = 20000.0;
    auto clean = renderer_.render(request);
    const Eigen::Vector3d where(8.0, 1.0, 0.5);
    const auto pixel = renderer_.camera().project(where);
    QVERIFY(pixel);
    constexpr double kIntensity_cd = 5.0, kRadius_m = 0.01;
    RenderRequest lit = request;
    lit.conditions.distractors.push_back(Distractor::lamp(where, kRadius_m, kIntensity_cd));
    auto lamp = renderer_.render(lit);
    RenderRequest diffuse = request;
    diffuse.conditions.distractors.push_back(
        Distractor::inWater(where, kRadius_m, kIntensity_cd / (std::numbers::pi * kRadius_m * kRadius_m)));
    auto blob = renderer_.render(diffuse);
    QVERIFY(clean.isOk() && lamp.isOk() && blob.isOk());
    const auto signal = [&](const cv::Mat& image, int half) {
      return windowMean(image, *pixel, half) - windowMean(clean->image, *pixel, half);
    };
    // The core stands out in clear and in turbid water; the light within 12 px (the glow's
    // reach) is several times the diffuse blob's once the water is turbid.
    QVERIFY2(signal(lamp->image, 3) > 5.0, qPrintable(QString::number(signal(lamp->image, 3))));
    const double lamp_wide = signal(lamp->image, 12), blob_wide = signal(blob->image, 12);
    if (attenuation_per_m > 0.5)
      QVERIFY2(lamp_wide > 3.0 * std::max(blob_wide, 0.05), qPrintable(QStringLiteral("%1 against %2").arg(lamp_wide).arg(blob_wide)));
    // Bad input is refused: a lamp must be in the water.
    RenderRequest bad = request;
    Distractor in_image = Distractor::inImage({10.0, 10.0}, 2.0, 1.0);
    in_image.intensity_cd = 1.0;
    bad.conditions.distractors.push_back(in_image);
    QVERIFY(!renderer_.render(bad).isOk());
  }

  void badInputIsRefused_data() {
    QTest::addColumn<int>("which");
    QTest::newRow("zero exposure") << 0;
    QTest::newRow("exposure above 2 s") << 1;
    QTest::newRow("negative gain") << 2;
    QTest::newRow("nan pose") << 3;
    QTest::newRow("led list size") << 4;
    QTest::newRow("bit depth") << 5;
    QTest::newRow("current") << 6;
  }
  void badInputIsRefused() {
    QFETCH(int, which);
    RenderRequest request = simtest::noseOnRequest(5.0);
    switch (which) {
      case 0: request.exposure_us = 0.0; break;
      case 1: request.exposure_us = 3.0e6; break;
      case 2: request.gain_db = -1.0; break;
      case 3: request.pose.position_m.x() = std::numeric_limits<double>::quiet_NaN(); break;
      case 4: request.conditions.led_enabled = {true}; break;
      case 5: request.conditions.bit_depth = 10; break;
      default: request.conditions.led_current_ma = 5000.0; break;
    }
    auto frame = renderer_.render(request);
    QVERIFY(!frame.isOk());
    QVERIFY(!frame.error().empty());
  }

  void badModelIsReported() {
    UuvModel empty;
    SceneRenderer broken(simtest::shippedCamera(), empty);
    QVERIFY(broken.problem().has_value());
    auto frame = broken.render(simtest::noseOnRequest(5.0));
    QVERIFY(!frame.isOk());
  }
};

QTEST_GUILESS_MAIN(TestSceneRenderer)
#include "tst_scene_renderer.moc"
