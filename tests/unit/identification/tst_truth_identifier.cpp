// The ground-truth identifier: each visible LED names the nearest detection within the radius,
// one detection per LED; hidden LEDs, far detections and a blob near two LEDs name nothing; only
// the candidates unless asked for every detection; a frame without truth is refused.
#include <QtTest>

#include <memory>
#include <vector>

#include "docksight/frame.hpp"
#include "docksight/ground_truth.hpp"
#include "docksight/interfaces/led_identifier.hpp"
#include "docksight/uuv_model.hpp"
#include "truth_identifier.hpp"

using namespace docksight;
using docksight::plugins::truth::TruthIdentifier;

namespace {

core::UuvModel threeLedModel() {
  core::UuvModel uuv;
  uuv.name = "three";
  for (const char* id : {"a", "b", "c"}) {
    core::Led led;
    led.id = id;
    uuv.leds.push_back(led);
  }
  return uuv;
}

core::Detection detectionAt(double x, double y) {
  core::Detection detection;
  detection.centroid_px = cv::Point2d(x, y);
  return detection;
}

core::LedTruth ledAt(const char* id, double x, double y, bool visible = true) {
  core::LedTruth led;
  led.led_id = id;
  led.pixel = {x, y};
  led.visible = visible;
  return led;
}

// Which LED each detection was named (-1: none), by detection index.
std::vector<int> namedLeds(const std::vector<core::LedIdentity>& identities, std::size_t detections) {
  std::vector<int> led_of(detections, -1);
  for (const auto& identity : identities) led_of[identity.detection_index] = static_cast<int>(identity.led_index);
  return led_of;
}

struct Scene {
  core::UuvModel uuv = threeLedModel();
  core::Frame frame;
  std::vector<core::Detection> detections;

  core::IdentifierInput input(const std::vector<std::size_t>& candidates) const {
    core::IdentifierInput in;
    in.frame = &frame;
    in.detections = &detections;
    in.candidates = candidates;
    in.uuv = &uuv;
    return in;
  }
};

}  // namespace

class TestTruthIdentifier : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void namesTheNearestDetectionOfEachVisibleLed_data() {
    QTest::addColumn<std::vector<double>>("detections_xy");
    QTest::addColumn<std::vector<int>>("expected");  // LED per detection, -1 none
    // LEDs: a at (100, 100), b at (200, 100), c hidden at (300, 100); radius 3 px.
    QTest::newRow("each LED its detection") << std::vector<double>{100.5, 100.0, 201.0, 99.0}
                                            << std::vector<int>{0, 1};
    QTest::newRow("the nearer of two takes it")
        << std::vector<double>{102.5, 100.0, 100.2, 100.1} << std::vector<int>{-1, 0};
    QTest::newRow("outside the radius") << std::vector<double>{104.0, 100.0, 200.0, 100.0}
                                        << std::vector<int>{-1, 1};
    QTest::newRow("a hidden LED names nothing") << std::vector<double>{300.0, 100.0} << std::vector<int>{-1};
  }
  void namesTheNearestDetectionOfEachVisibleLed() {
    QFETCH(std::vector<double>, detections_xy);
    QFETCH(std::vector<int>, expected);
    Scene scene;
    auto truth = std::make_shared<core::GroundTruth>();
    truth->leds = {ledAt("a", 100, 100), ledAt("b", 200, 100), ledAt("c", 300, 100, false)};
    scene.frame.truth = truth;
    std::vector<std::size_t> candidates;
    for (std::size_t i = 0; i + 1 < detections_xy.size(); i += 2) {
      candidates.push_back(scene.detections.size());
      scene.detections.push_back(detectionAt(detections_xy[i], detections_xy[i + 1]));
    }
    TruthIdentifier identifier;
    const auto identities = identifier.identify(scene.input(candidates));
    QVERIFY2(identities.isOk(), identities.isOk() ? "" : identities.error().c_str());
    QCOMPARE(namedLeds(identities.value(), scene.detections.size()), expected);
    for (const auto& identity : identities.value()) {
      QCOMPARE(identity.method, std::string("truth"));
      QVERIFY(!identity.ambiguous);
    }
  }

  // Two LEDs closer than twice the radius whose blobs merged: the one blob names neither.
  void aBlobOfTwoLedsNamesNeither() {
    Scene scene;
    auto truth = std::make_shared<core::GroundTruth>();
    truth->leds = {ledAt("a", 100, 100), ledAt("b", 104, 100), ledAt("c", 200, 200)};
    scene.frame.truth = truth;
    scene.detections = {detectionAt(102.0, 100.0), detectionAt(200.0, 200.5)};
    TruthIdentifier identifier;
    const auto identities = identifier.identify(scene.input({0, 1}));
    QVERIFY(identities.isOk());
    QCOMPARE(namedLeds(identities.value(), 2), (std::vector<int>{-1, 2}));
  }

  // Only the candidates by default (the tracker or the single-frame certainty decides which
  // blobs may be LEDs); every detection when asked.
  void candidatesOnlyUnlessAskedForAll() {
    Scene scene;
    auto truth = std::make_shared<core::GroundTruth>();
    truth->leds = {ledAt("a", 100, 100), ledAt("b", 200, 100), ledAt("c", 300, 100)};
    scene.frame.truth = truth;
    scene.detections = {detectionAt(100, 100), detectionAt(200, 100), detectionAt(300, 100)};
    TruthIdentifier identifier;
    auto identities = identifier.identify(scene.input({1}));
    QVERIFY(identities.isOk());
    QCOMPARE(namedLeds(identities.value(), 3), (std::vector<int>{-1, 1, -1}));

    core::ParameterSet all;
    all.set("use_all_detections", true);
    QVERIFY(identifier.setParameters(all).isOk());
    identities = identifier.identify(scene.input({1}));
    QVERIFY(identities.isOk());
    QCOMPARE(namedLeds(identities.value(), 3), (std::vector<int>{0, 1, 2}));
  }

  void refusesWhatItCannotUse_data() {
    QTest::addColumn<bool>("with_truth");
    QTest::addColumn<QString>("unknown_led");
    QTest::addColumn<QString>("reason");
    QTest::newRow("no truth") << false << QString() << "no ground truth";
    QTest::newRow("an LED the model lacks") << true << "z" << "which the model lacks";
  }
  void refusesWhatItCannotUse() {
    QFETCH(bool, with_truth);
    QFETCH(QString, unknown_led);
    QFETCH(QString, reason);
    Scene scene;
    if (with_truth) {
      auto truth = std::make_shared<core::GroundTruth>();
      truth->leds = {ledAt("a", 100, 100), ledAt(qPrintable(unknown_led), 50, 50)};
      scene.frame.truth = truth;
    }
    scene.detections = {detectionAt(100, 100)};
    TruthIdentifier identifier;
    const auto identities = identifier.identify(scene.input({0}));
    QVERIFY(!identities.isOk());
    QVERIFY2(QString::fromStdString(identities.error()).contains(reason), identities.error().c_str());

    core::ParameterSet bad;
    bad.set("match_radius_px", -1.0);
    QVERIFY(!identifier.setParameters(bad).isOk());
  }
};

QTEST_GUILESS_MAIN(TestTruthIdentifier)
#include "tst_truth_identifier.moc"
