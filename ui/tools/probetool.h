// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/deformdeltacomposer.h"
#include "ui/tools/orbitinteraction.h"
#include "ui/tools/viewinteraction.h"

#include <QPointF>
#include <QString>

#include <glm/glm.hpp>

#include <functional>
#include <optional>

namespace palpate {

class VolumeView;
class Workspace;

// What Grab and Push share: the probe radius, the stroke (press to release) recorded as one composed delta and
// pushed as one StrokeCommand on release, and the probe's position for drawing. The left button strokes;
// the middle button and the wheel still pan and zoom (through an OrbitInteraction) so the view stays usable.
// Every change goes through the Workspace, so every view hears about it.
class ProbeTool : public ViewInteraction
{
public:
    static constexpr double minRadiusMm = 0.5;
    static constexpr double maxRadiusMm = 500.0;

    explicit ProbeTool(Workspace *workspace);
    ~ProbeTool() override = default;

    double radiusMm() const { return m_radiusMm; }
    void setRadiusMm(double radiusMm);
    // Beyond this distance (mm) from the probe nothing moves (DeformationEngine::grab/push).
    static constexpr double minInfluenceMm = 1.0;
    static constexpr double maxInfluenceMm = 2000.0;
    double influenceMm() const { return m_influenceMm; }
    void setInfluenceMm(double influenceMm);
    // The last step of the stroke could not be followed in full (anchored tissue at its limit): the overlay
    // draws the probe so.
    bool saturated() const { return m_saturated; }

    bool strokeActive() const { return m_active; }
    // Ends the stroke: the tissue settles (DeformationEngine::settle), then one StrokeCommand on the
    // workspace's undo stack when the field changed, else nothing (and the engine's log loses the stroke's
    // no-op entries).
    void endStroke();
    // Takes the stroke back (the field as before the press), without a command.
    void cancelStroke();
    // Forgets the stroke without touching the field (the field was replaced under it).
    void abandonStroke();

    // The probe to draw (LPS centre); nullopt when there is nothing under the cursor.
    std::optional<glm::dvec3> probeCentre() const { return m_probeCentre; }

    // Called when the probe moves or a stroke starts or ends (the controller redraws and switches the cursor).
    std::function<void()> onProbeMoved;
    std::function<void(bool active)> onStrokeActiveChanged;

    bool mousePress(VolumeView &view, QMouseEvent *event) override;
    bool mouseMove(VolumeView &view, QMouseEvent *event) override;
    bool mouseRelease(VolumeView &view, QMouseEvent *event) override;
    bool wheel(VolumeView &view, QWheelEvent *event) override;

protected:
    // The left button went down at pos: start a stroke (beginStroke) or, over empty space, do nothing.
    virtual void pressAt(VolumeView &view, const QPointF &pos) = 0;
    virtual void dragAt(VolumeView &view, const QPointF &pos) = 0;
    virtual bool wheelDuringStroke(VolumeView &, QWheelEvent *) { return false; }
    virtual QString strokeText() const = 0; // the undo command's name

    // The first visible point under pos in the deformed volume (VolumeView::pickFirstVisible, the CPU reference
    // with the screen's TF): where the composite opacity reaches one half, or, along rays that never get that
    // opaque (a faint transfer function), a smaller share, so that what is visible can be grabbed.
    static std::optional<glm::dvec3> pick(const VolumeView &view, const QPointF &pos);
    void beginStroke();
    void recordApplied(const DeformationDelta &delta)
    {
        m_composer.add(delta);
        m_saturated = delta.hasStroke && delta.appliedScale < 1.0;
    }
    void recordReverted(const DeformationDelta &delta) { m_composer.addReverted(delta); }
    void setProbeCentre(const std::optional<glm::dvec3> &lps);
    QString lpsText(const glm::dvec3 &lps) const;

    Workspace *m_workspace;

private:
    void hover(VolumeView &view, const QPointF &pos);
    void setActive(bool active);

    double m_radiusMm = 10.0;
    double m_influenceMm = 60.0;
    bool m_saturated = false;
    bool m_active = false;
    DeformDeltaComposer m_composer;
    std::optional<glm::dvec3> m_probeCentre;
    OrbitInteraction m_orbit; // middle-button pan and wheel zoom in the probe modes
    bool m_orbiting = false;
};

} // namespace palpate
