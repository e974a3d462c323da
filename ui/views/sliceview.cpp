// SPDX-License-Identifier: MIT
#include "ui/views/sliceview.h"
#include "ui/views/slicedrags.h"

#include "core/deform/deformationgrid.h"
#include "ui/views/crosshair.h"
#include "ui/window/workspace.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace palpate {

SliceView::SliceView(SliceOrientation orientation, Workspace *workspace, Crosshair *crosshair, QWidget *parent)
    : QWidget(parent), m_orientation(orientation), m_axes(SliceAxes::of(orientation)), m_workspace(workspace),
      m_crosshair(crosshair)
{
    setObjectName(SliceAxes::name(orientation) + QStringLiteral("SliceView"));
    setMouseTracking(true);
    setFocusPolicy(Qt::ClickFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setMinimumSize(64, 64);
    connect(m_crosshair, &Crosshair::positionChanged, this, &SliceView::crosshairMoved);
    m_planeCoord = glm::dot(m_crosshair->position(), m_axes.normal);
    m_refineTimer.setSingleShot(true);
    m_refineTimer.setInterval(kRefineDelayMs);
    connect(&m_refineTimer, &QTimer::timeout, this, [this] {
        m_interactive = false;
        m_dirty = m_dirty.united(m_coarse);
        m_coarse = {};
        update();
    });
    volumeChanged();
}

const DisplacementField *SliceView::field() const
{
    const DisplacementField &f = m_workspace->deformation().field();
    return f.isEmpty() ? nullptr : &f;
}

void SliceView::setInverseIterations(int k)
{
    if (k == m_iterations)
        return;
    m_iterations = k;
    markAllDirty();
}

void SliceView::setHeatMap(bool on)
{
    if (on != m_style.heatMap) {
        m_style.heatMap = on;
        markAllDirty();
    }
}

void SliceView::setFoldWarning(bool on)
{
    if (on != m_style.foldWarning) {
        m_style.foldWarning = on;
        markAllDirty();
    }
}

void SliceView::setWindowLevel(double window, double level)
{
    m_style.window = std::max(window, 1e-6);
    m_style.level = level;
    markAllDirty();
}

void SliceView::volumeChanged()
{
    if (const ConstVolumePtr v = m_workspace->volume()) {
        const double lo = v->minValue(), hi = v->maxValue();
        m_style.window = std::max(hi - lo, 1e-6);
        m_style.level = 0.5 * (lo + hi);
    }
    m_ruler = Ruler();
    deformationReplaced();
}

void SliceView::deformationReplaced()
{
    const DisplacementField *f = field();
    m_lastMaxDisplacement = f ? float(SliceResampler::supportOf(*f).maxLength) : 0.0f;
    markAllDirty();
}

void SliceView::deformationChanged(const glm::ivec3 &nodeMin, const glm::ivec3 &nodeMax)
{
    const DisplacementField *f = field();
    const ConstVolumePtr v = m_workspace->volume();
    const float newMax = f ? float(SliceResampler::supportOf(*f).maxLength) : 0.0f;
    const double grow = double(std::max(newMax, m_lastMaxDisplacement));
    m_lastMaxDisplacement = newMax;
    m_interactive = true;
    m_refineTimer.start();
    if (!f || !v || m_style.heatMap) { // the heat map is scaled by the largest |u|: all of it may change
        markAllDirty();
        return;
    }
    // Pixels whose rest position changed lie within the cells touching the changed nodes, moved by at most the
    // largest displacement before or after; one voxel more for the trilinear footprint.
    const VolumeGeometry &g = v->geometry();
    const glm::dvec3 h = f->nodeSpacingMm();
    const double pad = grow + glm::length(g.spacing);
    const glm::dvec3 lo = glm::dvec3(nodeMin - 1) * h - pad;
    const glm::dvec3 hi = glm::dvec3(nodeMax + 1) * h + pad;
    double nMin = 1e300, nMax = -1e300;
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 box((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z);
        const glm::dvec3 lps = DeformationGrid::lpsFromBoxMm(g, box);
        const double n = glm::dot(lps, m_axes.normal);
        nMin = std::min(nMin, n);
        nMax = std::max(nMax, n);
        const QPointF w = lpsToWidget(lps);
        x0 = std::min(x0, w.x());
        y0 = std::min(y0, w.y());
        x1 = std::max(x1, w.x());
        y1 = std::max(y1, w.y());
    }
    if (m_planeCoord < nMin || m_planeCoord > nMax)
        return; // the change does not reach this slice
    const QRect r = QRect(QPoint(int(std::floor(x0)) - 2, int(std::floor(y0)) - 2),
        QPoint(int(std::ceil(x1)) + 2, int(std::ceil(y1)) + 2))
                        .intersected(rect());
    if (r.isEmpty())
        return;
    m_dirty = m_dirty.united(r);
    update(r);
}

void SliceView::markAllDirty()
{
    m_dirtyAll = true;
    update();
}

void SliceView::crosshairMoved(const glm::dvec3 &lps)
{
    const double n = glm::dot(lps, m_axes.normal);
    if (n != m_planeCoord) {
        m_planeCoord = n;
        markAllDirty();
    } else {
        update(); // only the lines move
    }
}

int SliceView::sliceAxis() const
{
    const ConstVolumePtr v = m_workspace->volume();
    if (!v)
        return 2;
    int best = 0;
    for (int a = 1; a < 3; ++a)
        if (std::abs(glm::dot(v->geometry().direction[a], m_axes.normal))
            > std::abs(glm::dot(v->geometry().direction[best], m_axes.normal)))
            best = a;
    return best;
}

int SliceView::sliceIndex() const
{
    const ConstVolumePtr v = m_workspace->volume();
    if (!v)
        return 0;
    return int(std::lround(v->geometry().physicalToIndex(m_crosshair->position())[sliceAxis()]));
}

int SliceView::sliceCount() const
{
    const ConstVolumePtr v = m_workspace->volume();
    return v ? v->dims()[sliceAxis()] : 0;
}

SliceView::Placement SliceView::placement(const QSize &size) const
{
    Placement p;
    const ConstVolumePtr v = m_workspace->volume();
    if (!v || size.isEmpty())
        return p;
    const VolumeGeometry &g = v->geometry();
    glm::dvec2 lo(1e300), hi(-1e300);
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 idx(
            (c & 1) ? g.dims.x - 0.5 : -0.5, (c & 2) ? g.dims.y - 0.5 : -0.5, (c & 4) ? g.dims.z - 0.5 : -0.5);
        const glm::dvec3 lps = g.indexToPhysical(idx);
        const glm::dvec2 uv(glm::dot(lps, m_axes.right), glm::dot(lps, m_axes.down));
        lo = glm::min(lo, uv);
        hi = glm::max(hi, uv);
    }
    p.centre = 0.5 * (lo + hi);
    p.mmPerPixel = 1.04 * std::max((hi.x - lo.x) / size.width(), (hi.y - lo.y) / size.height());
    return p;
}

SliceFrame SliceView::frameFor(const QSize &size) const
{
    const Placement p = placement(size);
    SliceFrame f;
    const glm::dvec2 uv0 = p.centre + (glm::dvec2(0.5) - 0.5 * glm::dvec2(size.width(), size.height())) * p.mmPerPixel;
    f.origin = uv0.x * m_axes.right + uv0.y * m_axes.down + m_planeCoord * m_axes.normal;
    f.right = m_axes.right * p.mmPerPixel;
    f.down = m_axes.down * p.mmPerPixel;
    return f;
}

glm::dvec3 SliceView::widgetToLps(const QPointF &pos) const
{
    const SliceFrame f = frameFor(size());
    return f.origin + (pos.x() - 0.5) * f.right + (pos.y() - 0.5) * f.down;
}

QPointF SliceView::lpsToWidget(const glm::dvec3 &lps) const
{
    const Placement p = placement(size());
    const glm::dvec2 uv(glm::dot(lps, m_axes.right), glm::dot(lps, m_axes.down));
    const glm::dvec2 w = (uv - p.centre) / p.mmPerPixel + 0.5 * glm::dvec2(width(), height());
    return { w.x, w.y };
}

void SliceView::ensureImage()
{
    const ConstVolumePtr v = m_workspace->volume();
    if (m_image.size() != size()) {
        m_image = QImage(size(), QImage::Format_ARGB32);
        m_dirtyAll = true;
    }
    if (!v) {
        m_image.fill(Qt::black);
        m_dirtyAll = false;
        m_dirty = {};
        return;
    }
    const QRect r = m_dirtyAll ? m_image.rect() : m_dirty.intersected(m_image.rect());
    m_dirtyAll = false;
    m_dirty = {};
    if (r.isEmpty())
        return;
    SliceResampler(*v, field(), m_iterations)
        .render(m_image, r, frameFor(size()), m_style, m_interactive ? kInteractiveStep : 1);
    if (m_interactive)
        m_coarse = m_coarse.united(r);
    else
        m_coarse = m_coarse.intersected(r) == m_coarse ? QRect() : m_coarse; // a full exact pass clears it
    m_lastRenderedPixels = r.width() * r.height();
}

void SliceView::refine()
{
    m_refineTimer.stop();
    m_interactive = false;
    m_dirty = m_dirty.united(m_coarse);
    m_coarse = {};
    ensureImage();
    update();
}

QImage SliceView::sliceImage()
{
    ensureImage();
    return m_image;
}

QImage SliceView::renderImage(const QSize &size) const
{
    QImage img(size, QImage::Format_ARGB32);
    img.fill(Qt::black);
    if (const ConstVolumePtr v = m_workspace->volume())
        SliceResampler(*v, field(), m_iterations).render(img, img.rect(), frameFor(size), m_style);
    return img;
}

void SliceView::setRuler(const Ruler &ruler)
{
    m_ruler = ruler;
    update();
    Q_EMIT rulerChanged();
}

void SliceView::clearRuler()
{
    setRuler(Ruler());
}

QString SliceView::rulerText() const
{
    if (!m_ruler.isValid())
        return {};
    return tr("%1 mm (rest %2 mm)")
        .arg(m_ruler.deformedLengthMm(field()), 0, 'f', 1)
        .arg(m_ruler.restLengthMm(), 0, 'f', 1);
}

void SliceView::paintEvent(QPaintEvent *)
{
    ensureImage();
    QPainter p(this);
    p.drawImage(0, 0, m_image);
    drawOverlay(p);
}

void SliceView::drawOverlay(QPainter &p) const
{
    const ConstVolumePtr v = m_workspace->volume();
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QColor(255, 210, 0));
    const QFontMetrics fm(font());
    const int m = 4;
    p.drawText(QRect(0, 0, width(), height()).adjusted(m, 0, 0, 0), Qt::AlignVCenter | Qt::AlignLeft, m_axes.leftLabel);
    p.drawText(
        QRect(0, 0, width(), height()).adjusted(0, 0, -m, 0), Qt::AlignVCenter | Qt::AlignRight, m_axes.rightLabel);
    p.drawText(QRect(0, m, width(), height()), Qt::AlignTop | Qt::AlignHCenter, m_axes.topLabel);
    p.drawText(QRect(0, 0, width(), height() - m), Qt::AlignBottom | Qt::AlignHCenter, m_axes.bottomLabel);
    if (!v)
        return;
    p.setPen(Qt::white);
    const QString title = tr("%1 %2/%3")
                              .arg(m_orientation == SliceOrientation::Axial        ? tr("Axial")
                                      : m_orientation == SliceOrientation::Coronal ? tr("Coronal")
                                                                                   : tr("Sagittal"))
                              .arg(sliceIndex() + 1)
                              .arg(sliceCount());
    p.drawText(QPoint(m, fm.ascent() + m), title);
    p.drawText(QPoint(m, height() - fm.descent() - m),
        tr("W %1 L %2").arg(m_style.window, 0, 'g', 4).arg(m_style.level, 0, 'g', 4));

    const QPointF c = lpsToWidget(m_crosshair->position());
    p.setPen(QPen(QColor(0, 200, 255, 170), 1.0));
    p.drawLine(QPointF(0, c.y()), QPointF(width(), c.y()));
    p.drawLine(QPointF(c.x(), 0), QPointF(c.x(), height()));

    if (m_ruler.isValid()) {
        const VolumeGeometry &g = v->geometry();
        const QPointF a = lpsToWidget(DeformationGrid::lpsFromBoxMm(g, m_ruler.deformedA(field())));
        const QPointF b = lpsToWidget(DeformationGrid::lpsFromBoxMm(g, m_ruler.deformedB(field())));
        p.setPen(QPen(QColor(120, 255, 120), 1.5));
        p.drawLine(a, b);
        p.drawEllipse(a, 2.5, 2.5);
        p.drawEllipse(b, 2.5, 2.5);
        p.drawText(b + QPointF(6, -6), rulerText());
    }
}

void SliceView::resizeEvent(QResizeEvent *)
{
    markAllDirty();
}

void SliceView::moveCrosshairTo(const QPointF &pos)
{
    // Within the plane only: the coordinate along the normal stays, so this view keeps its slice.
    glm::dvec3 lps = widgetToLps(pos);
    lps += (m_planeCoord - glm::dot(lps, m_axes.normal)) * m_axes.normal;
    m_crosshair->setPosition(lps);
}

SliceView::~SliceView() = default;

glm::dvec3 SliceView::restBoxMmAt(const QPointF &pos) const
{
    const ConstVolumePtr v = m_workspace->volume();
    const SliceResampler s(*v, field(), m_iterations);
    return DeformationGrid::boxMmFromLps(v->geometry(), s.restPosition(widgetToLps(pos)));
}

void SliceView::mousePressEvent(QMouseEvent *event)
{
    if (!m_workspace->volume() || m_drag)
        return;
    const QPointF pos = event->position();
    if (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ControlModifier))
        m_drag = std::make_unique<RulerDrag>(*this, pos);
    else if (event->button() == Qt::LeftButton)
        m_drag = std::make_unique<CrosshairDrag>(*this, pos);
    else if (event->button() == Qt::RightButton)
        m_drag = std::make_unique<WindowLevelDrag>(*this, pos);
}

void SliceView::mouseMoveEvent(QMouseEvent *event)
{
    if (!m_workspace->volume())
        return;
    Q_EMIT cursorMoved(widgetToLps(event->position()));
    if (m_drag)
        m_drag->move(*this, event->position());
}

void SliceView::mouseReleaseEvent(QMouseEvent *)
{
    if (const std::unique_ptr<Drag> drag = std::move(m_drag))
        drag->release(*this);
}

void SliceView::mouseDoubleClickEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton)
        Q_EMIT maximiseRequested();
}

void SliceView::wheelEvent(QWheelEvent *event)
{
    const ConstVolumePtr v = m_workspace->volume();
    const int steps = event->angleDelta().y() / 120;
    if (!v || steps == 0)
        return;
    const double step = v->geometry().spacing[sliceAxis()];
    m_crosshair->setPosition(m_crosshair->position() + double(steps) * step * m_axes.normal);
    event->accept();
}

void SliceView::keyPressEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) {
        clearRuler();
        return;
    }
    if (event->key() == Qt::Key_PageUp || event->key() == Qt::Key_PageDown) {
        QWheelEvent wheel(QPointF(), QPointF(), QPoint(), QPoint(0, event->key() == Qt::Key_PageUp ? 120 : -120),
            Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        wheelEvent(&wheel);
        return;
    }
    QWidget::keyPressEvent(event);
}

void SliceView::leaveEvent(QEvent *)
{
    Q_EMIT cursorLeft();
}

} // namespace palpate
