// SPDX-License-Identifier: MIT
#include "ui/tf/tfpointmodel.h"

#include "ui/tf/tfeditcommand.h"

#include <QUndoStack>

#include <algorithm>
#include <cmath>

namespace palpate {

TfPointModel::TfPointModel(QUndoStack *undoStack, QObject *parent) : QAbstractTableModel(parent), m_undoStack(undoStack)
{
    Q_ASSERT(undoStack);
}

QColor TfPointModel::toQColor(const glm::vec3 &c)
{
    return QColor::fromRgbF(std::clamp(c.r, 0.0f, 1.0f), std::clamp(c.g, 0.0f, 1.0f), std::clamp(c.b, 0.0f, 1.0f));
}

glm::vec3 TfPointModel::fromQColor(const QColor &c)
{
    const QColor rgb = c.toRgb();
    return { float(rgb.redF()), float(rgb.greenF()), float(rgb.blueF()) };
}

void TfPointModel::setTransferFunction(const TransferFunction &tf)
{
    // An undo (or a new volume) in the middle of a drag wins: the rest of the drag is ignored, so the
    // drag's command cannot overwrite what the user just undid.
    m_interacting = false;
    replace(tf);
}

void TfPointModel::applyEdit(const TransferFunction &tf, const QString &text)
{
    if (!m_editsEnabled || tf == m_tf)
        return;
    m_undoStack->push(new TfEditCommand(this, m_tf, tf, text));
}

void TfPointModel::beginInteraction()
{
    if (!m_editsEnabled)
        return;
    m_interactionStart = m_tf;
    m_interacting = true;
}

void TfPointModel::updateInteraction(const TransferFunction &tf)
{
    if (m_interacting && !(tf == m_tf))
        replace(tf);
}

void TfPointModel::endInteraction(const QString &text)
{
    if (!m_interacting)
        return;
    m_interacting = false;
    if (!(m_tf == m_interactionStart))
        m_undoStack->push(new TfEditCommand(this, m_interactionStart, m_tf, text));
    Q_EMIT interactionFinished();
}

// Tells the views as precisely as it can what changed, so the table keeps its selection and scroll
// position across drags: equal row count -> dataChanged, one contiguous insert/remove -> rows signals.
void TfPointModel::replace(const TransferFunction &tf)
{
    const auto &oldPts = m_tf.points();
    const auto &newPts = tf.points();
    const int oldN = int(oldPts.size());
    const int newN = int(newPts.size());
    const bool pointsEqual = oldPts == newPts;
    if (oldN == newN) {
        m_tf = tf;
        if (!pointsEqual && newN > 0)
            Q_EMIT dataChanged(index(0, 0), index(newN - 1, ColumnCount - 1));
    } else {
        int prefix = 0;
        while (prefix < std::min(oldN, newN) && oldPts[std::size_t(prefix)] == newPts[std::size_t(prefix)])
            ++prefix;
        const int k = std::abs(newN - oldN);
        const auto &longer = newN > oldN ? newPts : oldPts;
        const auto &shorter = newN > oldN ? oldPts : newPts;
        const bool suffixMatches = std::equal(shorter.begin() + prefix, shorter.end(), longer.begin() + prefix + k);
        if (!suffixMatches) {
            beginResetModel();
            m_tf = tf;
            endResetModel();
        } else if (newN > oldN) {
            beginInsertRows({}, prefix, prefix + k - 1);
            m_tf = tf;
            endInsertRows();
        } else {
            beginRemoveRows({}, prefix, prefix + k - 1);
            m_tf = tf;
            endRemoveRows();
        }
    }
    Q_EMIT transferFunctionChanged();
}

int TfPointModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_tf.points().size());
}

int TfPointModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant TfPointModel::data(const QModelIndex &index, int role) const
{
    if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
        return {};
    const TfPoint &p = m_tf.points()[std::size_t(index.row())];
    switch (index.column()) {
    case ValueColumn:
        if (role == Qt::DisplayRole || role == Qt::EditRole)
            return p.value;
        break;
    case OpacityColumn:
        if (role == Qt::DisplayRole || role == Qt::EditRole)
            return p.opacity;
        break;
    case ColorColumn:
        if (role == Qt::DisplayRole || role == Qt::ToolTipRole)
            return toQColor(p.color).name();
        if (role == Qt::EditRole || role == Qt::DecorationRole)
            return toQColor(p.color);
        break;
    default:
        break;
    }
    return {};
}

bool TfPointModel::setData(const QModelIndex &index, const QVariant &value, int role)
{
    if (!m_editsEnabled || role != Qt::EditRole
        || !checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
        return false;
    TfPoint p = m_tf.points()[std::size_t(index.row())];
    QString text;
    switch (index.column()) {
    case ValueColumn:
    case OpacityColumn: {
        bool ok = false;
        const double d = value.toDouble(&ok);
        if (!ok || !std::isfinite(d))
            return false;
        if (index.column() == ValueColumn) {
            p.value = d;
            text = tr("Set transfer function point value");
        } else {
            p.opacity = std::clamp(d, 0.0, 1.0);
            text = tr("Set transfer function point opacity");
        }
        break;
    }
    case ColorColumn: {
        const QColor c = value.metaType().id() == QMetaType::QColor ? value.value<QColor>() : QColor(value.toString());
        if (!c.isValid())
            return false;
        p.color = fromQColor(c);
        text = tr("Set transfer function point colour");
        break;
    }
    default:
        return false;
    }
    TransferFunction tf = m_tf;
    tf.setPoint(index.row(), p);
    applyEdit(tf, text);
    return true;
}

Qt::ItemFlags TfPointModel::flags(const QModelIndex &index) const
{
    if (!index.isValid())
        return Qt::NoItemFlags;
    return Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable | Qt::ItemNeverHasChildren;
}

QVariant TfPointModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (role != Qt::DisplayRole)
        return {};
    if (orientation == Qt::Vertical)
        return section + 1;
    switch (section) {
    case ValueColumn:
        return tr("Value");
    case OpacityColumn:
        return tr("Opacity");
    case ColorColumn:
        return tr("Colour");
    default:
        return {};
    }
}

bool TfPointModel::removeRows(int row, int count, const QModelIndex &parent)
{
    if (!m_editsEnabled || parent.isValid() || row < 0 || count <= 0 || row + count > rowCount())
        return false;
    TransferFunction tf = m_tf;
    for (int i = 0; i < count; ++i)
        tf.removePoint(row);
    applyEdit(tf, count == 1 ? tr("Remove transfer function point") : tr("Remove transfer function points"));
    return true;
}

} // namespace palpate
