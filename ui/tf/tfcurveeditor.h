// SPDX-License-Identifier: MIT
#pragma once

#include "core/histogram.h"

#include <QPointF>
#include <QRectF>
#include <QWidget>

#include <memory>

namespace palpate {

class TfPointModel;
class TransferFunction;

// The graphical transfer-function editor: the volume's histogram behind the opacity curve, a colour bar
// of the colour stops below it, and on request the stiffness curve as the curve being edited.
//
// Mouse: drag a point (hit radius kHitRadius px) to move it; drag a colour stop along the bar; double-click
// empty space to add a point, a point or stop to ask for its colour; Delete removes the selected point;
// Shift+drag anywhere moves all points (horizontal, level) and widens or narrows them about their centre
// (vertical, window). The wheel zooms the value axis about the cursor. Opacity is drawn on a power scale
// (y = opacity^(1/kOpacityGamma)) so the low opacities that matter most for volume rendering get room.
class TfCurveEditor : public QWidget
{
    Q_OBJECT

public:
    static constexpr double kHitRadius = 10.0;
    static constexpr double kOpacityGamma = 2.0;

    explicit TfCurveEditor(TfPointModel *model, QWidget *parent = nullptr);
    ~TfCurveEditor() override;

    // The histogram is drawn behind the curve; [dataLo, dataHi] is the volume's value range, which
    // zoomToDataRange() shows. The view zooms to it.
    void setHistogram(const Histogram &histogram, double dataLo, double dataHi);
    const Histogram &histogram() const { return m_histogram; }

    bool logScale() const { return m_logScale; }
    bool stiffnessEditing() const { return m_stiffnessEditing; }
    double viewLo() const { return m_viewLo; }
    double viewHi() const { return m_viewHi; }
    void setViewRange(double lo, double hi);

    // The selected point of the curve being edited (opacity points, or stiffness points when editing
    // stiffness); -1 when none.
    int selectedPoint() const { return m_selected; }

    // Widget coordinates, for tests and tool tips.
    QRectF plotRect() const;
    QRectF colorBarRect() const;
    QPointF pointPosition(int index) const;
    QPointF stiffnessPointPosition(int index) const;
    double valueAt(double x) const;
    double opacityAt(double y) const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

public Q_SLOTS:
    void setLogScale(bool on);
    void setStiffnessEditing(bool on);
    void setSelectedPoint(int index);
    void zoomToDataRange();
    void fitToCurve();

Q_SIGNALS:
    void selectedPointChanged(int index);
    void colorEditRequested(int index);
    void stiffnessEditingChanged(bool on);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;

private:
    class Drag; // tfcurvedrags.h: one class per drag, chosen at the press
    class PointDrag;
    class StiffnessPointDrag;
    class WindowLevelDrag;

    double valueToX(double v) const;
    double opacityToY(double opacity) const;
    double stiffnessToY(double s) const;
    double yToStiffness(double y) const;
    int hitPoint(const QPointF &pos) const;
    int hitStiffnessPoint(const QPointF &pos) const;
    int hitColorStop(const QPointF &pos) const;
    void dragTo(const QPointF &pos);
    void removeSelected();
    void onModelChanged();

    void paintHistogram(QPainter &p, const QRectF &plot) const;
    void paintAxes(QPainter &p, const QRectF &plot) const;
    void paintOpacityCurve(QPainter &p, const QRectF &plot, bool active) const;
    void paintStiffnessCurve(QPainter &p, const QRectF &plot) const;
    void paintColorBar(QPainter &p, const QRectF &bar) const;

    TfPointModel *m_model;
    Histogram m_histogram;
    double m_dataLo = 0.0;
    double m_dataHi = 1.0;
    bool m_hasDataRange = false;
    double m_viewLo = 0.0;
    double m_viewHi = 1.0;
    bool m_logScale = true;
    bool m_stiffnessEditing = false;
    int m_selected = -1;

    std::unique_ptr<Drag> m_drag; // the drag under way, if any
};

} // namespace palpate
