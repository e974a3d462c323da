// SPDX-License-Identifier: MIT
#pragma once

// The drags of a slice view, one class each, chosen at the press (the 3D view's ViewInteraction pattern, STYLE.md
// item 6). Private to SliceView (nested classes, so they reach its state); included by sliceview.cpp and
// slicedrags.cpp only.

#include "ui/views/sliceview.h"

namespace palpate {

class SliceView::Drag
{
public:
    virtual ~Drag() = default;
    virtual void move(SliceView &view, const QPointF &pos) = 0;
    virtual void release(SliceView &) { }
};

// Left drag: the crosshair follows within the plane.
class SliceView::CrosshairDrag : public Drag
{
public:
    CrosshairDrag(SliceView &view, const QPointF &pos);
    void move(SliceView &view, const QPointF &pos) override;
};

// Right drag: a full widget width doubles (halves) the window, a full height moves the level by one window.
class SliceView::WindowLevelDrag : public Drag
{
public:
    WindowLevelDrag(const SliceView &view, const QPointF &pos);
    void move(SliceView &view, const QPointF &pos) override;

private:
    QPointF m_start;
    double m_window;
    double m_level;
};

// Ctrl + left drag: a ruler from the press to the cursor, its ends pinned to the tissue (rest positions).
class SliceView::RulerDrag : public Drag
{
public:
    RulerDrag(SliceView &view, const QPointF &pos);
    void move(SliceView &view, const QPointF &pos) override;
    void release(SliceView &view) override;
};

} // namespace palpate
