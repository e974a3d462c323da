// SPDX-License-Identifier: MIT
#include "app/guiapplication.h"

#include "app/headlesscommands.h"
#include "ui/files/sessionactions.h"
#include "ui/window/mainwindow.h"
#include "ui/window/recoverycontroller.h"
#include "ui/window/terminationwatcher.h"
#include "ui/window/workspace.h"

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
    // A session (--session FILE or FILE.palpate) restores volume, TF, camera, deformation and layout.
    const QString session = !cl.session.isEmpty()                            ? cl.session
        : cl.input.endsWith(QStringLiteral(".palpate"), Qt::CaseInsensitive) ? cl.input
                                                                             : QString();
    if (!session.isEmpty())
        window.sessionActions()->openSessionInteractively(session);
    // The window is never empty: a file that fails to load leaves the phantom in its place and says why.
    const QString phantom = QStringLiteral("phantom:shepp-logan");
    const QString input = session.isEmpty() ? cl.input : QString();
    if (window.workspace()->volume()) {
        // the session opened
    } else if (input.isEmpty() || !window.openVolume(input, cl.load)) {
        if (!input.isEmpty())
            qWarning("palpate: %s", qPrintable(window.lastError()));
        window.openVolumeQuietly(phantom);
    }
    // Offers to restore a crashed session, then autosaves this one; SIGTERM (logout) keeps the work for the next start.
    TerminationWatcher *termination = watchTermination(&window);
    quitCleanlyOnTermination(termination, RecoveryController::install(&window));
    return app.exec();
}

} // namespace palpate
