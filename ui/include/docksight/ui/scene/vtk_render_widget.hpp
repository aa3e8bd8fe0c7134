#pragma once
// DockSight's own Qt 6 bridge to VTK 9.1 (VTK's GUISupportQt is built on Qt 5 here and must
// not be linked). A vtkGenericOpenGLRenderWindow renders, with its own framebuffers, inside a
// Qt OpenGL context on an offscreen surface; the display framebuffer is read back into an
// image that this ordinary widget paints. VTK's make-current requests call the context's
// makeCurrent(surface); own context off; ready for rendering once the context exists.
//
// Why not a QOpenGLWidget: one QOpenGLWidget switches the whole window to OpenGL composition.
// With Mesa's llvmpipe (Xvfb, machines without a GPU) that composition of a 1600 x 1000 window
// on every video frame held the console to 12-16 views per second; with the scene read back
// into a raster window the views keep up with a 25 fps camera. The readback of a 640 x 480
// scene is about a megabyte per render.
//
// Without OpenGL (QT_QPA_PLATFORM=offscreen) the context cannot be created: the widget then
// says so instead of drawing and its destructor touches no GL.
#include <cstdint>
#include <memory>

#include <QImage>
#include <QWidget>

class vtkGenericOpenGLRenderWindow;

namespace docksight::ui {

class VtkRenderWidget : public QWidget {
  Q_OBJECT

 public:
  explicit VtkRenderWidget(QWidget* parent = nullptr);
  ~VtkRenderWidget() override;

  vtkGenericOpenGLRenderWindow* renderWindow() const;
  // The OpenGL context exists and VTK attached to it (tries to create it on first use).
  bool isGraphicsReady();
  std::uint64_t renderedFrames() const;
  // Marks the scene changed; it is rendered at the next paint.
  void requestRender();
  // The scene at the widget's size, rendered now if it changed. Null without OpenGL.
  QImage grabFramebuffer();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  struct Bridge;
  bool ensureContext();
  void render();

  std::unique_ptr<Bridge> bridge_;
};

}  // namespace docksight::ui
