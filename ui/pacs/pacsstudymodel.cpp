// SPDX-License-Identifier: MIT
#include "ui/pacs/pacsstudymodel.h"

#include <QDate>

namespace palpate {

namespace {

// internalId 0 marks a study row; a series row carries its study's row + 1.
constexpr quintptr kStudyRow = 0;

int totalInstances(const PacsStudy &s)
{
    int total = 0;
    for (const PacsSeries &r : s.series) {
        if (r.instances < 0)
            return -1;
        total += r.instances;
    }
    return total;
}

QString instancesText(int n)
{
    return n >= 0 ? QString::number(n) : QStringLiteral("?");
}

} // namespace

PacsStudyModel::PacsStudyModel(QObject *parent) : QAbstractItemModel(parent) { }

void PacsStudyModel::setStudies(QList<PacsStudy> studies)
{
    beginResetModel();
    m_studies = std::move(studies);
    endResetModel();
}

const PacsStudy *PacsStudyModel::studyAt(const QModelIndex &index) const
{
    if (!index.isValid() || index.model() != this)
        return nullptr;
    const int study = index.internalId() == kStudyRow ? index.row() : int(index.internalId() - 1);
    return study >= 0 && study < m_studies.size() ? &m_studies[study] : nullptr;
}

const PacsSeries *PacsStudyModel::seriesAt(const QModelIndex &index) const
{
    if (!index.isValid() || index.model() != this || index.internalId() == kStudyRow)
        return nullptr;
    const PacsStudy *s = studyAt(index);
    return s && index.row() < s->series.size() ? &s->series[index.row()] : nullptr;
}

QModelIndex PacsStudyModel::index(int row, int column, const QModelIndex &parent) const
{
    if (!hasIndex(row, column, parent))
        return {};
    if (!parent.isValid())
        return createIndex(row, column, kStudyRow);
    return createIndex(row, column, quintptr(parent.row()) + 1);
}

QModelIndex PacsStudyModel::parent(const QModelIndex &child) const
{
    if (!child.isValid() || child.internalId() == kStudyRow)
        return {};
    return createIndex(int(child.internalId() - 1), 0, kStudyRow);
}

int PacsStudyModel::rowCount(const QModelIndex &parent) const
{
    if (!parent.isValid())
        return int(m_studies.size());
    if (parent.column() != 0 || parent.internalId() != kStudyRow)
        return 0;
    return parent.row() < m_studies.size() ? int(m_studies[parent.row()].series.size()) : 0;
}

int PacsStudyModel::columnCount(const QModelIndex &) const
{
    return ColumnCount;
}

QVariant PacsStudyModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid())
        return {};
    if (const PacsSeries *series = seriesAt(index)) {
        if (role == StudyUidRole)
            return studyAt(index)->studyUid;
        return seriesData(*series, index.column(), role);
    }
    if (const PacsStudy *study = studyAt(index))
        return studyData(*study, index.column(), role);
    return {};
}

QVariant PacsStudyModel::studyData(const PacsStudy &s, int column, int role) const
{
    switch (role) {
    case StudyUidRole:
        return s.studyUid;
    case SeriesUidRole:
        return QString();
    case InstancesRole:
        return totalInstances(s);
    case Qt::ToolTipRole:
        return tr("Study %1").arg(s.studyUid);
    case SortRole:
        if (column == Instances)
            return totalInstances(s);
        if (column == StudyDate)
            return s.studyDate + s.studyTime;
        break;
    case Qt::DisplayRole:
        break;
    default:
        return {};
    }
    switch (column) {
    case Patient:
        return displayName(s.patientName);
    case PatientId:
        return s.patientId;
    case StudyDate:
        return displayDate(s.studyDate);
    case Description:
        return s.studyDescription;
    case Modality:
        return s.modalitiesInStudy;
    case Instances:
        return instancesText(totalInstances(s));
    case Accession:
        return s.accessionNumber;
    default:
        return {};
    }
}

QVariant PacsStudyModel::seriesData(const PacsSeries &s, int column, int role) const
{
    switch (role) {
    case SeriesUidRole:
        return s.seriesUid;
    case InstancesRole:
        return s.instances;
    case Qt::ToolTipRole:
        return tr("Series %1").arg(s.seriesUid);
    case SortRole:
        if (column == Instances)
            return s.instances;
        if (column == Patient)
            return s.seriesNumber.toInt();
        break;
    case Qt::DisplayRole:
        break;
    default:
        return {};
    }
    switch (column) {
    case Patient:
        return s.seriesNumber.isEmpty() ? tr("Series") : tr("Series %1").arg(s.seriesNumber);
    case Description:
        return s.seriesDescription;
    case Modality:
        return s.modality;
    case Instances:
        return instancesText(s.instances);
    default:
        return QString();
    }
}

QVariant PacsStudyModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Patient:
        return tr("Patient / series");
    case PatientId:
        return tr("Patient ID");
    case StudyDate:
        return tr("Date");
    case Description:
        return tr("Description");
    case Modality:
        return tr("Modality");
    case Instances:
        return tr("Instances");
    case Accession:
        return tr("Accession");
    default:
        return {};
    }
}

QString PacsStudyModel::displayName(const QString &personName)
{
    // PN: family^given^middle^prefix^suffix, with "=" between alphabetic, ideographic and phonetic groups.
    QStringList parts = personName.section(u'=', 0, 0).split(u'^');
    while (!parts.isEmpty() && parts.back().trimmed().isEmpty())
        parts.removeLast();
    if (parts.size() <= 1)
        return parts.value(0).trimmed();
    const QString family = parts.takeFirst().trimmed();
    QStringList rest;
    for (const QString &p : parts) {
        if (!p.trimmed().isEmpty())
            rest << p.trimmed();
    }
    return rest.isEmpty() ? family : family + QStringLiteral(", ") + rest.join(u' ');
}

QString PacsStudyModel::displayDate(const QString &dicomDate)
{
    const QDate d = QDate::fromString(dicomDate, QStringLiteral("yyyyMMdd"));
    return d.isValid() ? d.toString(Qt::ISODate) : dicomDate;
}

} // namespace palpate
