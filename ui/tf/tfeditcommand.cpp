// SPDX-License-Identifier: MIT
#include "ui/tf/tfeditcommand.h"

#include "ui/tf/tfpointmodel.h"

namespace palpate {

TfEditCommand::TfEditCommand(
    TfPointModel *model, TransferFunction before, TransferFunction after, const QString &text, QUndoCommand *parent)
    : QUndoCommand(text, parent), m_model(model), m_before(std::move(before)), m_after(std::move(after))
{
}

void TfEditCommand::undo()
{
    if (m_model)
        m_model->setTransferFunction(m_before);
}

void TfEditCommand::redo()
{
    // On the first push the model usually holds m_after already (the drag applied it live); skipping the
    // no-op keeps the table's editors and selection undisturbed.
    if (m_model && !(m_model->transferFunction() == m_after))
        m_model->setTransferFunction(m_after);
}

} // namespace palpate
