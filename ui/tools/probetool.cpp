// SPDX-License-Identifier: MIT
#include "ui/tools/probetool.h"

#include "ui/deform/deformstrokecommand.h"
#include "ui/views/volumeview.h"
#include "ui/window/workspace.h"

#include <QMouseEvent>
#include <QWheelEvent>

#include <algorithm>

namespace palpate {

ProbeTool::ProbeTool(Workspace *workspace) : m_workspace(workspace) { }

void ProbeTool::setRadiusMm(double radiusMm)
{
    m_radiusMm = std::clamp(radiusMm, minRadiusMm, maxRadiusMm);
    if (onProbeMoved)
        onProbeMoved();
}

void ProbeTool::setInfluenceMm(double influenceMm)
{
    m_influenceMm = std::clamp(influenceMm, minInfluenceMm, maxInfluenceMm);
    if (onProbeMoved)
        onProbeMoved();
}

void ProbeTool::setActive(bool active)
{
    if (active == m_active)
        return;
    m_active = active;
    if (onStrokeActiveChanged)
        onStrokeActiveChanged(active);
}

void ProbeTool::setProbeCentre(const std::optional<glm::dvec3> &lps)
{
    m_probeCentre = lps;
    if (onProbeMoved)
        onProbeMoved();
}

QString ProbeTool::lpsText(const glm::dvec3 &p) const
{
    return QStringLiteral("(%1, %2, %3)").arg(p.x, 0, 'f', 1).arg(p.y, 0, 'f', 1).arg(p.z, 0, 'f', 1);
}

void ProbeTool::beginStroke()
{
    m_composer.begin(m_workspace->deformation().nodes());
    m_saturated = false;
    setActive(true);
}

void ProbeTool::endStroke()
{
    if (!m_active)
        return;
    setActive(false);
    m_saturated = false;
    if (m_composer.changed()) {
        m_composer.add(m_workspace->settle(m_composer.touchedNodes())); // part of the stroke's undo step
        m_workspace->undoStack()->push(
            new StrokeCommand(m_workspace, m_composer.result(), m_composer.strokes(), strokeText()));
        return;
    }
    // Nothing moved (a click, or a drag back to where it began): no undo step, and no log entries either.
    const std::vector<Stroke> &logged = m_composer.strokes();
    for (auto it = logged.rbegin(); it != logged.rend(); ++it) {
        DeformationDelta d;
        d.stroke = *it;
        d.hasStroke = true;
        m_workspace->revertDeformationDelta(d);
    }
}

void ProbeTool::cancelStroke()
{
    if (!m_active)
        return;
    setActive(false);
    StrokeCommand back(m_workspace, m_composer.result(), m_composer.strokes(), QString());
    back.undo();
}

void ProbeTool::abandonStroke()
{
    setActive(false);
    m_composer.begin(m_workspace->deformation().nodes());
}

std::optional<glm::dvec3> ProbeTool::pick(const VolumeView &view, const QPointF &pos)
{
    for (const float threshold : { 0.5f, 0.15f, 0.03f })
        if (std::optional<glm::dvec3> p = view.pickFirstVisible(pos, threshold))
            return p;
    return std::nullopt;
}

void ProbeTool::hover(VolumeView &view, const QPointF &pos)
{
    setProbeCentre(pick(view, pos));
}

bool ProbeTool::mousePress(VolumeView &view, QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton || (event->modifiers() & Qt::ShiftModifier)) {
        m_orbiting = m_orbit.mousePress(view, event); // pan with the middle button or shift
        return m_orbiting;
    }
    if (m_active)
        endStroke(); // a second press without a release (lost grab): close the first stroke
    pressAt(view, event->position());
    if (m_active)
        view.setInteracting(true);
    return true; // over empty space too: a probe click never orbits
}

bool ProbeTool::mouseMove(VolumeView &view, QMouseEvent *event)
{
    if (m_orbiting)
        return m_orbit.mouseMove(view, event);
    if (m_active)
        dragAt(view, event->position());
    else if (event->buttons() == Qt::NoButton)
        hover(view, event->position());
    return true;
}

bool ProbeTool::mouseRelease(VolumeView &view, QMouseEvent *event)
{
    if (m_orbiting) {
        m_orbiting = false;
        return m_orbit.mouseRelease(view, event);
    }
    if (event->button() != Qt::LeftButton || !m_active)
        return false;
    endStroke();
    view.setInteracting(false); // refine
    return true;
}

bool ProbeTool::wheel(VolumeView &view, QWheelEvent *event)
{
    if (m_active)
        return wheelDuringStroke(view, event);
    return m_orbit.wheel(view, event);
}

} // namespace palpate
