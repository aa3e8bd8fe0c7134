// FrameImage: frames to display images with the operator's levels.
#include <QtTest>

#include <opencv2/core.hpp>

#include "docksight/ui/video/frame_image.hpp"

using docksight::ui::DisplayLevels;
using docksight::ui::FrameImage;

class TestFrameImage : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void monoLevels_data() {
    QTest::addColumn<int>("type");
    QTest::addColumn<double>("black");
    QTest::addColumn<double>("white");
    QTest::addColumn<int>("value");
    QTest::addColumn<int>("expected_grey");
    QTest::newRow("8-bit full range, mid") << CV_8UC1 << 0.0 << 255.0 << 128 << 128;
    QTest::newRow("8-bit at black") << CV_8UC1 << 50.0 << 150.0 << 50 << 0;
    QTest::newRow("8-bit below black clips") << CV_8UC1 << 50.0 << 150.0 << 10 << 0;
    QTest::newRow("8-bit halfway") << CV_8UC1 << 50.0 << 150.0 << 100 << 128;
    QTest::newRow("8-bit above white clips") << CV_8UC1 << 50.0 << 150.0 << 200 << 255;
    QTest::newRow("12-bit in 16, full range") << CV_16UC1 << 0.0 << 4095.0 << 4095 << 255;
    QTest::newRow("12-bit in 16, quarter") << CV_16UC1 << 0.0 << 4095.0 << 1024 << 64;
    QTest::newRow("16-bit stretched") << CV_16UC1 << 1000.0 << 2000.0 << 1500 << 128;
  }
  void monoLevels() {
    QFETCH(int, type);
    QFETCH(double, black);
    QFETCH(double, white);
    QFETCH(int, value);
    QFETCH(int, expected_grey);
    cv::Mat image(4, 6, type, cv::Scalar(0));
    if (type == CV_8UC1) image.at<std::uint8_t>(2, 3) = static_cast<std::uint8_t>(value);
    else image.at<std::uint16_t>(2, 3) = static_cast<std::uint16_t>(value);
    FrameImage converter;
    const QImage& out = converter.convert(image, DisplayLevels{black, white});
    QCOMPARE(out.size(), QSize(6, 4));
    const QRgb pixel = out.pixel(3, 2);
    QVERIFY2(std::abs(qRed(pixel) - expected_grey) <= 1, qPrintable(QString::number(qRed(pixel))));
    QCOMPARE(qGreen(pixel), qRed(pixel));
    QCOMPARE(qBlue(pixel), qRed(pixel));
  }

  void bgrKeepsChannels() {
    cv::Mat image(2, 2, CV_8UC3, cv::Scalar(10, 20, 30));  // B, G, R
    FrameImage converter;
    const QImage& out = converter.convert(image, DisplayLevels{0.0, 255.0});
    const QRgb pixel = out.pixel(1, 1);
    QCOMPARE(qRed(pixel), 30);
    QCOMPARE(qGreen(pixel), 20);
    QCOMPARE(qBlue(pixel), 10);
  }

  void reusesBufferForSameSize() {
    FrameImage converter;
    cv::Mat a(100, 120, CV_8UC1, cv::Scalar(1));
    cv::Mat b(100, 120, CV_8UC1, cv::Scalar(200));
    const uchar* first = converter.convert(a, {}).constBits();
    const uchar* second = converter.convert(b, {}).constBits();
    QCOMPARE(second, first);
    QCOMPARE(qRed(converter.image().pixel(5, 5)), 200);
  }

  void unsupportedGivesNull() {
    FrameImage converter;
    QVERIFY(converter.convert(cv::Mat(), {}).isNull());
    QVERIFY(converter.convert(cv::Mat(3, 3, CV_32FC1, cv::Scalar(1.0)), {}).isNull());
  }

  void stretchedLevelsFollowHistogram() {
    cv::Mat image(100, 100, CV_16UC1, cv::Scalar(100));
    image(cv::Rect(0, 0, 10, 10)).setTo(3000);  // 1 % bright
    const DisplayLevels levels = docksight::ui::stretchedLevels(image, 0.01, 0.999);
    QCOMPARE(levels.black, 100.0);
    QCOMPARE(levels.white, 3000.0);
    const DisplayLevels flat = docksight::ui::stretchedLevels(cv::Mat(10, 10, CV_8UC1, cv::Scalar(7)), 0.0, 1.0);
    QVERIFY(flat.white > flat.black);
  }
};

QTEST_MAIN(TestFrameImage)
#include "tst_frame_image.moc"
