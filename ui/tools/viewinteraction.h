// SPDX-License-Identifier: MIT
#pragma once

class QMouseEvent;
class QWheelEvent;

namespace palpate {

class VolumeView;

// One interaction mode of the volume view (STYLE.md item 6: ITK-SNAP's InteractionMode classes). The view
// forwards its mouse events to the current mode; a mode returns true when it used the event. Rotate is
// OrbitInteraction; the tools add Grab and Push.
class ViewInteraction
{
public:
    virtual ~ViewInteraction() = default;
    virtual bool mousePress(VolumeView &view, QMouseEvent *event) = 0;
    virtual bool mouseMove(VolumeView &view, QMouseEvent *event) = 0;
    virtual bool mouseRelease(VolumeView &view, QMouseEvent *event) = 0;
    virtual bool wheel(VolumeView &view, QWheelEvent *event) = 0;
};

} // namespace palpate
