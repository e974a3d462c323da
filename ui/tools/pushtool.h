// SPDX-License-Identifier: MIT
#pragma once

#include "ui/tools/probetool.h"

namespace palpate {

// Push: a sphere of the probe radius that collides with the tissue. At the press it is centred on the first
// visible point under the cursor; it then follows the cursor in the plane parallel to the screen through that
// depth, and the wheel moves it along the view ray (into or out of the tissue). At every position the nodes it
// covers go to its surface (DeformationEngine::push). Moves longer than half the radius are swept in steps, so
// a fast mouse does not tunnel through tissue it should have pushed.
class PushTool : public ProbeTool
{
public:
    static constexpr double maxStepFraction = 0.5; // of the radius, between two pushes of a sweep
    static constexpr int maxStepsPerMove = 16;
    static constexpr double wheelStepFraction = 0.25; // of the radius, per wheel notch

    using ProbeTool::ProbeTool;

    // The stroke without a view: push at LPS `centre`, then each moveTo() sweeps the sphere there.
    bool beginPush(const glm::dvec3 &centreLps, const glm::dvec3 &viewDirection);
    void moveTo(const glm::dvec3 &centreLps);
    const glm::dvec3 &centreLps() const { return m_centre; }

protected:
    void pressAt(VolumeView &view, const QPointF &pos) override;
    void dragAt(VolumeView &view, const QPointF &pos) override;
    bool wheelDuringStroke(VolumeView &view, QWheelEvent *event) override;
    QString strokeText() const override;

private:
    void pushAt(const glm::dvec3 &centreLps);

    glm::dvec3 m_start{0.0};
    glm::dvec3 m_centre{0.0};
    glm::dvec3 m_normal{0.0, 0.0, 1.0};
    QPointF m_lastPos;
};

} // namespace palpate
