// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/deformationstate.h"

#include <QPointer>
#include <QUndoCommand>

#include <glm/glm.hpp>

#include <optional>

namespace palpate {

class Workspace;

// A change that replaces the whole field, as one undo step: a new grid resolution (redo resamples) or a loaded
// state (redo sets it). The state before is kept whole, because a resampled field cannot be turned back into
// the one it came from; undo restores it exactly, so the sparse stroke deltas below it on the stack, which
// name nodes of the old grid, stay valid.
class GridResolutionCommand : public QUndoCommand
{
public:
    // Resample to `nodes` (redo).
    GridResolutionCommand(Workspace *workspace, const glm::ivec3 &nodes, QUndoCommand *parent = nullptr);
    // Replace by `state` (redo), e.g. one loaded from a file.
    GridResolutionCommand(
        Workspace *workspace, DeformationState state, const QString &text, QUndoCommand *parent = nullptr);

    void undo() override;
    void redo() override;

    const DeformationState &before() const { return m_before; }
    // The change was made already (a load checks the fit by making it); the first redo() then does nothing.
    void setAlreadyApplied() { m_skipRedo = true; }

private:
    QPointer<Workspace> m_workspace;
    DeformationState m_before;
    glm::ivec3 m_nodes { 0 };
    std::optional<DeformationState> m_after; // set: replace by it; unset: resample to m_nodes
    bool m_skipRedo = false;
};

} // namespace palpate
