#include "docksight/ui/video/video_view.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include "overlay_painter.hpp"

namespace docksight::ui {

namespace {
constexpr double kMinZoom = 0.05;
constexpr double kMaxZoom = 32.0;
}  // namespace

VideoView::VideoView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("videoView"));
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setMinimumSize(160, 120);
}

void VideoView::setDetectorStyles(DetectorStyles styles) {
  detector_styles_ = std::move(styles);
  update();
}

void VideoView::setModels(const core::CameraModel& camera, const core::UuvModel& uuv) {
  camera_ = camera;
  uuv_ = uuv;
  update();
}

void VideoView::showResult(std::shared_ptr<const core::FrameResult> result) {
  result_ = std::move(result);
  if (result_ && result_->frame && !result_->frame->image.empty()) {
    const QSize size(result_->frame->image.cols, result_->frame->image.rows);
    if (size != image_size_) {
      image_size_ = size;
      mask_.resize(size.width(), size.height());
      if (fitting_) applyFit();
    }
  }
  update();
}

void VideoView::setLevels(const DisplayLevels& levels) {
  levels_ = levels;
  update();
}

void VideoView::setLayers(const OverlayLayers& layers) {
  layers_ = layers;
  update();
}

void VideoView::setTool(VideoTool tool) {
  tool_ = tool;
  setCursor(tool == VideoTool::Navigate ? Qt::OpenHandCursor : Qt::CrossCursor);
}

void VideoView::setBrushRadius(double radius_px) {
  if (std::isfinite(radius_px)) brush_radius_px_ = std::clamp(radius_px, 1.0, 500.0);
}

void VideoView::clearIgnoreMask() {
  mask_.clear();
  update();
  Q_EMIT ignoreMaskChanged();
}

void VideoView::fitToWindow() {
  fitting_ = true;
  applyFit();
  update();
}

void VideoView::applyFit() {
  if (image_size_.isEmpty() || width() <= 0 || height() <= 0) return;
  zoom_ = std::clamp(std::min(static_cast<double>(width()) / image_size_.width(),
                              static_cast<double>(height()) / image_size_.height()),
                     kMinZoom, kMaxZoom);
  offset_ = QPointF((width() - zoom_ * image_size_.width()) / 2.0, (height() - zoom_ * image_size_.height()) / 2.0);
  Q_EMIT zoomChanged(zoom_);
}

void VideoView::setZoom(double zoom, const QPointF& anchor_widget) {
  if (!std::isfinite(zoom)) return;
  const QPointF anchor_image = widgetToImage(anchor_widget);
  zoom_ = std::clamp(zoom, kMinZoom, kMaxZoom);
  offset_ = anchor_widget - anchor_image * zoom_;
  fitting_ = false;
  update();
  Q_EMIT zoomChanged(zoom_);
}

QTransform VideoView::imageToWidgetTransform() const {
  return QTransform(zoom_, 0.0, 0.0, zoom_, offset_.x(), offset_.y());
}

QPointF VideoView::imageToWidget(const QPointF& image_point) const { return image_point * zoom_ + offset_; }

QPointF VideoView::widgetToImage(const QPointF& widget_point) const { return (widget_point - offset_) / zoom_; }

double VideoView::pixelValue(const QPointF& image_point) const {
  if (!result_ || !result_->frame) return std::numeric_limits<double>::quiet_NaN();
  const cv::Mat& image = result_->frame->image;
  const int x = static_cast<int>(std::floor(image_point.x()));
  const int y = static_cast<int>(std::floor(image_point.y()));
  if (x < 0 || y < 0 || x >= image.cols || y >= image.rows) return std::numeric_limits<double>::quiet_NaN();
  switch (image.type()) {
    case CV_8UC1: return image.at<std::uint8_t>(y, x);
    case CV_16UC1: return image.at<std::uint16_t>(y, x);
    case CV_8UC3: {
      const auto& bgr = image.at<cv::Vec3b>(y, x);
      return (bgr[0] + bgr[1] + bgr[2]) / 3.0;
    }
    default: return std::numeric_limits<double>::quiet_NaN();
  }
}

void VideoView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(24, 24, 28));
  if (!result_ || !result_->frame || result_->frame->image.empty()) {
    painter.setPen(QColor(180, 180, 180));
    painter.drawText(rect(), Qt::AlignCenter, tr("No frame yet"));
    return;
  }
  if (result_->frame != converted_frame_ || !(levels_ == converted_levels_)) {
    image_.convert(result_->frame->image, levels_);
    converted_frame_ = result_->frame;
    converted_levels_ = levels_;
  }
  const QImage& image = image_.image();
  if (image.isNull()) {
    painter.setPen(QColor(220, 120, 120));
    painter.drawText(rect(), Qt::AlignCenter, tr("Unsupported frame format"));
    return;
  }
  // Smoothing only when shrinking a lot; magnified pixels stay crisp to judge blob edges.
  painter.setRenderHint(QPainter::SmoothPixmapTransform, zoom_ < 0.5);
  const QRectF target(offset_, QSizeF(image.width() * zoom_, image.height() * zoom_));
  painter.drawImage(target, image);
  const QImage& mask_overlay = mask_.overlay();
  if (!mask_overlay.isNull()) painter.drawImage(target, mask_overlay);

  OverlayPainter overlay(painter, imageToWidgetTransform(), detector_styles_);
  overlay.paint(*result_, camera_, uuv_, layers_);

  if (tool_ != VideoTool::Navigate && underMouse()) {
    painter.setPen(QPen(tool_ == VideoTool::DrawMask ? QColor(255, 80, 80) : QColor(200, 200, 200), 1.0, Qt::DashLine));
    painter.setBrush(Qt::NoBrush);
    const QPointF cursor = mapFromGlobal(QCursor::pos());
    painter.drawEllipse(cursor, brush_radius_px_ * zoom_, brush_radius_px_ * zoom_);
  }
  ++painted_frames_;
}

void VideoView::resizeEvent(QResizeEvent*) {
  if (fitting_) applyFit();
}

void VideoView::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  if (steps == 0.0) return;
  setZoom(zoom_ * std::pow(1.25, steps), event->position());
  event->accept();
}

void VideoView::mousePressEvent(QMouseEvent* event) {
  last_mouse_ = event->position();
  const bool pan_button = event->button() == Qt::MiddleButton || event->button() == Qt::RightButton ||
                          (event->button() == Qt::LeftButton && tool_ == VideoTool::Navigate);
  if (pan_button) {
    panning_ = true;
    setCursor(Qt::ClosedHandCursor);
  } else if (event->button() == Qt::LeftButton && !image_size_.isEmpty()) {
    stroking_ = true;
    last_stroke_image_ = widgetToImage(event->position());
    mask_.paintDisc(last_stroke_image_, brush_radius_px_, tool_ == VideoTool::EraseMask);
    update();
  }
  event->accept();
}

void VideoView::mouseMoveEvent(QMouseEvent* event) {
  const QPointF position = event->position();
  if (panning_) {
    offset_ += position - last_mouse_;
    fitting_ = false;
    update();
  } else if (stroking_) {
    const QPointF image_point = widgetToImage(position);
    mask_.paintStroke(last_stroke_image_, image_point, brush_radius_px_, tool_ == VideoTool::EraseMask);
    last_stroke_image_ = image_point;
    update();
  } else if (tool_ != VideoTool::Navigate) {
    update();  // the brush outline follows the cursor
  }
  last_mouse_ = position;
  const QPointF image_point = widgetToImage(position);
  Q_EMIT hovered(image_point, pixelValue(image_point));
}

void VideoView::mouseReleaseEvent(QMouseEvent* event) {
  if (panning_) {
    panning_ = false;
    setTool(tool_);
  }
  if (stroking_) {
    stroking_ = false;
    Q_EMIT ignoreMaskChanged();
  }
  event->accept();
}

void VideoView::mouseDoubleClickEvent(QMouseEvent* event) {
  if (tool_ == VideoTool::Navigate) fitToWindow();
  event->accept();
}

void VideoView::keyPressEvent(QKeyEvent* event) {
  const QPointF centre(width() / 2.0, height() / 2.0);
  switch (event->key()) {
    case Qt::Key_F: fitToWindow(); break;
    case Qt::Key_1: setZoom(1.0, centre); break;
    case Qt::Key_Plus:
    case Qt::Key_Equal: setZoom(zoom_ * 1.25, centre); break;
    case Qt::Key_Minus: setZoom(zoom_ / 1.25, centre); break;
    case Qt::Key_Escape: setTool(VideoTool::Navigate); break;
    default: QWidget::keyPressEvent(event); return;
  }
  event->accept();
}

}  // namespace docksight::ui
