// SPDX-License-Identifier: MIT
#pragma once

#include "core/volume.h"

#include <QStringList>
#include <QWidget>

class QTableWidget;

namespace palpate {

// Key facts of the loaded volume: geometry, voxel type, then the tags in Volume::metadata (clinical keys
// such as Modality, PatientName and the window first) and the loader's warnings. Put it in a QDockWidget.
class MetadataPanel : public QWidget
{
    Q_OBJECT

public:
    explicit MetadataPanel(QWidget *parent = nullptr);

    void setVolume(const ConstVolumePtr &volume, const QString &source = {}, const QStringList &warnings = {});
    void clear();

    QTableWidget *table() const { return m_table; }
    // The value shown for a key ("Modality", "Dimensions", ...), empty when the row is absent.
    QString valueFor(const QString &key) const;

private:
    void addRow(const QString &key, const QString &value);

    QTableWidget *m_table = nullptr;
};

} // namespace palpate
