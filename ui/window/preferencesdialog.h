// SPDX-License-Identifier: MIT
#pragma once

#include "ui/window/preferences.h"

#include <QDialog>

class QDoubleSpinBox;
class QPushButton;
class QSpinBox;

namespace palpate {
class PacsServersPage;
}

namespace palpate {

// Edit ▸ Preferences: the values of Preferences; the caller saves and applies them on accept.
class PreferencesDialog : public QDialog
{
    Q_OBJECT
public:
    explicit PreferencesDialog(const Preferences &initial, QWidget *parent = nullptr);
    Preferences preferences() const;

    void accept() override; // refuses a DICOM server entry that cannot be used, saying why

private:
    void setBackground(const QColor &c);

    QSpinBox *m_grid;
    QDoubleSpinBox *m_frame;
    QSpinBox *m_iterations;
    QPushButton *m_backgroundButton;
    QColor m_background;
    PacsServersPage *m_pacsPage;
};

} // namespace palpate
