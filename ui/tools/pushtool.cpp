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
    beginStroke();
    pushAt(centreLps);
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
    const DeformationDelta d = m_workspace->push(DeformationGrid::boxMmFromLps(g, centreLps), radiusMm());
    if (d.isEmpty()) {
        if (d.hasStroke)
            m_workspace->revertDeformationDelta(d); // touched nothing: keep the log free of it
        return;
    }
    recordApplied(d);
}

void PushTool::pressAt(VolumeView &view, const QPointF &pos)
{
    m_lastPos = pos;
    if (const std::optional<glm::dvec3> hit = pick(view, pos))
        beginPush(*hit, view.camera().direction());
}

void PushTool::dragAt(VolumeView &view, const QPointF &pos)
{
    m_lastPos = pos;
    if (const std::optional<glm::dvec3> p = ViewPlane::intersect(view.pixelRay(pos), m_centre, m_normal))
        moveTo(*p);
}

bool PushTool::wheelDuringStroke(VolumeView &view, QWheelEvent *event)
{
    const double notches = event->angleDelta().y() / 120.0;
    if (notches == 0.0)
        return false;
    // Wheel forward (away from the user) moves the sphere deeper along the ray under the cursor.
    const Ray ray = view.pixelRay(m_lastPos);
    moveTo(m_centre + ray.direction * (notches * wheelStepFraction * radiusMm()));
    return true;
}

QString PushTool::strokeText() const
{
    return QCoreApplication::translate("palpate::PushTool", "Push %1 mm sphere at %2")
        .arg(radiusMm(), 0, 'f', 1)
        .arg(lpsText(m_start));
}

} // namespace palpate
