// SPDX-License-Identifier: MIT
#include "app/guiapplication.h"

#include "app/headlesscommands.h"
#include "ui/mainwindow.h"
#include "ui/recoverycontroller.h"

#include <QApplication>
#include <QMessageBox>
#include <QSurfaceFormat>

namespace palpate {

void configureOpenGLFormat()
{
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setSamples(0);
    QSurfaceFormat::setDefaultFormat(format);
}

int runGui(int &argc, char **argv, const CommandLine &cl)
{
    configureOpenGLFormat();
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Palpate"));
    QApplication::setOrganizationName(QStringLiteral("Palpate"));
    QApplication::setApplicationVersion(QStringLiteral(PALPATE_VERSION));

    MainWindow window;
    window.show();
    // The window is never empty: a file that fails to load leaves the phantom in its place and says why.
    const QString phantom = QStringLiteral("phantom:shepp-logan");
    if (cl.input.isEmpty() || !window.openVolume(cl.input, cl.load)) {
        if (!cl.input.isEmpty())
            qWarning("palpate: %s", qPrintable(window.lastError()));
        window.openVolumeQuietly(phantom);
    }
    RecoveryController::install(&window); // offers to restore a crashed session, then autosaves this one
    return app.exec();
}

} // namespace palpate
