// SPDX-License-Identifier: MIT
#include "ui/tools/probeoverlay.h"

#include "core/raycast/viewplane.h"
#include "ui/tools/probetool.h"
#include "ui/views/volumeview.h"

#include <QEvent>
#include <QPainter>

namespace palpate {

ProbeOverlay::ProbeOverlay(VolumeView *view) : QWidget(view), m_view(view)
{
    setObjectName(QStringLiteral("probeOverlay"));
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setAttribute(Qt::WA_NoSystemBackground);
    setFocusPolicy(Qt::NoFocus);
    setGeometry(view->rect());
    view->installEventFilter(this);
    hide();
}

void ProbeOverlay::setProbe(const ProbeTool *probe)
{
    m_probe = probe;
    setVisible(probe != nullptr);
    update();
}

bool ProbeOverlay::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_view && event->type() == QEvent::Resize)
        setGeometry(m_view->rect());
    return QWidget::eventFilter(watched, event);
}

void ProbeOverlay::paintEvent(QPaintEvent *)
{
    if (!m_probe || !m_probe->probeCentre())
        return;
    const glm::dvec3 c = *m_probe->probeCentre();
    const QSizeF size(m_view->width(), m_view->height());
    const std::optional<QPointF> at = ViewPlane::project(m_view->camera(), size, c);
    if (!at)
        return;
    const double r = ViewPlane::projectedRadius(m_view->camera(), size, c, m_probe->radiusMm());
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    // Saturated: the tissue is at its limit and the probe has run ahead of it (red, dashed).
    const bool saturated = m_probe->strokeActive() && m_probe->saturated();
    const QColor ring = saturated ? QColor(235, 70, 60)
        : m_probe->strokeActive() ? QColor(255, 190, 60)
                                  : QColor(120, 200, 255);
    QColor fill = ring;
    fill.setAlpha(m_probe->strokeActive() ? 60 : 35);
    p.setPen(QPen(ring, saturated ? 2.5 : 1.5, saturated ? Qt::DashLine : Qt::SolidLine));
    p.setBrush(fill);
    p.drawEllipse(*at, r, r);
    p.drawLine(*at - QPointF(4, 0), *at + QPointF(4, 0));
    p.drawLine(*at - QPointF(0, 4), *at + QPointF(0, 4));
}

} // namespace palpate
