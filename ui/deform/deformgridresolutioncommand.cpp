// SPDX-License-Identifier: MIT
#include "ui/deform/deformgridresolutioncommand.h"

#include "ui/window/workspace.h"

#include <QCoreApplication>
#include <QLoggingCategory>

Q_LOGGING_CATEGORY(lcDeformCommand, "palpate.ui.deformcommand")

namespace palpate {

GridResolutionCommand::GridResolutionCommand(Workspace *workspace, const glm::ivec3 &nodes, QUndoCommand *parent)
    : QUndoCommand(QCoreApplication::translate("palpate::GridResolutionCommand", "Deformation grid %1×%2×%3")
                       .arg(nodes.x)
                       .arg(nodes.y)
                       .arg(nodes.z),
        parent),
      m_workspace(workspace), m_before(workspace->deformation().state()), m_nodes(nodes)
{
}

GridResolutionCommand::GridResolutionCommand(
    Workspace *workspace, DeformationState state, const QString &text, QUndoCommand *parent)
    : QUndoCommand(text, parent), m_workspace(workspace), m_before(workspace->deformation().state()),
      m_nodes(state.field.nodes()), m_after(std::move(state))
{
}

void GridResolutionCommand::redo()
{
    if (!m_workspace)
        return;
    if (m_skipRedo) {
        m_skipRedo = false;
        return;
    }
    if (!m_after) {
        m_workspace->setDeformationResolution(m_nodes);
        return;
    }
    QString error;
    if (!m_workspace->setDeformationState(*m_after, &error))
        qCWarning(lcDeformCommand) << "redo of" << text() << "failed:" << error; // checked before the push
}

void GridResolutionCommand::undo()
{
    if (!m_workspace)
        return;
    QString error;
    if (!m_workspace->setDeformationState(m_before, &error))
        qCWarning(lcDeformCommand) << "undo of" << text() << "failed:" << error; // it was the engine's own state
}

} // namespace palpate
