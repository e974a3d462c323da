// SPDX-License-Identifier: MIT
#pragma once

#include "ui/views/sliceorientation.h"

#include <QWidget>

#include <array>
#include <optional>

class QGridLayout;

namespace palpate {

class Crosshair;
class CrosshairMarker;
class SliceView;
class VolumeView;
class Workspace;

// The inspection layout: the 3D view and the axial, coronal and sagittal slice views, linked by one crosshair, in
// one of four arrangements (2×2 by default; the 3D view alone; the 3D view large beside a column of the three
// slices; the slices alone). Any view can fill the whole area (maximise) and be put back (restore) to the
// arrangement it came from. A view that is not shown costs nothing: slice views render only when painted.
class ViewLayout : public QWidget
{
    Q_OBJECT
public:
    enum ViewIndex { View3D = 0, ViewAxial = 1, ViewCoronal = 2, ViewSagittal = 3, ViewCount = 4 };
    enum class Arrangement { Grid, Only3D, Column, SlicesOnly };
    static constexpr Arrangement kArrangements[]
        = { Arrangement::Only3D, Arrangement::Grid, Arrangement::Column, Arrangement::SlicesOnly };

    // The names sessions and `palpate-bench interact --layout` use: "3d", "2x2", "3d-column", "slices".
    static QString arrangementName(Arrangement a);
    static std::optional<Arrangement> arrangementNamed(const QString &name);

    ViewLayout(VolumeView *volumeView, Workspace *workspace, QWidget *parent = nullptr);

    VolumeView *volumeView() const { return m_volumeView; }
    SliceView *sliceView(SliceOrientation o) const { return m_slices[std::size_t(o)]; }
    QWidget *view(int index) const;
    Crosshair *crosshair() const { return m_crosshair; }
    CrosshairMarker *marker() const { return m_marker; }

    Arrangement arrangement() const { return m_arrangement; }
    void setArrangement(Arrangement a); // also ends a maximised view

    int maximised() const { return m_maximised; } // -1: the arrangement's views shown
    void setMaximised(int index); // -1 or out of range restores
    void toggleMaximised(int index);
    // The shown view the mouse cursor is over (as Qt tracks it: enter and leave events), -1 when none.
    int viewUnderMouse() const;
    // Maximises the view under the mouse cursor; when a view is maximised, restores the arrangement instead.
    void toggleMaximisedUnderMouse();

    bool heatMap() const { return m_heatMap; }
    bool foldWarning() const { return m_foldWarning; }
    void setHeatMap(bool on);
    void setFoldWarning(bool on);

Q_SIGNALS:
    void maximisedChanged(int index);
    void arrangementChanged(palpate::ViewLayout::Arrangement arrangement);

private:
    void centreCrosshair();
    void arrange(); // puts the views of the arrangement (or the maximised one) into a new grid

    Workspace *m_workspace;
    VolumeView *m_volumeView;
    std::array<SliceView *, 3> m_slices {};
    Crosshair *m_crosshair;
    CrosshairMarker *m_marker;
    QGridLayout *m_grid;
    Arrangement m_arrangement = Arrangement::Grid;
    int m_maximised = -1;
    bool m_heatMap = false;
    bool m_foldWarning = false;
};

} // namespace palpate
