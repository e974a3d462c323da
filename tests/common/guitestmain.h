// SPDX-License-Identifier: MIT
#pragma once

#include <QApplication>
#include <QSurfaceFormat>
#include <QtTest>

// main() for tests that show GL widgets: every context 3.3 core, as the application sets it, so the
// widget's context and the window compositor's can share textures. CTest sets QT_QPA_PLATFORM=offscreen,
// where Qt 6.4 has no QOpenGLWidget composition; with an X display (xvfb-run) use xcb instead.
#define PALPATE_GUI_TEST_MAIN(TestClass)                                                                               \
    int main(int argc, char **argv)                                                                                    \
    {                                                                                                                  \
        QSurfaceFormat format;                                                                                         \
        format.setVersion(3, 3);                                                                                       \
        format.setProfile(QSurfaceFormat::CoreProfile);                                                                \
        format.setDepthBufferSize(24);                                                                                 \
        QSurfaceFormat::setDefaultFormat(format);                                                                      \
        if (qgetenv("QT_QPA_PLATFORM") == "offscreen" && !qgetenv("DISPLAY").isEmpty())                                \
            qputenv("QT_QPA_PLATFORM", "xcb");                                                                         \
        QApplication app(argc, argv);                                                                                  \
        TestClass test;                                                                                                \
        QTEST_SET_MAIN_SOURCE_PATH                                                                                     \
        return QTest::qExec(&test, argc, argv);                                                                        \
    }
