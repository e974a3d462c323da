// SPDX-License-Identifier: MIT
#include "ui/deform/deformparamscommand.h"

#include "ui/window/workspace.h"

#include <QCoreApplication>

namespace palpate {

DeformParamsCommand::DeformParamsCommand(
    Workspace *workspace, const ChainMailParams &before, const ChainMailParams &after, QUndoCommand *parent)
    : QUndoCommand(QCoreApplication::translate("palpate::DeformParamsCommand", "Change tissue limits"), parent),
      m_workspace(workspace), m_before(before), m_after(after)
{
}

void DeformParamsCommand::undo()
{
    if (m_workspace)
        m_workspace->setDeformationParams(m_before);
}

void DeformParamsCommand::redo()
{
    if (m_workspace)
        m_workspace->setDeformationParams(m_after);
}

} // namespace palpate
