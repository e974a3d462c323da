// SPDX-License-Identifier: MIT
#include "ui/tf/tfcurvedrags.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace palpate {

namespace {

// The open interval a point may move in without passing a neighbour.
template<typename Points> std::pair<double, double> betweenNeighbours(const Points &pts, int index)
{
    const int n = int(pts.size());
    return { index > 0 ? pts[std::size_t(index - 1)].value : -std::numeric_limits<double>::max(),
        index < n - 1 ? pts[std::size_t(index + 1)].value : std::numeric_limits<double>::max() };
}

} // namespace

TransferFunction TfCurveEditor::PointDrag::at(
    const TfCurveEditor &editor, TransferFunction tf, const QPointF &pos) const
{
    const auto &pts = tf.points();
    if (m_index < 0 || m_index >= int(pts.size()))
        return tf;
    TfPoint p = pts[std::size_t(m_index)];
    const auto [lo, hi] = betweenNeighbours(pts, m_index);
    p.value = std::clamp(editor.valueAt(pos.x()), lo, hi);
    if (!m_valueOnly)
        p.opacity = editor.opacityAt(pos.y());
    tf.setPoint(m_index, p);
    return tf;
}

QString TfCurveEditor::PointDrag::undoText() const
{
    return TfCurveEditor::tr("Move transfer function point");
}

TransferFunction TfCurveEditor::StiffnessPointDrag::at(
    const TfCurveEditor &editor, TransferFunction tf, const QPointF &pos) const
{
    std::vector<StiffnessPoint> curve = tf.stiffnessCurve();
    if (m_index < 0 || m_index >= int(curve.size()))
        return tf;
    const auto [lo, hi] = betweenNeighbours(curve, m_index);
    curve[std::size_t(m_index)] = { std::clamp(editor.valueAt(pos.x()), lo, hi), editor.yToStiffness(pos.y()) };
    tf.setStiffnessCurve(std::move(curve));
    return tf;
}

QString TfCurveEditor::StiffnessPointDrag::undoText() const
{
    return TfCurveEditor::tr("Move stiffness point");
}

TfCurveEditor::WindowLevelDrag::WindowLevelDrag(const TransferFunction &tf, const QPointF &start) : m_start(start)
{
    for (const TfPoint &p : tf.points())
        m_startValues.push_back(p.value);
}

TransferFunction TfCurveEditor::WindowLevelDrag::at(
    const TfCurveEditor &editor, TransferFunction tf, const QPointF &pos) const
{
    std::vector<TfPoint> pts = tf.points();
    if (pts.size() != m_startValues.size() || pts.empty())
        return tf;
    const auto [minIt, maxIt] = std::minmax_element(m_startValues.begin(), m_startValues.end());
    const double centre = 0.5 * (*minIt + *maxIt);
    const double shift = (pos.x() - m_start.x()) / editor.plotRect().width() * (editor.viewHi() - editor.viewLo());
    const double scale = std::exp2((m_start.y() - pos.y()) / kPixelsPerDoubling);
    for (std::size_t i = 0; i < pts.size(); ++i)
        pts[i].value = centre + shift + (m_startValues[i] - centre) * scale;
    tf.setPoints(std::move(pts));
    return tf;
}

QString TfCurveEditor::WindowLevelDrag::undoText() const
{
    return TfCurveEditor::tr("Window/level transfer function");
}

} // namespace palpate
