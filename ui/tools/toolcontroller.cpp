// SPDX-License-Identifier: MIT
#include "ui/tools/toolcontroller.h"

#include "core/deform/deformationengine.h"

#include "ui/tools/probeoverlay.h"
#include "ui/views/volumeview.h"
#include "ui/window/workspace.h"

#include <QAction>
#include <QActionGroup>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QToolBar>

#include <cmath>

namespace palpate {

ToolController::ToolController(Workspace *workspace, VolumeView *view, QWidget *window)
    : QObject(window), m_workspace(workspace), m_view(view), m_grab(workspace), m_push(workspace),
      m_overlay(new ProbeOverlay(view)), m_group(new QActionGroup(this))
{
    setObjectName(QStringLiteral("toolController"));
    struct Spec
    {
        Tool tool;
        const char *name;
        QString text;
        Qt::Key key;
        QString tip;
    };
    const Spec specs[] = {
        { Tool::Rotate, "actionToolRotate", tr("&Rotate"), Qt::Key_R,
            tr("Rotate: drag to orbit, middle-drag to pan, wheel to zoom (R)") },
        { Tool::Grab, "actionToolGrab", tr("&Grab"), Qt::Key_G, tr("Grab: drag tissue in the view plane (G)") },
        { Tool::Push, "actionToolPush", tr("&Push"), Qt::Key_P,
            tr("Push: a sphere that pushes tissue aside; the wheel moves it along the view ray while pressed (P)") },
    };
    for (const Spec &s : specs) {
        QAction *a = new QAction(s.text, this);
        a->setObjectName(QString::fromLatin1(s.name));
        a->setCheckable(true);
        a->setShortcut(QKeySequence(s.key));
        a->setToolTip(s.tip);
        a->setStatusTip(s.tip);
        m_group->addAction(a);
        window->addAction(a);
        connect(a, &QAction::triggered, this, [this, t = s.tool] { setTool(t); });
        m_actions[int(s.tool)] = a;
    }
    m_actions[int(Tool::Rotate)]->setChecked(true);

    m_smaller = new QAction(tr("Smaller Probe"), this);
    m_smaller->setObjectName(QStringLiteral("actionRadiusSmaller"));
    m_smaller->setShortcut(QKeySequence(Qt::Key_BracketLeft));
    connect(m_smaller, &QAction::triggered, this, [this] { setRadiusMm(radiusMm() / radiusStepFactor); });
    m_larger = new QAction(tr("Larger Probe"), this);
    m_larger->setObjectName(QStringLiteral("actionRadiusLarger"));
    m_larger->setShortcut(QKeySequence(Qt::Key_BracketRight));
    connect(m_larger, &QAction::triggered, this, [this] { setRadiusMm(radiusMm() * radiusStepFactor); });
    window->addAction(m_smaller);
    window->addAction(m_larger);
    m_cancel = new QAction(tr("Cancel Stroke"), this);
    m_cancel->setObjectName(QStringLiteral("actionCancelStroke"));
    m_cancel->setShortcut(QKeySequence(Qt::Key_Escape));
    connect(m_cancel, &QAction::triggered, this, [this] {
        if (ProbeTool *p = activeProbe(); p && p->strokeActive()) {
            p->cancelStroke(); // the rest of the drag does nothing; the release makes no undo step
            if (m_view)
                m_view->setInteracting(false);
        }
    });
    window->addAction(m_cancel);

    for (ProbeTool *t : { static_cast<ProbeTool *>(&m_grab), static_cast<ProbeTool *>(&m_push) }) {
        t->onProbeMoved = [this] {
            if (m_overlay)
                m_overlay->update();
        };
        t->onStrokeActiveChanged = [this](bool active) {
            updateCursor();
            if (m_overlay)
                m_overlay->update();
            Q_EMIT strokeActiveChanged(active);
        };
    }
    // The probe sits in LPS: redraw it when the camera moves.
    connect(m_view, &VolumeView::frameRendered, m_overlay, [this] {
        if (m_overlay && m_overlay->isVisible())
            m_overlay->update();
    });
    connect(m_workspace, &Workspace::volumeChanged, this, &ToolController::volumeChanged);
    connect(m_workspace, &Workspace::deformationReplaced, this, [this] {
        m_grab.abandonStroke(); // the field under the stroke is gone; its deltas no longer apply
        m_push.abandonStroke();
    });
    updateCursor();
}

ToolController::~ToolController()
{
    if (m_view && (m_view->interaction() == &m_grab || m_view->interaction() == &m_push))
        m_view->setInteraction(nullptr);
}

QAction *ToolController::toolAction(Tool tool) const
{
    return m_actions[int(tool)];
}

ProbeTool *ToolController::activeProbe()
{
    switch (m_tool) {
    case Tool::Grab:
        return &m_grab;
    case Tool::Push:
        return &m_push;
    case Tool::Rotate:
        break;
    }
    return nullptr;
}

void ToolController::setTool(Tool tool)
{
    if (tool == m_tool)
        return;
    if (ProbeTool *p = activeProbe())
        p->endStroke(); // switching mid-stroke (a shortcut while dragging) keeps what was done as one step
    m_tool = tool;
    m_actions[int(tool)]->setChecked(true);
    ProbeTool *probe = activeProbe();
    if (m_view) {
        m_view->setInteraction(probe);
        m_view->setMouseTracking(probe != nullptr); // the probe follows the cursor before the press
    }
    if (m_overlay)
        m_overlay->setProbe(probe);
    updateCursor();
    Q_EMIT toolChanged(tool);
}

void ToolController::setRadiusMm(double radiusMm)
{
    const double r = std::clamp(radiusMm, ProbeTool::minRadiusMm, ProbeTool::maxRadiusMm);
    if (r == m_grab.radiusMm() && r == m_push.radiusMm())
        return;
    m_grab.setRadiusMm(r);
    m_push.setRadiusMm(r);
    // The influence distance follows the radius (three radii) until the user sets it.
    if (m_influenceFollowsRadius)
        applyInfluence(DeformationEngine::defaultInfluenceMm(r));
    if (m_spin) {
        const QSignalBlocker block(m_spin);
        m_spin->setValue(r);
    }
    Q_EMIT radiusChanged(r);
}

void ToolController::setInfluenceMm(double influenceMm)
{
    m_influenceFollowsRadius = false;
    applyInfluence(influenceMm);
}

void ToolController::applyInfluence(double influenceMm)
{
    const double d = std::clamp(influenceMm, ProbeTool::minInfluenceMm, ProbeTool::maxInfluenceMm);
    if (d == m_grab.influenceMm() && d == m_push.influenceMm())
        return;
    m_grab.setInfluenceMm(d);
    m_push.setInfluenceMm(d);
    if (m_influenceSpin) {
        const QSignalBlocker block(m_influenceSpin);
        m_influenceSpin->setValue(d);
    }
    Q_EMIT influenceChanged(d);
}

void ToolController::volumeChanged()
{
    m_grab.abandonStroke();
    m_push.abandonStroke();
    if (const ConstVolumePtr v = m_workspace->volume()) {
        // A probe a tenth of the volume's size, in whole half millimetres: it means the same on every volume.
        const glm::dvec3 box = v->geometry().boxSizeMm();
        setRadiusMm(std::max(ProbeTool::minRadiusMm, std::round(0.2 * std::max({ box.x, box.y, box.z })) * 0.5));
        m_influenceFollowsRadius = true;
        applyInfluence(DeformationEngine::defaultInfluenceMm(radiusMm()));
    }
}

void ToolController::updateCursor()
{
    if (!m_view)
        return;
    switch (m_tool) {
    case Tool::Rotate:
        m_view->setCursor(Qt::SizeAllCursor);
        break;
    case Tool::Grab:
        m_view->setCursor(m_grab.strokeActive() ? Qt::ClosedHandCursor : Qt::OpenHandCursor);
        break;
    case Tool::Push:
        m_view->setCursor(Qt::CrossCursor);
        break;
    }
}

QToolBar *ToolController::createToolBar(QWidget *parent)
{
    auto *bar = new QToolBar(tr("Probe"), parent);
    bar->setObjectName(QStringLiteral("probeToolBar"));
    for (QAction *a : m_actions)
        bar->addAction(a);
    bar->addSeparator();
    auto *label = new QLabel(tr("Radius "), bar);
    label->setObjectName(QStringLiteral("probeRadiusLabel"));
    bar->addWidget(label);
    m_spin = new QDoubleSpinBox(bar);
    m_spin->setObjectName(QStringLiteral("probeRadiusSpin"));
    m_spin->setRange(ProbeTool::minRadiusMm, ProbeTool::maxRadiusMm);
    m_spin->setDecimals(1);
    m_spin->setSingleStep(0.5);
    m_spin->setSuffix(tr(" mm"));
    m_spin->setKeyboardTracking(false);
    m_spin->setToolTip(tr("Probe radius ([ smaller, ] larger)"));
    m_spin->setValue(radiusMm());
    label->setBuddy(m_spin);
    bar->addWidget(m_spin);
    connect(m_spin, &QDoubleSpinBox::valueChanged, this, &ToolController::setRadiusMm);
    auto *influenceLabel = new QLabel(tr(" Influence "), bar);
    influenceLabel->setObjectName(QStringLiteral("probeInfluenceLabel"));
    bar->addWidget(influenceLabel);
    m_influenceSpin = new QDoubleSpinBox(bar);
    m_influenceSpin->setObjectName(QStringLiteral("probeInfluenceSpin"));
    m_influenceSpin->setRange(ProbeTool::minInfluenceMm, ProbeTool::maxInfluenceMm);
    m_influenceSpin->setDecimals(1);
    m_influenceSpin->setSingleStep(5.0);
    m_influenceSpin->setSuffix(tr(" mm"));
    m_influenceSpin->setKeyboardTracking(false);
    m_influenceSpin->setToolTip(tr("Influence distance: tissue farther than this from the probe stays where it is"));
    m_influenceSpin->setValue(m_grab.influenceMm());
    influenceLabel->setBuddy(m_influenceSpin);
    bar->addWidget(m_influenceSpin);
    connect(m_influenceSpin, &QDoubleSpinBox::valueChanged, this, &ToolController::setInfluenceMm);
    return bar;
}

} // namespace palpate
