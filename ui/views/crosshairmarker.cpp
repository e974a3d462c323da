// SPDX-License-Identifier: MIT
#include "ui/views/crosshairmarker.h"

#include "ui/views/crosshair.h"
#include "ui/views/volumeview.h"

#include <QEvent>
#include <QPainter>

namespace palpate {

CrosshairMarker::CrosshairMarker(VolumeView *view, Crosshair *crosshair)
    : QWidget(view), m_view(view), m_crosshair(crosshair)
{
    setObjectName(QStringLiteral("crosshairMarker"));
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setAttribute(Qt::WA_NoSystemBackground);
    setGeometry(view->rect());
    view->installEventFilter(this);
    connect(crosshair, &Crosshair::positionChanged, this, [this] { update(); });
}

glm::dvec3 CrosshairMarker::markerPosition() const
{
    return m_crosshair->position();
}

std::optional<QPointF> CrosshairMarker::markerWidgetPosition() const
{
    const Camera &cam = m_view->camera();
    const double w = std::max(1, m_view->width()), h = std::max(1, m_view->height());
    const double d = std::max(cam.distance(), 1e-6);
    const glm::dvec4 clip
        = cam.projectionMatrix(w / h, d * 1e-3, d * 1e3) * cam.viewMatrix() * glm::dvec4(markerPosition(), 1.0);
    if (clip.w <= 0.0)
        return std::nullopt;
    const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
    return QPointF((ndc.x + 1.0) * 0.5 * w, (1.0 - ndc.y) * 0.5 * h);
}

void CrosshairMarker::paintEvent(QPaintEvent *)
{
    if (!m_view->volume())
        return;
    const std::optional<QPointF> c = markerWidgetPosition();
    if (!c)
        return;
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(QColor(0, 200, 255), 1.5));
    const double r = 7.0;
    p.drawLine(*c - QPointF(r, 0), *c - QPointF(2, 0));
    p.drawLine(*c + QPointF(2, 0), *c + QPointF(r, 0));
    p.drawLine(*c - QPointF(0, r), *c - QPointF(0, 2));
    p.drawLine(*c + QPointF(0, 2), *c + QPointF(0, r));
}

bool CrosshairMarker::eventFilter(QObject *watched, QEvent *event)
{
    // Only the size: the marker is repainted with the view's own dirty region (a child inside it), so it follows
    // the camera without a signal; asking for repaints from the view's paint events would loop.
    if (watched == m_view && event->type() == QEvent::Resize)
        setGeometry(m_view->rect());
    return QWidget::eventFilter(watched, event);
}

} // namespace palpate
