// SPDX-License-Identifier: MIT
#include "ui/files/metadatapanel.h"

#include <QHeaderView>
#include <QTableWidget>
#include <QVBoxLayout>

namespace palpate {

namespace {

QString vec(const glm::dvec3 &v)
{
    return QStringLiteral("%1, %2, %3").arg(v.x, 0, 'g', 6).arg(v.y, 0, 'g', 6).arg(v.z, 0, 'g', 6);
}

// Tags a clinician looks for first, in reading order; everything else follows alphabetically.
const char *const kFirstKeys[]
    = { "Format", "Modality", "PatientName", "PatientID", "StudyDate", "StudyDescription", "SeriesDescription",
          "SeriesNumber", "Manufacturer", "Units", "WindowCenter", "WindowWidth", "RescaleSlope", "RescaleIntercept" };

} // namespace

MetadataPanel::MetadataPanel(QWidget *parent) : QWidget(parent), m_table(new QTableWidget(0, 2, this))
{
    setObjectName(QStringLiteral("metadataPanel"));
    m_table->setObjectName(QStringLiteral("metadataTable"));
    m_table->setHorizontalHeaderLabels({ tr("Tag"), tr("Value") });
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_table);
}

void MetadataPanel::clear()
{
    m_table->setRowCount(0);
}

void MetadataPanel::addRow(const QString &key, const QString &value)
{
    const int row = m_table->rowCount();
    m_table->insertRow(row);
    m_table->setItem(row, 0, new QTableWidgetItem(key));
    auto *item = new QTableWidgetItem(value);
    item->setToolTip(value);
    m_table->setItem(row, 1, item);
}

void MetadataPanel::setVolume(const ConstVolumePtr &volume, const QString &source, const QStringList &warnings)
{
    clear();
    if (!volume)
        return;
    const VolumeGeometry &g = volume->geometry();
    if (!source.isEmpty())
        addRow(tr("Source"), source);
    addRow(tr("Dimensions"), QStringLiteral("%1 × %2 × %3").arg(g.dims.x).arg(g.dims.y).arg(g.dims.z));
    addRow(tr("Voxel type"), voxelTypeName(volume->voxelType()));
    addRow(tr("Spacing (mm)"), vec(g.spacing));
    addRow(tr("Origin (LPS mm)"), vec(g.origin));
    addRow(tr("Direction"),
        QStringLiteral("[%1] [%2] [%3]").arg(vec(g.direction[0]), vec(g.direction[1]), vec(g.direction[2])));
    addRow(tr("Value range"),
        QStringLiteral("%1 … %2").arg(volume->minValue(), 0, 'g', 6).arg(volume->maxValue(), 0, 'g', 6));
    QMap<QString, QString> rest = volume->metadata;
    for (const char *k : kFirstKeys) {
        const QString key = QString::fromLatin1(k);
        if (rest.contains(key))
            addRow(key, rest.take(key));
    }
    for (auto it = rest.cbegin(); it != rest.cend(); ++it)
        addRow(it.key(), it.value());
    for (const QString &w : warnings)
        addRow(tr("Warning"), w);
    m_table->resizeColumnToContents(0);
}

QString MetadataPanel::valueFor(const QString &key) const
{
    for (int r = 0; r < m_table->rowCount(); ++r) {
        if (m_table->item(r, 0)->text() == key)
            return m_table->item(r, 1)->text();
    }
    return {};
}

} // namespace palpate
