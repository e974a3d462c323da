// SPDX-License-Identifier: MIT
#include "ui/deform/tissuedialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace palpate {

namespace {
const char *const kindNames[3] = { "Compression", "Stretch", "Shear" };
} // namespace

TissueDialog::TissueDialog(const ChainMailParams &params, QWidget *parent) : QDialog(parent), m_base(params)
{
    setObjectName(QStringLiteral("tissueDialog"));
    setWindowTitle(tr("Tissue"));
    auto *layout = new QVBoxLayout(this);
    auto *intro
        = new QLabel(tr("How far a link between two grid nodes may deform, in % of its length. A link takes the "
                        "limits of its softer end; bone at 0 % is rigid."),
            this);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    auto *grid = new QGridLayout;
    for (int k = 0; k < 3; ++k)
        grid->addWidget(new QLabel(tr(kindNames[k]), this), 0, k + 1);
    const QString classLabels[tissueClassCount]
        = { tr("Void (air)"), tr("Soft tissue"), tr("Stiff tissue"), tr("Bone") };
    for (int c = 0; c < tissueClassCount; ++c) {
        grid->addWidget(new QLabel(classLabels[c], this), c + 1, 0);
        const LinkLimits &l = params.tissue[std::size_t(c)];
        const double values[3] = { l.compression, l.stretch, l.shear };
        for (int k = 0; k < 3; ++k) {
            auto *s = new QDoubleSpinBox(this);
            s->setObjectName(QStringLiteral("%1%2Spin")
                                 .arg(QLatin1String(tissueClassName(TissueClass(c))), QLatin1String(kindNames[k])));
            s->setRange(0.0, k == 0 ? 99.0 : 1000.0);
            s->setDecimals(1);
            s->setSuffix(QStringLiteral(" %"));
            s->setValue(values[k] * 100.0);
            connect(s, &QDoubleSpinBox::valueChanged, this, &TissueDialog::updateValidity);
            grid->addWidget(s, c + 1, k + 1);
            m_spins[std::size_t(c)][std::size_t(k)] = s;
        }
    }
    layout->addLayout(grid);
    auto *form = new QFormLayout;
    m_relax = new QSpinBox(this);
    m_relax->setObjectName(QStringLiteral("relaxSpin"));
    m_relax->setRange(0, 1000);
    m_relax->setValue(params.relaxIterations);
    m_settle = new QSpinBox(this);
    m_settle->setObjectName(QStringLiteral("settleSpin"));
    m_settle->setRange(0, 1000);
    m_settle->setValue(params.settleIterations);
    m_pin = new QCheckBox(tr("Pin the box faces"), this);
    m_pin->setObjectName(QStringLiteral("pinBorderCheck"));
    m_pin->setChecked(params.pinBorder);
    form->addRow(tr("Relaxation sweeps per drag step"), m_relax);
    form->addRow(tr("Relaxation sweeps after release"), m_settle);
    form->addRow(m_pin);
    layout->addLayout(form);
    m_warning = new QLabel(this);
    m_warning->setObjectName(QStringLiteral("tissueWarning"));
    m_warning->setWordWrap(true);
    layout->addWidget(m_warning);
    m_buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(m_buttons);
    updateValidity();
}

ChainMailParams TissueDialog::params() const
{
    ChainMailParams p = m_base;
    for (int c = 0; c < tissueClassCount; ++c) {
        const auto &s = m_spins[std::size_t(c)];
        p.tissue[std::size_t(c)] = LinkLimits { s[0]->value() / 100.0, s[1]->value() / 100.0, s[2]->value() / 100.0 };
    }
    p.relaxIterations = m_relax->value();
    p.settleIterations = m_settle->value();
    p.pinBorder = m_pin->isChecked();
    return p;
}

void TissueDialog::updateValidity()
{
    const ChainMailParams p = params();
    const bool ok = p.isValid() && p.isInvertible();
    m_warning->setText(ok ? QString()
                          : tr("These limits would let the tissue fold over: the largest compression plus twice the "
                               "shear of each class must stay below 100 %."));
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(ok);
}

} // namespace palpate
