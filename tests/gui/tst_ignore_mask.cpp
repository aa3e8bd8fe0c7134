// IgnoreMask: the operator's mask drawn and erased with a round brush.
#include <QtTest>

#include "docksight/ui/video/ignore_mask.hpp"

using docksight::ui::IgnoreMask;

class TestIgnoreMask : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void emptyUntilPainted() {
    IgnoreMask mask;
    mask.resize(100, 80);
    QVERIFY(mask.isEmpty());
    QVERIFY(mask.toPipelineMask().empty());
  }

  void discCoversItsRadius_data() {
    QTest::addColumn<double>("radius");
    QTest::addColumn<int>("dx");
    QTest::addColumn<bool>("ignored");
    QTest::newRow("centre") << 10.0 << 0 << true;
    QTest::newRow("inside") << 10.0 << 8 << true;
    QTest::newRow("outside") << 10.0 << 13 << false;
    QTest::newRow("small brush") << 3.0 << 5 << false;
  }
  void discCoversItsRadius() {
    QFETCH(double, radius);
    QFETCH(int, dx);
    QFETCH(bool, ignored);
    IgnoreMask mask;
    mask.resize(100, 80);
    mask.paintDisc(QPointF(50, 40), radius, false);
    QCOMPARE(mask.isIgnored(50 + dx, 40), ignored);
    const cv::Mat pipeline_mask = mask.toPipelineMask();
    QCOMPARE(pipeline_mask.type(), CV_8UC1);
    QCOMPARE(pipeline_mask.at<std::uint8_t>(40, 50 + dx) != 0, ignored);
  }

  void strokeAndErase() {
    IgnoreMask mask;
    mask.resize(200, 100);
    mask.paintStroke(QPointF(20, 50), QPointF(180, 50), 5.0, false);
    QVERIFY(mask.isIgnored(100, 50));
    mask.paintDisc(QPointF(100, 50), 10.0, true);
    QVERIFY(!mask.isIgnored(100, 50));
    QVERIFY(mask.isIgnored(30, 50));
    mask.clear();
    QVERIFY(mask.isEmpty());
  }

  void overlayMarksIgnoredPixels() {
    IgnoreMask mask;
    mask.resize(40, 30);
    mask.paintDisc(QPointF(10, 10), 3.0, false);
    const QImage& overlay = mask.overlay();
    QCOMPARE(overlay.size(), QSize(40, 30));
    QVERIFY(qAlpha(overlay.pixel(10, 10)) > 0);
    QCOMPARE(qAlpha(overlay.pixel(35, 25)), 0);
  }

  void badInputIsHarmless() {
    IgnoreMask mask;
    mask.paintDisc(QPointF(1, 1), 5.0, false);  // no size yet
    QVERIFY(mask.isEmpty());
    mask.resize(50, 50);
    mask.paintDisc(QPointF(qQNaN(), 3), 5.0, false);
    mask.paintDisc(QPointF(1e12, -1e12), 1e9, false);
    QVERIFY(!mask.isIgnored(-1, 0));
    mask.resize(0, 0);
    QVERIFY(mask.isEmpty());
  }

  void newSizeStartsEmpty() {
    IgnoreMask mask;
    mask.resize(50, 50);
    mask.paintDisc(QPointF(25, 25), 5.0, false);
    mask.resize(60, 50);
    QVERIFY(mask.isEmpty());
  }
};

QTEST_MAIN(TestIgnoreMask)
#include "tst_ignore_mask.moc"
