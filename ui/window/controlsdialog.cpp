// SPDX-License-Identifier: MIT
#include "ui/window/controlsdialog.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QTableWidget>
#include <QVBoxLayout>

namespace palpate {

QList<QPair<QString, QString>> ControlsDialog::controls()
{
    return {
        { tr("3D view"), {} },
        { tr("Left drag (Rotate tool)"), tr("Orbit the camera") },
        { tr("Middle drag, or Shift + left drag"), tr("Pan") },
        { tr("Wheel"), tr("Zoom (Push tool: move the probe along the view ray)") },
        { tr("Ctrl+1 … Ctrl+6"), tr("Anterior, posterior, left, right, superior, inferior view") },
        { tr("Home"), tr("Reset the camera") },
        { tr("L"), tr("Shading on/off") },
        { tr("Tools"), {} },
        { tr("R"), tr("Rotate tool (default)") },
        { tr("G"), tr("Grab tool: drag tissue in the view plane") },
        { tr("P"), tr("Push tool: a sphere probe that pushes tissue aside") },
        { tr("[ and ]"), tr("Shrink / grow the probe radius") },
        { tr("Editing"), {} },
        { tr("Ctrl+Z"), tr("Undo (one stroke, transfer-function drag or reset per step)") },
        { tr("Ctrl+Shift+Z, Ctrl+Y"), tr("Redo") },
        { tr("Transfer-function editor"), {} },
        { tr("Drag a point"), tr("Move it (value and opacity)") },
        { tr("Double-click"), tr("Add a point") },
        { tr("Delete"), tr("Remove the selected point") },
        { tr("Shift + drag"), tr("Window/level: move and widen all points together") },
        { tr("Slice views"), {} },
        { tr("Left click"), tr("Move the linked crosshair") },
        { tr("Wheel"), tr("Scroll slices") },
        { tr("Right drag"), tr("Window/level") },
        { tr("Page Up / Page Down"), tr("Next / previous slice") },
        { tr("Ctrl + left drag"), tr("Ruler pinned to the tissue: deformed and rest length in mm") },
        { tr("Delete"), tr("Remove the view's ruler") },
        { tr("Double-click"), tr("Maximise the view / restore the layout") },
        { tr("Ctrl+Alt+H / Ctrl+Alt+J"), tr("Displacement heat map / fold-over warning (det J ≤ 0) on the slices") },
        { tr("Layout (View ▸ Layout)"), {} },
        { tr("Ctrl+Alt+1 … Ctrl+Alt+4"),
            tr("3D only; 2×2 (the default); 3D large with the slices in a column beside it; slices only") },
        { tr("M"), tr("Maximise the view under the mouse cursor; M again restores the layout") },
        { tr("Alt+1 … Alt+4, Alt+0"), tr("Maximise the 3D, axial, coronal, sagittal view; restore the layout") },
        { tr("Files"), {} },
        { tr("Ctrl+O / Ctrl+Shift+O"), tr("Open a volume file / a DICOM folder") },
        { tr("Ctrl+Alt+R"), tr("Query/Retrieve: a series from a DICOM server (PACS)") },
        { tr("Drop a file or folder"), tr("Open it (a .palpate file opens as a session)") },
        { tr("Ctrl+Alt+O / Ctrl+Alt+S"), tr("Open / save a session (Ctrl+Alt+Shift+S: save as)") },
        { tr("Ctrl+Shift+E"), tr("Export a view as PNG at a chosen resolution") },
        { tr("Ctrl+Q"), tr("Quit") },
    };
}

ControlsDialog::ControlsDialog(QWidget *parent) : QDialog(parent)
{
    setObjectName(QStringLiteral("controlsDialog"));
    setWindowTitle(tr("Controls"));
    auto *table = new QTableWidget(this);
    table->setObjectName(QStringLiteral("controlsTable"));
    table->setColumnCount(2);
    table->setHorizontalHeaderLabels({ tr("Control"), tr("Action") });
    table->verticalHeader()->hide();
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    const auto rows = controls();
    table->setRowCount(int(rows.size()));
    for (int r = 0; r < rows.size(); ++r) {
        auto *key = new QTableWidgetItem(rows[r].first);
        auto *what = new QTableWidgetItem(rows[r].second);
        if (rows[r].second.isEmpty()) {
            QFont bold = key->font();
            bold.setBold(true);
            key->setFont(bold);
        }
        table->setItem(r, 0, key);
        table->setItem(r, 1, what);
    }
    table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    table->horizontalHeader()->setStretchLastSection(true);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(table);
    layout->addWidget(buttons);
    resize(560, 640);
}

} // namespace palpate
