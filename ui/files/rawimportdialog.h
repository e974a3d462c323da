// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/loadoptions.h"

#include <QDialog>

#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace palpate {

// Asks what a headerless RAW file cannot say: dimensions, voxel type, byte order, header bytes to skip and
// spacing. Prefilled from what the loader already knows; Open is enabled only when skip + voxels fill the
// file exactly (formats.md §2b), and a button takes the header to be whatever the voxels leave over.
class RawImportDialog : public QDialog
{
    Q_OBJECT

public:
    RawImportDialog(const QString &path, const RawParameters &known, QWidget *parent = nullptr);

    RawParameters parameters() const;
    bool consistent() const; // skip + dims * type size == file size
    qint64 fileSize() const { return m_fileSize; }

    static std::optional<RawParameters> ask(QWidget *parent, const QString &path, const RawParameters &known);

private:
    void update();
    qint64 voxelBytes() const;

    qint64 m_fileSize = 0;
    QSpinBox *m_dims[3] = {};
    QComboBox *m_type = nullptr;
    QComboBox *m_endian = nullptr;
    QSpinBox *m_skip = nullptr;
    QDoubleSpinBox *m_spacing[3] = {};
    QLabel *m_check = nullptr;
    QPushButton *m_open = nullptr;
    QPushButton *m_skipFromSize = nullptr;
};

} // namespace palpate
