// Bloom fragments: a saturated LED's charge runs along its column on a CCD, and erosion cuts
// the streak into blobs. A saturated blob joined to a larger saturated one by an unbroken
// saturated run of its column is dropped; a saturated LED in line but apart (dark between),
// an unsaturated blob on the streak and a saturated blob beside it are kept. Mono and colour
// frames of 8 and 16 bits.
#include <QtTest>

#include <opencv2/imgproc.hpp>

#include "docksight/detection/bloom_fragments.hpp"

using namespace docksight::core;

namespace {

Detection detectionAt(cv::Point2d centre, double area_px, double saturated_fraction, int half_width_px) {
  Detection d;
  d.centroid_px = centre;
  d.area_px = area_px;
  d.saturated_fraction = saturated_fraction;
  d.certainty = 1.0;
  d.bounding_box = cv::Rect(static_cast<int>(centre.x) - half_width_px, static_cast<int>(centre.y) - half_width_px,
                            2 * half_width_px + 1, 2 * half_width_px + 1);
  return d;
}

}  // namespace

class TestBloomFragments final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void dropsOnlyWhatTheStreakJoins_data() {
    QTest::addColumn<int>("type");
    QTest::addColumn<double>("full_scale");
    QTest::newRow("mono 8 bit") << CV_8UC1 << 255.0;
    QTest::newRow("mono 12 bit in 16") << CV_16UC1 << 4095.0;
    QTest::newRow("colour 8 bit, blue LED") << CV_8UC3 << 255.0;
    QTest::newRow("colour 16 bit, blue LED") << CV_16UC3 << 65535.0;
  }
  void dropsOnlyWhatTheStreakJoins() {
    QFETCH(int, type);
    QFETCH(double, full_scale);
    const int channels = CV_MAT_CN(type);
    cv::Mat image(520, 696, type, cv::Scalar::all(0.05 * full_scale));
    // A blue LED saturates only its blue channel.
    const cv::Scalar saturated = channels == 3 ? cv::Scalar(full_scale, 0.2 * full_scale, 0.1 * full_scale)
                                               : cv::Scalar::all(full_scale);
    cv::circle(image, {300, 250}, 8, saturated, cv::FILLED);                    // the LED's core
    cv::rectangle(image, cv::Rect(299, 100, 3, 301), saturated, cv::FILLED);     // its bloom, y 100-400
    cv::circle(image, {300, 60}, 3, saturated, cv::FILLED);                      // an LED above, apart
    cv::circle(image, {360, 250}, 3, saturated, cv::FILLED);                     // an LED beside
    std::vector<Detection> detections{
        detectionAt({300.0, 250.0}, 200.0, 1.0, 8),   // 0: the core
        detectionAt({300.0, 150.0}, 20.0, 1.0, 2),    // 1: a fragment above
        detectionAt({300.4, 380.0}, 15.0, 1.0, 2),    // 2: a fragment below
        detectionAt({300.0, 60.0}, 28.0, 1.0, 3),     // 3: the LED above, dark pixels between
        detectionAt({360.0, 250.0}, 28.0, 1.0, 3),    // 4: the LED beside
        detectionAt({300.0, 200.0}, 12.0, 0.0, 2),    // 5: unsaturated (a gradient hit on the streak)
    };
    QCOMPARE(dropBloomFragments(detections, image, full_scale), std::size_t{2});
    QCOMPARE(detections.size(), std::size_t{4});
    const std::vector<cv::Point2d> kept{{300.0, 250.0}, {300.0, 60.0}, {360.0, 250.0}, {300.0, 200.0}};
    for (std::size_t i = 0; i < kept.size(); ++i) QCOMPARE(detections[i].centroid_px, kept[i]);  // order kept
  }

  // A gap of one pixel below saturation breaks the run: the blob beyond it is an LED of its own.
  void aBrokenRunKeepsTheBlob() {
    cv::Mat image(200, 200, CV_8UC1, cv::Scalar(10));
    cv::circle(image, {100, 100}, 6, cv::Scalar(255), cv::FILLED);
    cv::rectangle(image, cv::Rect(99, 40, 3, 121), cv::Scalar(255), cv::FILLED);
    cv::rectangle(image, cv::Rect(98, 70, 5, 1), cv::Scalar(200), cv::FILLED);  // below 0.9 of full scale
    std::vector<Detection> detections{detectionAt({100.0, 100.0}, 120.0, 1.0, 6),
                                      detectionAt({100.0, 50.0}, 10.0, 1.0, 2),
                                      detectionAt({100.0, 150.0}, 10.0, 1.0, 2)};
    QCOMPARE(dropBloomFragments(detections, image, 255.0), std::size_t{1});
    QCOMPARE(detections.size(), std::size_t{2});
    QCOMPARE(detections[1].centroid_px, cv::Point2d(100.0, 50.0));
  }

  // Two LEDs in one column with a lit surface between them, saturated across and wider than
  // either core: no streak, both kept.
  void aSaturatedSurfaceIsNoStreak() {
    cv::Mat image(300, 300, CV_8UC1, cv::Scalar(10));
    cv::rectangle(image, cv::Rect(100, 80, 100, 140), cv::Scalar(255), cv::FILLED);  // the lit interior
    cv::circle(image, {150, 60}, 8, cv::Scalar(255), cv::FILLED);
    cv::circle(image, {150, 240}, 5, cv::Scalar(255), cv::FILLED);
    std::vector<Detection> detections{detectionAt({150.0, 60.0}, 200.0, 1.0, 8),
                                      detectionAt({150.0, 240.0}, 80.0, 1.0, 5)};
    QCOMPARE(dropBloomFragments(detections, image, 255.0), std::size_t{0});
    QCOMPARE(detections.size(), std::size_t{2});
  }

  // Nothing to do, or nothing it can judge: no change.
  void leavesWhatItCannotJudge() {
    std::vector<Detection> one{detectionAt({10.0, 10.0}, 20.0, 1.0, 2)};
    QCOMPARE(dropBloomFragments(one, cv::Mat(50, 50, CV_8UC1, cv::Scalar(255)), 255.0), std::size_t{0});
    std::vector<Detection> two{detectionAt({10.0, 10.0}, 20.0, 1.0, 2), detectionAt({10.0, 30.0}, 10.0, 1.0, 2)};
    QCOMPARE(dropBloomFragments(two, cv::Mat(), 255.0), std::size_t{0});
    QCOMPARE(dropBloomFragments(two, cv::Mat(50, 50, CV_32FC1, cv::Scalar(1.0)), 1.0), std::size_t{0});
    two.push_back(detectionAt({std::nan(""), 5.0}, 10.0, 1.0, 2));
    two.push_back(detectionAt({500.0, 5.0}, 10.0, 1.0, 2));  // outside the image
    // Saturated everywhere: no streak to follow.
    QCOMPARE(dropBloomFragments(two, cv::Mat(50, 50, CV_8UC1, cv::Scalar(255)), 255.0), std::size_t{0});
    QCOMPARE(two.size(), std::size_t{4});
  }
};

QTEST_GUILESS_MAIN(TestBloomFragments)
#include "tst_bloom_fragments.moc"
