// SPDX-License-Identifier: MIT
#pragma once

#include <QStyledItemDelegate>

namespace palpate {

// A QDoubleSpinBox editor with a range and precision fit for the column (the default editor has two
// decimals, which would round opacities like 0.005 away).
class TfNumberDelegate : public QStyledItemDelegate
{
    Q_OBJECT

public:
    TfNumberDelegate(double minimum, double maximum, int decimals, double step, QObject *parent = nullptr);

    QWidget *createEditor(QWidget *parent, const QStyleOptionViewItem &option, const QModelIndex &index) const override;
    void setEditorData(QWidget *editor, const QModelIndex &index) const override;
    // Leaves the model alone when the user did not change the number, so opening and closing an editor
    // neither rounds the value to the spin box's decimals nor adds an undo step.
    void setModelData(QWidget *editor, QAbstractItemModel *model, const QModelIndex &index) const override;

private:
    double m_minimum;
    double m_maximum;
    int m_decimals;
    double m_step;
};

} // namespace palpate
