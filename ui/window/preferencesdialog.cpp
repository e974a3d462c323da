// SPDX-License-Identifier: MIT
#include "ui/window/preferencesdialog.h"

#include "ui/pacs/pacsserverspage.h"

#include <QColorDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QVBoxLayout>

namespace palpate {

PreferencesDialog::PreferencesDialog(const Preferences &initial, QWidget *parent)
    : QDialog(parent), m_grid(new QSpinBox(this)), m_frame(new QDoubleSpinBox(this)), m_iterations(new QSpinBox(this)),
      m_backgroundButton(new QPushButton(this)), m_pacsPage(new PacsServersPage(initial.pacsServers, this))
{
    setObjectName(QStringLiteral("preferencesDialog"));
    setWindowTitle(tr("Preferences"));
    m_grid->setObjectName(QStringLiteral("gridNodesSpin"));
    m_grid->setRange(4, 128);
    m_grid->setValue(initial.gridNodes);
    m_grid->setToolTip(tr("Deformation nodes along the longest axis of a newly opened volume"));
    m_frame->setObjectName(QStringLiteral("targetFrameSpin"));
    m_frame->setRange(5.0, 1000.0);
    m_frame->setSuffix(tr(" ms"));
    m_frame->setValue(initial.targetFrameMs);
    m_iterations->setObjectName(QStringLiteral("inverseIterationsSpin"));
    m_iterations->setRange(1, 16);
    m_iterations->setValue(initial.inverseIterations);
    m_iterations->setToolTip(tr("Fixed-point iterations of the inverse deformation (1 = the seed paper's offset)"));
    m_backgroundButton->setObjectName(QStringLiteral("backgroundButton"));
    setBackground(initial.background);
    connect(m_backgroundButton, &QPushButton::clicked, this, [this] {
        const QColor c = QColorDialog::getColor(m_background, this, tr("Background"));
        if (c.isValid())
            setBackground(c);
    });

    auto *form = new QFormLayout;
    form->addRow(tr("Deformation grid nodes:"), m_grid);
    form->addRow(tr("Target frame time while interacting:"), m_frame);
    form->addRow(tr("Inverse iterations:"), m_iterations);
    form->addRow(tr("3D background:"), m_backgroundButton);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->setObjectName(QStringLiteral("preferencesButtons"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *general = new QWidget(this);
    general->setLayout(form);
    auto *tabs = new QTabWidget(this);
    tabs->setObjectName(QStringLiteral("preferencesTabs"));
    tabs->addTab(general, tr("General"));
    tabs->addTab(m_pacsPage, tr("DICOM servers"));
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(tabs);
    layout->addWidget(buttons);
}

void PreferencesDialog::setBackground(const QColor &c)
{
    m_background = c;
    m_backgroundButton->setText(c.name());
    m_backgroundButton->setStyleSheet(
        QStringLiteral("background-color: %1; color: %2;")
            .arg(c.name(), c.lightness() > 128 ? QStringLiteral("black") : QStringLiteral("white")));
}

Preferences PreferencesDialog::preferences() const
{
    Preferences p;
    p.gridNodes = m_grid->value();
    p.targetFrameMs = m_frame->value();
    p.inverseIterations = m_iterations->value();
    p.background = m_background;
    p.pacsServers = m_pacsPage->servers();
    return p;
}

void PreferencesDialog::accept()
{
    if (const QString why = m_pacsPage->validationError(); !why.isEmpty()) {
        QMessageBox::warning(this, tr("Preferences"), why);
        return;
    }
    QDialog::accept();
}

} // namespace palpate
