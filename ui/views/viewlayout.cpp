// SPDX-License-Identifier: MIT
#include "ui/views/viewlayout.h"

#include "ui/views/crosshair.h"
#include "ui/views/crosshairmarker.h"
#include "ui/views/sliceview.h"
#include "ui/views/volumeview.h"
#include "ui/window/workspace.h"

#include <QGridLayout>

namespace palpate {

ViewLayout::ViewLayout(VolumeView *volumeView, Workspace *workspace, QWidget *parent)
    : QWidget(parent), m_workspace(workspace), m_volumeView(volumeView), m_crosshair(new Crosshair(this)),
      m_grid(new QGridLayout(this))
{
    setObjectName(QStringLiteral("viewLayout"));
    m_grid->setContentsMargins(0, 0, 0, 0);
    m_grid->setSpacing(2);
    m_grid->addWidget(volumeView, 0, 0);
    const SliceOrientation orientations[]
        = { SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal };
    for (int i = 0; i < 3; ++i) {
        auto *s = new SliceView(orientations[i], workspace, m_crosshair, this);
        m_slices[std::size_t(i)] = s;
        m_grid->addWidget(s, (i + 1) / 2, (i + 1) % 2);
        connect(s, &SliceView::maximiseRequested, this, [this, i] { toggleMaximised(i + 1); });
        s->setInverseIterations(volumeView->renderSettings().inverseIterations);
    }
    for (int r = 0; r < 2; ++r) {
        m_grid->setRowStretch(r, 1);
        m_grid->setColumnStretch(r, 1);
    }
    m_marker = new CrosshairMarker(volumeView, m_crosshair);

    connect(workspace, &Workspace::volumeChanged, this, [this] {
        for (SliceView *s : m_slices)
            s->volumeChanged();
        centreCrosshair();
    });
    for (SliceView *s : m_slices) {
        connect(workspace, &Workspace::deformationChanged, s, &SliceView::deformationChanged);
        connect(workspace, &Workspace::deformationReplaced, s, &SliceView::deformationReplaced);
    }
    connect(volumeView, &VolumeView::settingsChanged, this, [this] {
        for (SliceView *s : m_slices)
            s->setInverseIterations(m_volumeView->renderSettings().inverseIterations);
    });
    centreCrosshair();
}

void ViewLayout::centreCrosshair()
{
    if (const ConstVolumePtr v = m_workspace->volume()) {
        const VolumeGeometry &g = v->geometry();
        m_crosshair->setPosition(g.indexToPhysical(glm::dvec3(g.dims / 2)));
    }
}

QWidget *ViewLayout::view(int index) const
{
    if (index == View3D)
        return m_volumeView;
    if (index > View3D && index < ViewCount)
        return m_slices[std::size_t(index - 1)];
    return nullptr;
}

void ViewLayout::setMaximised(int index)
{
    if (index < 0 || index >= ViewCount)
        index = -1;
    if (index == m_maximised)
        return;
    m_maximised = index;
    for (int i = 0; i < ViewCount; ++i)
        view(i)->setVisible(index < 0 || i == index);
    Q_EMIT maximisedChanged(index);
}

void ViewLayout::toggleMaximised(int index)
{
    setMaximised(m_maximised == index ? -1 : index);
}

void ViewLayout::setHeatMap(bool on)
{
    m_heatMap = on;
    for (SliceView *s : m_slices)
        s->setHeatMap(on);
}

void ViewLayout::setFoldWarning(bool on)
{
    m_foldWarning = on;
    for (SliceView *s : m_slices)
        s->setFoldWarning(on);
}

} // namespace palpate
