#include "docksight/ui/scene/vtk_render_widget.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QPainter>
#include <QSurfaceFormat>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRendererCollection.h>

#ifndef GL_READ_FRAMEBUFFER
#define GL_READ_FRAMEBUFFER 0x8CA8
#endif

namespace docksight::ui {

struct VtkRenderWidget::Bridge {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkCallbackCommand> make_current;
  vtkNew<vtkCallbackCommand> is_current;
  vtkNew<vtkCallbackCommand> frame;
  std::unique_ptr<QOpenGLContext> context;
  std::unique_ptr<QOffscreenSurface> surface;
  bool ready = false;
  bool failed = false;
  bool stale = true;
  std::uint64_t rendered = 0;
  QImage image;                        // the scene, top row first
  std::vector<std::uint8_t> readback;  // GL's rows, bottom row first
};

VtkRenderWidget::VtkRenderWidget(QWidget* parent) : QWidget(parent), bridge_(std::make_unique<Bridge>()) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  auto* window = bridge_->window.Get();
  window->SetOwnContext(false);
  window->SetReadyForRendering(false);
  window->SetFrameBlitModeToNoBlit();
  window->SetForceMaximumHardwareLineWidth(1);
  window->SetMultiSamples(0);
  Bridge* bridge = bridge_.get();
  bridge_->make_current->SetClientData(bridge);
  bridge_->make_current->SetCallback([](vtkObject*, unsigned long, void* client_data, void*) {
    auto* b = static_cast<Bridge*>(client_data);
    if (b->context && b->surface && QOpenGLContext::currentContext() != b->context.get())
      b->context->makeCurrent(b->surface.get());
  });
  bridge_->is_current->SetClientData(bridge);
  bridge_->is_current->SetCallback([](vtkObject*, unsigned long, void* client_data, void* call_data) {
    auto* b = static_cast<Bridge*>(client_data);
    if (auto* is_current = static_cast<bool*>(call_data))
      *is_current = b->context && QOpenGLContext::currentContext() == b->context.get();
  });
  // Nothing to swap: the image is read back from VTK's display framebuffer.
  bridge_->frame->SetCallback([](vtkObject*, unsigned long, void*, void*) {});
  window->AddObserver(vtkCommand::WindowMakeCurrentEvent, bridge_->make_current);
  window->AddObserver(vtkCommand::WindowIsCurrentEvent, bridge_->is_current);
  window->AddObserver(vtkCommand::WindowFrameEvent, bridge_->frame);
}

VtkRenderWidget::~VtkRenderWidget() {
  auto* window = bridge_->window.Get();
  if (bridge_->ready && bridge_->context->makeCurrent(bridge_->surface.get())) {
    window->Finalize();
    bridge_->context->doneCurrent();
  }
  window->SetReadyForRendering(false);
  window->RemoveObserver(bridge_->make_current);
  window->RemoveObserver(bridge_->is_current);
  window->RemoveObserver(bridge_->frame);
  // Renderers keep a pointer back to the window; detach them while both still exist.
  window->GetRenderers()->RemoveAllItems();
}

vtkGenericOpenGLRenderWindow* VtkRenderWidget::renderWindow() const { return bridge_->window.Get(); }

std::uint64_t VtkRenderWidget::renderedFrames() const { return bridge_->rendered; }

bool VtkRenderWidget::isGraphicsReady() { return ensureContext(); }

bool VtkRenderWidget::ensureContext() {
  if (bridge_->ready) return true;
  if (bridge_->failed) return false;
  auto surface = std::make_unique<QOffscreenSurface>();
  surface->setFormat(QSurfaceFormat::defaultFormat());
  surface->create();
  auto context = std::make_unique<QOpenGLContext>();
  context->setFormat(QSurfaceFormat::defaultFormat());
  if (!surface->isValid() || !context->create() || !context->makeCurrent(surface.get())) {
    bridge_->failed = true;
    return false;
  }
  bridge_->surface = std::move(surface);
  bridge_->context = std::move(context);
  auto* window = bridge_->window.Get();
  window->SetMapped(1);
  window->SetIsDirect(1);
  window->SetSupportsOpenGL(1);
  window->SetIsCurrent(true);
  window->OpenGLInitContext();
  window->SetReadyForRendering(true);
  bridge_->ready = true;
  bridge_->context->doneCurrent();
  return true;
}

void VtkRenderWidget::requestRender() {
  bridge_->stale = true;
  update();
}

void VtkRenderWidget::render() {
  if (!ensureContext()) return;
  QOpenGLContext* context = bridge_->context.get();
  if (!context->makeCurrent(bridge_->surface.get())) return;
  auto* window = bridge_->window.Get();
  const double ratio = devicePixelRatioF();
  const int width_px = std::max(1, static_cast<int>(width() * ratio));
  const int height_px = std::max(1, static_cast<int>(height() * ratio));
  if (window->GetSize()[0] != width_px || window->GetSize()[1] != height_px) window->SetSize(width_px, height_px);

  vtkOpenGLState* state = window->GetState();
  state->Reset();
  state->Push();
  window->Render();
  vtkOpenGLFramebufferObject* display = window->GetDisplayFramebuffer();
  if (display != nullptr) {
    // Rendering may have made another context current; read back in ours.
    context->makeCurrent(bridge_->surface.get());
    state->PushReadFramebufferBinding();
    display->Bind(GL_READ_FRAMEBUFFER);
    display->ActivateReadBuffer(0);
    QOpenGLFunctions* gl = context->functions();
    const std::size_t row_bytes = static_cast<std::size_t>(width_px) * 4;
    bridge_->readback.resize(row_bytes * static_cast<std::size_t>(height_px));
    gl->glPixelStorei(GL_PACK_ALIGNMENT, 1);
    gl->glReadPixels(0, 0, width_px, height_px, GL_RGBA, GL_UNSIGNED_BYTE, bridge_->readback.data());
    state->PopReadFramebufferBinding();
    QImage& image = bridge_->image;
    if (image.width() != width_px || image.height() != height_px)
      image = QImage(width_px, height_px, QImage::Format_RGBX8888);
    for (int row = 0; row < height_px; ++row)
      std::memcpy(image.scanLine(height_px - 1 - row), bridge_->readback.data() + row_bytes * static_cast<std::size_t>(row),
                  row_bytes);
    image.setDevicePixelRatio(ratio);
    ++bridge_->rendered;
  }
  state->Pop();
  context->doneCurrent();
  bridge_->stale = false;
}

QImage VtkRenderWidget::grabFramebuffer() {
  if (!ensureContext()) return {};
  const double ratio = devicePixelRatioF();
  const QSize wanted(std::max(1, static_cast<int>(width() * ratio)), std::max(1, static_cast<int>(height() * ratio)));
  if (bridge_->stale || bridge_->image.size() != wanted) render();
  return bridge_->image;
}

void VtkRenderWidget::resizeEvent(QResizeEvent*) { bridge_->stale = true; }

void VtkRenderWidget::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  if (!ensureContext()) {
    painter.fillRect(rect(), QColor(20, 30, 45));
    painter.setPen(QColor(200, 200, 200));
    painter.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap,
                     tr("The 3-D view needs OpenGL, which this display platform does not offer."));
    return;
  }
  const double ratio = devicePixelRatioF();
  const QSize wanted(std::max(1, static_cast<int>(width() * ratio)), std::max(1, static_cast<int>(height() * ratio)));
  if (bridge_->stale || bridge_->image.size() != wanted) render();
  painter.drawImage(QPointF(0, 0), bridge_->image);
}

}  // namespace docksight::ui
