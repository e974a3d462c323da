// SPDX-License-Identifier: MIT
#include "ui/files/sessionactions.h"

#include "core/deform/deformationstatefile.h"
#include "core/io/volumeloader.h"
#include "core/session/sessionfile.h"
#include "ui/views/crosshair.h"
#include "ui/views/viewlayout.h"
#include "ui/views/volumeview.h"
#include "ui/window/mainwindow.h"
#include "ui/window/unsavedchangesguard.h"
#include "ui/window/workspace.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>

namespace palpate {

SessionActions::SessionActions(MainWindow *window, ViewLayout *layout)
    : QObject(window), m_window(window), m_layout(layout)
{
    setObjectName(QStringLiteral("sessionActions"));
    m_locator = [this](const QString &missing) { return defaultLocate(missing); };
}

void SessionActions::addTo(QMenu *menu, QAction *before)
{
    auto add = [&](const QString &text, const char *name, const QKeySequence &key, auto slot) {
        auto *a = new QAction(text, menu);
        a->setObjectName(QString::fromLatin1(name));
        a->setShortcut(key);
        connect(a, &QAction::triggered, this, slot);
        menu->insertAction(before, a);
        return a;
    };
    add(tr("Open &Session…"), "actionOpenSession", QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_O),
        &SessionActions::showOpenDialog);
    add(tr("&Save Session"), "actionSaveSession", QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_S), &SessionActions::save);
    add(tr("Save Session &As…"), "actionSaveSessionAs", QKeySequence(Qt::CTRL | Qt::ALT | Qt::SHIFT | Qt::Key_S),
        &SessionActions::saveAs);
}

Session SessionActions::capture() const
{
    const Workspace *ws = m_window->workspace();
    const VolumeView *view = m_layout->volumeView();
    Session s;
    s.volumeSource = ws->source();
    s.loadOptions.raw = ws->loadOptions().raw;
    s.loadOptions.seriesId = ws->loadOptions().seriesId;
    s.transferFunction = ws->transferFunction();
    s.camera = view->camera();
    s.renderSettings = view->renderSettings();
    s.crosshair = m_layout->crosshair()->position();
    s.windowGeometry = m_window->saveGeometry();
    s.windowState = m_window->saveState();
    s.maximisedView = m_layout->maximised();
    s.layout = ViewLayout::arrangementName(m_layout->arrangement());
    return s;
}

bool SessionActions::saveSession(const QString &path, QString *error)
{
    const Workspace *ws = m_window->workspace();
    if (!ws->volume()) {
        if (error)
            *error = tr("%1: there is no volume to save a session of").arg(path);
        return false;
    }
    const DeformationState state = ws->deformation().state();
    if (!SessionFile::save(path, capture(), &state, error))
        return false;
    m_window->workspace()->markSaved(); // the deformation is on disk now, in the session's state file
    m_path = path;
    Q_EMIT sessionSaved(path);
    return true;
}

bool SessionActions::openSession(const QString &path, QString *error)
{
    auto fail = [error](const QString &why) {
        if (error)
            *error = why;
        return false;
    };
    QString reason;
    std::optional<Session> s = SessionFile::load(path, &reason);
    if (!s)
        return fail(reason);
    std::optional<DeformationState> state;
    if (!s->deformationFile.isEmpty()) {
        state = DeformationStateFile::load(s->deformationFile, &reason);
        if (!state)
            return fail(tr("%1: its deformation cannot be read: %2").arg(path, reason));
    }
    QString source = s->volumeSource;
    if (!isPhantomSource(source) && !QFileInfo::exists(source)) {
        source = m_locator ? m_locator(source) : QString();
        if (source.isEmpty())
            return fail(tr("%1: its volume %2 is missing").arg(path, s->volumeSource));
    }
    const LoadResult loaded = m_window->openVolumeQuietly(source, s->loadOptions);
    if (!loaded.ok())
        return fail(tr("%1: its volume cannot be opened: %2").arg(path, loaded.message()));

    Workspace *ws = m_window->workspace();
    VolumeView *view = m_layout->volumeView();
    ws->setTransferFunction(s->transferFunction);
    view->setRenderSettings(s->renderSettings);
    view->camera() = s->camera;
    view->cameraChanged();
    bool ok = true;
    if (state && !ws->setDeformationState(std::move(*state), &reason)) {
        ok = fail(tr("%1: the volume was opened but its deformation does not fit it: %2").arg(path, reason));
    }
    if (s->crosshair)
        m_layout->crosshair()->setPosition(*s->crosshair);
    if (!s->windowGeometry.isEmpty())
        m_window->restoreGeometry(s->windowGeometry);
    if (!s->windowState.isEmpty())
        m_window->restoreState(s->windowState);
    // A session from before arrangements (no "layout"), or naming one this build does not know, opens as 2×2.
    m_layout->setArrangement(ViewLayout::arrangementNamed(s->layout).value_or(ViewLayout::Arrangement::Grid));
    m_layout->setMaximised(s->maximisedView);
    ws->markSaved();
    m_path = path;
    Q_EMIT sessionOpened(path);
    return ok;
}

QString SessionActions::defaultLocate(const QString &missingPath)
{
    QMessageBox::information(m_window, tr("Volume moved"),
        tr("The session's volume is no longer at\n%1\nPlease show where it is now.").arg(missingPath));
    const QFileInfo info(missingPath);
    const QString found = QFileDialog::getOpenFileName(m_window, tr("Locate %1").arg(info.fileName()),
        info.absolutePath(), tr("%1;;All files (*)").arg(info.fileName()));
    return found;
}

void SessionActions::openSessionInteractively(const QString &path)
{
    // The same question File ▸ Open asks before unsaved deformation work is replaced.
    if (auto *guard = m_window->findChild<UnsavedChangesGuard *>(); guard && !guard->confirm(tr("open a session")))
        return;
    QString error;
    if (!openSession(path, &error)) {
        QMessageBox box(QMessageBox::Warning, tr("Cannot open session"), tr("Palpate could not open the session."),
            QMessageBox::Ok, m_window);
        box.setObjectName(QStringLiteral("sessionErrorBox"));
        box.setInformativeText(error);
        box.exec();
    }
}

void SessionActions::showOpenDialog()
{
    const QString path = QFileDialog::getOpenFileName(m_window, tr("Open Session"), QFileInfo(m_path).absolutePath(),
        tr("Palpate sessions (*.palpate);;All files (*)"));
    if (!path.isEmpty())
        openSessionInteractively(path);
}

void SessionActions::save()
{
    if (m_path.isEmpty()) {
        saveAs();
        return;
    }
    QString error;
    if (!saveSession(m_path, &error))
        QMessageBox::warning(m_window, tr("Cannot save session"), error);
}

void SessionActions::saveAs()
{
    QString path
        = QFileDialog::getSaveFileName(m_window, tr("Save Session"), m_path, tr("Palpate sessions (*.palpate)"));
    if (path.isEmpty())
        return;
    if (!path.endsWith(QStringLiteral(".palpate")))
        path += QStringLiteral(".palpate");
    QString error;
    if (!saveSession(path, &error))
        QMessageBox::warning(m_window, tr("Cannot save session"), error);
}

} // namespace palpate
