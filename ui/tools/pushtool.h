// SPDX-License-Identifier: MIT
#pragma once

#include "ui/tools/probetool.h"

namespace palpate {

// Push: a sphere of the probe radius pressed into the tissue like a plunger. The press puts it against the first
// visible point under the cursor, touching it from the viewer's side along the view ray, and changes nothing.
// Dragging down drives it in along that ray (one screen pixel = one pixel's worth of mm at the surface), dragging
// back up draws it out; the wheel does the same in steps of a quarter radius. The engine acts on contact only
// (DeformationEngine::push). Moves longer than half the radius are swept in steps, so a fast mouse does not
// tunnel through tissue it should have pushed.
class PushTool : public ProbeTool
{
public:
    static constexpr double maxStepFraction = 0.5; // of the radius, between two pushes of a sweep
    static constexpr int maxStepsPerMove = 16;
    static constexpr double wheelStepFraction = 0.25; // of the radius, per wheel notch

    using ProbeTool::ProbeTool;

    // The stroke without a view: the sphere at LPS `centre` (no push yet), then each moveTo() sweeps it there.
    bool beginPush(const glm::dvec3 &centreLps, const glm::dvec3 &viewDirection);
    void moveTo(const glm::dvec3 &centreLps);
    // Drives the sphere to `depthMm` (>= 0) along the press ray from where the press put it.
    void driveTo(double depthMm);
    const glm::dvec3 &centreLps() const { return m_centre; }

protected:
    void pressAt(VolumeView &view, const QPointF &pos) override;
    void dragAt(VolumeView &view, const QPointF &pos) override;
    bool wheelDuringStroke(VolumeView &view, QWheelEvent *event) override;
    QString strokeText() const override;

private:
    void pushAt(const glm::dvec3 &centreLps);

    glm::dvec3 m_start { 0.0 };
    glm::dvec3 m_centre { 0.0 };
    glm::dvec3 m_normal { 0.0, 0.0, 1.0 }; // the press ray's direction, into the scene
    double m_depthMm = 0.0;
    double m_mmPerPixel = 1.0;
    QPointF m_pressPos;
    QPointF m_lastPos;
};

} // namespace palpate
