#pragma once
// QTEST_MAIN for the OpenGL tests: VTK's OpenGL2 backend needs the 3.2 core surface format,
// which must be the default before the QApplication exists.
#include <QApplication>
#include <QtTest>

#include "docksight/ui/shell/surface_format.hpp"

#define DOCKSIGHT_GL_TEST_MAIN(TestClass)        \
  int main(int argc, char** argv) {              \
    docksight::ui::setDefaultSurfaceFormat();    \
    QApplication app(argc, argv);                \
    app.setAttribute(Qt::AA_Use96Dpi, true);     \
    TestClass test;                              \
    QTEST_SET_MAIN_SOURCE_PATH                   \
    return QTest::qExec(&test, argc, argv);      \
  }
