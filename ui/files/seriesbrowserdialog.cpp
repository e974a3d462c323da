// SPDX-License-Identifier: MIT
#include "ui/files/seriesbrowserdialog.h"

#include "ui/files/seriestablemodel.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>

namespace palpate {

SeriesBrowserDialog::SeriesBrowserDialog(std::vector<DicomSeriesInfo> series, QWidget *parent)
    : QDialog(parent), m_model(new SeriesTableModel(this)), m_view(new QTableView(this)),
      m_buttons(new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel, this))
{
    setObjectName(QStringLiteral("seriesBrowserDialog"));
    setWindowTitle(tr("Choose a DICOM series"));
    const int count = int(series.size());
    m_model->setSeries(std::move(series));

    auto *label = new QLabel(tr("This folder holds %n series. Choose the one to open:", nullptr, count), this);
    m_view->setObjectName(QStringLiteral("seriesTable"));
    m_view->setModel(m_model);
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setSelectionMode(QAbstractItemView::SingleSelection);
    m_view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_view->setSortingEnabled(false);
    m_view->verticalHeader()->hide();
    m_view->horizontalHeader()->setSectionResizeMode(SeriesTableModel::Description, QHeaderView::Stretch);
    m_view->resizeColumnsToContents();
    m_buttons->setObjectName(QStringLiteral("seriesButtons"));
    m_buttons->button(QDialogButtonBox::Open)->setObjectName(QStringLiteral("seriesOpenButton"));
    m_buttons->button(QDialogButtonBox::Cancel)->setObjectName(QStringLiteral("seriesCancelButton"));

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(label);
    layout->addWidget(m_view);
    layout->addWidget(m_buttons);
    resize(760, 360);

    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_view, &QTableView::doubleClicked, this, [this](const QModelIndex &i) {
        if (i.isValid())
            accept();
    });
    connect(
        m_view->selectionModel(), &QItemSelectionModel::selectionChanged, this, &SeriesBrowserDialog::updateButtons);

    // The biggest series is usually the diagnostic one; localizers and scouts are small.
    const auto &all = m_model->series();
    if (!all.empty()) {
        const auto best = std::max_element(all.begin(), all.end(), [](const auto &a, const auto &b) {
            return std::int64_t(a.sliceCount) * a.rows * a.columns < std::int64_t(b.sliceCount) * b.rows * b.columns;
        });
        m_view->selectRow(int(best - all.begin()));
    }
    updateButtons();
}

QString SeriesBrowserDialog::selectedSeriesId() const
{
    const QModelIndexList rows = m_view->selectionModel()->selectedRows();
    return rows.isEmpty() ? QString() : rows.first().data(SeriesTableModel::SeriesIdRole).toString();
}

void SeriesBrowserDialog::updateButtons()
{
    m_buttons->button(QDialogButtonBox::Open)->setEnabled(!selectedSeriesId().isEmpty());
}

std::optional<QString> SeriesBrowserDialog::choose(QWidget *parent, std::vector<DicomSeriesInfo> series)
{
    SeriesBrowserDialog dlg(std::move(series), parent);
    if (dlg.exec() != QDialog::Accepted || dlg.selectedSeriesId().isEmpty())
        return std::nullopt;
    return dlg.selectedSeriesId();
}

} // namespace palpate
