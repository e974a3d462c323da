// SPDX-License-Identifier: MIT
#include "ui/deform/deformstrokecommand.h"

#include "ui/window/workspace.h"

namespace palpate {

namespace {
DeformationDelta strokeOnly(const Stroke &s)
{
    DeformationDelta d; // no nodes: the engine only logs or drops the stroke
    d.stroke = s;
    d.hasStroke = true;
    return d;
}
} // namespace

StrokeCommand::StrokeCommand(Workspace *workspace, DeformationDelta delta, std::vector<Stroke> strokes,
    const QString &text, QUndoCommand *parent)
    : QUndoCommand(text, parent), m_workspace(workspace), m_delta(std::move(delta)), m_strokes(std::move(strokes))
{
    m_delta.hasStroke = false;
}

void StrokeCommand::redo()
{
    if (m_applied || !m_workspace) {
        m_applied = false; // the stroke was applied live, while the user dragged
        return;
    }
    m_workspace->applyDeformationDelta(m_delta);
    for (const Stroke &s : m_strokes)
        m_workspace->applyDeformationDelta(strokeOnly(s));
}

void StrokeCommand::undo()
{
    if (!m_workspace)
        return;
    m_workspace->revertDeformationDelta(m_delta);
    for (auto it = m_strokes.rbegin(); it != m_strokes.rend(); ++it)
        m_workspace->revertDeformationDelta(strokeOnly(*it));
}

} // namespace palpate
