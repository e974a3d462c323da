// SPDX-License-Identifier: MIT
// Slice views on the deformed volume: a grab in 3D changes the slices only where the tissue moved, the
// incremental update after a grab equals a full resampling, the views sample V(φ⁻¹(y)) with the 3D view's k,
// and the overlays mark displaced and folded tissue.
#include "core/deform/deformationgrid.h"
#include "render/sliceresampler.h"
#include "ui/views/crosshair.h"
#include "ui/views/sliceview.h"
#include "ui/views/viewlayout.h"
#include "ui/views/volumeview.h"
#include "ui/window/mainwindow.h"
#include "ui/window/workspace.h"

#include "common/guiinspect.h"
#include "common/guitestmain.h"

#include <QTemporaryDir>

using namespace palpate;

namespace {

struct Fixture
{
    MainWindow window;
    ViewLayout *layout = nullptr;
    VolumePtr volume;

    Fixture()
    {
        window.resize(900, 700);
        volume = test::patternVolume(64, 2.0, glm::dvec3(-64.0, -50.0, 20.0)); // box 128 mm
        window.workspace()->setVolume(volume, QStringLiteral("pattern"), {});
        // Every value visible: the pattern is all tissue to the probe (under the opening ramp its low values are
        // air, which a grab does not hold).
        TransferFunction tf = window.workspace()->transferFunction();
        std::vector<TfPoint> points = tf.points();
        for (TfPoint &p : points)
            p.opacity = std::max(p.opacity, 0.05);
        tf.setPoints(points);
        window.workspace()->setTransferFunction(tf);
        layout = window.findChild<ViewLayout *>(QStringLiteral("viewLayout"));
    }
    SliceView *slice(const char *name) const { return window.findChild<SliceView *>(QString::fromLatin1(name)); }
    glm::dvec3 centreBox() const { return volume->geometry().boxSizeMm() * 0.5; }
};

} // namespace

class TestSlice : public QObject
{
    Q_OBJECT
private:
    QTemporaryDir m_settings;

private Q_SLOTS:
    void initTestCase() { test::isolateSettings(m_settings.path()); }

    void layoutHoldsFourViews()
    {
        Fixture f;
        QVERIFY(f.layout);
        QCOMPARE(f.layout->view(ViewLayout::View3D), static_cast<QWidget *>(f.window.volumeView()));
        for (const char *name : { "axialSliceView", "coronalSliceView", "sagittalSliceView" })
            QVERIFY2(f.slice(name), name);
        f.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&f.window));
        // Double-click maximises a slice view, again restores; the action maximises the 3D view.
        SliceView *axial = f.slice("axialSliceView");
        QTest::mouseDClick(axial, Qt::LeftButton, {}, QPoint(40, 40));
        QCOMPARE(f.layout->maximised(), int(ViewLayout::ViewAxial));
        QVERIFY(axial->isVisible() && !f.slice("coronalSliceView")->isVisible() && !f.window.volumeView()->isVisible());
        QTest::mouseDClick(axial, Qt::LeftButton, {}, QPoint(40, 40));
        QCOMPARE(f.layout->maximised(), -1);
        QVERIFY(f.slice("coronalSliceView")->isVisible() && f.window.volumeView()->isVisible());
        f.window.findChild<QAction *>(QStringLiteral("actionMaximise3D"))->trigger();
        QCOMPARE(f.layout->maximised(), int(ViewLayout::View3D));
        QVERIFY(!axial->isVisible());
        f.window.findChild<QAction *>(QStringLiteral("actionShowAllViews"))->trigger();
        QVERIFY(axial->isVisible());
    }

    void undeformedSliceIsTheVolume()
    {
        Fixture f;
        SliceView *axial = f.slice("axialSliceView");
        axial->resize(200, 200);
        const QImage img = axial->sliceImage();
        // Pixel centre -> LPS -> index: the grey level is the windowed trilinear value of the volume itself.
        const SliceStyle &st = axial->style();
        int checked = 0;
        for (int y = 20; y < 180; y += 37)
            for (int x = 20; x < 180; x += 41) {
                const glm::dvec3 lps = axial->widgetToLps(QPointF(x + 0.5, y + 0.5));
                const double v = f.volume->sampleLinear(f.volume->geometry().physicalToIndex(lps));
                const int expected
                    = int(std::clamp((v - (st.level - 0.5 * st.window)) * 255.0 / st.window, 0.0, 255.0));
                QVERIFY2(std::abs(qGray(img.pixel(x, y)) - expected) <= 1,
                    qPrintable(
                        QStringLiteral("(%1,%2): %3 vs %4").arg(x).arg(y).arg(qGray(img.pixel(x, y))).arg(expected)));
                ++checked;
            }
        QVERIFY(checked > 10);
        // Orientation: the patient's left (+x LPS) is on the screen's right in the axial view, anterior at the top.
        QVERIFY(axial->widgetToLps(QPointF(150, 100)).x > axial->widgetToLps(QPointF(50, 100)).x);
        QVERIFY(axial->widgetToLps(QPointF(100, 150)).y > axial->widgetToLps(QPointF(100, 50)).y);
        QCOMPARE(axial->axes().leftLabel, QStringLiteral("R"));
        QCOMPARE(f.slice("coronalSliceView")->axes().topLabel, QStringLiteral("S"));
        QCOMPARE(f.slice("sagittalSliceView")->axes().leftLabel, QStringLiteral("A"));
    }

    void grabChangesSlicesOnlyWhereTissueMoved()
    {
        Fixture f;
        f.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&f.window));
        SliceView *axial = f.slice("axialSliceView");
        SliceView *sagittal = f.slice("sagittalSliceView");
        const QImage axialBefore = axial->sliceImage();
        const QImage sagittalBefore = sagittal->sliceImage();
        axial->setRefineDelayMs(60000); // refined by hand below, however slow this machine is

        // A grab off the centre, the way the 3D tool does it: box mm, a radius and a drag in the view plane.
        const glm::dvec3 grabBox = f.centreBox() + glm::dvec3(20.0, -10.0, 0.0);
        // (Palpation is local: a 16 mm probe dragged 13 mm towards the sagittal slice reaches it 20 mm away.)
        f.window.workspace()->grab(grabBox, 16.0, glm::dvec3(-12.0, 5.0, 0.0));
        const DisplacementField &field = f.window.workspace()->deformation().field();
        QVERIFY(!field.isZero());
        QCoreApplication::processEvents(); // the partial repaint

        // While the deformation changes, moved tissue takes the inverse once per block (its offset reused within the
        // block), so a changed pixel is at most one block from tissue that moved.
        QVERIFY(axial->hasCoarsePixels());
        const QImage coarse = axial->sliceImage();
        QVERIFY(test::differingPixels(axialBefore, coarse) > 50);
        {
            const SliceResampler r(*f.volume, &field, axial->inverseIterations());
            const int s = SliceView::kInteractiveStep;
            auto moved = [&](int x, int y) {
                const glm::dvec3 lps = axial->widgetToLps(QPointF(x + 0.5, y + 0.5));
                return r.restPosition(lps) != lps;
            };
            for (int y = 0; y < coarse.height(); y += 2)
                for (int x = 0; x < coarse.width(); x += 2) {
                    if (coarse.pixel(x, y) == axialBefore.pixel(x, y) || moved(x, y))
                        continue;
                    bool near = false;
                    for (int dy = -s; dy <= s && !near; ++dy)
                        for (int dx = -s; dx <= s && !near; ++dx)
                            near = moved(x + dx, y + dy);
                    QVERIFY2(near, "the interactive pass changed tissue far from any that moved");
                }
        }
        // Refined (after the delay, or now): exactly the full resampling, done on the dirty box's pixels only.
        axial->refine();
        QVERIFY(!axial->hasCoarsePixels());
        const QImage axialAfter = axial->sliceImage();
        QVERIFY(test::differingPixels(axialBefore, axialAfter) > 50);
        QCOMPARE(test::differingPixels(axialAfter, axial->renderImage(axial->size())), 0);
        QVERIFY(axial->lastRenderedPixels() < axial->width() * axial->height());
        QVERIFY(test::differingPixels(coarse, axialAfter) > 0);

        // Every pixel whose rest position is its own position (φ = identity there) is unchanged; the pixels that
        // did change are all near the grab.
        const SliceResampler resampler(*f.volume, &field, axial->inverseIterations());
        const glm::dvec3 grabLps = DeformationGrid::lpsFromBoxMm(f.volume->geometry(), grabBox);
        double farthest = 0.0;
        int unchangedFar = 0;
        for (int y = 0; y < axialAfter.height(); ++y)
            for (int x = 0; x < axialAfter.width(); ++x) {
                const glm::dvec3 lps = axial->widgetToLps(QPointF(x + 0.5, y + 0.5));
                const bool changed = axialAfter.pixel(x, y) != axialBefore.pixel(x, y);
                const double d = glm::length(glm::dvec2(lps - grabLps));
                if (changed) {
                    QVERIFY2(resampler.restPosition(lps) != lps, "a pixel changed where the tissue did not move");
                    farthest = std::max(farthest, d);
                } else if (d > 60.0) {
                    ++unchangedFar;
                }
            }
        qInfo("farthest change from the grab: %.1f mm", farthest);
        QVERIFY2(farthest < 60.0, qPrintable(QStringLiteral("a change %1 mm from the grab").arg(farthest)));
        QVERIFY(unchangedFar > 1000);

        // The sagittal slice through the centre (x = volume centre) is 20 mm from the grab, within the tissue the grab
        // carries along: it changed too, only where the tissue moved, and the incremental/full identity holds there.
        QTRY_VERIFY(!sagittal->hasCoarsePixels()); // the refine timer
        const QImage sagittalAfter = sagittal->sliceImage();
        QCOMPARE(test::differingPixels(sagittalAfter, sagittal->renderImage(sagittal->size())), 0);
        const SliceResampler sagittalResampler(*f.volume, &field, sagittal->inverseIterations());
        int sagittalChanged = 0;
        for (int y = 0; y < sagittalAfter.height(); ++y)
            for (int x = 0; x < sagittalAfter.width(); ++x) {
                if (sagittalAfter.pixel(x, y) == sagittalBefore.pixel(x, y))
                    continue;
                ++sagittalChanged;
                const glm::dvec3 lps = sagittal->widgetToLps(QPointF(x + 0.5, y + 0.5));
                QVERIFY2(sagittalResampler.restPosition(lps) != lps,
                    "a sagittal pixel changed where the tissue did not move");
            }
        QVERIFY2(sagittalChanged > 0, "the grab 20 mm from the sagittal slice left it unchanged");

        // Resetting the deformation gives back the very same image.
        f.window.workspace()->resetDeformation();
        axial->refine();
        QCOMPARE(test::differingPixels(axial->sliceImage(), axialBefore), 0);
    }

    void usesTheViewsInverseIterations()
    {
        Fixture f;
        SliceView *axial = f.slice("axialSliceView");
        QCOMPARE(axial->inverseIterations(), f.window.volumeView()->renderSettings().inverseIterations);
        RenderSettings s = f.window.volumeView()->renderSettings();
        s.inverseIterations = 1;
        f.window.volumeView()->setRenderSettings(s);
        QCOMPARE(axial->inverseIterations(), 1);
        f.window.workspace()->grab(f.centreBox(), 20.0, glm::dvec3(10.0, 0.0, 0.0));
        axial->refine();
        const QImage k1 = axial->sliceImage();
        // Each pixel is V(φ⁻¹(y)) with the field's own fixed-point inverse at the view's k.
        {
            const VolumeGeometry &g = f.volume->geometry();
            const DisplacementField &field = f.window.workspace()->deformation().field();
            const SliceStyle &st = axial->style();
            int moved = 0;
            // Every fifth pixel: palpation moves a region a few probe radii wide, not the whole slice.
            for (int y = 2; y < k1.height(); y += 5)
                for (int x = 2; x < k1.width(); x += 5) {
                    const glm::dvec3 lps = axial->widgetToLps(QPointF(x + 0.5, y + 0.5));
                    const glm::dvec3 yBox = DeformationGrid::boxMmFromLps(g, lps);
                    const glm::dvec3 xBox = field.inverse(yBox, 1);
                    const glm::dvec3 index = DeformationGrid::indexFromBoxMm(g, xBox);
                    if (glm::any(glm::lessThan(index, glm::dvec3(-0.5)))
                        || glm::any(glm::greaterThan(index, glm::dvec3(g.dims) - 0.5))) {
                        QCOMPARE(k1.pixel(x, y), qRgb(0, 0, 0)); // nothing outside the box
                        continue;
                    }
                    moved += glm::length(xBox - yBox) > 0.5;
                    const double v = f.volume->sampleLinear(index);
                    const int expected
                        = int(std::clamp((v - (st.level - 0.5 * st.window)) * 255.0 / st.window, 0.0, 255.0));
                    QVERIFY2(std::abs(qGray(k1.pixel(x, y)) - expected) <= 1,
                        qPrintable(QStringLiteral("(%1,%2): %3 vs %4")
                                       .arg(x)
                                       .arg(y)
                                       .arg(qGray(k1.pixel(x, y)))
                                       .arg(expected)));
                }
            QVERIFY(moved > 5);
        }
        s.inverseIterations = 6;
        f.window.volumeView()->setRenderSettings(s);
        const QImage k6 = axial->sliceImage();
        QVERIFY2(test::differingPixels(k1, k6) > 0, "one and six fixed-point iterations gave the same slice");
    }

    void overlaysMarkDisplacementAndFolds()
    {
        Fixture f;
        SliceView *axial = f.slice("axialSliceView");
        axial->resize(160, 160);
        f.window.workspace()->grab(f.centreBox(), 12.0, glm::dvec3(5.0, 0.0, 0.0));
        axial->refine();
        const QImage plain = axial->sliceImage();
        f.window.findChild<QAction *>(QStringLiteral("actionHeatMap"))->trigger();
        QVERIFY(f.layout->heatMap());
        axial->refine();
        const QImage heat = axial->sliceImage();
        // Heat is red/yellow over grey: coloured pixels appear, only where the tissue moved.
        int coloured = 0;
        for (int y = 0; y < heat.height(); ++y)
            for (int x = 0; x < heat.width(); ++x) {
                const QRgb c = heat.pixel(x, y);
                if (qRed(c) != qBlue(c)) {
                    ++coloured;
                    QVERIFY(plain.pixel(x, y) != c);
                }
            }
        QVERIFY(coloured > 20);

        // A field that folds (det J < 0) shows magenta where the fold-over warning is on.
        f.window.findChild<QAction *>(QStringLiteral("actionHeatMap"))->trigger();
        DeformationState folded = f.window.workspace()->deformation().state();
        DisplacementField &u = folded.field;
        const glm::ivec3 mid = u.nodes() / 2;
        // 2.5 node spacings past its +x neighbour's displacement: the node lands beyond that neighbour.
        const glm::vec3 next = u.at(u.nodeIndex(mid.x + 1, mid.y, mid.z));
        u.set(u.nodeIndex(mid.x, mid.y, mid.z), next + glm::vec3(float(2.5 * u.nodeSpacingMm().x), 0.0f, 0.0f));
        u.touch();
        QString error;
        // A state file made elsewhere may fold; the view must load it and show where.
        QVERIFY2(f.window.workspace()->setDeformationState(folded, &error), qPrintable(error));
        f.window.findChild<QAction *>(QStringLiteral("actionFoldWarning"))->trigger();
        axial->refine();
        const QImage warn = axial->sliceImage();
        int magenta = 0;
        for (int y = 0; y < warn.height(); ++y)
            for (int x = 0; x < warn.width(); ++x)
                magenta
                    += warn.pixel(x, y) == qRgb(255, qGreen(warn.pixel(x, y)), 255) && qGreen(warn.pixel(x, y)) < 100;
        QVERIFY2(magenta > 0, "no fold-over warning on a folded field");
    }
};

PALPATE_GUI_TEST_MAIN(TestSlice)
#include "tst_slice.moc"
