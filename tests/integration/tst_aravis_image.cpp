// The aravis source's pixel conversion on synthetic buffers: each Bayer mosaic (GenICam names)
// demosaics to the colour it was made from, mono formats keep their words and significant
// bits, and a short or unknown buffer is a clear error.
#include <arv.h>

#include <QtTest>

#include "aravis_image.hpp"

using namespace docksight::plugins::aravis;

namespace {

// A uniform colour as a camera's mosaic would hold it; `pattern` is the 2x2 cell in reading
// order as GenICam spells it ("RGGB" for BayerRG8).
std::vector<std::uint8_t> mosaic(const char* pattern, int width, int height, cv::Vec3b bgr) {
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const char colour = pattern[(y % 2) * 2 + (x % 2)];
      pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] =
          colour == 'B' ? bgr[0] : colour == 'G' ? bgr[1] : bgr[2];
    }
  return pixels;
}

}  // namespace

class TestAravisImage final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void bayerDemosaicsToTheMosaicsColour_data();
  void bayerDemosaicsToTheMosaicsColour();
  void monoKeepsWordsAndSignificantBits();
  void shortOrUnknownBuffersAreClearErrors();
};

void TestAravisImage::bayerDemosaicsToTheMosaicsColour_data() {
  QTest::addColumn<QString>("choice");
  QTest::addColumn<QString>("pattern");
  QTest::newRow("BayerRG8") << "bayer_rg8" << "RGGB";
  QTest::newRow("BayerBG8") << "bayer_bg8" << "BGGR";
  QTest::newRow("BayerGB8") << "bayer_gb8" << "GBRG";
  QTest::newRow("BayerGR8") << "bayer_gr8" << "GRBG";
}

void TestAravisImage::bayerDemosaicsToTheMosaicsColour() {
  QFETCH(QString, choice);
  QFETCH(QString, pattern);
  const auto format = pixelFormatForChoice(choice.toStdString());
  QVERIFY(format);
  QVERIFY(isBayer(*format));
  const int width = 16, height = 12;
  const cv::Vec3b colour(30, 120, 220);  // B, G, R: all different, so a swapped pattern shows
  const auto pixels = mosaic(pattern.toLatin1().constData(), width, height, colour);
  auto decoded = decodeImage(*format, width, height, pixels.data(), pixels.size());
  QVERIFY2(decoded, decoded.isOk() ? "" : decoded.error().c_str());
  QCOMPARE(decoded->image.type(), CV_8UC3);
  QCOMPARE(decoded->image.cols, width);
  QCOMPARE(decoded->image.rows, height);
  QCOMPARE(decoded->significant_bits, 8);
  // Away from the border, where every neighbour exists, the colour is exact.
  for (int y = 2; y < height - 2; ++y)
    for (int x = 2; x < width - 2; ++x) {
      const cv::Vec3b got = decoded->image.at<cv::Vec3b>(y, x);
      QVERIFY2(got == colour, qPrintable(QString("(%1,%2): B%3 G%4 R%5").arg(x).arg(y).arg(got[0]).arg(got[1]).arg(got[2])));
    }
}

void TestAravisImage::monoKeepsWordsAndSignificantBits() {
  const int width = 4, height = 3;
  std::vector<std::uint16_t> words(static_cast<std::size_t>(width * height));
  for (std::size_t i = 0; i < words.size(); ++i) words[i] = static_cast<std::uint16_t>(100 * i + 4095 - 1100);
  auto mono12 = decodeImage(*pixelFormatForChoice("mono12"), width, height, words.data(), words.size() * 2);
  QVERIFY(mono12);
  QCOMPARE(mono12->image.type(), CV_16UC1);
  QCOMPARE(mono12->significant_bits, 12);
  QCOMPARE(mono12->image.at<std::uint16_t>(2, 3), words.back());
  QVERIFY(mono12->image.data != reinterpret_cast<const uchar*>(words.data()));  // owns its pixels
  auto mono16 = decodeImage(*pixelFormatForChoice("mono16"), width, height, words.data(), words.size() * 2);
  QVERIFY(mono16);
  QCOMPARE(mono16->significant_bits, 16);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(width * height), 7);
  auto mono8 = decodeImage(*pixelFormatForChoice("mono8"), width, height, bytes.data(), bytes.size());
  QVERIFY(mono8);
  QCOMPARE(mono8->image.type(), CV_8UC1);
  QCOMPARE(mono8->significant_bits, 8);
  QVERIFY(!isBayer(*pixelFormatForChoice("mono8")));
}

void TestAravisImage::shortOrUnknownBuffersAreClearErrors() {
  std::vector<std::uint8_t> bytes(10, 0);
  auto short_buffer = decodeImage(*pixelFormatForChoice("bayer_rg8"), 4, 4, bytes.data(), bytes.size());
  QVERIFY(!short_buffer);
  QVERIFY2(QString::fromStdString(short_buffer.error()).contains("needs 16"), short_buffer.error().c_str());
  auto unknown = decodeImage(ARV_PIXEL_FORMAT_RGB_8_PACKED, 2, 2, bytes.data(), bytes.size());
  QVERIFY(!unknown);
  QVERIFY2(QString::fromStdString(unknown.error()).contains("0x02180014"), unknown.error().c_str());
  QVERIFY(!pixelFormatForChoice("bayer_rg16"));
  auto tiny = decodeImage(*pixelFormatForChoice("mono8"), 1, 1, bytes.data(), bytes.size());
  QVERIFY(!tiny);
}

QTEST_GUILESS_MAIN(TestAravisImage)
#include "tst_aravis_image.moc"
