// SPDX-License-Identifier: MIT
#include "ui/tf/tfcurveeditor.h"

#include "ui/tf/tfpointmodel.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <limits>

namespace palpate {

namespace {

constexpr double kLeftMargin = 44.0;
constexpr double kRightMargin = 10.0;
constexpr double kTopMargin = 8.0;
constexpr double kBottomMargin = 40.0; // colour bar + value labels
constexpr double kColorBarGap = 4.0;
constexpr double kColorBarHeight = 14.0;
// Shift+drag: pixels of vertical motion that double (or halve) the window.
constexpr double kWindowPixelsPerDoubling = 120.0;

double distance(const QPointF &a, const QPointF &b)
{
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

} // namespace

TfCurveEditor::TfCurveEditor(TfPointModel *model, QWidget *parent) : QWidget(parent), m_model(model)
{
    Q_ASSERT(model);
    setObjectName(QStringLiteral("tfCurveEditor"));
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true); // for the hover cursor over points
    setToolTip(tr("Drag points; double-click to add; Delete removes; Shift+drag: window/level; wheel: zoom"));
    connect(model, &TfPointModel::transferFunctionChanged, this, &TfCurveEditor::onModelChanged);
    connect(model, &QAbstractItemModel::modelReset, this, &TfCurveEditor::onModelChanged);
    fitToCurve();
}

QSize TfCurveEditor::sizeHint() const
{
    return {420, 220};
}

QSize TfCurveEditor::minimumSizeHint() const
{
    return {200, 120};
}

void TfCurveEditor::setHistogram(const Histogram &histogram, double dataLo, double dataHi)
{
    m_histogram = histogram;
    m_dataLo = dataLo;
    m_dataHi = dataHi > dataLo ? dataHi : dataLo + 1.0;
    m_hasDataRange = true;
    zoomToDataRange();
}

void TfCurveEditor::setViewRange(double lo, double hi)
{
    if (!std::isfinite(lo) || !std::isfinite(hi))
        return;
    if (!(hi > lo))
        hi = lo + 1.0;
    m_viewLo = lo;
    m_viewHi = hi;
    update();
}

void TfCurveEditor::setLogScale(bool on)
{
    m_logScale = on;
    update();
}

void TfCurveEditor::setStiffnessEditing(bool on)
{
    if (on == m_stiffnessEditing)
        return;
    m_stiffnessEditing = on;
    setSelectedPoint(-1);
    Q_EMIT stiffnessEditingChanged(on);
    update();
}

void TfCurveEditor::setSelectedPoint(int index)
{
    const int n = int(m_stiffnessEditing ? m_model->transferFunction().stiffnessCurve().size()
                                         : m_model->transferFunction().points().size());
    if (index < 0 || index >= n)
        index = -1;
    if (index == m_selected)
        return;
    m_selected = index;
    Q_EMIT selectedPointChanged(index);
    update();
}

void TfCurveEditor::zoomToDataRange()
{
    if (m_hasDataRange)
        setViewRange(m_dataLo, m_dataHi);
    else
        fitToCurve();
}

void TfCurveEditor::fitToCurve()
{
    const TransferFunction &tf = m_model->transferFunction();
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (const TfPoint &p : tf.points()) {
        lo = std::min(lo, p.value);
        hi = std::max(hi, p.value);
    }
    for (const StiffnessPoint &s : tf.stiffnessCurve()) {
        lo = std::min(lo, s.value);
        hi = std::max(hi, s.value);
    }
    if (m_hasDataRange) {
        lo = std::min(lo, m_dataLo);
        hi = std::max(hi, m_dataHi);
    }
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
        lo = 0.0;
        hi = 1.0;
    }
    const double pad = 0.02 * std::max(hi - lo, 1e-6);
    setViewRange(lo - pad, hi + pad);
}

QRectF TfCurveEditor::plotRect() const
{
    return QRectF(kLeftMargin, kTopMargin, std::max(1.0, width() - kLeftMargin - kRightMargin),
                  std::max(1.0, height() - kTopMargin - kBottomMargin));
}

QRectF TfCurveEditor::colorBarRect() const
{
    const QRectF plot = plotRect();
    return QRectF(plot.left(), plot.bottom() + kColorBarGap, plot.width(), kColorBarHeight);
}

double TfCurveEditor::valueToX(double v) const
{
    const QRectF plot = plotRect();
    return plot.left() + (v - m_viewLo) / (m_viewHi - m_viewLo) * plot.width();
}

double TfCurveEditor::valueAt(double x) const
{
    const QRectF plot = plotRect();
    return m_viewLo + (x - plot.left()) / plot.width() * (m_viewHi - m_viewLo);
}

double TfCurveEditor::opacityToY(double opacity) const
{
    const QRectF plot = plotRect();
    const double f = std::pow(std::clamp(opacity, 0.0, 1.0), 1.0 / kOpacityGamma);
    return plot.bottom() - f * plot.height();
}

double TfCurveEditor::opacityAt(double y) const
{
    const QRectF plot = plotRect();
    const double f = std::clamp((plot.bottom() - y) / plot.height(), 0.0, 1.0);
    return std::pow(f, kOpacityGamma);
}

double TfCurveEditor::stiffnessToY(double s) const
{
    const QRectF plot = plotRect();
    return plot.bottom() - std::clamp(s, 0.0, 1.0) * plot.height();
}

double TfCurveEditor::yToStiffness(double y) const
{
    const QRectF plot = plotRect();
    return std::clamp((plot.bottom() - y) / plot.height(), 0.0, 1.0);
}

QPointF TfCurveEditor::pointPosition(int index) const
{
    const TfPoint &p = m_model->transferFunction().points().at(std::size_t(index));
    return {valueToX(p.value), opacityToY(p.opacity)};
}

QPointF TfCurveEditor::stiffnessPointPosition(int index) const
{
    const StiffnessPoint &s = m_model->transferFunction().stiffnessCurve().at(std::size_t(index));
    return {valueToX(s.value), stiffnessToY(s.stiffness)};
}

// The nearest point within the hit radius, so that crowded points still pick the one under the cursor.
int TfCurveEditor::hitPoint(const QPointF &pos) const
{
    int best = -1;
    double bestD = kHitRadius;
    for (int i = 0; i < int(m_model->transferFunction().points().size()); ++i) {
        const double d = distance(pointPosition(i), pos);
        if (d <= bestD) {
            best = i;
            bestD = d;
        }
    }
    return best;
}

int TfCurveEditor::hitStiffnessPoint(const QPointF &pos) const
{
    int best = -1;
    double bestD = kHitRadius;
    for (int i = 0; i < int(m_model->transferFunction().stiffnessCurve().size()); ++i) {
        const double d = distance(stiffnessPointPosition(i), pos);
        if (d <= bestD) {
            best = i;
            bestD = d;
        }
    }
    return best;
}

int TfCurveEditor::hitColorStop(const QPointF &pos) const
{
    const QRectF bar = colorBarRect().adjusted(0, -kColorBarGap, 0, kColorBarGap);
    if (!bar.contains(pos))
        return -1;
    int best = -1;
    double bestD = kHitRadius;
    for (int i = 0; i < int(m_model->transferFunction().points().size()); ++i) {
        const double d = std::abs(pointPosition(i).x() - pos.x());
        if (d <= bestD) {
            best = i;
            bestD = d;
        }
    }
    return best;
}

void TfCurveEditor::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton || m_drag != Drag::None) {
        QWidget::mousePressEvent(event);
        return;
    }
    const QPointF pos = event->position();
    m_dragStartPos = pos;
    if (event->modifiers() & Qt::ShiftModifier) {
        m_dragStartValues.clear();
        for (const TfPoint &p : m_model->transferFunction().points())
            m_dragStartValues.push_back(p.value);
        if (m_dragStartValues.empty())
            return;
        m_drag = Drag::WindowLevel;
    } else if (m_stiffnessEditing) {
        const int hit = hitStiffnessPoint(pos);
        setSelectedPoint(hit);
        if (hit < 0)
            return;
        m_drag = Drag::StiffnessPoint;
    } else {
        int hit = hitPoint(pos);
        Drag drag = Drag::Point;
        if (hit < 0) {
            hit = hitColorStop(pos);
            drag = Drag::ColorStop;
        }
        setSelectedPoint(hit);
        if (hit < 0)
            return;
        m_drag = drag;
    }
    m_model->beginInteraction();
    event->accept();
}

void TfCurveEditor::mouseMoveEvent(QMouseEvent *event)
{
    if (m_drag == Drag::None) {
        const QPointF pos = event->position();
        const bool overPoint = m_stiffnessEditing ? hitStiffnessPoint(pos) >= 0 : hitPoint(pos) >= 0;
        const bool overStop = !m_stiffnessEditing && hitColorStop(pos) >= 0;
        setCursor(overPoint ? Qt::SizeAllCursor : overStop ? Qt::SizeHorCursor : Qt::ArrowCursor);
        QWidget::mouseMoveEvent(event);
        return;
    }
    if (m_drag == Drag::WindowLevel)
        windowLevelTo(event->position());
    else
        dragTo(event->position());
    event->accept();
}

void TfCurveEditor::mouseReleaseEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton || m_drag == Drag::None) {
        QWidget::mouseReleaseEvent(event);
        return;
    }
    if (m_drag == Drag::WindowLevel)
        windowLevelTo(event->position());
    else
        dragTo(event->position());
    const Drag drag = m_drag;
    m_drag = Drag::None;
    m_model->endInteraction(drag == Drag::WindowLevel       ? tr("Window/level transfer function")
                            : drag == Drag::StiffnessPoint ? tr("Move stiffness point")
                                                           : tr("Move transfer function point"));
    event->accept();
}

// Moves the dragged point, kept between its neighbours so that its index (and the selection) stays put.
void TfCurveEditor::dragTo(const QPointF &pos)
{
    TransferFunction tf = m_model->transferFunction();
    const double v = valueAt(pos.x());
    if (m_drag == Drag::StiffnessPoint) {
        std::vector<StiffnessPoint> curve = tf.stiffnessCurve();
        const int n = int(curve.size());
        if (m_selected < 0 || m_selected >= n)
            return;
        const double lo = m_selected > 0 ? curve[std::size_t(m_selected - 1)].value : -std::numeric_limits<double>::max();
        const double hi = m_selected < n - 1 ? curve[std::size_t(m_selected + 1)].value : std::numeric_limits<double>::max();
        curve[std::size_t(m_selected)] = {std::clamp(v, lo, hi), yToStiffness(pos.y())};
        tf.setStiffnessCurve(std::move(curve));
    } else {
        const auto &pts = tf.points();
        const int n = int(pts.size());
        if (m_selected < 0 || m_selected >= n)
            return;
        TfPoint p = pts[std::size_t(m_selected)];
        const double lo = m_selected > 0 ? pts[std::size_t(m_selected - 1)].value : -std::numeric_limits<double>::max();
        const double hi = m_selected < n - 1 ? pts[std::size_t(m_selected + 1)].value : std::numeric_limits<double>::max();
        p.value = std::clamp(v, lo, hi);
        if (m_drag == Drag::Point)
            p.opacity = opacityAt(pos.y());
        tf.setPoint(m_selected, p);
    }
    m_model->updateInteraction(tf);
}

// Level: horizontal motion shifts every point; window: vertical motion scales their spread about the
// centre of the points at the press (up widens), so the curve's shape is kept.
void TfCurveEditor::windowLevelTo(const QPointF &pos)
{
    const auto [minIt, maxIt] = std::minmax_element(m_dragStartValues.begin(), m_dragStartValues.end());
    const double centre = 0.5 * (*minIt + *maxIt);
    const double shift = (pos.x() - m_dragStartPos.x()) / plotRect().width() * (m_viewHi - m_viewLo);
    const double scale = std::exp2((m_dragStartPos.y() - pos.y()) / kWindowPixelsPerDoubling);
    TransferFunction tf = m_model->transferFunction();
    std::vector<TfPoint> pts = tf.points();
    if (pts.size() != m_dragStartValues.size())
        return;
    for (std::size_t i = 0; i < pts.size(); ++i)
        pts[i].value = centre + shift + (m_dragStartValues[i] - centre) * scale;
    tf.setPoints(std::move(pts));
    m_model->updateInteraction(tf);
}

void TfCurveEditor::mouseDoubleClickEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton || (event->modifiers() & Qt::ShiftModifier)) {
        QWidget::mouseDoubleClickEvent(event);
        return;
    }
    const QPointF pos = event->position();
    TransferFunction tf = m_model->transferFunction();
    if (m_stiffnessEditing) {
        if (hitStiffnessPoint(pos) >= 0 || !plotRect().contains(pos))
            return;
        std::vector<StiffnessPoint> curve = tf.stiffnessCurve();
        const StiffnessPoint s{valueAt(pos.x()), yToStiffness(pos.y())};
        curve.push_back(s);
        tf.setStiffnessCurve(curve);
        m_model->applyEdit(tf, tr("Add stiffness point"));
        const auto &sorted = m_model->transferFunction().stiffnessCurve();
        setSelectedPoint(int(std::find(sorted.begin(), sorted.end(), s) - sorted.begin()));
        event->accept();
        return;
    }
    int hit = hitPoint(pos);
    if (hit < 0)
        hit = hitColorStop(pos);
    if (hit >= 0) {
        setSelectedPoint(hit);
        Q_EMIT colorEditRequested(hit);
    } else if (plotRect().contains(pos)) {
        const double v = valueAt(pos.x());
        const TfPoint p{v, glm::vec3(tf.points().empty() ? glm::vec4(1.0f) : tf.sample(v)), opacityAt(pos.y())};
        const int index = tf.addPoint(p);
        m_model->applyEdit(tf, tr("Add transfer function point"));
        setSelectedPoint(index);
    }
    event->accept();
}

void TfCurveEditor::removeSelected()
{
    if (m_selected < 0)
        return;
    TransferFunction tf = m_model->transferFunction();
    if (m_stiffnessEditing) {
        std::vector<StiffnessPoint> curve = tf.stiffnessCurve();
        if (m_selected >= int(curve.size()))
            return;
        curve.erase(curve.begin() + m_selected);
        tf.setStiffnessCurve(std::move(curve));
        m_model->applyEdit(tf, tr("Remove stiffness point"));
    } else {
        tf.removePoint(m_selected);
        m_model->applyEdit(tf, tr("Remove transfer function point"));
    }
    setSelectedPoint(-1);
}

void TfCurveEditor::keyPressEvent(QKeyEvent *event)
{
    if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) && m_drag == Drag::None
        && m_selected >= 0) {
        removeSelected();
        event->accept();
        return;
    }
    QWidget::keyPressEvent(event);
}

void TfCurveEditor::wheelEvent(QWheelEvent *event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0.0) {
        QWidget::wheelEvent(event);
        return;
    }
    const double anchor = valueAt(event->position().x());
    const double factor = std::pow(0.85, steps);
    setViewRange(anchor + (m_viewLo - anchor) * factor, anchor + (m_viewHi - anchor) * factor);
    event->accept();
}

void TfCurveEditor::onModelChanged()
{
    const int n = int(m_stiffnessEditing ? m_model->transferFunction().stiffnessCurve().size()
                                         : m_model->transferFunction().points().size());
    if (m_selected >= n)
        setSelectedPoint(-1);
    update();
}

} // namespace palpate
