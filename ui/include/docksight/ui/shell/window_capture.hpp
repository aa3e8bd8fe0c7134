#pragma once
// The whole window as an image, 3-D view included. QWidget::grab() alone may leave an OpenGL
// child blank, so every visible QOpenGLWidget's own framebuffer is painted over its place.
#include <QImage>

class QWidget;

namespace docksight::ui {

QImage captureWindow(QWidget* window);

}  // namespace docksight::ui
