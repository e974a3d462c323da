// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/dicomseriesinfo.h"

#include <QAbstractTableModel>

#include <vector>

namespace palpate {

// The series a DICOM scan found, one row each, for the series browser.
class SeriesTableModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column { Patient, StudyDate, Description, Modality, Size, Images, SeriesNumber, ColumnCount };
    static constexpr int SeriesIdRole = Qt::UserRole + 1;

    explicit SeriesTableModel(QObject *parent = nullptr);

    void setSeries(std::vector<DicomSeriesInfo> series);
    const std::vector<DicomSeriesInfo> &series() const { return m_series; }

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    std::vector<DicomSeriesInfo> m_series;
};

} // namespace palpate
