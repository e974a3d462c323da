// SPDX-License-Identifier: MIT
#include "ui/tools/grabtool.h"

#include "core/deform/deformationgrid.h"
#include "core/raycast/viewplane.h"
#include "ui/views/volumeview.h"
#include "ui/window/workspace.h"

#include <QCoreApplication>

namespace palpate {

bool GrabTool::beginGrab(const glm::dvec3 &pickedLps, const glm::dvec3 &viewDirection)
{
    if (!m_workspace->volume() || m_workspace->deformation().field().isEmpty())
        return false;
    const VolumeGeometry &g = m_workspace->deformation().volumeGeometry();
    m_picked = pickedLps;
    m_normal = glm::normalize(viewDirection);
    m_material
        = m_workspace->deformation().field().inverse(DeformationGrid::boxMmFromLps(g, pickedLps), inverseIterations);
    m_dragLps = glm::dvec3(0.0);
    m_last = {};
    beginStroke();
    setProbeCentre(pickedLps);
    return true;
}

void GrabTool::dragTo(const glm::dvec3 &targetLps)
{
    if (!strokeActive())
        return;
    const glm::dvec3 dragLps = targetLps - m_picked;
    if (dragLps == m_dragLps)
        return;
    m_dragLps = dragLps;
    if (!m_last.isEmpty() || m_last.hasStroke) {
        m_workspace->revertDeformationDelta(m_last);
        recordReverted(m_last);
    }
    const VolumeGeometry &g = m_workspace->deformation().volumeGeometry();
    m_last = m_workspace->grab(m_material, radiusMm(), DeformationGrid::boxVectorFromLps(g, dragLps), influenceMm());
    recordApplied(m_last);
    setProbeCentre(targetLps);
}

void GrabTool::pressAt(VolumeView &view, const QPointF &pos)
{
    const std::optional<glm::dvec3> hit = pick(view, pos);
    if (hit)
        beginGrab(*hit, view.camera().direction());
}

void GrabTool::dragAt(VolumeView &view, const QPointF &pos)
{
    if (const std::optional<glm::dvec3> p = ViewPlane::intersect(view.pixelRay(pos), m_picked, m_normal))
        dragTo(*p);
}

QString GrabTool::strokeText() const
{
    return QCoreApplication::translate("palpate::GrabTool", "Grab %1 mm at %2")
        .arg(glm::length(m_dragLps), 0, 'f', 1)
        .arg(lpsText(m_picked));
}

} // namespace palpate
