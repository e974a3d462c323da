// SPDX-License-Identifier: MIT
#include "ui/tf/tfnumberdelegate.h"

#include <QDoubleSpinBox>

namespace palpate {

namespace {
constexpr auto kShownProperty = "tfShownValue";
}

TfNumberDelegate::TfNumberDelegate(double minimum, double maximum, int decimals, double step, QObject *parent)
    : QStyledItemDelegate(parent), m_minimum(minimum), m_maximum(maximum), m_decimals(decimals), m_step(step)
{
}

QWidget *TfNumberDelegate::createEditor(QWidget *parent, const QStyleOptionViewItem &, const QModelIndex &) const
{
    auto *spin = new QDoubleSpinBox(parent);
    spin->setObjectName(QStringLiteral("tfNumberEditor"));
    spin->setFrame(false);
    spin->setDecimals(m_decimals);
    spin->setRange(m_minimum, m_maximum);
    spin->setSingleStep(m_step);
    spin->setKeyboardTracking(false);
    return spin;
}

void TfNumberDelegate::setEditorData(QWidget *editor, const QModelIndex &index) const
{
    auto *spin = qobject_cast<QDoubleSpinBox *>(editor);
    if (!spin)
        return;
    spin->setValue(index.data(Qt::EditRole).toDouble());
    spin->setProperty(kShownProperty, spin->value());
}

void TfNumberDelegate::setModelData(QWidget *editor, QAbstractItemModel *model, const QModelIndex &index) const
{
    auto *spin = qobject_cast<QDoubleSpinBox *>(editor);
    if (!spin)
        return;
    spin->interpretText();
    if (spin->property(kShownProperty).toDouble() == spin->value())
        return;
    model->setData(index, spin->value(), Qt::EditRole);
}

} // namespace palpate
