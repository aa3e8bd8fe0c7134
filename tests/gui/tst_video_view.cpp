// VideoView: the frame with its overlay, zoom and pan, and the ignore mask drawn with the mouse.
#include <QtTest>

#include <opencv2/core.hpp>

#include "docksight/ui/video/video_view.hpp"

using namespace docksight;

namespace {

core::Detection detection(double x, double y, std::vector<std::string> detectors) {
  core::Detection d;
  d.centroid_px = {x, y};
  d.area_px = 40.0;
  d.certainty = 1.0;
  d.detectors = std::move(detectors);
  return d;
}

std::shared_ptr<core::FrameResult> resultWithDetections() {
  auto frame = std::make_shared<core::Frame>();
  frame->image = cv::Mat(240, 320, CV_8UC1, cv::Scalar(20));
  auto result = std::make_shared<core::FrameResult>();
  result->frame = frame;
  result->detections.push_back(detection(80, 60, {"threshold"}));
  result->detections.push_back(detection(240, 60, {"gradient"}));
  result->detections.push_back(detection(160, 180, {"threshold", "gradient"}));
  return result;
}

enum class Mark { Green, Yellow };

// Pixels of the mark's colour in a box around an image point.
int countNear(const QImage& image, const docksight::ui::VideoView& view, QPointF image_point, Mark mark) {
  const QPointF centre = view.imageToWidget(image_point + QPointF(0.5, 0.5));
  int count = 0;
  for (int y = static_cast<int>(centre.y()) - 30; y <= static_cast<int>(centre.y()) + 30; ++y) {
    for (int x = static_cast<int>(centre.x()) - 30; x <= static_cast<int>(centre.x()) + 30; ++x) {
      if (!image.rect().contains(x, y)) continue;
      const QColor c = image.pixelColor(x, y);
      const bool green = c.green() > 180 && c.red() < 100 && c.blue() < 100;
      const bool yellow = c.green() > 180 && c.red() > 180 && c.blue() < 100;
      if ((mark == Mark::Green && green) || (mark == Mark::Yellow && yellow)) ++count;
    }
  }
  return count;
}

}  // namespace

class TestVideoView : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  // Each detector's detections in its colour (the report's: threshold green, gradient yellow),
  // one ring per detector, in the pipeline's order.
  void detectionsInTheirDetectorsColours() {
    ui::VideoView view;
    ui::DetectorStyles styles;
    styles.add("threshold", QColor(0, 255, 0));
    styles.add("gradient", QColor(255, 255, 0));
    view.setDetectorStyles(styles);
    view.resize(640, 480);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.showResult(resultWithDetections());
    QVERIFY(view.isFitting());
    QCOMPARE(view.zoom(), 2.0);
    const QImage shot = view.grab().toImage();
    // Threshold only: green, no yellow.
    QVERIFY(countNear(shot, view, {80, 60}, Mark::Green) > 20);
    QCOMPARE(countNear(shot, view, {80, 60}, Mark::Yellow), 0);
    // Gradient only: yellow, no green.
    QVERIFY(countNear(shot, view, {240, 60}, Mark::Yellow) > 20);
    QCOMPARE(countNear(shot, view, {240, 60}, Mark::Green), 0);
    // Fused: both rings.
    QVERIFY(countNear(shot, view, {160, 180}, Mark::Green) > 20);
    QVERIFY(countNear(shot, view, {160, 180}, Mark::Yellow) > 20);
    QVERIFY(view.paintedFrames() >= 1);
  }

  void layersCanBeHidden() {
    ui::VideoView view;
    view.resize(640, 480);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.showResult(resultWithDetections());
    ui::OverlayLayers layers = view.layers();
    layers.detections = false;
    view.setLayers(layers);
    const QImage shot = view.grab().toImage();
    QCOMPARE(countNear(shot, view, {80, 60}, Mark::Green), 0);
  }

  void noFrameShowsPlaceholder() {
    ui::VideoView view;
    view.resize(200, 150);
    view.showResult(std::make_shared<core::FrameResult>());
    QVERIFY(!view.grab().isNull());
    QCOMPARE(view.imageSize(), QSize());
  }

  void wheelZoomKeepsPointUnderCursor_data() {
    QTest::addColumn<int>("delta");
    QTest::newRow("in") << 120;
    QTest::newRow("out") << -240;
  }
  void wheelZoomKeepsPointUnderCursor() {
    QFETCH(int, delta);
    ui::VideoView view;
    view.resize(640, 480);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.showResult(resultWithDetections());
    const QPointF cursor(200, 150);
    const QPointF before = view.widgetToImage(cursor);
    const double zoom_before = view.zoom();
    QWheelEvent wheel(cursor, view.mapToGlobal(cursor), QPoint(), QPoint(0, delta), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(&view, &wheel);
    QVERIFY(!view.isFitting());
    QCOMPARE(view.zoom() > zoom_before, delta > 0);
    const QPointF after = view.widgetToImage(cursor);
    QVERIFY(std::abs(after.x() - before.x()) < 1e-9 && std::abs(after.y() - before.y()) < 1e-9);
    view.fitToWindow();
    QCOMPARE(view.zoom(), zoom_before);
  }

  void drawingAndErasingTheMask() {
    ui::VideoView view;
    view.resize(640, 480);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.showResult(resultWithDetections());
    QSignalSpy changed(&view, &ui::VideoView::ignoreMaskChanged);
    view.setTool(ui::VideoTool::DrawMask);
    view.setBrushRadius(6.0);
    const QPoint from = view.imageToWidget({100, 100}).toPoint();
    const QPoint to = view.imageToWidget({140, 100}).toPoint();
    QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, from);
    QTest::mouseMove(&view, to);
    QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, to);
    QCOMPARE(changed.count(), 1);
    QVERIFY(view.ignoreMask().isIgnored(100, 100));
    QVERIFY(view.ignoreMask().isIgnored(120, 100));
    QVERIFY(view.ignoreMask().isIgnored(140, 100));
    QVERIFY(!view.ignoreMask().isIgnored(120, 120));
    view.setTool(ui::VideoTool::EraseMask);
    QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, view.imageToWidget({120, 100}).toPoint());
    QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, view.imageToWidget({120, 100}).toPoint());
    QCOMPARE(changed.count(), 2);
    QVERIFY(!view.ignoreMask().isIgnored(120, 100));
    QVERIFY(view.ignoreMask().isIgnored(100, 100));
    view.clearIgnoreMask();
    QCOMPARE(changed.count(), 3);
    QVERIFY(view.ignoreMask().isEmpty());
  }

  void panningDoesNotPaint() {
    ui::VideoView view;
    view.resize(640, 480);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.showResult(resultWithDetections());
    QSignalSpy changed(&view, &ui::VideoView::ignoreMaskChanged);
    const QPointF image_before = view.widgetToImage({300, 200});
    QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, QPoint(300, 200));
    QTest::mouseMove(&view, QPoint(340, 220));
    QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, QPoint(340, 220));
    QCOMPARE(changed.count(), 0);
    QVERIFY(view.ignoreMask().isEmpty());
    const QPointF image_after = view.widgetToImage({340, 220});
    QVERIFY(std::abs(image_after.x() - image_before.x()) < 1e-9);
  }
};

QTEST_MAIN(TestVideoView)
#include "tst_video_view.moc"
