// SPDX-License-Identifier: MIT
#include "ui/files/seriestablemodel.h"

#include <QDate>

namespace palpate {

SeriesTableModel::SeriesTableModel(QObject *parent) : QAbstractTableModel(parent) { }

void SeriesTableModel::setSeries(std::vector<DicomSeriesInfo> series)
{
    beginResetModel();
    m_series = std::move(series);
    endResetModel();
}

int SeriesTableModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_series.size());
}

int SeriesTableModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant SeriesTableModel::data(const QModelIndex &index, int role) const
{
    if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
        return {};
    const DicomSeriesInfo &s = m_series[std::size_t(index.row())];
    if (role == SeriesIdRole)
        return s.id;
    if (role == Qt::ToolTipRole)
        return QStringLiteral("%1\n%2 file(s)").arg(s.seriesInstanceUid).arg(s.files.size());
    if (role == Qt::TextAlignmentRole && (index.column() == Images || index.column() == SeriesNumber))
        return QVariant::fromValue(Qt::Alignment(Qt::AlignRight | Qt::AlignVCenter));
    if (role != Qt::DisplayRole)
        return {};
    switch (index.column()) {
    case Patient:
        return s.patientName.isEmpty() ? s.patientId : s.patientName;
    case StudyDate: {
        const QDate d = QDate::fromString(s.studyDate, QStringLiteral("yyyyMMdd"));
        return d.isValid() ? d.toString(Qt::ISODate) : s.studyDate;
    }
    case Description:
        return s.seriesDescription;
    case Modality:
        return s.modality;
    case Size:
        return QStringLiteral("%1 × %2 × %3").arg(s.columns).arg(s.rows).arg(s.sliceCount);
    case Images:
        return s.sliceCount;
    case SeriesNumber:
        return s.seriesNumber;
    default:
        return {};
    }
}

QVariant SeriesTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (role != Qt::DisplayRole || orientation != Qt::Horizontal)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
    case Patient:
        return tr("Patient");
    case StudyDate:
        return tr("Study date");
    case Description:
        return tr("Series description");
    case Modality:
        return tr("Modality");
    case Size:
        return tr("Dimensions");
    case Images:
        return tr("Images");
    case SeriesNumber:
        return tr("Series #");
    default:
        return {};
    }
}

} // namespace palpate
