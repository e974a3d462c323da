// SPDX-License-Identifier: MIT
#include "ui/files/screenshotaction.h"

#include "core/io/savefilecommit.h"
#include "render/offscreenrenderer.h"
#include "ui/views/sliceview.h"
#include "ui/views/viewlayout.h"
#include "ui/views/volumeview.h"
#include "ui/window/workspace.h"

#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QMessageBox>
#include <QSaveFile>
#include <QSpinBox>

namespace palpate {

ScreenshotAction::ScreenshotAction(ViewLayout *layout, Workspace *workspace, QWidget *parent)
    : QAction(tr("&Export View as PNG…"), parent), m_layout(layout), m_workspace(workspace), m_parent(parent)
{
    setObjectName(QStringLiteral("actionExportScreenshot"));
    setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
    connect(this, &QAction::triggered, this, &ScreenshotAction::run);
}

QImage ScreenshotAction::renderView(
    ViewLayout *layout, Workspace *workspace, int viewIndex, const QSize &size, QString *error)
{
    if (size.isEmpty() || size.width() > 16384 || size.height() > 16384) {
        if (error)
            *error = tr("%1×%2 is not a size Palpate can export (1 to 16384 pixels a side)")
                         .arg(size.width())
                         .arg(size.height());
        return {};
    }
    if (viewIndex > ViewLayout::View3D && viewIndex < ViewLayout::ViewCount)
        return static_cast<SliceView *>(layout->view(viewIndex))
            ->renderImage(size)
            .convertToFormat(QImage::Format_RGB32);
    if (!workspace->volume()) {
        if (error)
            *error = tr("no volume to render");
        return {};
    }
    VolumeView *view = layout->volumeView();
    OffscreenRenderer r;
    if (!r.create(size, error))
        return {};
    r.renderer().setVolume(workspace->volume());
    r.renderer().setTransferFunction(workspace->transferFunction());
    r.renderer().setDisplacementField(&workspace->deformation().field());
    if (!r.draw(view->camera(), view->renderSettings(), error))
        return {};
    return r.image();
}

bool ScreenshotAction::savePng(const QImage &image, const QString &path, QString *error)
{
    // commitSaveFile, not commit(): on a full disk Qt 6.4's commit() drops the failing flush of a small PNG and
    // reports success with an empty file in place of the old one (tests/gui/tst_screenshotfault.cpp).
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || !image.save(&file, "PNG") || !commitSaveFile(file)) {
        if (error)
            *error = tr("%1: cannot write the PNG: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

void ScreenshotAction::run()
{
    QDialog dialog(m_parent);
    dialog.setObjectName(QStringLiteral("screenshotDialog"));
    dialog.setWindowTitle(tr("Export View as PNG"));
    auto *viewBox = new QComboBox(&dialog);
    viewBox->setObjectName(QStringLiteral("screenshotViewCombo"));
    viewBox->addItems({ tr("3D view"), tr("Axial"), tr("Coronal"), tr("Sagittal") });
    auto *w = new QSpinBox(&dialog);
    auto *h = new QSpinBox(&dialog);
    w->setObjectName(QStringLiteral("screenshotWidthSpin"));
    h->setObjectName(QStringLiteral("screenshotHeightSpin"));
    for (QSpinBox *s : { w, h }) {
        s->setRange(16, 16384);
        s->setSuffix(tr(" px"));
    }
    auto syncSize = [&] {
        const QWidget *v = m_layout->view(viewBox->currentIndex());
        w->setValue(std::max(16, v->width() * 2));
        h->setValue(std::max(16, v->height() * 2));
    };
    syncSize();
    connect(viewBox, &QComboBox::currentIndexChanged, &dialog, syncSize);
    auto *form = new QFormLayout(&dialog);
    form->addRow(tr("View:"), viewBox);
    form->addRow(tr("Width:"), w);
    form->addRow(tr("Height:"), h);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    form->addRow(buttons);
    if (dialog.exec() != QDialog::Accepted)
        return;
    const QString path
        = QFileDialog::getSaveFileName(m_parent, tr("Export View as PNG"), QString(), tr("PNG images (*.png)"));
    if (path.isEmpty())
        return;
    QString error;
    const QImage img
        = renderView(m_layout, m_workspace, viewBox->currentIndex(), QSize(w->value(), h->value()), &error);
    if (img.isNull() || !savePng(img, path, &error))
        QMessageBox::warning(m_parent, tr("Export failed"), error);
}

} // namespace palpate
