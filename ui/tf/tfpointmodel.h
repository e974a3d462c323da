// SPDX-License-Identifier: MIT
#pragma once

#include "core/tf/transferfunction.h"

#include <QAbstractTableModel>
#include <QColor>

class QUndoStack;

namespace palpate {

// The one model of a transfer function that the curve editor and the table both edit: one row per
// opacity/colour control point (value, opacity, colour columns); the stiffness curve rides along in the
// same TransferFunction. Every user edit becomes a TfEditCommand on the shared undo stack; a drag is
// bracketed by beginInteraction/endInteraction so the whole drag is one undo step.
class TfPointModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column { ValueColumn, OpacityColumn, ColorColumn, ColumnCount };

    explicit TfPointModel(QUndoStack *undoStack, QObject *parent = nullptr);

    const TransferFunction &transferFunction() const { return m_tf; }
    QUndoStack *undoStack() const { return m_undoStack; }

    // Replaces the TF without an undo entry (a new volume, or an undo command applying its state); ends
    // a drag in progress without a command.
    void setTransferFunction(const TransferFunction &tf);
    // One undoable edit from the current TF to `tf`; nothing is pushed when they are equal.
    void applyEdit(const TransferFunction &tf, const QString &text);

    // A live edit (mouse drag): updates go straight to the model, and endInteraction pushes one command
    // from the state at beginInteraction to the final state.
    void beginInteraction();
    void updateInteraction(const TransferFunction &tf);
    void endInteraction(const QString &text);
    bool isInteracting() const { return m_interacting; }

    // With edits disabled, setData and the edit calls do nothing. The owner turns them off while it is
    // being destroyed: closing a window commits an open cell editor, which must not push a command then.
    void setEditsEnabled(bool enabled) { m_editsEnabled = enabled; }
    bool editsEnabled() const { return m_editsEnabled; }

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex &index, const QVariant &value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex &index) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    bool removeRows(int row, int count, const QModelIndex &parent = {}) override;

    static QColor toQColor(const glm::vec3 &c);
    static glm::vec3 fromQColor(const QColor &c);

Q_SIGNALS:
    // Any change of the TF (points or stiffness), interactive or not.
    void transferFunctionChanged();
    // A drag ended (its command is on the stack, if it changed anything).
    void interactionFinished();

private:
    void replace(const TransferFunction &tf);

    QUndoStack *m_undoStack = nullptr;
    TransferFunction m_tf;
    TransferFunction m_interactionStart;
    bool m_interacting = false;
    bool m_editsEnabled = true;
};

} // namespace palpate
