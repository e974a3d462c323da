// SPDX-License-Identifier: MIT
#pragma once

#include "ui/views/sliceorientation.h"

#include <QWidget>

#include <array>

class QGridLayout;

namespace palpate {

class Crosshair;
class CrosshairMarker;
class SliceView;
class VolumeView;
class Workspace;

// The inspection layout: the 3D view and the axial, coronal and sagittal slice views in a 2×2 grid, linked by one
// crosshair. Any view can fill the whole area (maximise) and be put back (restore).
class ViewLayout : public QWidget
{
    Q_OBJECT
public:
    enum ViewIndex { View3D = 0, ViewAxial = 1, ViewCoronal = 2, ViewSagittal = 3, ViewCount = 4 };

    ViewLayout(VolumeView *volumeView, Workspace *workspace, QWidget *parent = nullptr);

    VolumeView *volumeView() const { return m_volumeView; }
    SliceView *sliceView(SliceOrientation o) const { return m_slices[std::size_t(o)]; }
    QWidget *view(int index) const;
    Crosshair *crosshair() const { return m_crosshair; }
    CrosshairMarker *marker() const { return m_marker; }

    int maximised() const { return m_maximised; } // -1: all views shown
    void setMaximised(int index); // -1 or out of range restores
    void toggleMaximised(int index);

    bool heatMap() const { return m_heatMap; }
    bool foldWarning() const { return m_foldWarning; }
    void setHeatMap(bool on);
    void setFoldWarning(bool on);

Q_SIGNALS:
    void maximisedChanged(int index);

private:
    void centreCrosshair();

    Workspace *m_workspace;
    VolumeView *m_volumeView;
    std::array<SliceView *, 3> m_slices {};
    Crosshair *m_crosshair;
    CrosshairMarker *m_marker;
    QGridLayout *m_grid;
    int m_maximised = -1;
    bool m_heatMap = false;
    bool m_foldWarning = false;
};

} // namespace palpate
