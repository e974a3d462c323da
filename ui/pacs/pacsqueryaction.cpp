// SPDX-License-Identifier: MIT
#include "ui/pacs/pacsqueryaction.h"

#include "core/pacs/pacsserversettings.h"
#include "ui/pacs/pacsquerydialog.h"
#include "ui/window/mainwindow.h"

namespace palpate {

PacsQueryAction::PacsQueryAction(MainWindow *window) : QAction(tr("&Query/Retrieve…"), window), m_window(window)
{
    setObjectName(QStringLiteral("actionQueryRetrieve"));
    // Ctrl+Shift+R is Deformation ▸ Reset.
    setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_R));
    setToolTip(tr("Search a DICOM server (PACS) and retrieve a series"));
    connect(this, &QAction::triggered, this, &PacsQueryAction::showDialog);
}

PacsQueryDialog *PacsQueryAction::dialog() const
{
    return m_dialog;
}

void PacsQueryAction::showDialog()
{
    if (!m_dialog) {
        m_dialog = new PacsQueryDialog(m_window);
        connect(m_dialog, &PacsQueryDialog::seriesRetrieved, m_window,
            [this](const QString &folder) { m_window->openVolume(folder); });
    }
    // The servers may have changed in Preferences since the dialog was last shown.
    if (!m_dialog->isBusy())
        m_dialog->setServers(PacsServerSettings::load());
    m_dialog->show();
    m_dialog->raise();
    m_dialog->activateWindow();
}

} // namespace palpate
