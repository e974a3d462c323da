// SPDX-License-Identifier: MIT
// TfCurveEditor's drawing, kept apart from its interaction code.
#include "ui/tf/tfcurveeditor.h"

#include "ui/tf/tfpointmodel.h"

#include <QImage>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace palpate {

namespace {

// A step of 1, 2 or 5 times a power of ten giving about `ticks` ticks over `span`.
double niceStep(double span, int ticks)
{
    const double raw = span / std::max(ticks, 1);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : { 1.0, 2.0, 5.0, 10.0 })
        if (m * mag >= raw)
            return m * mag;
    return 10.0 * mag;
}

const QColor kStiffnessColor(230, 120, 20);

} // namespace

void TfCurveEditor::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing, true);
    p.fillRect(rect(), palette().window());
    const QRectF plot = plotRect();
    p.fillRect(plot, palette().base());
    if (m_hasDataRange) {
        // Shade what lies outside the volume's values: points there affect nothing visible.
        const QColor shade = palette().color(QPalette::Mid);
        const double x0 = std::clamp(valueToX(m_dataLo), plot.left(), plot.right());
        const double x1 = std::clamp(valueToX(m_dataHi), plot.left(), plot.right());
        p.fillRect(QRectF(plot.left(), plot.top(), x0 - plot.left(), plot.height()), shade);
        p.fillRect(QRectF(x1, plot.top(), plot.right() - x1, plot.height()), shade);
    }
    p.save();
    p.setClipRect(plot);
    paintHistogram(p, plot);
    paintAxes(p, plot);
    paintOpacityCurve(p, plot, !m_stiffnessEditing);
    if (m_stiffnessEditing)
        paintStiffnessCurve(p, plot);
    p.restore();
    p.setPen(palette().color(QPalette::Dark));
    p.setBrush(Qt::NoBrush);
    p.drawRect(plot);
    paintColorBar(p, colorBarRect());
}

void TfCurveEditor::paintHistogram(QPainter &p, const QRectF &plot) const
{
    const auto &counts = m_histogram.counts;
    if (counts.empty())
        return;
    const double maxCount = double(*std::max_element(counts.begin(), counts.end()));
    if (maxCount <= 0.0)
        return;
    const double norm = m_logScale ? std::log1p(maxCount) : maxCount;
    QPainterPath path;
    path.moveTo(valueToX(m_histogram.lo), plot.bottom());
    for (std::size_t b = 0; b < counts.size(); ++b) {
        const double c = double(counts[b]);
        const double h = (m_logScale ? std::log1p(c) : c) / norm * plot.height();
        const double x0 = valueToX(m_histogram.lo + double(b) * m_histogram.binWidth());
        const double x1 = valueToX(m_histogram.lo + double(b + 1) * m_histogram.binWidth());
        path.lineTo(x0, plot.bottom() - h);
        path.lineTo(x1, plot.bottom() - h);
    }
    path.lineTo(valueToX(m_histogram.hi), plot.bottom());
    path.closeSubpath();
    QColor fill = palette().color(QPalette::Text);
    fill.setAlphaF(0.18f);
    p.setPen(Qt::NoPen);
    p.setBrush(fill);
    p.drawPath(path);
}

void TfCurveEditor::paintAxes(QPainter &p, const QRectF &plot) const
{
    QColor grid = palette().color(QPalette::Text);
    grid.setAlphaF(0.15f);
    p.setPen(QPen(grid, 1.0, Qt::DotLine));
    for (double a : { 0.01, 0.05, 0.1, 0.25, 0.5 })
        p.drawLine(QPointF(plot.left(), opacityToY(a)), QPointF(plot.right(), opacityToY(a)));
    const double step = niceStep(m_viewHi - m_viewLo, std::max(2, int(plot.width() / 70.0)));
    for (double v = std::ceil(m_viewLo / step) * step; v <= m_viewHi; v += step)
        p.drawLine(QPointF(valueToX(v), plot.top()), QPointF(valueToX(v), plot.bottom()));

    // Labels sit outside the plot, so drop the clip for them.
    p.save();
    p.setClipping(false);
    p.setPen(palette().color(QPalette::WindowText));
    QFont f = font();
    f.setPointSizeF(std::max(6.0, f.pointSizeF() * 0.8));
    p.setFont(f);
    const auto label = m_stiffnessEditing ? std::vector<double> { 0.0, 0.25, 0.5, 0.75, 1.0 }
                                          : std::vector<double> { 0.0, 0.01, 0.05, 0.1, 0.25, 0.5, 1.0 };
    for (double a : label) {
        const double y = m_stiffnessEditing ? stiffnessToY(a) : opacityToY(a);
        p.drawText(QRectF(0, y - 7, plot.left() - 4, 14), Qt::AlignRight | Qt::AlignVCenter, QString::number(a));
    }
    p.drawText(plot.adjusted(6, 2, -6, 0), Qt::AlignRight | Qt::AlignTop,
        m_stiffnessEditing ? tr("stiffness (0 soft, 1 rigid)") : tr("opacity (square-root scale)"));
    const double labelTop = colorBarRect().bottom() + 1;
    for (double v = std::ceil(m_viewLo / step) * step; v <= m_viewHi; v += step) {
        const double shown = std::abs(v) < step * 1e-6 ? 0.0 : v;
        p.drawText(QRectF(valueToX(v) - 40, labelTop, 80, 14), Qt::AlignCenter, QString::number(shown, 'g', 6));
    }
    p.restore();
}

void TfCurveEditor::paintOpacityCurve(QPainter &p, const QRectF &plot, bool active) const
{
    const TransferFunction &tf = m_model->transferFunction();
    if (tf.points().empty())
        return;
    // Sampled per pixel column: on the power-scaled axis a linear segment is a curve.
    QPolygonF line;
    const int n = std::max(2, int(plot.width()));
    for (int i = 0; i <= n; ++i) {
        const double x = plot.left() + plot.width() * double(i) / double(n);
        line << QPointF(x, opacityToY(tf.sample(valueAt(x)).a));
    }
    QPolygonF area = line;
    area << QPointF(plot.right(), plot.bottom()) << QPointF(plot.left(), plot.bottom());
    QLinearGradient gradient(plot.left(), 0, plot.right(), 0);
    for (int i = 0; i <= 16; ++i) {
        const double x = plot.left() + plot.width() * i / 16.0;
        QColor c = TfPointModel::toQColor(glm::vec3(tf.sample(valueAt(x))));
        c.setAlphaF(active ? 0.35f : 0.15f);
        gradient.setColorAt(i / 16.0, c);
    }
    p.setPen(Qt::NoPen);
    p.setBrush(gradient);
    p.drawPolygon(area);
    QColor lineColor = palette().color(QPalette::Text);
    lineColor.setAlphaF(active ? 1.0f : 0.35f);
    p.setPen(QPen(lineColor, active ? 1.5 : 1.0));
    p.setBrush(Qt::NoBrush);
    p.drawPolyline(line);
    if (!active)
        return;
    // Handles at the plot's edges (opacity 0 or 1) are drawn whole.
    p.setClipping(false);
    for (int i = 0; i < int(tf.points().size()); ++i) {
        if (!plot.adjusted(-kHitRadius, -kHitRadius, kHitRadius, kHitRadius).contains(pointPosition(i)))
            continue;
        const bool selected = i == m_selected;
        const double r = selected ? 6.5 : 5.0;
        p.setPen(QPen(selected ? palette().color(QPalette::Highlight) : lineColor, selected ? 2.5 : 1.2));
        p.setBrush(TfPointModel::toQColor(tf.points()[std::size_t(i)].color));
        p.drawEllipse(pointPosition(i), r, r);
    }
}

void TfCurveEditor::paintStiffnessCurve(QPainter &p, const QRectF &plot) const
{
    const auto &curve = m_model->transferFunction().stiffnessCurve();
    if (curve.empty())
        return;
    QPolygonF line;
    line << QPointF(plot.left(), stiffnessToY(curve.front().stiffness));
    for (int i = 0; i < int(curve.size()); ++i)
        line << stiffnessPointPosition(i);
    line << QPointF(plot.right(), stiffnessToY(curve.back().stiffness));
    p.setPen(QPen(kStiffnessColor, 2.0));
    p.setBrush(Qt::NoBrush);
    p.drawPolyline(line);
    p.setClipping(false);
    for (int i = 0; i < int(curve.size()); ++i) {
        if (!plot.adjusted(-kHitRadius, -kHitRadius, kHitRadius, kHitRadius).contains(stiffnessPointPosition(i)))
            continue;
        const bool selected = i == m_selected;
        const double r = selected ? 6.0 : 4.5;
        p.setPen(
            QPen(selected ? palette().color(QPalette::Highlight) : kStiffnessColor.darker(), selected ? 2.5 : 1.2));
        p.setBrush(kStiffnessColor);
        const QPointF c = stiffnessPointPosition(i);
        p.drawRect(QRectF(c.x() - r, c.y() - r, 2 * r, 2 * r));
    }
}

void TfCurveEditor::paintColorBar(QPainter &p, const QRectF &bar) const
{
    const TransferFunction &tf = m_model->transferFunction();
    const int w = std::max(1, int(bar.width()));
    QImage strip(w, 1, QImage::Format_RGB32);
    for (int i = 0; i < w; ++i) {
        const glm::vec4 s = tf.sample(valueAt(bar.left() + i + 0.5));
        strip.setPixel(i, 0, TfPointModel::toQColor(glm::vec3(s)).rgb());
    }
    p.drawImage(bar, strip);
    p.setPen(palette().color(QPalette::Dark));
    p.setBrush(Qt::NoBrush);
    p.drawRect(bar);
    // Colour stops: a small marker for each point, on the bar's top edge.
    for (int i = 0; i < int(tf.points().size()); ++i) {
        const double x = valueToX(tf.points()[std::size_t(i)].value);
        if (x < bar.left() - 1 || x > bar.right() + 1)
            continue;
        const bool selected = !m_stiffnessEditing && i == m_selected;
        QPolygonF tri;
        tri << QPointF(x, bar.top() + 5) << QPointF(x - 4, bar.top() - 3) << QPointF(x + 4, bar.top() - 3);
        p.setPen(QPen(selected ? palette().color(QPalette::Highlight) : palette().color(QPalette::WindowText), 1.0));
        p.setBrush(TfPointModel::toQColor(tf.points()[std::size_t(i)].color));
        p.drawPolygon(tri);
    }
}

} // namespace palpate
