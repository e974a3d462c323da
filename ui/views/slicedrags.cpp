// SPDX-License-Identifier: MIT
#include "ui/views/slicedrags.h"

#include "core/deform/deformationgrid.h"
#include "ui/window/workspace.h"

#include <algorithm>
#include <cmath>

namespace palpate {

SliceView::CrosshairDrag::CrosshairDrag(SliceView &view, const QPointF &pos)
{
    view.moveCrosshairTo(pos);
}

void SliceView::CrosshairDrag::move(SliceView &view, const QPointF &pos)
{
    view.moveCrosshairTo(pos);
}

SliceView::WindowLevelDrag::WindowLevelDrag(const SliceView &view, const QPointF &pos)
    : m_start(pos), m_window(view.m_style.window), m_level(view.m_style.level)
{
}

void SliceView::WindowLevelDrag::move(SliceView &view, const QPointF &pos)
{
    const ConstVolumePtr v = view.m_workspace->volume();
    if (!v)
        return;
    const QPointF d = pos - m_start;
    const double range = std::max(v->maxValue() - v->minValue(), 1e-6);
    view.setWindowLevel(std::clamp(m_window * std::exp2(d.x() / std::max(1, view.width())), range * 1e-4, range * 4.0),
        m_level - d.y() / std::max(1, view.height()) * m_window);
}

SliceView::RulerDrag::RulerDrag(SliceView &view, const QPointF &pos)
{
    const glm::dvec3 rest = view.restBoxMmAt(pos);
    view.m_ruler = Ruler(rest, rest);
    view.update();
}

void SliceView::RulerDrag::move(SliceView &view, const QPointF &pos)
{
    view.m_ruler.setRestB(view.restBoxMmAt(pos));
    view.update();
    Q_EMIT view.rulerChanged();
}

void SliceView::RulerDrag::release(SliceView &view)
{
    Q_EMIT view.rulerChanged();
}

} // namespace palpate
