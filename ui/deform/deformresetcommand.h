// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/nodedelta.h"

#include <QPointer>
#include <QUndoCommand>

namespace palpate {

class Workspace;

// Deformation ▸ Reset as an undo step: its first redo() resets, keeping the sparse delta of the nodes it zeroed;
// undo gives them back, later redos replay the delta.
class ResetDeformationCommand : public QUndoCommand
{
public:
    explicit ResetDeformationCommand(Workspace *workspace, QUndoCommand *parent = nullptr);

    void undo() override;
    void redo() override;

private:
    QPointer<Workspace> m_workspace;
    DeformationDelta m_delta;
    bool m_done = false;
};

} // namespace palpate
