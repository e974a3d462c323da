// SPDX-License-Identifier: MIT
#pragma once

#include <QDialog>

namespace palpate {

// Help ▸ Controls: every keyboard and mouse control, the same list README.md gives.
class ControlsDialog : public QDialog
{
    Q_OBJECT
public:
    explicit ControlsDialog(QWidget *parent = nullptr);

    // (control, what it does) pairs grouped under headings; a heading has an empty second field.
    static QList<QPair<QString, QString>> controls();
};

} // namespace palpate
