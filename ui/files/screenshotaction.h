// SPDX-License-Identifier: MIT
#pragma once

#include <QAction>
#include <QImage>
#include <QSize>

namespace palpate {

class ViewLayout;
class Workspace;

// File ▸ Export View as PNG: any of the four views at a chosen resolution. The 3D view is rendered again
// offscreen at that size (not scaled from the screen), a slice view resampled at that size.
class ScreenshotAction : public QAction
{
    Q_OBJECT
public:
    ScreenshotAction(ViewLayout *layout, Workspace *workspace, QWidget *parent);

    // viewIndex as ViewLayout::ViewIndex. A null image with *error when it cannot be made.
    static QImage renderView(
        ViewLayout *layout, Workspace *workspace, int viewIndex, const QSize &size, QString *error);
    // Through QSaveFile; false with the path and reason in *error.
    static bool savePng(const QImage &image, const QString &path, QString *error);

private:
    void run();

    ViewLayout *m_layout;
    Workspace *m_workspace;
    QWidget *m_parent;
};

} // namespace palpate
