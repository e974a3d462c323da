// SPDX-License-Identifier: MIT
#pragma once

#include <QStyledItemDelegate>

namespace palpate {

// Edits a colour cell (EditRole QColor) with a QColorDialog. The dialog is the cell's editor, so the view
// manages it like any other editor (commit on OK, revert on Cancel or Escape) and it does not block.
class TfColorDelegate : public QStyledItemDelegate
{
    Q_OBJECT

public:
    using QStyledItemDelegate::QStyledItemDelegate;

    QWidget *createEditor(QWidget *parent, const QStyleOptionViewItem &option, const QModelIndex &index) const override;
    void setEditorData(QWidget *editor, const QModelIndex &index) const override;
    void setModelData(QWidget *editor, QAbstractItemModel *model, const QModelIndex &index) const override;
    // A dialog is a window of its own: it is not squeezed into the cell.
    void updateEditorGeometry(
        QWidget *editor, const QStyleOptionViewItem &option, const QModelIndex &index) const override;

protected:
    // Focus moves between the dialog's own window and others (the screen colour picker, the main window),
    // and the dialog hides on Cancel too: unlike an in-cell editor, neither means "done"; only OK commits.
    bool eventFilter(QObject *object, QEvent *event) override;
};

} // namespace palpate
