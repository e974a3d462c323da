// SPDX-License-Identifier: MIT
#include "ui/files/rawimportdialog.h"

#include "core/volume.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>

#include <cmath>

namespace palpate {

namespace {
const VoxelType kTypes[] = { VoxelType::UInt8, VoxelType::Int8, VoxelType::UInt16, VoxelType::Int16, VoxelType::UInt32,
    VoxelType::Int32, VoxelType::Float32 };
}

RawImportDialog::RawImportDialog(const QString &path, const RawParameters &known, QWidget *parent)
    : QDialog(parent), m_fileSize(QFileInfo(path).size())
{
    setObjectName(QStringLiteral("rawImportDialog"));
    setWindowTitle(tr("Import RAW volume"));
    auto *form = new QFormLayout;
    form->addRow(new QLabel(tr("<b>%1</b> (%2 bytes) has no header. Describe its voxels:")
                                .arg(QFileInfo(path).fileName().toHtmlEscaped())
                                .arg(m_fileSize),
        this));

    auto *dimRow = new QHBoxLayout;
    const char *axes[] = { "X", "Y", "Z" };
    for (int a = 0; a < 3; ++a) {
        m_dims[a] = new QSpinBox(this);
        m_dims[a]->setObjectName(QStringLiteral("rawDim%1").arg(QLatin1String(axes[a])));
        m_dims[a]->setRange(1, 65535);
        dimRow->addWidget(m_dims[a]);
        m_spacing[a] = new QDoubleSpinBox(this);
        m_spacing[a]->setObjectName(QStringLiteral("rawSpacing%1").arg(QLatin1String(axes[a])));
        m_spacing[a]->setRange(1e-4, 1e4);
        m_spacing[a]->setDecimals(4);
        m_spacing[a]->setSuffix(tr(" mm"));
    }
    form->addRow(tr("Dimensions (x fastest)"), dimRow);

    m_type = new QComboBox(this);
    m_type->setObjectName(QStringLiteral("rawType"));
    for (VoxelType t : kTypes)
        m_type->addItem(voxelTypeName(t), int(t));
    form->addRow(tr("Voxel type"), m_type);

    m_endian = new QComboBox(this);
    m_endian->setObjectName(QStringLiteral("rawEndian"));
    m_endian->addItem(tr("Little-endian (PC)"), false);
    m_endian->addItem(tr("Big-endian"), true);
    form->addRow(tr("Byte order"), m_endian);

    auto *skipRow = new QHBoxLayout;
    m_skip = new QSpinBox(this);
    m_skip->setObjectName(QStringLiteral("rawHeaderSkip"));
    m_skip->setRange(0, std::numeric_limits<int>::max());
    m_skip->setSuffix(tr(" bytes"));
    m_skipFromSize = new QPushButton(tr("Rest of file"), this);
    m_skipFromSize->setObjectName(QStringLiteral("rawSkipFromSize"));
    m_skipFromSize->setToolTip(tr("Take the header to be whatever the voxels leave at the start of the file"));
    skipRow->addWidget(m_skip);
    skipRow->addWidget(m_skipFromSize);
    form->addRow(tr("Header to skip"), skipRow);

    auto *spacingRow = new QHBoxLayout;
    for (auto *s : m_spacing)
        spacingRow->addWidget(s);
    form->addRow(tr("Spacing"), spacingRow);

    m_check = new QLabel(this);
    m_check->setObjectName(QStringLiteral("rawSizeCheck"));
    m_check->setWordWrap(true);
    form->addRow(m_check);

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel, this);
    buttons->setObjectName(QStringLiteral("rawButtons"));
    m_open = buttons->button(QDialogButtonBox::Open);
    m_open->setObjectName(QStringLiteral("rawOpenButton"));
    buttons->button(QDialogButtonBox::Cancel)->setObjectName(QStringLiteral("rawCancelButton"));
    form->addRow(buttons);
    setLayout(form);

    // Prefill: what the loader knows, else a cube of bytes when the file size allows one.
    const VoxelType type = known.type.value_or(VoxelType::UInt8);
    m_type->setCurrentIndex(m_type->findData(int(type)));
    m_endian->setCurrentIndex(known.bigEndian.value_or(false) ? 1 : 0);
    m_skip->setValue(int(std::min<std::int64_t>(known.headerSkip.value_or(0), std::numeric_limits<int>::max())));
    glm::ivec3 dims(1);
    if (known.dims) {
        dims = *known.dims;
    } else {
        const double n = double(m_fileSize - known.headerSkip.value_or(0)) / double(voxelTypeSize(type));
        const int side = int(std::lround(std::cbrt(n)));
        if (side > 0 && double(side) * side * side == n)
            dims = glm::ivec3(side);
    }
    const glm::dvec3 spacing = known.spacing.value_or(glm::dvec3(1.0));
    for (int a = 0; a < 3; ++a) {
        m_dims[a]->setValue(dims[a]);
        m_spacing[a]->setValue(spacing[a]);
        connect(m_dims[a], &QSpinBox::valueChanged, this, &RawImportDialog::update);
    }
    connect(m_type, &QComboBox::currentIndexChanged, this, &RawImportDialog::update);
    connect(m_skip, &QSpinBox::valueChanged, this, &RawImportDialog::update);
    connect(m_skipFromSize, &QPushButton::clicked, this, [this] {
        const qint64 rest = m_fileSize - voxelBytes();
        if (rest >= 0 && rest <= std::numeric_limits<int>::max())
            m_skip->setValue(int(rest));
    });
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    update();
}

qint64 RawImportDialog::voxelBytes() const
{
    const VoxelType t = VoxelType(m_type->currentData().toInt());
    return Volume::requiredBytes(glm::ivec3(m_dims[0]->value(), m_dims[1]->value(), m_dims[2]->value()), t);
}

bool RawImportDialog::consistent() const
{
    const qint64 need = voxelBytes();
    return need > 0 && need + m_skip->value() == m_fileSize;
}

void RawImportDialog::update()
{
    const qint64 need = voxelBytes();
    const qint64 have = m_fileSize - m_skip->value();
    if (consistent())
        m_check->setText(tr("The voxels fill the file exactly (%1 bytes).").arg(need));
    else if (need > have)
        m_check->setText(
            tr("These voxels need %1 bytes, but only %2 follow the header: too large.").arg(need).arg(have));
    else
        m_check->setText(tr("These voxels need %1 bytes, but %2 follow the header: %3 bytes left over.")
                             .arg(need)
                             .arg(have)
                             .arg(have - need));
    m_open->setEnabled(consistent());
    m_skipFromSize->setEnabled(need > 0 && need <= m_fileSize);
}

RawParameters RawImportDialog::parameters() const
{
    RawParameters p;
    p.dims = glm::ivec3(m_dims[0]->value(), m_dims[1]->value(), m_dims[2]->value());
    p.type = VoxelType(m_type->currentData().toInt());
    p.bigEndian = m_endian->currentData().toBool();
    p.headerSkip = m_skip->value();
    p.spacing = glm::dvec3(m_spacing[0]->value(), m_spacing[1]->value(), m_spacing[2]->value());
    return p;
}

std::optional<RawParameters> RawImportDialog::ask(QWidget *parent, const QString &path, const RawParameters &known)
{
    RawImportDialog dlg(path, known, parent);
    if (dlg.exec() != QDialog::Accepted)
        return std::nullopt;
    return dlg.parameters();
}

} // namespace palpate
