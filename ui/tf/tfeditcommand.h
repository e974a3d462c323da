// SPDX-License-Identifier: MIT
#pragma once

#include "core/tf/transferfunction.h"

#include <QPointer>
#include <QUndoCommand>

namespace palpate {

class TfPointModel;

// One transfer-function edit (a drag, a table edit, a preset, a loaded file): it keeps the whole TF
// before and after. A TF is a few dozen points, so a copy is cheaper and surer than a delta, and undo
// gives back exactly the previous TF (operator==).
class TfEditCommand : public QUndoCommand
{
public:
    TfEditCommand(TfPointModel *model, TransferFunction before, TransferFunction after, const QString &text,
        QUndoCommand *parent = nullptr);

    void undo() override;
    void redo() override;

    const TransferFunction &before() const { return m_before; }
    const TransferFunction &after() const { return m_after; }

private:
    // The dock (and its model) may go before the shared stack does; then the command does nothing.
    QPointer<TfPointModel> m_model;
    TransferFunction m_before;
    TransferFunction m_after;
};

} // namespace palpate
