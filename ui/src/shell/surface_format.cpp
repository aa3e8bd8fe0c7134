#include "docksight/ui/shell/surface_format.hpp"

#include <QSurfaceFormat>

namespace docksight::ui {

void setDefaultSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setSamples(0);  // VTK renders into its own framebuffer; Qt's needs no multisampling
  QSurfaceFormat::setDefaultFormat(format);
}

}  // namespace docksight::ui
