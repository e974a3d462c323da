// SPDX-License-Identifier: MIT
#pragma once

#include <QAction>
#include <QPointer>

namespace palpate {

class MainWindow;
class PacsQueryDialog;

// File ▸ Query/Retrieve… (Ctrl+Alt+R): opens the query dialog (modeless, so the volume stays usable while a
// series arrives) with the servers from Preferences; a retrieved series opens through MainWindow::openVolume,
// like a folder, and so lands in File ▸ Open Recent.
class PacsQueryAction : public QAction
{
    Q_OBJECT
public:
    explicit PacsQueryAction(MainWindow *window);

    PacsQueryDialog *dialog() const; // null until first shown

private:
    void showDialog();

    MainWindow *m_window;
    QPointer<PacsQueryDialog> m_dialog;
};

} // namespace palpate
