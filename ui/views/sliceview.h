// SPDX-License-Identifier: MIT
#pragma once

#include "render/sliceresampler.h"
#include "ui/views/ruler.h"
#include "ui/views/sliceorientation.h"

#include <glm/glm.hpp>

#include <memory>

#include <QImage>
#include <QPointF>
#include <QTimer>
#include <QWidget>

namespace palpate {

class Crosshair;
class Workspace;

// One slice of the *deformed* volume in patient orientation (axial, coronal or sagittal), through the linked
// crosshair. Resampled on the CPU at the widget's resolution (SliceResampler), only where something changed:
// a deformation re-renders the pixels its dirty node box can reach, a crosshair move along the view's normal
// re-renders the slice, one within the plane only repaints the lines.
//
// Mouse: left click/drag moves the crosshair, wheel scrolls slices, right drag sets window/level, Ctrl + left
// drag draws a ruler pinned to the tissue (Delete clears it), double-click maximises the view.
class SliceView : public QWidget
{
    Q_OBJECT
public:
    SliceView(SliceOrientation orientation, Workspace *workspace, Crosshair *crosshair, QWidget *parent = nullptr);
    ~SliceView() override;

    SliceOrientation orientation() const { return m_orientation; }
    const SliceAxes &axes() const { return m_axes; }

    // The fixed-point iterations of the inverse: the 3D view's RenderSettings::inverseIterations.
    void setInverseIterations(int k);
    int inverseIterations() const { return m_iterations; }
    void setHeatMap(bool on);
    void setFoldWarning(bool on);
    const SliceStyle &style() const { return m_style; }
    void setWindowLevel(double window, double level);

    // The volume axis closest to the view's normal, and the crosshair's voxel index along it.
    int sliceAxis() const;
    int sliceIndex() const;
    int sliceCount() const;

    // Widget (logical pixel) position <-> LPS mm of the displayed (deformed) space on this slice.
    glm::dvec3 widgetToLps(const QPointF &pos) const;
    QPointF lpsToWidget(const glm::dvec3 &lps) const;

    // While the deformation keeps changing (a drag in 3D), moved tissue is resampled with the inverse taken once
    // per kInteractiveStep² pixels; refineDelayMs after the last change those pixels are redone exactly.
    static constexpr int kInteractiveStep = 3;
    static constexpr int kRefineDelayMs = 150;
    bool hasCoarsePixels() const { return !m_coarse.isEmpty() || m_interactive; }
    void refine(); // now, instead of after the delay
    void setRefineDelayMs(int ms) { m_refineTimer.setInterval(ms); }

    // The image as it is drawn now (rendered first if anything is pending), and one at another size for export.
    QImage sliceImage();
    QImage renderImage(const QSize &size) const;
    int lastRenderedPixels() const { return m_lastRenderedPixels; }

    const Ruler &ruler() const { return m_ruler; }
    void setRuler(const Ruler &ruler);
    void clearRuler();
    QString rulerText() const;

public Q_SLOTS:
    void volumeChanged();
    void deformationChanged(const glm::ivec3 &nodeMin, const glm::ivec3 &nodeMax);
    void deformationReplaced();

Q_SIGNALS:
    void cursorMoved(const glm::dvec3 &lps);
    void cursorLeft();
    void maximiseRequested();
    void rulerChanged();

protected:
    void paintEvent(QPaintEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void leaveEvent(QEvent *event) override;

private:
    struct Placement
    {
        glm::dvec2 centre { 0.0 }; // in-plane (right, down) coordinates of the widget centre, mm
        double mmPerPixel = 1.0;
    };
    Placement placement(const QSize &size) const;
    SliceFrame frameFor(const QSize &size) const;
    void markAllDirty();
    void ensureImage();
    void crosshairMoved(const glm::dvec3 &lps);
    void moveCrosshairTo(const QPointF &pos);
    void drawOverlay(QPainter &p) const;
    const DisplacementField *field() const;
    glm::dvec3 restBoxMmAt(const QPointF &pos) const; // the tissue's rest position under a widget point, box mm

    class Drag; // slicedrags.h: one class per drag, chosen at the press
    class CrosshairDrag;
    class WindowLevelDrag;
    class RulerDrag;

    SliceOrientation m_orientation;
    SliceAxes m_axes;
    Workspace *m_workspace;
    Crosshair *m_crosshair;
    int m_iterations = 3;
    SliceStyle m_style;

    QImage m_image;
    QRect m_dirty;
    bool m_dirtyAll = true;
    double m_planeCoord = 0.0; // crosshair along the normal that m_image shows
    float m_lastMaxDisplacement = 0.0f;
    bool m_interactive = false;
    QRect m_coarse; // pixels drawn with the interactive step, to refine
    QTimer m_refineTimer;
    int m_lastRenderedPixels = 0;

    std::unique_ptr<Drag> m_drag; // the drag under way, if any
    Ruler m_ruler;
};

} // namespace palpate
