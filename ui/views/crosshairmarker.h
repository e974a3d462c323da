// SPDX-License-Identifier: MIT
#pragma once

#include <glm/glm.hpp>

#include <QPointF>
#include <QWidget>

#include <optional>

namespace palpate {

class Crosshair;
class VolumeView;

// Marks the linked crosshair in the 3D view: a transparent child widget over the VolumeView that projects the
// point with the view's camera each time the view repaints, so it needs no hook in the renderer.
class CrosshairMarker : public QWidget
{
    Q_OBJECT
public:
    CrosshairMarker(VolumeView *view, Crosshair *crosshair);

    glm::dvec3 markerPosition() const; // LPS mm
    // Where the marker is drawn, in the view's widget pixels; nullopt when behind the camera.
    std::optional<QPointF> markerWidgetPosition() const;

protected:
    void paintEvent(QPaintEvent *event) override;
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    VolumeView *m_view;
    Crosshair *m_crosshair;
};

} // namespace palpate
