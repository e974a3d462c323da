// SPDX-License-Identifier: MIT
#include "ui/tf/tfcolordelegate.h"

#include <QColorDialog>
#include <QEvent>

namespace palpate {

QWidget *TfColorDelegate::createEditor(QWidget *parent, const QStyleOptionViewItem &, const QModelIndex &) const
{
    auto *dialog = new QColorDialog(parent);
    dialog->setObjectName(QStringLiteral("tfColorDialog"));
    dialog->setOption(QColorDialog::DontUseNativeDialog, true);
    dialog->setWindowTitle(tr("Control point colour"));
    // createEditor is const by Qt's signature, but the editor's signals must reach the view through us.
    auto *self = const_cast<TfColorDelegate *>(this);
    connect(dialog, &QDialog::accepted, self, [self, dialog] {
        Q_EMIT self->commitData(dialog);
        Q_EMIT self->closeEditor(dialog, QAbstractItemDelegate::NoHint);
    });
    connect(dialog, &QDialog::rejected, self,
        [self, dialog] { Q_EMIT self->closeEditor(dialog, QAbstractItemDelegate::RevertModelCache); });
    return dialog;
}

void TfColorDelegate::setEditorData(QWidget *editor, const QModelIndex &index) const
{
    if (auto *dialog = qobject_cast<QColorDialog *>(editor))
        dialog->setCurrentColor(index.data(Qt::EditRole).value<QColor>());
}

void TfColorDelegate::setModelData(QWidget *editor, QAbstractItemModel *model, const QModelIndex &index) const
{
    auto *dialog = qobject_cast<QColorDialog *>(editor);
    if (!dialog)
        return;
    const QColor c = dialog->currentColor();
    if (c.isValid() && c != index.data(Qt::EditRole).value<QColor>())
        model->setData(index, c, Qt::EditRole);
}

void TfColorDelegate::updateEditorGeometry(QWidget *, const QStyleOptionViewItem &, const QModelIndex &) const { }

bool TfColorDelegate::eventFilter(QObject *object, QEvent *event)
{
    // Qt's filter commits a window editor when it hides, which would also commit on Cancel; the
    // accepted/rejected connections made in createEditor decide instead.
    const bool focusOrHide = event->type() == QEvent::FocusOut || event->type() == QEvent::Hide;
    if (focusOrHide && qobject_cast<QColorDialog *>(object))
        return false;
    return QStyledItemDelegate::eventFilter(object, event);
}

} // namespace palpate
