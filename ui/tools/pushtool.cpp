// SPDX-License-Identifier: MIT
#include "ui/tools/pushtool.h"

#include "core/deform/deformationgrid.h"
#include "core/raycast/viewplane.h"
#include "ui/views/volumeview.h"
#include "ui/window/workspace.h"

#include <QCoreApplication>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace palpate {

bool PushTool::beginPush(const glm::dvec3 &centreLps, const glm::dvec3 &viewDirection)
{
    if (!m_workspace->volume() || m_workspace->deformation().field().isEmpty())
        return false;
    m_start = m_centre = centreLps;
    m_normal = glm::normalize(viewDirection);
    m_depthMm = 0.0;
    beginStroke();
    setProbeCentre(centreLps);
    return true;
}

void PushTool::moveTo(const glm::dvec3 &centreLps)
{
    if (!strokeActive() || centreLps == m_centre)
        return;
    const glm::dvec3 from = m_centre;
    const double len = glm::length(centreLps - from);
    const int steps = std::clamp(int(std::ceil(len / (maxStepFraction * radiusMm()))), 1, maxStepsPerMove);
    for (int i = 1; i <= steps; ++i)
        pushAt(glm::mix(from, centreLps, double(i) / steps));
    m_centre = centreLps;
    setProbeCentre(centreLps);
}

void PushTool::pushAt(const glm::dvec3 &centreLps)
{
    const VolumeGeometry &g = m_workspace->deformation().volumeGeometry();
    const DeformationDelta d = m_workspace->push(DeformationGrid::boxMmFromLps(g, centreLps), radiusMm(), influenceMm(),
        DeformationGrid::boxVectorFromLps(g, m_normal), DeformationGrid::boxMmFromLps(g, m_start));
    if (d.isEmpty()) {
        if (d.hasStroke)
            m_workspace->revertDeformationDelta(d); // touched nothing: keep the log free of it
        return;
    }
    recordApplied(d);
}

void PushTool::driveTo(double depthMm)
{
    m_depthMm = std::max(0.0, depthMm);
    moveTo(m_start + m_normal * m_depthMm);
}

void PushTool::pressAt(VolumeView &view, const QPointF &pos)
{
    m_lastPos = m_pressPos = pos;
    const std::optional<glm::dvec3> hit = pick(view, pos);
    if (!hit)
        return;
    const glm::dvec3 dir = glm::normalize(view.pixelRay(pos).direction);
    const QSizeF size(view.width(), view.height());
    const double px = ViewPlane::projectedRadius(view.camera(), size, *hit, radiusMm());
    m_mmPerPixel = px > 1e-6 ? radiusMm() / px : 1.0;
    // Touching the surface from the viewer's side: the sphere's front point is the picked one.
    beginPush(*hit - dir * radiusMm(), dir);
}

void PushTool::dragAt(VolumeView &, const QPointF &pos)
{
    m_lastPos = pos;
    if (strokeActive())
        driveTo((pos.y() - m_pressPos.y()) * m_mmPerPixel);
}

bool PushTool::wheelDuringStroke(VolumeView &, QWheelEvent *event)
{
    const double notches = event->angleDelta().y() / 120.0;
    if (notches == 0.0)
        return false;
    // Wheel forward (away from the user) drives the sphere deeper along the press ray.
    driveTo(m_depthMm + notches * wheelStepFraction * radiusMm());
    return true;
}

QString PushTool::strokeText() const
{
    return QCoreApplication::translate("palpate::PushTool", "Push %1 mm sphere at %2")
        .arg(radiusMm(), 0, 'f', 1)
        .arg(lpsText(m_start));
}

} // namespace palpate
