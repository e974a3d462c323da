// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/dicomseriesinfo.h"

#include <QDialog>

#include <optional>
#include <vector>

class QTableView;
class QDialogButtonBox;

namespace palpate {

class SeriesTableModel;

// Lets the user pick one of the series a DICOM folder or DICOMDIR holds. The largest series is preselected;
// double-clicking a row accepts it.
class SeriesBrowserDialog : public QDialog
{
    Q_OBJECT

public:
    SeriesBrowserDialog(std::vector<DicomSeriesInfo> series, QWidget *parent = nullptr);

    QString selectedSeriesId() const;
    SeriesTableModel *model() const { return m_model; }

    // Shows the dialog modally; the chosen DicomSeriesInfo::id, or nullopt when cancelled.
    static std::optional<QString> choose(QWidget *parent, std::vector<DicomSeriesInfo> series);

private:
    void updateButtons();

    SeriesTableModel *m_model = nullptr;
    QTableView *m_view = nullptr;
    QDialogButtonBox *m_buttons = nullptr;
};

} // namespace palpate
