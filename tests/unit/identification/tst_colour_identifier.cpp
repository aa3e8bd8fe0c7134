// The colour identifier: a blob's colour measured off its saturated core and background, the
// model's colours classified in log-chromaticity after the water's tint (fitted to each frame's
// blobs together), LEDs that share a colour left unnamed, and the five-LED vehicle in colours
// named right through the simulator's coastal and green-brown waters, whose tint is far
// stronger than the margins between colours.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "../simulator/simulator_test_support.hpp"
#include "colour_classifier.hpp"
#include "colour_identifier.hpp"
#include "docksight/detection/blob_colour.hpp"

using namespace docksight;
using docksight::plugins::colour::ColourClassifier;
using docksight::plugins::colour::ColourIdentifier;
using docksight::plugins::colour::nominalLogChromaticity;

namespace {

cv::Vec3d bgrOf(const Eigen::Vector2d& log_chromaticity, double green = 100.0) {
  return {green * std::exp(log_chromaticity.x()), green, green * std::exp(log_chromaticity.y())};
}

ColourClassifier classifierFor(const std::vector<core::LedColour>& colours) {
  ColourClassifier classifier;
  classifier.configure(plugins::colour::colourParameterBinder().defaults());
  classifier.setPalette(colours);
  return classifier;
}

const std::vector<core::LedColour> kAllColours = {core::LedColour::White, core::LedColour::Green, core::LedColour::Blue,
                                                  core::LedColour::Red};

}  // namespace

class TestColourIdentifier : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void blobColourIsTheGlowsNotTheSaturatedCore() {
    cv::Mat image(64, 64, CV_8UC3, cv::Scalar(20, 30, 15));
    cv::circle(image, {32, 32}, 8, cv::Scalar(180, 70, 25), cv::FILLED);   // blue glow
    cv::circle(image, {32, 32}, 3, cv::Scalar(255, 255, 255), cv::FILLED);  // saturated core
    core::Detection blob;
    blob.centroid_px = cv::Point2d(32.0, 32.0);
    blob.area_px = 29.0;  // the core
    blob.halo_radius_px = 8.0;
    const auto colour = core::measureBlobColour(image, blob, 255.0);
    QVERIFY(colour.has_value());
    QVERIFY(colour->pixels > 100);
    QVERIFY2(std::abs(colour->mean_bgr[0] - 160.0) < 15.0 && std::abs(colour->mean_bgr[1] - 40.0) < 8.0 &&
                 std::abs(colour->mean_bgr[2] - 10.0) < 5.0,
             qPrintable(QString("%1 %2 %3").arg(colour->mean_bgr[0]).arg(colour->mean_bgr[1]).arg(colour->mean_bgr[2])));
    // Saturated throughout: nothing to measure. Mono: no colour.
    cv::Mat white(64, 64, CV_8UC3, cv::Scalar(255, 255, 255));
    QVERIFY(!core::measureBlobColour(white, blob, 255.0));
    QVERIFY(!core::measureBlobColour(cv::Mat(64, 64, CV_8UC1, cv::Scalar(10)), blob, 255.0));
  }

  void nominalColoursAreTheirOwn_data() {
    QTest::addColumn<int>("colour");
    for (core::LedColour colour : kAllColours)
      QTest::newRow(core::toString(colour).c_str()) << static_cast<int>(colour);
  }
  void nominalColoursAreTheirOwn() {
    QFETCH(int, colour);
    const ColourClassifier classifier = classifierFor(kAllColours);
    const auto match = classifier.classify(bgrOf(nominalLogChromaticity(static_cast<core::LedColour>(colour))));
    QVERIFY(match.has_value());
    QCOMPARE(static_cast<int>(match->colour), colour);
    QVERIFY(match->distance < 1e-9);
  }

  // A far approach through coastal water: red nearly gone, blue dimmed. Unfitted, the white
  // nose is no colour at all; fitted to the frame's blobs together, each is its own.
  void tintIsFittedToTheFrame() {
    ColourClassifier classifier = classifierFor(kAllColours);
    const Eigen::Vector2d tint(-0.9, -3.0);
    const std::vector<core::LedColour> shown = {core::LedColour::White, core::LedColour::Blue, core::LedColour::Red,
                                                core::LedColour::Green};
    std::vector<Eigen::Vector2d> observed;
    for (core::LedColour colour : shown) observed.push_back(nominalLogChromaticity(colour) + tint);
    const auto white = classifier.classify(bgrOf(observed[0]));
    QVERIFY(!white || white->colour != core::LedColour::White);
    const auto fitted = classifier.fitTint(observed);
    QVERIFY(fitted.has_value());
    QVERIFY2((*fitted - tint).norm() < 1e-9, qPrintable(QString("%1 %2").arg(fitted->x()).arg(fitted->y())));
    classifier.follow(*fitted);
    for (std::size_t k = 0; k < shown.size(); ++k) {
      const auto match = classifier.classify(bgrOf(observed[k]));
      QVERIFY(match.has_value());
      QCOMPARE(core::toString(match->colour), core::toString(shown[k]));
    }
    // One blob alone fixes no tint.
    QVERIFY(!classifier.fitTint({observed[0]}));
  }

  void identifierLeavesSharedColoursUnnamed() {
    auto uuv = core::loadUuvModel(DOCKSIGHT_RESOURCE_DIR "/models/iver2-5led-colours.json");
    QVERIFY(uuv.isOk());
    std::vector<core::Detection> detections(uuv->leds.size());
    core::IdentifierInput input;
    input.detections = &detections;
    input.uuv = &uuv.value();
    for (std::size_t i = 0; i < uuv->leds.size(); ++i) {
      input.candidates.push_back(i);
      input.colours.push_back(core::BlobColour{bgrOf(nominalLogChromaticity(uuv->leds[i].colour)), 50});
    }
    ColourIdentifier identifier;
    auto identities = identifier.identify(input);
    QVERIFY(identities.isOk());
    QCOMPARE(identities->size(), std::size_t{3});  // white, blue, red; the two green fins are left
    for (const auto& identity : identities.value()) {
      QCOMPARE(identity.led_index, identity.detection_index);
      QCOMPARE(identity.method, std::string("colour"));
      QVERIFY(uuv->leds[identity.led_index].colour != core::LedColour::Green);
    }
    // A mono frame has no colours: nothing is named.
    input.colours.clear();
    QVERIFY(identifier.identify(input)->empty());
  }

  // The renderer's colours are its own (its emitters' channel shares, the colour filters, white
  // balance, noise and the water's per-channel attenuation), not the identifier's nominal ones.
  void coloursSurviveTheSimulatorsWater_data() {
    QTest::addColumn<bool>("pool");
    QTest::addColumn<double>("range_m");
    QTest::addColumn<double>("yaw_off_deg");  // which side fin (blue starboard, red port) shows
    QTest::newRow("coastal, 5 m, port side") << false << 5.0 << 25.0;
    QTest::newRow("coastal, 12 m, port side") << false << 12.0 << 25.0;
    QTest::newRow("coastal, 8 m, starboard side") << false << 8.0 << -25.0;
    QTest::newRow("green-brown pool, 4 m, starboard side") << true << 4.0 << -25.0;
    QTest::newRow("green-brown pool, 9 m, port side") << true << 9.0 << 25.0;
  }
  void coloursSurviveTheSimulatorsWater() {
    QFETCH(bool, pool);
    QFETCH(double, range_m);
    QFETCH(double, yaw_off_deg);
    auto uuv = core::loadUuvModel(DOCKSIGHT_RESOURCE_DIR "/models/iver2-5led-colours.json");
    QVERIFY(uuv.isOk());
    core::SceneRenderer renderer(simtest::shippedCamera("camera-720x576-pool"), uuv.value());
    core::RenderRequest request = simtest::noseOnRequest(range_m, yaw_off_deg);
    if (pool) request.conditions.water_colour = core::WaterColour::greenBrownPool();
    request.exposure_us = renderer.autoExposure_us(request);
    ColourIdentifier identifier;
    std::size_t named_right = 0;
    std::size_t named_wrong = 0;
    std::size_t nameable = 0;  // visible LEDs of a colour the model has once
    for (std::uint64_t frame = 0; frame < 5; ++frame) {
      request.frame_index = frame;
      auto rendered = renderer.render(request);
      QVERIFY(rendered.isOk());
      std::vector<core::Detection> detections;
      std::vector<std::size_t> truth_led;
      for (std::size_t i = 0; i < rendered->truth->leds.size(); ++i) {
        const auto& led = rendered->truth->leds[i];
        if (!led.visible) continue;
        core::Detection detection;
        detection.centroid_px = cv::Point2d(led.pixel.x(), led.pixel.y());
        detection.area_px = 12.0;
        detections.push_back(detection);
        truth_led.push_back(i);
        nameable += std::count_if(uuv->leds.begin(), uuv->leds.end(),
                                  [&](const core::Led& other) { return other.colour == uuv->leds[i].colour; }) == 1;
      }
      QVERIFY(detections.size() >= 4);
      core::Frame frame_data;
      frame_data.image = rendered->image;
      frame_data.significant_bits = 8;
      core::IdentifierInput input;
      input.frame = &frame_data;
      input.detections = &detections;
      input.uuv = &uuv.value();
      for (std::size_t i = 0; i < detections.size(); ++i) {
        input.candidates.push_back(i);
        input.colours.push_back(core::measureBlobColour(rendered->image, detections[i], 255.0));
      }
      auto identities = identifier.identify(input);
      QVERIFY(identities.isOk());
      for (const auto& identity : identities.value())
        (identity.led_index == truth_led[identity.detection_index] ? named_right : named_wrong)++;
    }
    QCOMPARE(named_wrong, std::size_t{0});
    // White, blue and red in every frame where they show (the green pair is shared).
    QVERIFY2(named_right + 1 >= nameable, qPrintable(QString("%1 of %2 named right").arg(named_right).arg(nameable)));
  }
};

QTEST_GUILESS_MAIN(TestColourIdentifier)
#include "tst_colour_identifier.moc"
