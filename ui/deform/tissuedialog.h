// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/chainmailparams.h"

#include <QDialog>

#include <array>

class QCheckBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace palpate {

// Deformation ▸ Tissue…: the ChainMail limits of each tissue class (void, soft, stiff, bone) as percentages of
// the link length, the relaxation sweeps per drag step and after release, and whether the box faces are pinned.
// OK stays disabled, with the reason shown, while the limits would let the field fold (ChainMailParams::
// isInvertible).
class TissueDialog : public QDialog
{
    Q_OBJECT

public:
    explicit TissueDialog(const ChainMailParams &params, QWidget *parent = nullptr);
    ChainMailParams params() const;

private:
    void updateValidity();

    ChainMailParams m_base;
    std::array<std::array<QDoubleSpinBox *, 3>, tissueClassCount> m_spins {};
    QSpinBox *m_relax = nullptr;
    QSpinBox *m_settle = nullptr;
    QCheckBox *m_pin = nullptr;
    QLabel *m_warning = nullptr;
    QDialogButtonBox *m_buttons = nullptr;
};

} // namespace palpate
