// SPDX-License-Identifier: MIT
#pragma once

#include "ui/tools/viewinteraction.h"

#include <QPointF>

namespace palpate {

// The default mode: left-drag orbits about the focal point, middle-drag or shift+left-drag pans, the wheel
// zooms. Dragging turns the view's interactive level of detail on; releasing refines.
class OrbitInteraction : public ViewInteraction
{
public:
    bool mousePress(VolumeView &view, QMouseEvent *event) override;
    bool mouseMove(VolumeView &view, QMouseEvent *event) override;
    bool mouseRelease(VolumeView &view, QMouseEvent *event) override;
    bool wheel(VolumeView &view, QWheelEvent *event) override;

    double degreesPerPixel = 0.4;

private:
    enum class Drag { None, Orbit, Pan };
    Drag m_drag = Drag::None;
    QPointF m_last;
};

} // namespace palpate
