// The threshold detector on synthetic frames: same blobs as the plain OpenCV chain, sub-pixel
// centroids, ROI mode, the operator mask, colour and 16-bit input, bad frames.
#include <QtTest>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "bad_frames.hpp"
#include "reference_chain.hpp"
#include "synthetic_scene.hpp"
#include "threshold_detector.hpp"

using namespace docksight::core;
using namespace docksight::testing;
using docksight::plugins::threshold::ThresholdDetector;
using docksight::plugins::threshold::ThresholdParameters;
using docksight::plugins::threshold::thresholdParameterBinder;

namespace {

SyntheticScene fiveLeds(cv::Size size = {640, 480}) {
  SyntheticScene scene;
  scene.size = size;
  scene.spots = {{{100.3, 80.6}, 1.8, 230.0}, {{300.5, 240.25}, 2.5, 250.0}, {{500.8, 120.1}, 1.2, 180.0},
                 {{420.0, 400.7}, 3.0, 120.0}, {{60.2, 420.9}, 1.5, 90.0}};
  return scene;
}

Frame frameOf(cv::Mat image, int bits = 8) {
  Frame frame;
  frame.image = std::move(image);
  frame.significant_bits = bits;
  return frame;
}

ParameterSet parameters(std::initializer_list<std::pair<const char*, ParameterValue>> values) {
  ParameterSet set;
  for (const auto& [name, value] : values) set.set(name, value);
  return set;
}

}  // namespace

class TestThresholdDetector final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  // metadata.json is the one declaration: every parameter is bound to a member and starts at
  // its declared default.
  void defaultsComeFromTheSchema() {
    const auto& binder = thresholdParameterBinder();
    QVERIFY2(binder.status().isOk(), binder.status().message().c_str());
    QVERIFY(!binder.schema().empty());
    ThresholdDetector detector;
    const ParameterSet values = binder.valuesOf(detector.parameters());
    for (const auto& spec : binder.schema())
      QVERIFY2(values.values().at(spec.name) == spec.default_value, spec.name.c_str());
    QVERIFY(detector.parameters().channel == ChannelChoice::Luminance);
  }

  void sameBlobsAsTheOpenCvChain_data() {
    QTest::addColumn<int>("scene_kind");  // 0 five LEDs, 1 veil, 2 saturated disc, 3 dense noise
    QTest::addColumn<double>("percentile");
    QTest::addColumn<int>("erode");
    QTest::addColumn<int>("dilate");
    QTest::addColumn<int>("min_area");
    QTest::addColumn<bool>("masked");
    QTest::addColumn<int>("depth");
    for (int kind = 0; kind < 4; ++kind) {
      QTest::addRow("scene %d default", kind) << kind << 99.9 << 3 << 3 << 1 << false << CV_8U;
      QTest::addRow("scene %d top 1%%", kind) << kind << 99.0 << 3 << 3 << 1 << false << CV_8U;
      QTest::addRow("scene %d top 0.001%%", kind) << kind << 99.999 << 3 << 3 << 1 << false << CV_8U;
      QTest::addRow("scene %d no morphology", kind) << kind << 99.5 << 1 << 1 << 1 << false << CV_8U;
      QTest::addRow("scene %d erode 5 dilate 3 min 4", kind) << kind << 99.5 << 5 << 3 << 4 << false << CV_8U;
      QTest::addRow("scene %d erode 3 dilate 7", kind) << kind << 99.5 << 3 << 7 << 1 << false << CV_8U;
      QTest::addRow("scene %d masked", kind) << kind << 99.9 << 3 << 3 << 1 << true << CV_8U;
      QTest::addRow("scene %d 16-bit", kind) << kind << 99.9 << 3 << 3 << 1 << false << CV_16U;
    }
  }
  void sameBlobsAsTheOpenCvChain() {
    QFETCH(int, scene_kind);
    QFETCH(double, percentile);
    QFETCH(int, erode);
    QFETCH(int, dilate);
    QFETCH(int, min_area);
    QFETCH(bool, masked);
    QFETCH(int, depth);
    SyntheticScene scene = fiveLeds();
    if (depth == CV_16U) {
      scene.full_scale = 4095.0;
      for (Spot& s : scene.spots) s.peak *= 16.0;
      scene.background *= 16.0;
      scene.noise_sigma *= 16.0;
    }
    if (scene_kind == 1) {
      scene.veil_peak = scene.full_scale * 0.6;
      scene.veil_centre_px = {320.0, 0.0};
      scene.veil_sigma_px = 150.0;
    } else if (scene_kind == 2) {
      scene.discs.push_back({{200.0, 300.0}, 25.0});
    } else if (scene_kind == 3) {
      scene.noise_sigma = scene.full_scale * 0.1;
    }
    const cv::Mat image = render(scene, depth);
    cv::Mat mask;
    if (masked) {
      mask = cv::Mat::zeros(image.size(), CV_8UC1);
      cv::circle(mask, {300, 240}, 6, cv::Scalar(255), cv::FILLED);  // half of one LED
      mask(cv::Rect(0, 0, 640, 40)).setTo(255);
    }
    ThresholdDetector detector;
    QVERIFY(detector.setParameters(parameters({{"percentile", percentile}, {"erode_px", std::int64_t{erode}},
                                               {"dilate_px", std::int64_t{dilate}},
                                               {"min_area_px", std::int64_t{min_area}}})).isOk());
    detector.setKeepBlobPixels(true);
    const Frame frame = frameOf(image, depth == CV_16U ? 12 : 8);
    DetectorInput input;
    input.frame = &frame;
    input.ignore_mask = mask;
    auto detections = detector.detect(input);
    QVERIFY2(detections.isOk(), detections.error().c_str());

    const int threshold = std::min(referencePercentile(image, mask, percentile), static_cast<int>(scene.full_scale) - 1);
    QCOMPARE(*detector.lastFullScanThreshold(), threshold);
    const long long max_area = static_cast<long long>(0.25 * static_cast<double>(image.total()));
    const auto reference = referenceBlobs(image, threshold, mask, {erode, dilate, min_area, max_area});
    const auto ours = canonical(detector.lastBlobPixels());
    QCOMPARE(ours.size(), reference.size());
    QVERIFY(ours == reference);
    QCOMPARE(detections->size(), reference.size());
  }

  void subPixelCentroid_data() {
    QTest::addColumn<double>("x");
    QTest::addColumn<double>("y");
    QTest::addColumn<double>("sigma");
    QTest::addColumn<double>("peak");
    for (double fx : {0.0, 0.25, 0.5, 0.75}) {
      for (double sigma : {1.2, 2.0, 3.0}) {
        QTest::addRow("dx %.2f sigma %.1f", fx, sigma) << 160.0 + fx << 120.0 + 0.5 * fx << sigma << 200.0;
      }
    }
  }
  void subPixelCentroid() {
    QFETCH(double, x);
    QFETCH(double, y);
    QFETCH(double, sigma);
    QFETCH(double, peak);
    SyntheticScene scene;
    scene.noise_sigma = 1.0;
    scene.spots = {{{x, y}, sigma, peak}};
    const Frame frame = frameOf(render(scene));
    ThresholdDetector detector;
    QVERIFY(detector.setParameters(parameters({{"percentile", 99.0}})).isOk());
    DetectorInput input;
    input.frame = &frame;
    auto detections = detector.detect(input);
    QVERIFY(detections.isOk());
    QCOMPARE(detections->size(), std::size_t{1});
    const Detection& d = detections->front();
    const double error = std::hypot(d.centroid_px.x - x, d.centroid_px.y - y);
    QVERIFY2(error < 0.15, qPrintable(QString("centroid error %1 px").arg(error)));
    QVERIFY(d.bounding_box.contains(cv::Point(static_cast<int>(x), static_cast<int>(y))));
    QVERIFY(d.peak_intensity >= d.mean_intensity);
    QCOMPARE(d.detectors, std::vector<std::string>{"threshold"});
    QCOMPARE(d.full_scale, 255.0);
    QVERIFY(d.certainty > 0.0 && d.certainty <= 1.0);
  }

  void saturatedFractionAndCertainty() {
    SyntheticScene scene;
    scene.discs.push_back({{100.0, 100.0}, 8.0});
    const Frame frame = frameOf(render(scene));
    ThresholdDetector detector;
    DetectorInput input;
    input.frame = &frame;
    auto detections = detector.detect(input);
    QVERIFY(detections.isOk());
    QCOMPARE(detections->size(), std::size_t{1});
    QVERIFY(detections->front().saturated_fraction > 0.9);
    QCOMPARE(detections->front().certainty, 1.0);  // rule 1: bright and >= 10 px
    QVERIFY(std::abs(detections->front().centroid_px.x - 100.0) < 0.2);
  }

  // The peak-contrast rule: a light stands out from its surroundings by most of its height above
  // the water, in dark water or in daylight, and a saturated core still does beside its CCD bloom
  // streak; a bump on a lit surface (a reflection on it) stands out by a few percent.
  void peakContrastRefusesBumpsOnLitSurfaces_data() {
    QTest::addColumn<int>("water");
    QTest::addColumn<bool>("bump_on_surface");
    QTest::addColumn<bool>("bloom_column");
    QTest::addColumn<bool>("kept");
    QTest::newRow("light over dark water") << 10 << false << false << true;
    QTest::newRow("light in daylit water") << 120 << false << false << true;
    QTest::newRow("saturated core and its bloom streak") << 10 << false << true << true;
    QTest::newRow("bump on a lit surface") << 10 << true << false << false;
  }
  void peakContrastRefusesBumpsOnLitSurfaces() {
    QFETCH(int, water);
    QFETCH(bool, bump_on_surface);
    QFETCH(bool, bloom_column);
    QFETCH(bool, kept);
    cv::Mat image(480, 640, CV_8UC1, cv::Scalar(water));
    const cv::Point centre(320, 240);
    if (bump_on_surface) {
      cv::rectangle(image, cv::Rect(200, 150, 240, 180), cv::Scalar(230), cv::FILLED);  // refused as a surface
      cv::circle(image, centre, 3, cv::Scalar(238), cv::FILLED);
    } else {
      cv::circle(image, centre, 12, cv::Scalar(std::min(255, water + 90)), cv::FILLED);  // glow
      cv::GaussianBlur(image, image, cv::Size(0, 0), 2.0);
      if (bloom_column) {
        // Just short of full scale, as a contrast channel shows an LED's clipped disc and the
        // streak drained from it: the threshold blob is the core alone, the streak beside it.
        cv::circle(image, centre, 7, cv::Scalar(254), cv::FILLED);
        cv::rectangle(image, cv::Rect(centre.x - 1, centre.y - 40, 3, 81), cv::Scalar(254), cv::FILLED);
      }
      cv::circle(image, centre, 4, cv::Scalar(255), cv::FILLED);  // saturated core
    }
    const Frame frame = frameOf(image);
    DetectorInput input;
    input.frame = &frame;
    const auto nearCentre = [&](double min_peak_contrast) {
      ThresholdDetector detector;
      if (!detector.setParameters(parameters({{"min_peak_contrast", min_peak_contrast}})).isOk()) return -1;
      auto detections = detector.detect(input);
      if (!detections.isOk()) return -1;
      int count = 0;
      for (const Detection& d : detections.value()) count += std::hypot(d.centroid_px.x - centre.x, d.centroid_px.y - centre.y) < 3.0;
      return count;
    };
    QCOMPARE(nearCentre(-1.0), 1);  // the rule off: every one of them is found
    QCOMPARE(nearCentre(0.05), kept ? 1 : 0);
  }

  // The local-contrast rule: on a raised background (a daylit, mottled band near the surface) a
  // light is compact and keeps most of its height above the band, the band's highest bump has
  // its neighbours about as bright around it; on the water the rule leaves a blob to the
  // frame-level one.
  void localContrastRefusesBumpsOfABrightBackground_data() {
    QTest::addColumn<bool>("band");           // a bright band (115) over water at 40
    QTest::addColumn<double>("sigma_px");     // the feature's spread: an LED's blur, or a bump
    QTest::addColumn<double>("height");       // its peak above what it sits on
    QTest::addColumn<bool>("kept");
    QTest::newRow("faint light on the band") << true << 1.0 << 20.0 << true;
    QTest::newRow("bright light on the band") << true << 1.5 << 120.0 << true;
    QTest::newRow("the band's highest bump") << true << 3.5 << 10.0 << false;
    QTest::newRow("faint light over the water") << false << 1.0 << 20.0 << true;
    QTest::newRow("a wide glow over the water") << false << 4.0 << 30.0 << true;
  }
  void localContrastRefusesBumpsOfABrightBackground() {
    QFETCH(bool, band);
    QFETCH(double, sigma_px);
    QFETCH(double, height);
    QFETCH(bool, kept);
    cv::Point2d centre;
    const cv::Mat image = docksight::testing::mottledBandScene(band, sigma_px, height, centre);
    const Frame frame = frameOf(image);
    DetectorInput input;
    input.frame = &frame;
    const auto nearCentre = [&](double min_local_contrast) {
      ThresholdDetector detector;
      const auto set = detector.setParameters(
          parameters({{"min_local_contrast", min_local_contrast}, {"erode_px", std::int64_t{1}}, {"dilate_px", std::int64_t{1}}}));
      if (!set.isOk()) return -1;
      auto detections = detector.detect(input);
      if (!detections.isOk()) return -1;
      int count = 0;
      for (const Detection& d : detections.value()) count += std::hypot(d.centroid_px.x - centre.x, d.centroid_px.y - centre.y) < 3.0;
      return count;
    };
    QCOMPARE(nearCentre(-1.0), 1);  // the rule off: found
    QCOMPARE(nearCentre(0.6), kept ? 1 : 0);
  }

  void regionsOfInterest() {
    const SyntheticScene scene = fiveLeds();
    const Frame frame = frameOf(render(scene));
    ThresholdDetector detector;
    QVERIFY(detector.setParameters(parameters({{"full_scan_interval_frames", std::int64_t{3}}})).isOk());
    detector.setKeepBlobPixels(true);
    DetectorInput input;
    input.frame = &frame;
    input.regions_of_interest = {cv::Rect(85, 65, 30, 30), cv::Rect(285, 225, 30, 30)};

    // First frame: no threshold yet, so the whole frame is scanned.
    auto first = detector.detect(input);
    QVERIFY(first.isOk());
    QVERIFY(detector.lastScanWasFullFrame());
    const auto full_pixels = canonical(detector.lastBlobPixels());
    QCOMPARE(first->size(), scene.spots.size());

    // Then only the windows, finding the same pixels for the LEDs inside them.
    auto second = detector.detect(input);
    QVERIFY(second.isOk());
    QVERIFY(!detector.lastScanWasFullFrame());
    QCOMPARE(second->size(), std::size_t{2});
    for (const PixelSet& blob : canonical(detector.lastBlobPixels())) {
      QVERIFY(std::find(full_pixels.begin(), full_pixels.end(), blob) != full_pixels.end());
    }
    auto third = detector.detect(input);
    QVERIFY(third.isOk());
    QVERIFY(!detector.lastScanWasFullFrame());
    // Every third frame is a full scan again.
    auto fourth = detector.detect(input);
    QVERIFY(fourth.isOk());
    QVERIFY(detector.lastScanWasFullFrame());
    QCOMPARE(fourth->size(), scene.spots.size());

    // Windows partly or wholly outside the image are clipped, not an error.
    input.regions_of_interest = {cv::Rect(-50, -50, 20, 20), cv::Rect(630, 470, 100, 100)};
    auto outside = detector.detect(input);
    QVERIFY(outside.isOk());
  }

  void ignoreMaskHidesAnLed() {
    const SyntheticScene scene = fiveLeds();
    const Frame frame = frameOf(render(scene));
    cv::Mat mask = cv::Mat::zeros(frame.image.size(), CV_8UC1);
    cv::circle(mask, {300, 240}, 15, cv::Scalar(255), cv::FILLED);
    ThresholdDetector detector;
    DetectorInput input;
    input.frame = &frame;
    input.ignore_mask = mask;
    auto detections = detector.detect(input);
    QVERIFY(detections.isOk());
    QCOMPARE(detections->size(), scene.spots.size() - 1);
    for (const Detection& d : detections.value()) QVERIFY(std::hypot(d.centroid_px.x - 300.5, d.centroid_px.y - 240.25) > 15.0);
  }

  void colourFrames_data() {
    QTest::addColumn<QString>("channel");
    QTest::addColumn<int>("depth");
    QTest::addColumn<int>("expected");
    // A blue LED (B 250) and a red one (R 250) on a dark background, 8-bit and 12-bit in 16.
    for (int depth : {CV_8U, CV_16U}) {
      const char* bits = depth == CV_8U ? "8-bit" : "16-bit";
      QTest::addRow("%s luminance", bits) << "luminance" << depth << 2;
      QTest::addRow("%s blue", bits) << "blue" << depth << 1;
      QTest::addRow("%s red", bits) << "red" << depth << 1;
      QTest::addRow("%s green", bits) << "green" << depth << 0;
      QTest::addRow("%s brightest", bits) << "brightest" << depth << 2;
    }
  }
  void colourFrames() {
    QFETCH(QString, channel);
    QFETCH(int, depth);
    QFETCH(int, expected);
    const double scale = depth == CV_16U ? 16.0 : 1.0;
    SyntheticScene blue_scene, red_scene;
    blue_scene.noise_sigma = red_scene.noise_sigma = 0.0;
    blue_scene.background = red_scene.background = 5.0 * scale;
    blue_scene.full_scale = red_scene.full_scale = depth == CV_16U ? 4095.0 : 255.0;
    blue_scene.spots = {{{80.0, 60.0}, 2.0, 245.0 * scale}};
    red_scene.spots = {{{200.0, 150.0}, 2.0, 245.0 * scale}};
    const cv::Mat dark(blue_scene.size, CV_MAKETYPE(depth, 1), cv::Scalar(5.0 * scale));
    cv::Mat bgr;
    cv::merge(std::vector<cv::Mat>{render(blue_scene, depth), dark, render(red_scene, depth)}, bgr);
    const Frame frame = frameOf(bgr, depth == CV_16U ? 12 : 8);
    ThresholdDetector detector;
    QVERIFY(detector.setParameters(parameters({{"channel", channel.toStdString()}, {"percentile", 99.0},
                                               {"min_level_fraction", 0.1}})).isOk());
    DetectorInput input;
    input.frame = &frame;
    auto detections = detector.detect(input);
    QVERIFY2(detections.isOk(), detections.error().c_str());
    QCOMPARE(static_cast<int>(detections->size()), expected);
  }

  void liveParameterChange() {
    const Frame frame = frameOf(render(fiveLeds()));
    ThresholdDetector detector;
    DetectorInput input;
    input.frame = &frame;
    auto before = detector.detect(input);
    QVERIFY(before.isOk());
    QVERIFY(detector.setParameters(parameters({{"min_area_px", std::int64_t{40}}})).isOk());
    auto after = detector.detect(input);
    QVERIFY(after.isOk());
    QVERIFY(after->size() < before->size());
    for (const Detection& d : after.value()) QVERIFY(d.area_px >= 40.0);
  }

  void badParametersAreRefused() {
    ThresholdDetector detector;
    const double before = detector.parameters().percentile;
    auto status = detector.setParameters(parameters({{"percentile", 120.0}}));
    QVERIFY(!status.isOk());
    QVERIFY(!status.message().empty());
    QCOMPARE(detector.parameters().percentile, before);
    QVERIFY(!detector.setParameters(parameters({{"no_such_parameter", 1.0}})).isOk());
    QVERIFY(!detector.setParameters(parameters({{"channel", std::string("purple")}})).isOk());
  }

  void badFrames_data() {
    QTest::addColumn<int>("kind");
    QTest::addColumn<bool>("is_error");
    for (const BadFrameCase& c : badFrameCases()) QTest::newRow(c.name) << static_cast<int>(c.kind) << c.is_error;
  }
  void badFrames() {
    QFETCH(int, kind);
    QFETCH(bool, is_error);
    Frame frame;
    DetectorInput input;
    makeBadFrame(static_cast<BadFrame>(kind), frame, input);
    ThresholdDetector detector;
    auto detections = detector.detect(input);
    QCOMPARE(!detections.isOk(), is_error);
    if (is_error) {
      QVERIFY(!detections.error().empty());
    } else {
      QVERIFY(detections->empty());
    }
  }
};

QTEST_GUILESS_MAIN(TestThresholdDetector)
#include "tst_threshold_detector.moc"
