// SPDX-License-Identifier: MIT
#include "ui/views/viewlayout.h"

#include "ui/views/crosshair.h"
#include "ui/views/crosshairmarker.h"
#include "ui/views/sliceview.h"
#include "ui/views/volumeview.h"
#include "ui/window/workspace.h"

#include <QApplication>
#include <QGridLayout>

namespace palpate {

ViewLayout::ViewLayout(VolumeView *volumeView, Workspace *workspace, QWidget *parent)
    : QWidget(parent), m_workspace(workspace), m_volumeView(volumeView), m_crosshair(new Crosshair(this)),
      m_grid(nullptr)
{
    setObjectName(QStringLiteral("viewLayout"));
    const SliceOrientation orientations[]
        = { SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal };
    for (int i = 0; i < 3; ++i) {
        auto *s = new SliceView(orientations[i], workspace, m_crosshair, this);
        m_slices[std::size_t(i)] = s;
        connect(s, &SliceView::maximiseRequested, this, [this, i] { toggleMaximised(i + 1); });
        s->setInverseIterations(volumeView->renderSettings().inverseIterations);
    }
    arrange();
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

QString ViewLayout::arrangementName(Arrangement a)
{
    switch (a) {
    case Arrangement::Grid:
        return QStringLiteral("2x2");
    case Arrangement::Only3D:
        return QStringLiteral("3d");
    case Arrangement::Column:
        return QStringLiteral("3d-column");
    case Arrangement::SlicesOnly:
        return QStringLiteral("slices");
    }
    return QStringLiteral("2x2");
}

std::optional<ViewLayout::Arrangement> ViewLayout::arrangementNamed(const QString &name)
{
    for (Arrangement a : kArrangements)
        if (arrangementName(a) == name)
            return a;
    return std::nullopt;
}

void ViewLayout::arrange()
{
    // A fresh grid each time: QGridLayout keeps the stretch of rows and columns that no longer hold anything.
    delete m_grid;
    m_grid = new QGridLayout(this);
    m_grid->setContentsMargins(0, 0, 0, 0);
    m_grid->setSpacing(2);
    std::array<bool, ViewCount> shown {};
    auto place = [&](int index, int row, int column, int rowSpan = 1) {
        m_grid->addWidget(view(index), row, column, rowSpan, 1);
        shown[std::size_t(index)] = true;
    };
    if (m_maximised >= 0) {
        place(m_maximised, 0, 0);
    } else {
        switch (m_arrangement) {
        case Arrangement::Grid:
            place(View3D, 0, 0);
            place(ViewAxial, 0, 1);
            place(ViewCoronal, 1, 0);
            place(ViewSagittal, 1, 1);
            for (int i = 0; i < 2; ++i) {
                m_grid->setRowStretch(i, 1);
                m_grid->setColumnStretch(i, 1);
            }
            break;
        case Arrangement::Only3D:
            place(View3D, 0, 0);
            break;
        case Arrangement::Column:
            // Three quarters of the width for the 3D view: on a 1600-pixel-wide window it is the size the
            // whole 2×2 layout gave all four views.
            place(View3D, 0, 0, 3);
            for (int i = 0; i < 3; ++i) {
                place(ViewAxial + i, i, 1);
                m_grid->setRowStretch(i, 1);
            }
            m_grid->setColumnStretch(0, 3);
            m_grid->setColumnStretch(1, 1);
            break;
        case Arrangement::SlicesOnly:
            for (int i = 0; i < 3; ++i) {
                place(ViewAxial + i, 0, i);
                m_grid->setColumnStretch(i, 1);
            }
            break;
        }
    }
    // Hiding the view that has the keyboard focus would hand it to the next widget in the tab chain (the tool
    // bar's radius box), which then takes the views' single-key shortcuts (M, R, G, P, L) as typing: give it to
    // a view that stays.
    QWidget *focus = QApplication::focusWidget();
    bool focusHidden = false;
    for (int i = 0; i < ViewCount; ++i)
        if (!shown[std::size_t(i)] && focus && (focus == view(i) || view(i)->isAncestorOf(focus)))
            focusHidden = true;
    for (int i = 0; i < ViewCount; ++i)
        if (shown[std::size_t(i)])
            view(i)->setVisible(true);
    if (focusHidden)
        for (int i = 0; i < ViewCount; ++i)
            if (shown[std::size_t(i)]) {
                view(i)->setFocus(Qt::OtherFocusReason);
                break;
            }
    for (int i = 0; i < ViewCount; ++i)
        if (!shown[std::size_t(i)])
            view(i)->setVisible(false);
}

void ViewLayout::setArrangement(Arrangement a)
{
    if (a == m_arrangement && m_maximised < 0)
        return;
    const bool wasMaximised = m_maximised >= 0;
    const bool changed = a != m_arrangement;
    m_arrangement = a;
    m_maximised = -1;
    arrange();
    if (wasMaximised)
        Q_EMIT maximisedChanged(-1);
    if (changed)
        Q_EMIT arrangementChanged(a);
}

void ViewLayout::setMaximised(int index)
{
    if (index < 0 || index >= ViewCount)
        index = -1;
    if (index == m_maximised)
        return;
    m_maximised = index;
    arrange();
    Q_EMIT maximisedChanged(index);
}

void ViewLayout::toggleMaximised(int index)
{
    setMaximised(m_maximised == index ? -1 : index);
}

int ViewLayout::viewUnderMouse() const
{
    for (int i = 0; i < ViewCount; ++i)
        if (view(i)->isVisible() && view(i)->underMouse())
            return i;
    return -1;
}

void ViewLayout::toggleMaximisedUnderMouse()
{
    if (m_maximised >= 0)
        setMaximised(-1);
    else if (const int i = viewUnderMouse(); i >= 0)
        setMaximised(i);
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
