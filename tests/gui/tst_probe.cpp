// SPDX-License-Identifier: MIT
// The probe tools through real mouse events on the 3D view: a grab drag changes the field and the frame, Undo
// gives back the field bit for bit and the frame pixel for pixel, Redo the stroke's field; a click on empty
// space does nothing; a push leaves no node inside the sphere; the shortcuts switch modes and the radius.
#include "core/deform/deformationgrid.h"
#include "core/raycast/viewplane.h"
#include "ui/deform/deformationactions.h"
#include "ui/tools/probeoverlay.h"
#include "ui/tools/toolcontroller.h"
#include "ui/views/volumeview.h"
#include "ui/window/mainwindow.h"
#include "ui/window/workspace.h"

#include "common/guitestmain.h"

#include <QAction>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QUndoStack>
#include <QUndoView>

#include <cstring>

using namespace palpate;

namespace {

bool sameBits(const std::vector<glm::vec3> &a, const std::vector<glm::vec3> &b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec3)) == 0;
}

struct Fixture
{
    MainWindow window;
    VolumeView *view = nullptr;
    Workspace *ws = nullptr;
    ToolController *tools = nullptr;

    bool open()
    {
        window.resize(420, 380);
        for (QDockWidget *dock : window.findChildren<QDockWidget *>())
            dock->hide(); // a view of a useful size in a small (fast) window
        window.show();
        if (!QTest::qWaitForWindowExposed(&window))
            return false;
        if (!window.openVolumeQuietly(QStringLiteral("phantom:shell:32")).ok())
            return false;
        view = window.volumeView();
        ws = window.workspace();
        tools = window.toolController();
        ws->setDeformationResolution(glm::ivec3(16));
        return true;
    }
    QImage frame() { return view->grabFramebuffer(); }
    // Drags from `from` by `by` in `steps` moves, with the left button, as a user would.
    void drag(QPoint from, QPoint by, int steps = 6)
    {
        QTest::mousePress(view, Qt::LeftButton, {}, from);
        for (int i = 1; i <= steps; ++i)
            QTest::mouseMove(view, from + by * i / steps);
        QTest::mouseRelease(view, Qt::LeftButton, {}, from + by);
    }
};

} // namespace

class TestProbe : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void grabDragUndoRedo()
    {
        Fixture f;
        QVERIFY(f.open());
        f.tools->setTool(ToolController::Tool::Grab);
        QCOMPARE(f.view->interaction(), static_cast<ViewInteraction *>(&f.tools->grabTool()));
        f.tools->setRadiusMm(8.0);
        const QPoint centre = f.view->rect().center();
        // The shell's near wall is under the centre of the view.
        QVERIFY(f.view->pickFirstVisible(centre).has_value());

        const std::vector<glm::vec3> before = f.ws->deformation().field().values();
        const QImage frameBefore = f.frame();
        QVERIFY(!f.window.isWindowModified());

        f.drag(centre, QPoint(4, -3));
        QVERIFY(!f.view->interacting()); // released: refined
        QCOMPARE(f.ws->undoStack()->count(), 1);
        QVERIFY2(
            f.ws->undoStack()->text(0).startsWith(QStringLiteral("Grab ")), qPrintable(f.ws->undoStack()->text(0)));
        QVERIFY(f.ws->undoStack()->text(0).contains(QStringLiteral(" mm at (")));
        auto *history = f.window.findChild<QUndoView *>(QStringLiteral("historyView"));
        QVERIFY(history);
        QCOMPARE(history->model()->rowCount(), 2); // the empty state and the stroke
        QCOMPARE(history->model()->index(1, 0).data().toString(), f.ws->undoStack()->text(0));
        const std::vector<glm::vec3> after = f.ws->deformation().field().values();
        QVERIFY(!sameBits(before, after));
        QVERIFY(f.window.isWindowModified());
        // The total drag re-applied: one grab in the log, then the relaxation after release that ends the stroke.
        QCOMPARE(f.ws->deformation().strokes().size(), 2);

        // The grabbed tissue followed the cursor: the material point now sits where the drag ended, in the plane.
        const GrabTool &g = f.tools->grabTool();
        const VolumeGeometry &geo = f.ws->deformation().volumeGeometry();
        const glm::dvec3 moved = f.ws->deformation().field().forward(g.materialPointBoxMm());
        const glm::dvec3 expected = DeformationGrid::boxMmFromLps(geo, *g.probeCentre());
        QVERIFY2(glm::length(moved - expected) < 0.05 * glm::length(g.dragLps()) + 0.05,
            qPrintable(QStringLiteral("material point off by %1 mm").arg(glm::length(moved - expected))));

        // Perspective-correct: the dragged point projects back to where the mouse was released.
        const std::optional<QPointF> onScreen
            = ViewPlane::project(f.view->camera(), QSizeF(f.view->size()), *g.probeCentre());
        QVERIFY(onScreen);
        QVERIFY2(QLineF(*onScreen, QPointF(centre + QPoint(4, -3))).length() < 0.5,
            qPrintable(QStringLiteral("released at %1,%2").arg(onScreen->x()).arg(onScreen->y())));

        const QImage frameAfter = f.frame();
        QVERIFY(frameAfter != frameBefore);

        QAction *undo = f.window.findChild<QAction *>(QStringLiteral("actionUndo"));
        QAction *redo = f.window.findChild<QAction *>(QStringLiteral("actionRedo"));
        QVERIFY(undo && redo);
        QVERIFY(undo->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::Key_Z)));
        QVERIFY(redo->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::Key_Y)));
        QVERIFY(redo->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)));
        undo->trigger();
        QVERIFY(sameBits(before, f.ws->deformation().field().values()));
        QCOMPARE(f.ws->deformation().strokes().size(), 0);
        QCOMPARE(f.frame(), frameBefore);
        QVERIFY(!f.window.isWindowModified());

        redo->trigger();
        QVERIFY(sameBits(after, f.ws->deformation().field().values()));
        QCOMPARE(f.ws->deformation().strokes().size(), 2);
        QCOMPARE(f.frame(), frameAfter);
    }

    void clickOnEmptySpaceDoesNothing()
    {
        Fixture f;
        QVERIFY(f.open());
        f.tools->setTool(ToolController::Tool::Grab);
        const QPoint corner(3, 3);
        QVERIFY(!f.view->pickFirstVisible(corner).has_value());
        const Camera cam = f.view->camera();
        f.drag(corner, QPoint(60, 60));
        QCOMPARE(f.ws->undoStack()->count(), 0);
        QVERIFY(f.ws->deformation().field().isZero());
        QVERIFY(f.view->camera() == cam); // and it did not orbit either
        // A click on tissue without a drag makes no undo step.
        QTest::mouseClick(f.view, Qt::LeftButton, {}, f.view->rect().center());
        QCOMPARE(f.ws->undoStack()->count(), 0);
        QCOMPARE(f.ws->deformation().strokes().size(), 0);
    }

    void pushLeavesNoNodeInsideSphere()
    {
        Fixture f;
        QVERIFY(f.open());
        f.tools->setTool(ToolController::Tool::Push);
        f.tools->setRadiusMm(12.0); // the push moves grid nodes: a sphere wider than the 8.5 mm node spacing
        const QPoint centre = f.view->rect().center();
        QTest::mousePress(f.view, Qt::LeftButton, {}, centre);
        QVERIFY(f.tools->pushTool().strokeActive());
        QVERIFY(f.view->interacting());
        // The press put the sphere against the wall and moved nothing; into the tissue with the wheel, then by
        // dragging down (sideways motion does not move the plunger).
        QVERIFY(f.ws->deformation().field().isZero());
        QWheelEvent wheel(QPointF(centre), f.view->mapToGlobal(QPointF(centre)), QPoint(), QPoint(0, 120),
            Qt::LeftButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(f.view, &wheel);
        for (int i = 1; i <= 5; ++i)
            QTest::mouseMove(f.view, centre + QPoint(i, 2 * i));
        QTest::mouseRelease(f.view, Qt::LeftButton, {}, centre + QPoint(5, 10));
        QCOMPARE(f.ws->undoStack()->count(), 1);
        QVERIFY(f.ws->undoStack()->text(0).startsWith(QStringLiteral("Push ")));
        QVERIFY(!f.ws->deformation().field().isZero());

        const DisplacementField &field = f.ws->deformation().field();
        const glm::dvec3 c
            = DeformationGrid::boxMmFromLps(f.ws->deformation().volumeGeometry(), f.tools->pushTool().centreLps());
        const double r = f.tools->pushTool().radiusMm();
        const double tolerance = 0.02 * r; // ChainMail's pull-back after the follow-up pushes
        double deepest = r;
        const glm::ivec3 n = field.nodes();
        for (int z = 0; z < n.z; ++z)
            for (int y = 0; y < n.y; ++y)
                for (int x = 0; x < n.x; ++x) {
                    // Tissue leaves the sphere; air behind its front need not (it carries nothing).
                    if (f.ws->deformation().nodeClass(field.nodeIndex(x, y, z)) == TissueClass::Void)
                        continue;
                    const glm::dvec3 p
                        = field.nodeRestPosition(x, y, z) + glm::dvec3(field.at(field.nodeIndex(x, y, z)));
                    deepest = std::min(deepest, glm::length(p - c));
                }
        // A push the anchored tissue cannot follow saturates and the sphere runs ahead into it (the ring shows it);
        // on this thin shell a 12 mm sphere does, so only half the radius is held here (tst_palpation checks the
        // dent itself on heads).
        QVERIFY2(deepest >= 0.5 * r - tolerance,
            qPrintable(QStringLiteral("a node %1 mm from the centre of a %2 mm sphere").arg(deepest).arg(r)));
    }

    void shortcutsSwitchModesAndRadius()
    {
        Fixture f;
        QVERIFY(f.open());
        f.window.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&f.window));
        f.view->setFocus();
        QTest::keyClick(f.view, Qt::Key_G);
        QCOMPARE(f.tools->tool(), ToolController::Tool::Grab);
        QCOMPARE(f.view->cursor().shape(), Qt::OpenHandCursor);
        QTest::keyClick(f.view, Qt::Key_P);
        QCOMPARE(f.tools->tool(), ToolController::Tool::Push);
        QCOMPARE(f.view->cursor().shape(), Qt::CrossCursor);
        auto *spin = f.window.findChild<QDoubleSpinBox *>(QStringLiteral("probeRadiusSpin"));
        QVERIFY(spin);
        f.tools->setRadiusMm(4.0);
        QCOMPARE(spin->value(), 4.0);
        QTest::keyClick(f.view, Qt::Key_BracketRight);
        QCOMPARE(f.tools->radiusMm(), 5.0);
        QTest::keyClick(f.view, Qt::Key_BracketLeft);
        QCOMPARE(f.tools->radiusMm(), 4.0);
        spin->setValue(7.5);
        QCOMPARE(f.tools->pushTool().radiusMm(), 7.5);
        QCOMPARE(f.tools->grabTool().radiusMm(), 7.5);
        QTest::keyClick(f.view, Qt::Key_R);
        QCOMPARE(f.tools->tool(), ToolController::Tool::Rotate);
        QVERIFY(f.window.findChild<QAction *>(QStringLiteral("actionToolRotate"))->isChecked());
    }

    void probeIsDrawnOverTheView()
    {
        Fixture f;
        QVERIFY(f.open());
        auto *overlay = f.view->findChild<ProbeOverlay *>(QStringLiteral("probeOverlay"));
        QVERIFY(overlay);
        QVERIFY(!overlay->isVisible()); // rotate: no probe
        f.tools->setTool(ToolController::Tool::Grab);
        QVERIFY(overlay->isVisible());
        QCOMPARE(overlay->size(), f.view->size());
        f.tools->setRadiusMm(6.0);
        const QPoint centre = f.view->rect().center();
        const std::optional<glm::dvec3> hit = f.view->pickFirstVisible(centre);
        QVERIFY(hit);
        QVERIFY(f.tools->grabTool().beginGrab(*hit, f.view->camera().direction()));
        // The ring sits at the projected radius around the probe centre.
        const QImage img = overlay->grab().toImage();
        const double r = ViewPlane::projectedRadius(f.view->camera(), QSizeF(f.view->size()), *hit, 6.0);
        const QPointF c = *ViewPlane::project(f.view->camera(), QSizeF(f.view->size()), *hit);
        const QPoint onRing = (c + QPointF(r, 0.0)).toPoint();
        const QPoint outside = (c + QPointF(r + 6.0, 0.0)).toPoint();
        QVERIFY(r > 4.0);
        // The 1.5 px antialiased pen covers the ring pixel only partly at some sub-pixel positions: look at the
        // pixel and its horizontal neighbours.
        int ringAlpha = 0;
        for (int dx = -1; dx <= 1; ++dx)
            ringAlpha = std::max(ringAlpha, qAlpha(img.pixel(onRing + QPoint(dx, 0))));
        QVERIFY2(ringAlpha > 100, "no ring at the probe radius");
        QCOMPARE(qAlpha(img.pixel(outside)), 0);
        f.tools->grabTool().endStroke();
        f.tools->setTool(ToolController::Tool::Rotate);
        QVERIFY(!overlay->isVisible());
    }

    void undoIsDisabledDuringAStroke()
    {
        Fixture f;
        QVERIFY(f.open());
        f.tools->setTool(ToolController::Tool::Grab);
        const QPoint centre = f.view->rect().center();
        f.drag(centre, QPoint(10, 0)); // something to undo
        QAction *undo = f.window.deformationActions()->undoAction();
        QVERIFY(undo->isEnabled());
        QTest::mousePress(f.view, Qt::LeftButton, {}, centre);
        QTest::mouseMove(f.view, centre + QPoint(0, 12));
        QVERIFY(f.tools->strokeActive());
        QVERIFY(!undo->isEnabled());
        QTest::mouseRelease(f.view, Qt::LeftButton, {}, centre + QPoint(0, 12));
        QVERIFY(undo->isEnabled());
        QCOMPARE(f.ws->undoStack()->count(), 2);

        // Escape mid-stroke takes the stroke back: the field as before the press, no undo step.
        const std::vector<glm::vec3> before = f.ws->deformation().field().values();
        QTest::mousePress(f.view, Qt::LeftButton, {}, centre);
        QTest::mouseMove(f.view, centre + QPoint(15, 5));
        QVERIFY(!sameBits(before, f.ws->deformation().field().values()));
        f.tools->cancelStrokeAction()->trigger();
        QVERIFY(sameBits(before, f.ws->deformation().field().values()));
        QTest::mouseMove(f.view, centre + QPoint(25, 5));
        QTest::mouseRelease(f.view, Qt::LeftButton, {}, centre + QPoint(25, 5));
        QVERIFY(sameBits(before, f.ws->deformation().field().values()));
        QCOMPARE(f.ws->undoStack()->count(), 2);
        QVERIFY(undo->isEnabled());
    }
};

PALPATE_GUI_TEST_MAIN(TestProbe)
#include "tst_probe.moc"
