// SPDX-License-Identifier: MIT
#include "ui/window/unsavedchangesguard.h"

#include "ui/window/workspace.h"

#include <QMessageBox>
#include <QPushButton>

namespace palpate {

UnsavedChangesGuard::UnsavedChangesGuard(QWidget *window, Workspace *workspace, std::function<bool()> save)
    : QObject(window), m_window(window), m_workspace(workspace), m_save(std::move(save))
{
    setObjectName(QStringLiteral("unsavedChangesGuard"));
}

bool UnsavedChangesGuard::confirm(const QString &what)
{
    if (!m_workspace->hasUnsavedChanges() || !m_workspace->volume())
        return true;
    ++m_prompts;
    QMessageBox box(QMessageBox::Warning, tr("Unsaved deformation"),
        tr("The deformation has changes that are not saved."), QMessageBox::NoButton, m_window);
    box.setObjectName(QStringLiteral("unsavedChangesBox"));
    box.setInformativeText(tr("Save the deformation state before you %1?").arg(what));
    box.setStandardButtons(QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    box.setDefaultButton(QMessageBox::Save);
    box.button(QMessageBox::Save)->setObjectName(QStringLiteral("unsavedSaveButton"));
    box.button(QMessageBox::Discard)->setObjectName(QStringLiteral("unsavedDiscardButton"));
    box.button(QMessageBox::Cancel)->setObjectName(QStringLiteral("unsavedCancelButton"));
    switch (box.exec()) {
    case QMessageBox::Save:
        return m_save && m_save(); // a cancelled or failed save keeps the work
    case QMessageBox::Discard:
        return true;
    default:
        return false;
    }
}

} // namespace palpate
