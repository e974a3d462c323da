// SPDX-License-Identifier: MIT
#include "ui/tf/tfcurveeditor.h"
#include "ui/tf/tfcurvedrags.h"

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
    return { 420, 220 };
}

QSize TfCurveEditor::minimumSizeHint() const
{
    return { 200, 120 };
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
    return { valueToX(p.value), opacityToY(p.opacity) };
}

QPointF TfCurveEditor::stiffnessPointPosition(int index) const
{
    const StiffnessPoint &s = m_model->transferFunction().stiffnessCurve().at(std::size_t(index));
    return { valueToX(s.value), stiffnessToY(s.stiffness) };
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

TfCurveEditor::~TfCurveEditor() = default;

void TfCurveEditor::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton || m_drag) {
        QWidget::mousePressEvent(event);
        return;
    }
    const QPointF pos = event->position();
    if (event->modifiers() & Qt::ShiftModifier) {
        auto drag = std::make_unique<WindowLevelDrag>(m_model->transferFunction(), pos);
        if (drag->isEmpty())
            return;
        m_drag = std::move(drag);
    } else if (m_stiffnessEditing) {
        const int hit = hitStiffnessPoint(pos);
        setSelectedPoint(hit);
        if (hit < 0)
            return;
        m_drag = std::make_unique<StiffnessPointDrag>(hit);
    } else {
        int hit = hitPoint(pos);
        const bool onColorBar = hit < 0;
        if (onColorBar)
            hit = hitColorStop(pos);
        setSelectedPoint(hit);
        if (hit < 0)
            return;
        m_drag = std::make_unique<PointDrag>(hit, onColorBar);
    }
    m_model->beginInteraction();
    event->accept();
}

void TfCurveEditor::mouseMoveEvent(QMouseEvent *event)
{
    if (!m_drag) {
        const QPointF pos = event->position();
        const bool overPoint = m_stiffnessEditing ? hitStiffnessPoint(pos) >= 0 : hitPoint(pos) >= 0;
        const bool overStop = !m_stiffnessEditing && hitColorStop(pos) >= 0;
        setCursor(overPoint ? Qt::SizeAllCursor : overStop ? Qt::SizeHorCursor : Qt::ArrowCursor);
        QWidget::mouseMoveEvent(event);
        return;
    }
    dragTo(event->position());
    event->accept();
}

void TfCurveEditor::mouseReleaseEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton || !m_drag) {
        QWidget::mouseReleaseEvent(event);
        return;
    }
    dragTo(event->position());
    const std::unique_ptr<Drag> drag = std::move(m_drag);
    m_model->endInteraction(drag->undoText());
    event->accept();
}

void TfCurveEditor::dragTo(const QPointF &pos)
{
    m_model->updateInteraction(m_drag->at(*this, m_model->transferFunction(), pos));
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
        const StiffnessPoint s { valueAt(pos.x()), yToStiffness(pos.y()) };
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
        const TfPoint p { v, glm::vec3(tf.points().empty() ? glm::vec4(1.0f) : tf.sample(v)), opacityAt(pos.y()) };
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
    if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) && !m_drag && m_selected >= 0) {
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
