// SPDX-License-Identifier: MIT
#pragma once

#include "ui/tools/grabtool.h"
#include "ui/tools/pushtool.h"

#include <QObject>
#include <QPointer>

class QAction;
class QActionGroup;
class QDoubleSpinBox;
class QToolBar;
class QWidget;

namespace palpate {

class ProbeOverlay;
class VolumeView;
class Workspace;

// The interaction modes of the 3D view and their controls: Rotate (the view's own orbit), Grab and Push, as
// checkable actions with the single-key shortcuts R, G and P; the probe radius in mm (a spin box, and [ and ]
// to shrink or grow it); Escape to take back the stroke in progress; the cursor of each mode; and the probe drawn over
// the view.
class ToolController : public QObject
{
    Q_OBJECT
public:
    enum class Tool { Rotate, Grab, Push };
    Q_ENUM(Tool)

    static constexpr double radiusStepFactor = 1.25; // per [ or ]

    // The actions are added to `window`, so their shortcuts work wherever the focus is in it.
    ToolController(Workspace *workspace, VolumeView *view, QWidget *window);
    ~ToolController() override;

    Tool tool() const { return m_tool; }
    void setTool(Tool tool);
    double radiusMm() const { return m_grab.radiusMm(); }
    void setRadiusMm(double radiusMm);
    double influenceMm() const { return m_grab.influenceMm(); }
    // The user's influence distance; until one is set (per volume) it follows the radius
    // (DeformationEngine::defaultInfluenceMm).
    void setInfluenceMm(double influenceMm);

    QAction *toolAction(Tool tool) const;
    QAction *radiusSmallerAction() const { return m_smaller; }
    QAction *radiusLargerAction() const { return m_larger; }
    QAction *cancelStrokeAction() const { return m_cancel; } // Escape: the field as before the press
    // The tool bar: the three modes, the radius and the influence distance side by side (objectName
    // probeToolBar / probeRadiusSpin / probeInfluenceSpin).
    QToolBar *createToolBar(QWidget *parent);

    GrabTool &grabTool() { return m_grab; }
    PushTool &pushTool() { return m_push; }
    ProbeTool *activeProbe();
    bool strokeActive() const { return m_grab.strokeActive() || m_push.strokeActive(); }

Q_SIGNALS:
    void toolChanged(palpate::ToolController::Tool tool);
    void radiusChanged(double radiusMm);
    void influenceChanged(double influenceMm);
    void strokeActiveChanged(bool active);

private:
    void updateCursor();
    void volumeChanged();

    Workspace *m_workspace;
    QPointer<VolumeView> m_view; // a sibling in the window: it may go first when the window is destroyed
    GrabTool m_grab;
    PushTool m_push;
    QPointer<ProbeOverlay> m_overlay; // the view's child
    Tool m_tool = Tool::Rotate;
    QActionGroup *m_group;
    QAction *m_actions[3] = {};
    QAction *m_smaller;
    QAction *m_larger;
    QAction *m_cancel;
    QDoubleSpinBox *m_spin = nullptr;
    QDoubleSpinBox *m_influenceSpin = nullptr;
    bool m_influenceFollowsRadius = true;
    void applyInfluence(double influenceMm);
};

} // namespace palpate
