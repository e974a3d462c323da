// SPDX-License-Identifier: MIT
#pragma once

#include "ui/tools/probetool.h"

namespace palpate {

// Grab: press on tissue, drag it. At the press the first visible point y under the cursor is picked in the
// deformed volume and traced back to its rest position X = φ⁻¹(y); the mouse then moves y in the plane
// parallel to the screen through y (the camera's own rays, so perspective-correct), and the nodes around X
// follow through ChainMail.
//
// Each move takes back the stroke's previous grab and grabs again from the stroke's start with the whole drag
// so far (not the step since the last move): ChainMail is path dependent, so increments would leave
// the result depending on how fast and along which path the mouse went, and dragging back would not bring the
// tissue back. Re-applying the total makes the tissue a function of the cursor position alone (smooth, and
// back to rest when the cursor returns), costs the same (the wave covers the same nodes either way; the revert
// is a sparse copy), and leaves exactly one grab in the stroke log, which replays the stroke.
class GrabTool : public ProbeTool
{
public:
    static constexpr int inverseIterations = 40; // φ⁻¹ to far below a micrometre with ChainMail's limits

    using ProbeTool::ProbeTool;

    // The stroke without a view (tests, scripts): grab at LPS point `picked`, drag in the plane through it with
    // normal `viewDirection`, each dragTo() the new LPS position of the picked point.
    bool beginGrab(const glm::dvec3 &pickedLps, const glm::dvec3 &viewDirection);
    void dragTo(const glm::dvec3 &targetLps);

    const glm::dvec3 &materialPointBoxMm() const { return m_material; }
    glm::dvec3 dragLps() const { return m_dragLps; }

protected:
    void pressAt(VolumeView &view, const QPointF &pos) override;
    void dragAt(VolumeView &view, const QPointF &pos) override;
    QString strokeText() const override;

private:
    glm::dvec3 m_picked{0.0};   // LPS
    glm::dvec3 m_normal{0.0, 0.0, 1.0};
    glm::dvec3 m_material{0.0}; // box mm, rest position of the picked tissue
    glm::dvec3 m_dragLps{0.0};
    DeformationDelta m_last;    // the stroke's current grab, taken back before the next
};

} // namespace palpate
