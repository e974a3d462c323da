// SPDX-License-Identifier: MIT
#pragma once

// The drags of the TF curve editor, one class each, chosen at the press (the 3D view's ViewInteraction pattern,
// STYLE.md item 6). Private to TfCurveEditor (nested classes, so they reach its mapping of the plot); included by
// tfcurveeditor.cpp and tfcurvedrags.cpp only.

#include "core/tf/transferfunction.h"
#include "ui/tf/tfcurveeditor.h"

#include <QString>

#include <vector>

namespace palpate {

class TfCurveEditor::Drag
{
public:
    virtual ~Drag() = default;
    // The transfer function with the drag at `pos`, from the one being edited.
    virtual TransferFunction at(const TfCurveEditor &editor, TransferFunction tf, const QPointF &pos) const = 0;
    virtual QString undoText() const = 0; // the one undo step the drag becomes
};

// A control point (value and opacity) or, along the colour bar, a colour stop (value only), kept between its
// neighbours so that its index (and the selection) stays put.
class TfCurveEditor::PointDrag : public Drag
{
public:
    PointDrag(int index, bool valueOnly) : m_index(index), m_valueOnly(valueOnly) { }
    TransferFunction at(const TfCurveEditor &editor, TransferFunction tf, const QPointF &pos) const override;
    QString undoText() const override;

private:
    int m_index;
    bool m_valueOnly;
};

// A point of the stiffness curve (value and stiffness), kept between its neighbours.
class TfCurveEditor::StiffnessPointDrag : public Drag
{
public:
    explicit StiffnessPointDrag(int index) : m_index(index) { }
    TransferFunction at(const TfCurveEditor &editor, TransferFunction tf, const QPointF &pos) const override;
    QString undoText() const override;

private:
    int m_index;
};

// Shift + drag, window/level of the whole curve. Level: horizontal motion shifts every point; window: vertical
// motion scales their spread about the centre of the points at the press (up widens), so the shape is kept.
class TfCurveEditor::WindowLevelDrag : public Drag
{
public:
    WindowLevelDrag(const TransferFunction &tf, const QPointF &start);
    bool isEmpty() const { return m_startValues.empty(); }
    TransferFunction at(const TfCurveEditor &editor, TransferFunction tf, const QPointF &pos) const override;
    QString undoText() const override;

    static constexpr double kPixelsPerDoubling = 120.0; // vertical motion that doubles (or halves) the window

private:
    QPointF m_start;
    std::vector<double> m_startValues;
};

} // namespace palpate
