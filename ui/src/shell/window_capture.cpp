#include "docksight/ui/shell/window_capture.hpp"

#include <QOpenGLContext>
#include <QOpenGLWidget>
#include <QPainter>
#include <QWidget>

namespace docksight::ui {

QImage captureWindow(QWidget* window) {
  if (window == nullptr) return {};
  QImage image = window->grab().toImage().convertToFormat(QImage::Format_RGB32);
  if (image.isNull()) return image;
  const double ratio = image.devicePixelRatio();
  QPainter painter(&image);
  for (QOpenGLWidget* gl : window->findChildren<QOpenGLWidget*>()) {
    if (!gl->isVisibleTo(window) || gl->context() == nullptr || !gl->context()->isValid()) continue;
    const QImage scene = gl->grabFramebuffer();
    if (scene.isNull()) continue;
    const QPoint origin = gl->mapTo(window, QPoint(0, 0));
    painter.drawImage(QRectF(origin.x(), origin.y(), gl->width(), gl->height()), scene);
  }
  painter.end();
  image.setDevicePixelRatio(ratio);
  return image;
}

}  // namespace docksight::ui
