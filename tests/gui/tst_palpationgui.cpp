// SPDX-License-Identifier: MIT
// Palpation through real mouse events on the 3D view of the Shepp–Logan phantom, with the defaults a user gets:
// a click with the Push tool changes nothing; a push drag on the scalp dents it and leaves the far side where it
// was; a grab of the scalp keeps the head in all three slice views.
#include "core/deform/deformationgrid.h"
#include "ui/tools/toolcontroller.h"
#include "ui/views/sliceview.h"
#include "ui/views/volumeview.h"
#include "ui/window/mainwindow.h"
#include "ui/window/workspace.h"

#include "common/guiinspect.h"
#include "common/guitestmain.h"

#include <QTemporaryDir>
#include <QUndoStack>

using namespace palpate;

namespace {

struct Fixture
{
    MainWindow window;
    VolumeView *view = nullptr;
    Workspace *ws = nullptr;
    ToolController *tools = nullptr;

    bool open()
    {
        window.resize(900, 700);
        window.show();
        if (!QTest::qWaitForWindowExposed(&window))
            return false;
        if (!window.openVolumeQuietly(QStringLiteral("phantom:shepp-logan:128")).ok())
            return false;
        view = window.volumeView();
        ws = window.workspace();
        tools = window.toolController();
        return true;
    }
    SliceView *slice(const char *name) const { return window.findChild<SliceView *>(QString::fromLatin1(name)); }
    // Where the head's surface is under the view's centre, in box mm (the anterior view looks along +y).
    std::optional<glm::dvec3> surfaceBox(const QPoint &at) const
    {
        // The thresholds the probe picks with (ProbeTool::pick): the phantom's TF is faint.
        for (const float threshold : { 0.5f, 0.15f, 0.03f })
            if (const std::optional<glm::dvec3> hit = view->pickFirstVisible(at, threshold))
                return DeformationGrid::boxMmFromLps(ws->deformation().volumeGeometry(), *hit);
        return std::nullopt;
    }
    // The largest |u| of tissue nodes farther than `distance` from `centre` (box mm).
    double tissueMovedBeyond(const glm::dvec3 &centre, double distance) const
    {
        const DeformationEngine &e = ws->deformation();
        const DisplacementField &f = e.field();
        double worst = 0.0;
        const glm::ivec3 n = f.nodes();
        for (int c = 0; c < n.z; ++c)
            for (int b = 0; b < n.y; ++b)
                for (int a = 0; a < n.x; ++a) {
                    const std::int64_t i = f.nodeIndex(a, b, c);
                    if (e.nodeClass(i) != TissueClass::Void
                        && glm::length(f.nodeRestPosition(a, b, c) - centre) > distance)
                        worst = std::max(worst, double(glm::length(f.at(i))));
                }
        return worst;
    }
};

// Pixels of a slice image brighter than the background: how much of the head the slice shows.
int headPixels(const QImage &image)
{
    int count = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            count += qGray(image.pixel(x, y)) > 24 ? 1 : 0;
    return count;
}

} // namespace

class TestPalpationGui : public QObject
{
    Q_OBJECT
private:
    QTemporaryDir m_settings;

private Q_SLOTS:
    void initTestCase() { test::isolateSettings(m_settings.path()); }

    void pushClickChangesNothing()
    {
        Fixture f;
        QVERIFY(f.open());
        f.tools->setTool(ToolController::Tool::Push);
        const QPoint centre = f.view->rect().center();
        QVERIFY(f.surfaceBox(centre));
        QTest::mouseClick(f.view, Qt::LeftButton, {}, centre);
        QVERIFY(f.ws->deformation().field().isZero());
        QCOMPARE(f.ws->undoStack()->count(), 0);
        QCOMPARE(f.ws->deformation().strokes().size(), 0);
        // Nor does a press with a drag upwards (out of the tissue, towards the viewer).
        QTest::mousePress(f.view, Qt::LeftButton, {}, centre);
        for (int i = 1; i <= 4; ++i)
            QTest::mouseMove(f.view, centre - QPoint(0, 8 * i));
        QTest::mouseRelease(f.view, Qt::LeftButton, {}, centre - QPoint(0, 32));
        QVERIFY(f.ws->deformation().field().isZero());
        QCOMPARE(f.ws->undoStack()->count(), 0);
    }

    void pushDragDentsTheScalpAndLeavesTheFarSide()
    {
        Fixture f;
        QVERIFY(f.open());
        // The phantom's preset makes its outer shell, the skull, rigid bone, which a push cannot dent (it stays or
        // moves as one body): take the stiffness curve away, as a user treating it all as soft tissue would.
        TransferFunction tf = f.ws->transferFunction();
        tf.setStiffnessCurve({});
        f.ws->setTransferFunction(tf);
        f.tools->setTool(ToolController::Tool::Push);
        f.tools->setRadiusMm(15.0);
        const QPoint at = f.view->rect().center() + QPoint(0, -f.view->height() / 10);
        const std::optional<glm::dvec3> contact = f.surfaceBox(at);
        QVERIFY(contact);
        QTest::mousePress(f.view, Qt::LeftButton, {}, at);
        for (int i = 1; i <= 10; ++i)
            QTest::mouseMove(f.view, at + QPoint(0, 4 * i)); // down: into the tissue
        QTest::mouseRelease(f.view, Qt::LeftButton, {}, at + QPoint(0, 40));
        QCOMPARE(f.ws->undoStack()->count(), 1);
        // The dent: how far the tissue under the probe moved (the picked point lies where the faint TF's opacity
        // adds up to a half, inside the surface, so the largest move of the tissue nodes near it).
        double dent = 0.0;
        {
            const DisplacementField &fd = f.ws->deformation().field();
            const glm::ivec3 n = fd.nodes();
            for (int c = 0; c < n.z; ++c)
                for (int b = 0; b < n.y; ++b)
                    for (int a = 0; a < n.x; ++a)
                        if (glm::length(fd.nodeRestPosition(a, b, c) - *contact) < 20.0
                            && f.ws->deformation().nodeClass(fd.nodeIndex(a, b, c)) != TissueClass::Void)
                            dent = std::max(dent, double(glm::length(fd.at(fd.nodeIndex(a, b, c)))));
        }
        const double far = f.tissueMovedBeyond(*contact, 60.0);
        qInfo("dent under the probe %.2f mm; tissue beyond 60 mm at most %.3f mm", dent, far);
        QVERIFY2(dent > 3.0, qPrintable(QString::number(dent)));
        QVERIFY2(far <= 0.5, qPrintable(QString::number(far)));
        // The far side of the head: not a node moved.
        const VolumeGeometry &g = f.ws->deformation().volumeGeometry();
        const glm::dvec3 farSide = g.boxSizeMm() - *contact;
        QVERIFY(glm::length(f.ws->deformation().field().sample(farSide)) == 0.0);
    }

    void grabKeepsTheHeadInTheSliceViews()
    {
        Fixture f;
        QVERIFY(f.open());
        const char *names[3] = { "axialSliceView", "coronalSliceView", "sagittalSliceView" };
        int before[3];
        for (int i = 0; i < 3; ++i) {
            QVERIFY(f.slice(names[i]));
            before[i] = headPixels(f.slice(names[i])->sliceImage());
            QVERIFY(before[i] > 1000);
        }
        f.tools->setTool(ToolController::Tool::Grab);
        const QPoint at = f.view->rect().center() + QPoint(0, -f.view->height() / 10);
        QVERIFY(f.surfaceBox(at));
        QTest::mousePress(f.view, Qt::LeftButton, {}, at);
        for (int i = 1; i <= 8; ++i)
            QTest::mouseMove(f.view, at + QPoint(6 * i, 3 * i));
        QTest::mouseRelease(f.view, Qt::LeftButton, {}, at + QPoint(48, 24));
        QCOMPARE(f.ws->undoStack()->count(), 1);
        QVERIFY(!f.ws->deformation().field().isZero());
        for (int i = 0; i < 3; ++i) {
            SliceView *s = f.slice(names[i]);
            s->refine();
            const int after = headPixels(s->sliceImage());
            qInfo("%s: %d head pixels before, %d after the grab", names[i], before[i], after);
            QVERIFY2(std::abs(after - before[i]) < before[i] / 10, names[i]);
        }
    }
};

PALPATE_GUI_TEST_MAIN(TestPalpationGui)
#include "tst_palpationgui.moc"
