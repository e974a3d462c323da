// SPDX-License-Identifier: MIT
#pragma once

#include "core/pacs/pacsstudy.h"

#include <QAbstractItemModel>

namespace palpate {

// The query's answer as a tree: one row per study (patient, ID, date, description, modalities, instances,
// accession), its series as children (number, description, modality, instances). Read-only; the dialog sorts it
// through a QSortFilterProxyModel on SortRole.
class PacsStudyModel : public QAbstractItemModel
{
    Q_OBJECT
public:
    enum Column { Patient, PatientId, StudyDate, Description, Modality, Instances, Accession, ColumnCount };
    enum Role {
        StudyUidRole = Qt::UserRole + 1,
        SeriesUidRole, // empty on a study row
        InstancesRole, // int, -1 when the server did not say
        SortRole, // numbers as numbers, text as text
    };

    explicit PacsStudyModel(QObject *parent = nullptr);

    void setStudies(QList<PacsStudy> studies);
    const QList<PacsStudy> &studies() const { return m_studies; }
    // The study a row (either level) belongs to, and the series a series row is; nullptr otherwise.
    const PacsStudy *studyAt(const QModelIndex &index) const;
    const PacsSeries *seriesAt(const QModelIndex &index) const;

    QModelIndex index(int row, int column, const QModelIndex &parent = {}) const override;
    QModelIndex parent(const QModelIndex &child) const override;
    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    // "DOE^JOHN^^^" as "DOE, JOHN"; "20260315" as "2026-03-15".
    static QString displayName(const QString &personName);
    static QString displayDate(const QString &dicomDate);

private:
    QVariant studyData(const PacsStudy &s, int column, int role) const;
    QVariant seriesData(const PacsSeries &s, int column, int role) const;

    QList<PacsStudy> m_studies;
};

} // namespace palpate
