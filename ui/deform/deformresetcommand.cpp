// SPDX-License-Identifier: MIT
#include "ui/deform/deformresetcommand.h"

#include "ui/window/workspace.h"

#include <QCoreApplication>

namespace palpate {

ResetDeformationCommand::ResetDeformationCommand(Workspace *workspace, QUndoCommand *parent)
    : QUndoCommand(QCoreApplication::translate("palpate::ResetDeformationCommand", "Reset deformation"), parent),
      m_workspace(workspace)
{
}

void ResetDeformationCommand::redo()
{
    if (!m_workspace)
        return;
    if (!m_done) {
        m_delta = m_workspace->resetDeformation();
        m_done = true;
    } else {
        m_workspace->applyDeformationDelta(m_delta);
    }
}

void ResetDeformationCommand::undo()
{
    if (m_workspace && m_done)
        m_workspace->revertDeformationDelta(m_delta);
}

} // namespace palpate
