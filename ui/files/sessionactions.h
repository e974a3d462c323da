// SPDX-License-Identifier: MIT
#pragma once

#include "core/session/session.h"

#include <QObject>
#include <QString>

#include <functional>

class QAction;
class QMenu;

namespace palpate {

class MainWindow;
class ViewLayout;

// File ▸ Open Session / Save Session / Save Session As: everything the user set up, in a `.palpate` file
// (core/session). Opening puts the volume back through MainWindow::openVolumeQuietly and then the transfer
// function, camera, render settings, deformation, crosshair and window layout on top of it.
class SessionActions : public QObject
{
    Q_OBJECT
public:
    // Asked for the new location of a volume that is not where the session says; empty: give up.
    using VolumeLocator = std::function<QString(const QString &missingPath)>;

    SessionActions(MainWindow *window, ViewLayout *layout);

    // Adds Open Session, Save Session and Save Session As to `menu` before `before` (null: at the end).
    void addTo(QMenu *menu, QAction *before);
    void setVolumeLocator(VolumeLocator locator) { m_locator = std::move(locator); }

    Session capture() const;
    // Without dialogs; false with the reason in *error. A failed open keeps the current state whenever the
    // failure is known before the volume is replaced (bad file, missing volume or deformation state).
    bool saveSession(const QString &path, QString *error);
    bool openSession(const QString &path, QString *error);
    QString currentPath() const { return m_path; }

    // The interactive forms: dialogs for the path and for errors.
    void openSessionInteractively(const QString &path);
    void showOpenDialog();
    void save();
    void saveAs();

Q_SIGNALS:
    void sessionOpened(const QString &path);
    void sessionSaved(const QString &path);

private:
    QString defaultLocate(const QString &missingPath);

    MainWindow *m_window;
    ViewLayout *m_layout;
    VolumeLocator m_locator;
    QString m_path;
};

} // namespace palpate
