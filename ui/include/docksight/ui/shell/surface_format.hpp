#pragma once
// The OpenGL surface format VTK 9.1's OpenGL2 backend needs (3.2 core). Call before the
// QApplication is created.
namespace docksight::ui {

void setDefaultSurfaceFormat();

}  // namespace docksight::ui
