// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/chainmailparams.h"

#include <QPointer>
#include <QUndoCommand>

namespace palpate {

class Workspace;

// A change of the tissue limits (Deformation ▸ Tissue…) as an undo step. The limits shape strokes to come; the
// field stays as it is either way.
class DeformParamsCommand : public QUndoCommand
{
public:
    DeformParamsCommand(Workspace *workspace, const ChainMailParams &before, const ChainMailParams &after,
        QUndoCommand *parent = nullptr);

    void undo() override;
    void redo() override;

private:
    QPointer<Workspace> m_workspace;
    ChainMailParams m_before, m_after;
};

} // namespace palpate
