// SPDX-License-Identifier: MIT
#include "ui/tools/orbitinteraction.h"

#include "ui/views/volumeview.h"

#include <QMouseEvent>
#include <QWheelEvent>

#include <cmath>

namespace palpate {

bool OrbitInteraction::mousePress(VolumeView &view, QMouseEvent *event)
{
    const bool pan = event->button() == Qt::MiddleButton
        || (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier));
    if (pan)
        m_drag = Drag::Pan;
    else if (event->button() == Qt::LeftButton)
        m_drag = Drag::Orbit;
    else
        return false;
    m_last = event->position();
    view.setInteracting(true);
    return true;
}

bool OrbitInteraction::mouseMove(VolumeView &view, QMouseEvent *event)
{
    if (m_drag == Drag::None)
        return false;
    const QPointF d = event->position() - m_last;
    m_last = event->position();
    Camera &cam = view.camera();
    if (m_drag == Drag::Orbit) {
        // Dragging right turns the object right (the camera left), as in VTK's trackball camera.
        cam.azimuth(-d.x() * degreesPerPixel);
        cam.elevation(d.y() * degreesPerPixel);
    } else {
        const double h = std::max(1, view.height());
        cam.pan(glm::dvec2(d.x() * 2.0 / h, -d.y() * 2.0 / h), 1.0);
    }
    view.cameraChanged();
    return true;
}

bool OrbitInteraction::mouseRelease(VolumeView &view, QMouseEvent *)
{
    if (m_drag == Drag::None)
        return false;
    m_drag = Drag::None;
    view.setInteracting(false);
    return true;
}

bool OrbitInteraction::wheel(VolumeView &view, QWheelEvent *event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0.0)
        return false;
    view.camera().zoom(std::pow(1.1, steps));
    view.interactBriefly(); // wheel clicks come one by one: stay in low detail until they stop
    view.cameraChanged();
    return true;
}

} // namespace palpate
