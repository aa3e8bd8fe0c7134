// The gradient detector on synthetic frames: its fused gradient image and its blobs equal the
// plain OpenCV chain; the report's observations (dim LEDs, bright veil, rims of large blobs);
// ROI mode; bad frames.
#include <QtTest>

#include "bad_frames.hpp"
#include "benchmark_scene.hpp"
#include "docksight/detection/fusion.hpp"
#include "gradient_detector.hpp"
#include "reference_chain.hpp"
#include "synthetic_scene.hpp"
#include "threshold_detector.hpp"

using namespace docksight::core;
using namespace docksight::testing;
using docksight::plugins::gradient::GradientDetector;
using docksight::plugins::gradient::GradientImage;
using docksight::plugins::gradient::GradientParameters;
using docksight::plugins::gradient::gradientParameterBinder;
using docksight::plugins::threshold::ThresholdDetector;

namespace {

SyntheticScene fiveLeds() {
  SyntheticScene scene;
  scene.size = {640, 480};
  scene.spots = {{{100.3, 80.6}, 1.8, 230.0}, {{300.5, 240.25}, 2.5, 250.0}, {{500.8, 120.1}, 1.2, 180.0},
                 {{420.0, 400.7}, 3.0, 120.0}, {{60.2, 420.9}, 1.5, 90.0}};
  return scene;
}

// Uniform noise over the depth's whole range, or the five-LED scene (12-bit levels in 16 bits).
cv::Mat testImage(int width, int height, bool random, int depth, int seed) {
  if (random) {
    cv::Mat image(height, width, CV_MAKETYPE(depth, 1));
    cv::RNG rng(static_cast<std::uint64_t>(seed));
    rng.fill(image, cv::RNG::UNIFORM, 0, depth == CV_16U ? 65536 : 256);
    return image;
  }
  SyntheticScene scene = fiveLeds();
  scene.size = {width, height};
  if (depth == CV_16U) {
    scene.full_scale = 4095.0;
    for (Spot& spot : scene.spots) spot.peak *= 16.0;
    scene.background *= 16.0;
    scene.noise_sigma *= 16.0;
  }
  return render(scene, depth);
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

Result<std::vector<Detection>> run(LedDetector& detector, const Frame& frame) {
  DetectorInput input;
  input.frame = &frame;
  return detector.detect(input);
}

}  // namespace

class TestGradientDetector final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  // metadata.json is the one declaration: every parameter is bound to a member and starts at
  // its declared default; a kernel without a centre is refused beyond the schema's range.
  void defaultsComeFromTheSchema() {
    const auto& binder = gradientParameterBinder();
    QVERIFY2(binder.status().isOk(), binder.status().message().c_str());
    GradientDetector detector;
    const ParameterSet values = binder.valuesOf(detector.parameters());
    for (const auto& spec : binder.schema())
      QVERIFY2(values.values().at(spec.name) == spec.default_value, spec.name.c_str());
    ParameterSet even;
    even.set("sobel_kernel_px", std::int64_t{4});
    const Status refused = detector.setParameters(even);
    QVERIFY(!refused.isOk());
    QVERIFY(refused.message().find("sobel_kernel_px") != std::string::npos);
    QCOMPARE(detector.parameters().sobel_kernel_px, 5);
  }

  void fusedGradientEqualsOpenCv_data() {
    QTest::addColumn<int>("width");
    QTest::addColumn<int>("height");
    QTest::addColumn<QRect>("rect");
    QTest::addColumn<double>("scale");
    QTest::addColumn<bool>("random");
    QTest::addColumn<int>("depth");
    // 16-bit frames: the detector's scale for a 12-bit and for a full 16-bit range, and a scale
    // too large for the fused pass's rounding (handed to OpenCV).
    for (int depth : {CV_16U}) {
      for (double scale : {0.125 * 255.0 / 4095.0, 0.3 * 255.0 / 65535.0, 10.0 * 255.0 / 65535.0, 2.0}) {
        for (bool random : {false, true}) {
          const char* content = random ? "random" : "scene";
          QTest::addRow("16-bit 640x480 full s%g %s", scale, content) << 640 << 480 << QRect(0, 0, 640, 480) << scale << random << depth;
          QTest::addRow("16-bit 640x480 corner s%g %s", scale, content) << 640 << 480 << QRect(600, 450, 40, 30) << scale << random << depth;
          QTest::addRow("16-bit 37x23 full s%g %s", scale, content) << 37 << 23 << QRect(0, 0, 37, 23) << scale << random << depth;
        }
      }
    }
    for (double scale : {1.0 / 48.0, 1.0, 0.3, 7.5}) {
      for (bool random : {false, true}) {
        const char* content = random ? "random" : "scene";
        QTest::addRow("640x480 full s%g %s", scale, content) << 640 << 480 << QRect(0, 0, 640, 480) << scale << random << int{CV_8U};
        QTest::addRow("640x480 inner s%g %s", scale, content) << 640 << 480 << QRect(93, 61, 117, 45) << scale << random << int{CV_8U};
        QTest::addRow("640x480 corner s%g %s", scale, content) << 640 << 480 << QRect(600, 450, 40, 30) << scale << random << int{CV_8U};
        QTest::addRow("640x480 left edge s%g %s", scale, content) << 640 << 480 << QRect(0, 100, 3, 50) << scale << random << int{CV_8U};
        QTest::addRow("37x23 full s%g %s", scale, content) << 37 << 23 << QRect(0, 0, 37, 23) << scale << random << int{CV_8U};
        QTest::addRow("5x5 full s%g %s", scale, content) << 5 << 5 << QRect(0, 0, 5, 5) << scale << random << int{CV_8U};
      }
    }
  }
  void fusedGradientEqualsOpenCv() {
    QFETCH(int, width);
    QFETCH(int, height);
    QFETCH(QRect, rect);
    QFETCH(double, scale);
    QFETCH(bool, random);
    QFETCH(int, depth);
    const cv::Mat image = testImage(width, height, random, depth, 11);
    const cv::Rect r(rect.x(), rect.y(), rect.width(), rect.height());
    cv::Mat fused(image.size(), CV_8UC1, cv::Scalar(0));
    GradientImage gradient;
    gradient.compute(image, r, 5, scale, fused);
    const cv::Mat reference = referenceGradient(image, 5, scale, 1);
    QCOMPARE(cv::countNonZero(fused(r) != reference(r)), 0);
  }

  // The fused gradient + box blur against Sobel, convertScaleAbs, add and cv::blur: every blur
  // width, windows touching each border, images barely larger than the blur's reach, and the
  // widths the fused pass hands to OpenCV (even blur, image smaller than the reach).
  void fusedBlurEqualsOpenCv_data() {
    QTest::addColumn<int>("width");
    QTest::addColumn<int>("height");
    QTest::addColumn<QRect>("rect");
    QTest::addColumn<int>("blur");
    QTest::addColumn<double>("scale");
    QTest::addColumn<bool>("random");
    QTest::addColumn<int>("depth");
    for (int blur : {3, 15}) {
      for (bool random : {false, true}) {
        const char* content = random ? "random" : "scene";
        const double scale = (random ? 0.3 : 0.125) * 255.0 / 4095.0;
        QTest::addRow("16-bit 640x480 full b%d %s", blur, content) << 640 << 480 << QRect(0, 0, 640, 480) << blur << scale << random << int{CV_16U};
        QTest::addRow("16-bit 640x480 top-left b%d %s", blur, content) << 640 << 480 << QRect(0, 0, 31, 17) << blur << scale << random << int{CV_16U};
        QTest::addRow("16-bit 37x23 full b%d %s", blur, content) << 37 << 23 << QRect(0, 0, 37, 23) << blur << scale << random << int{CV_16U};
      }
    }
    for (int blur : {3, 5, 7, 15, 2, 4}) {
      for (bool random : {false, true}) {
        const char* content = random ? "random" : "scene";
        const double scale = random ? 0.3 : 0.125;
        QTest::addRow("640x480 full b%d %s", blur, content) << 640 << 480 << QRect(0, 0, 640, 480) << blur << scale << random << int{CV_8U};
        QTest::addRow("640x480 inner b%d %s", blur, content) << 640 << 480 << QRect(93, 61, 117, 45) << blur << scale << random << int{CV_8U};
        QTest::addRow("640x480 top-left b%d %s", blur, content) << 640 << 480 << QRect(0, 0, 31, 17) << blur << scale << random << int{CV_8U};
        QTest::addRow("640x480 bottom-right b%d %s", blur, content) << 640 << 480 << QRect(611, 470, 29, 10) << blur << scale << random << int{CV_8U};
        QTest::addRow("640x480 one column b%d %s", blur, content) << 640 << 480 << QRect(639, 100, 1, 50) << blur << scale << random << int{CV_8U};
        QTest::addRow("37x23 full b%d %s", blur, content) << 37 << 23 << QRect(0, 0, 37, 23) << blur << scale << random << int{CV_8U};
        QTest::addRow("9x16 full b%d %s", blur, content) << 9 << 16 << QRect(0, 0, 9, 16) << blur << scale << random << int{CV_8U};
        QTest::addRow("5x5 full b%d %s", blur, content) << 5 << 5 << QRect(0, 0, 5, 5) << blur << scale << random << int{CV_8U};
      }
    }
  }
  void fusedBlurEqualsOpenCv() {
    QFETCH(int, width);
    QFETCH(int, height);
    QFETCH(QRect, rect);
    QFETCH(int, blur);
    QFETCH(double, scale);
    QFETCH(bool, random);
    QFETCH(int, depth);
    const cv::Mat image = testImage(width, height, random, depth, 23);
    const cv::Rect r(rect.x(), rect.y(), rect.width(), rect.height());
    cv::Mat fused(image.size(), CV_8UC1, cv::Scalar(0));
    GradientImage gradient;
    gradient.computeBlurred(image, r, 5, scale, blur, fused);
    const cv::Mat reference = referenceGradient(image, 5, scale, blur);
    QCOMPARE(cv::countNonZero(fused(r) != reference(r)), 0);
    // Nothing outside the rectangle is written.
    cv::Mat outside = fused.clone();
    outside(r).setTo(0);
    QCOMPARE(cv::countNonZero(outside), 0);
  }

  void sameBlobsAsTheOpenCvChain_data() {
    QTest::addColumn<int>("scene_kind");  // 0 five LEDs, 1 veil, 2 saturated disc, 3 dense noise
    QTest::addColumn<double>("percentile");
    QTest::addColumn<int>("kernel");
    QTest::addColumn<int>("blur");
    QTest::addColumn<int>("erode");
    QTest::addColumn<int>("dilate");
    QTest::addColumn<bool>("masked");
    QTest::addColumn<int>("depth");
    for (int kind = 0; kind < 4; ++kind) {
      QTest::addRow("scene %d default", kind) << kind << 99.0 << 5 << 3 << 3 << 3 << false << CV_8U;
      QTest::addRow("scene %d p99.9", kind) << kind << 99.9 << 5 << 3 << 3 << 3 << false << CV_8U;
      QTest::addRow("scene %d blur 5 erode 5", kind) << kind << 99.0 << 5 << 5 << 5 << 3 << false << CV_8U;
      QTest::addRow("scene %d no blur no morphology", kind) << kind << 99.0 << 5 << 1 << 1 << 1 << false << CV_8U;
      QTest::addRow("scene %d kernel 3", kind) << kind << 99.0 << 3 << 3 << 3 << 3 << false << CV_8U;
      QTest::addRow("scene %d kernel 7", kind) << kind << 99.0 << 7 << 3 << 3 << 3 << false << CV_8U;
      QTest::addRow("scene %d masked", kind) << kind << 99.0 << 5 << 3 << 3 << 3 << true << CV_8U;
      QTest::addRow("scene %d 16-bit", kind) << kind << 99.0 << 5 << 3 << 3 << 3 << false << CV_16U;
    }
  }
  void sameBlobsAsTheOpenCvChain() {
    QFETCH(int, scene_kind);
    QFETCH(double, percentile);
    QFETCH(int, kernel);
    QFETCH(int, blur);
    QFETCH(int, erode);
    QFETCH(int, dilate);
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
      cv::circle(mask, {300, 240}, 6, cv::Scalar(255), cv::FILLED);
      mask(cv::Rect(0, 0, 640, 40)).setTo(255);
    }
    GradientDetector detector;
    QVERIFY(detector.setParameters(parameters({{"percentile", percentile},
                                               {"sobel_kernel_px", std::int64_t{kernel}},
                                               {"blur_px", std::int64_t{blur}},
                                               {"erode_px", std::int64_t{erode}},
                                               {"dilate_px", std::int64_t{dilate}}})).isOk());
    detector.setKeepBlobPixels(true);
    const Frame frame = frameOf(image, depth == CV_16U ? 12 : 8);
    DetectorInput input;
    input.frame = &frame;
    input.ignore_mask = mask;
    auto detections = detector.detect(input);
    QVERIFY2(detections.isOk(), detections.error().c_str());

    const double scale = detector.parameters().gradient_scale * 255.0 / scene.full_scale;
    const cv::Mat blurred = referenceGradient(image, kernel, scale, blur);
    const int floor_level = static_cast<int>(std::ceil(detector.parameters().min_gradient_fraction * 255.0));
    const int threshold = std::min(std::max(referencePercentile(blurred, mask, percentile), floor_level), 254);
    QCOMPARE(*detector.lastFullScanThreshold(), threshold);
    const long long max_area = static_cast<long long>(0.25 * static_cast<double>(image.total()));
    const auto reference = referenceBlobs(blurred, threshold, mask, {erode, dilate, 1, max_area});
    const auto ours = canonical(detector.lastBlobPixels());
    QCOMPARE(ours.size(), reference.size());
    QVERIFY(ours == reference);
  }

  // The frames bench_detectors times (benchmark_scene.hpp): both detectors, full frame and the
  // five windows, find exactly the OpenCV chain's blobs there.
  void sameBlobsOnTheBenchmarkFrames_data() {
    QTest::addColumn<int>("width");
    QTest::addColumn<bool>("windows");
    for (int width : {1392, 696}) {
      QTest::addRow("%d full frame", width) << width << false;
      QTest::addRow("%d five windows", width) << width << true;
    }
  }
  void sameBlobsOnTheBenchmarkFrames() {
    QFETCH(int, width);
    QFETCH(bool, windows);
    const cv::Mat image = render(benchmarkScene(width));
    const Frame frame = frameOf(image);
    ThresholdDetector threshold;
    GradientDetector gradient;
    threshold.setKeepBlobPixels(true);
    gradient.setKeepBlobPixels(true);
    DetectorInput input;
    input.frame = &frame;
    QVERIFY(run(threshold, frame).isOk());
    QVERIFY(run(gradient, frame).isOk());
    if (windows) {
      // Window scans reuse the full scan's thresholds, as in tracking.
      input.regions_of_interest = benchmarkWindows(width);
      QVERIFY(threshold.detect(input).isOk());
      QVERIFY(gradient.detect(input).isOk());
      QVERIFY(!threshold.lastScanWasFullFrame());
      QVERIFY(!gradient.lastScanWasFullFrame());
    }
    const long long max_area = static_cast<long long>(0.25 * static_cast<double>(image.total()));

    const int level = std::min(referencePercentile(image, cv::Mat(), threshold.parameters().percentile), 254);
    QCOMPARE(*threshold.lastFullScanThreshold(), level);
    const auto threshold_reference = referenceBlobs(image, level, cv::Mat(), {3, 3, 1, max_area});
    QCOMPARE(threshold_reference.size(), std::size_t{5});
    QVERIFY(canonical(threshold.lastBlobPixels()) == threshold_reference);

    const GradientParameters& p = gradient.parameters();
    const cv::Mat blurred = referenceGradient(image, p.sobel_kernel_px, p.gradient_scale, p.blur_px);
    const int floor_level = static_cast<int>(std::ceil(p.min_gradient_fraction * 255.0));
    const int gradient_level = std::min(std::max(referencePercentile(blurred, cv::Mat(), p.percentile), floor_level), 254);
    QCOMPARE(*gradient.lastFullScanThreshold(), gradient_level);
    const auto gradient_reference = referenceBlobs(blurred, gradient_level, cv::Mat(), {p.erode_px, p.dilate_px, 1, max_area});
    QCOMPARE(gradient_reference.size(), std::size_t{5});
    QVERIFY(canonical(gradient.lastBlobPixels()) == gradient_reference);
  }

  void findsDimSmallLedsTheThresholdDetectorMisses() {
    // Far range: LEDs a few pixels wide and barely above the water's glow.
    SyntheticScene scene;
    scene.size = {640, 480};
    scene.background = 20.0;
    scene.noise_sigma = 1.0;
    scene.spots = {{{150.4, 200.2}, 0.7, 30.0}, {{400.7, 300.5}, 0.8, 25.0}};
    const Frame frame = frameOf(render(scene));
    GradientDetector gradient;
    ThresholdDetector threshold;
    auto by_gradient = run(gradient, frame);
    auto by_threshold = run(threshold, frame);
    QVERIFY(by_gradient.isOk() && by_threshold.isOk());
    for (const Spot& spot : scene.spots) {
      const auto near = [&](const Detection& d) { return cv::norm(d.centroid_px - spot.centre_px) < 2.0; };
      QVERIFY(std::any_of(by_gradient->begin(), by_gradient->end(), near));
      QVERIFY(std::none_of(by_threshold->begin(), by_threshold->end(), near));
    }
  }

  // The local-contrast rule on the gradient's blobs: a faint compact light on the daylit,
  // mottled band is kept, and so is one on the water, where the rule leaves a blob to the
  // frame-level one.
  void localContrastKeepsCompactLights_data() {
    QTest::addColumn<bool>("band");
    QTest::newRow("faint light on the band") << true;
    QTest::newRow("faint light over the water") << false;
  }
  void localContrastKeepsCompactLights() {
    QFETCH(bool, band);
    cv::Point2d centre;
    const Frame frame = frameOf(mottledBandScene(band, 1.0, 25.0, centre));
    for (double rule : {-1.0, 0.6}) {
      GradientDetector gradient;
      QVERIFY(gradient.setParameters(parameters({{"min_local_contrast", rule}})).isOk());
      const auto detections = run(gradient, frame);
      QVERIFY(detections.isOk());
      QVERIFY2(std::any_of(detections->begin(), detections->end(),
                           [&](const Detection& d) { return cv::norm(d.centroid_px - centre) < 2.0; }),
               qPrintable(QString("rule %1").arg(rule)));
    }
  }

  void rejectsABrightAmbientVeil() {
    SyntheticScene scene = fiveLeds();
    scene.veil_peak = 200.0;  // sunlight through the surface: bright but smooth
    scene.veil_centre_px = {320.0, -40.0};
    scene.veil_sigma_px = 120.0;
    scene.spots.resize(2);
    scene.spots[0].centre_px = {100.3, 300.6};
    const Frame frame = frameOf(render(scene));
    GradientDetector gradient;
    ThresholdDetector threshold;
    auto by_gradient = run(gradient, frame);
    auto by_threshold = run(threshold, frame);
    QVERIFY(by_gradient.isOk() && by_threshold.isOk());
    const auto on_veil = [&](const Detection& d) { return d.centroid_px.y < 100.0 && std::abs(d.centroid_px.x - 320.0) < 120.0; };
    // The threshold detector takes the veil's brightest part for a light, with full certainty.
    QVERIFY(std::any_of(by_threshold->begin(), by_threshold->end(),
                        [&](const Detection& d) { return on_veil(d) && d.certainty == 1.0; }));
    // The gradient detector finds the LEDs, and whatever it finds on the smooth veil is less
    // certain than every LED.
    double weakest_led = 1.0;
    for (const Spot& spot : scene.spots) {
      const auto led = std::find_if(by_gradient->begin(), by_gradient->end(),
                                    [&](const Detection& d) { return cv::norm(d.centroid_px - spot.centre_px) < 1.0; });
      QVERIFY(led != by_gradient->end());
      weakest_led = std::min(weakest_led, led->certainty);
    }
    for (const Detection& d : by_gradient.value()) {
      if (on_veil(d)) QVERIFY2(d.certainty < 0.5 * weakest_led, qPrintable(QString("veil certainty %1, weakest LED %2").arg(d.certainty).arg(weakest_led)));
    }
  }

  void hitsTheRimOfALargeBlobAndFusionMerges() {
    SyntheticScene scene;
    scene.size = {640, 480};
    const cv::Point2d centre(320.0, 240.0);
    scene.discs.push_back({centre, 20.0});  // a near LED's saturated blob
    const Frame frame = frameOf(render(scene));
    GradientDetector gradient;
    ThresholdDetector threshold;
    gradient.setKeepBlobPixels(true);
    auto by_gradient = run(gradient, frame);
    auto by_threshold = run(threshold, frame);
    QVERIFY(by_gradient.isOk() && by_threshold.isOk());
    QCOMPARE(by_threshold->size(), std::size_t{1});
    QVERIFY(cv::norm(by_threshold->front().centroid_px - centre) < 0.2);
    QCOMPARE(by_threshold->front().certainty, 1.0);
    QVERIFY(!by_gradient->empty());
    // Every gradient blob lies on the rim: none covers the blob's middle.
    for (const auto& pixels : gradient.lastBlobPixels()) {
      for (const cv::Point& p : pixels) QVERIFY(cv::norm(cv::Point2d(p) - centre) > 10.0);
    }
    std::vector<Detection> candidates = by_threshold.value();
    candidates.insert(candidates.end(), by_gradient->begin(), by_gradient->end());
    FusionParameters fusion;
    fusion.separation_px = 25.0;  // the blob's radius: rim and centre are one LED
    const auto fused = fuseDetections(candidates, fusion);
    QVERIFY(!fused.empty());
    // The LED is the most certain fused detection, found by both, at the threshold's centre.
    QCOMPARE(fused[0].detectors, (std::vector<std::string>{"threshold", "gradient"}));
    QVERIFY(cv::norm(fused[0].centroid_px - centre) < 0.2);
    // Anything else is the gradient percentile reaching into sensor noise: far away and weak.
    for (std::size_t i = 1; i < fused.size(); ++i) {
      QVERIFY(cv::norm(fused[i].centroid_px - centre) > fusion.separation_px);
      QVERIFY(fused[i].certainty < 0.25);
    }
  }

  void regionsOfInterest() {
    const SyntheticScene scene = fiveLeds();
    const Frame frame = frameOf(render(scene));
    GradientDetector detector;
    detector.setKeepBlobPixels(true);
    DetectorInput input;
    input.frame = &frame;
    input.regions_of_interest = {cv::Rect(80, 60, 40, 40), cv::Rect(280, 220, 40, 40), cv::Rect(0, 0, 12, 12)};
    auto first = detector.detect(input);
    QVERIFY(first.isOk());
    QVERIFY(detector.lastScanWasFullFrame());
    const auto full_pixels = canonical(detector.lastBlobPixels());
    auto second = detector.detect(input);
    QVERIFY(second.isOk());
    QVERIFY(!detector.lastScanWasFullFrame());
    QCOMPARE(second->size(), std::size_t{2});
    for (const PixelSet& blob : canonical(detector.lastBlobPixels())) {
      QVERIFY(std::find(full_pixels.begin(), full_pixels.end(), blob) != full_pixels.end());
    }
  }

  void badParametersAreRefused() {
    GradientDetector detector;
    QVERIFY(!detector.setParameters(parameters({{"sobel_kernel_px", std::int64_t{4}}})).isOk());
    QVERIFY(!detector.setParameters(parameters({{"sobel_kernel_px", std::int64_t{9}}})).isOk());
    QVERIFY(!detector.setParameters(parameters({{"weight", -1.0}})).isOk());
    QCOMPARE(detector.parameters().sobel_kernel_px, 5);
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
    GradientDetector detector;
    auto detections = detector.detect(input);
    QCOMPARE(!detections.isOk(), is_error);
    if (is_error) {
      QVERIFY(!detections.error().empty());
    } else if (static_cast<BadFrame>(kind) != BadFrame::TinyPattern) {
      // Every edge of the 3 x 2 pattern is a gradient: it may give candidates, nothing else may.
      QVERIFY(detections->empty());
    }
  }
};

QTEST_GUILESS_MAIN(TestGradientDetector)
#include "tst_gradient_detector.moc"
