// SPDX-License-Identifier: MIT
// The inspection workspace around the slices: the linked crosshair (and its 3D marker), the status-bar read-out
// at deformed and rest positions, the tissue-pinned ruler, PNG export, preferences, recent files and drops.
#include "core/deform/deformationgrid.h"
#include "core/io/rawwriter.h"
#include "ui/files/recentfiles.h"
#include "ui/files/screenshotaction.h"
#include "ui/views/crosshair.h"
#include "ui/views/crosshairmarker.h"
#include "ui/views/cursorinfo.h"
#include "ui/views/sliceview.h"
#include "ui/views/viewlayout.h"
#include "ui/views/volumeview.h"
#include "ui/window/mainwindow.h"
#include "ui/window/preferences.h"
#include "ui/window/preferencesdialog.h"
#include "ui/window/workspace.h"

#include "common/guiinspect.h"
#include "common/guitestmain.h"

#include <QDoubleSpinBox>
#include <QMimeData>
#include <QSettings>
#include <QSpinBox>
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
        volume = test::patternVolume(48, 2.0, glm::dvec3(-40.0, 10.0, -30.0));
        window.workspace()->setVolume(volume, QStringLiteral("pattern"), {});
        layout = window.findChild<ViewLayout *>(QStringLiteral("viewLayout"));
        window.show();
    }
    SliceView *slice(const char *name) const { return window.findChild<SliceView *>(QString::fromLatin1(name)); }
    CursorInfo *info() const { return window.findChild<CursorInfo *>(QStringLiteral("cursorInfoLabel")); }
    glm::dvec3 centreBox() const { return volume->geometry().boxSizeMm() * 0.5; }
};

glm::ivec3 nearest(const glm::dvec3 &index)
{
    return { int(std::lround(index.x)), int(std::lround(index.y)), int(std::lround(index.z)) };
}

} // namespace

class TestInspect : public QObject
{
    Q_OBJECT
private:
    QTemporaryDir m_settings;

private Q_SLOTS:
    void initTestCase() { test::isolateSettings(m_settings.path()); }

    void crosshairLinksTheViews()
    {
        Fixture f;
        QVERIFY(QTest::qWaitForWindowExposed(&f.window));
        SliceView *axial = f.slice("axialSliceView");
        SliceView *coronal = f.slice("coronalSliceView");
        SliceView *sagittal = f.slice("sagittalSliceView");
        const int axialBefore = axial->sliceIndex();
        QCOMPARE(axialBefore, 24);

        const QPoint click(axial->width() / 4, axial->height() * 2 / 3);
        QTest::mouseClick(axial, Qt::LeftButton, {}, click);
        const glm::dvec3 lps = axial->widgetToLps(click);
        const glm::ivec3 idx = nearest(f.volume->geometry().physicalToIndex(lps));
        QCOMPARE(sagittal->sliceIndex(), idx.x); // sagittal cuts along x (L/R)
        QCOMPARE(coronal->sliceIndex(), idx.y); // coronal along y (A/P)
        QCOMPARE(axial->sliceIndex(), axialBefore);
        QVERIFY(idx.x != 24 && idx.y != 24);
        const glm::dvec3 c = f.layout->crosshair()->position();
        QVERIFY(std::abs(c.x - lps.x) < 1e-9 && std::abs(c.y - lps.y) < 1e-9);

        // The 3D marker is at the crosshair and projects where the view's own picking ray says it is.
        CrosshairMarker *marker = f.window.findChild<CrosshairMarker *>(QStringLiteral("crosshairMarker"));
        QVERIFY(marker);
        QVERIFY(marker->markerPosition() == c);
        const std::optional<QPointF> px = marker->markerWidgetPosition();
        QVERIFY(px);
        const Ray ray = f.window.volumeView()->pixelRay(*px);
        const glm::dvec3 toMarker = glm::normalize(c - ray.origin);
        QVERIFY2(
            glm::dot(toMarker, ray.direction) > 1.0 - 1e-9, "the marker is not where the 3D view shows the crosshair");

        // The wheel scrolls the slice, and the other views follow the crosshair along that axis.
        auto wheel = [axial](int delta) {
            QWheelEvent e(QPointF(10, 10), axial->mapToGlobal(QPointF(10, 10)), QPoint(), QPoint(0, delta),
                Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
            QApplication::sendEvent(axial, &e);
        };
        wheel(120);
        QCOMPARE(axial->sliceIndex(), axialBefore + 1);
        wheel(-240);
        QCOMPARE(axial->sliceIndex(), axialBefore - 1);
        QTest::mouseClick(coronal, Qt::LeftButton, {}, QPoint(coronal->width() / 2, coronal->height() / 5));
        QVERIFY(axial->sliceIndex() > 30); // superior is at the top of the coronal view
    }

    void rightDragSetsWindowLevel()
    {
        Fixture f;
        QVERIFY(QTest::qWaitForWindowExposed(&f.window));
        SliceView *axial = f.slice("axialSliceView");
        const double w0 = axial->style().window, l0 = axial->style().level;
        QTest::mousePress(axial, Qt::RightButton, {}, QPoint(50, 50));
        QMouseEvent move(QEvent::MouseMove, QPointF(90, 30), axial->mapToGlobal(QPointF(90, 30)), Qt::NoButton,
            Qt::RightButton, Qt::NoModifier);
        QApplication::sendEvent(axial, &move);
        QTest::mouseRelease(axial, Qt::RightButton, {}, QPoint(90, 30));
        QVERIFY(axial->style().window > w0);
        QVERIFY(axial->style().level > l0);
    }

    void statusBarShowsDeformedAndRestValues()
    {
        Fixture f;
        QVERIFY(QTest::qWaitForWindowExposed(&f.window));
        SliceView *axial = f.slice("axialSliceView");
        CursorInfo *info = f.info();
        QVERIFY(info);
        const VolumeGeometry &g = f.volume->geometry();

        // Undeformed: the value under the cursor is the value of the voxel there.
        const QPoint pos(axial->width() / 3, axial->height() / 2);
        QTest::mouseMove(axial, pos);
        QTRY_VERIFY(info->last().has_value());
        const CursorSample s = *info->last();
        const glm::ivec3 idx = nearest(g.physicalToIndex(axial->widgetToLps(pos)));
        QCOMPARE(s.restIndex, idx);
        QCOMPARE(s.deformedIndex, idx);
        QVERIFY(s.restValue);
        QCOMPARE(*s.restValue, f.volume->value(idx.x, idx.y, idx.z));
        QVERIFY(info->text().contains(QString::number(f.volume->value(idx.x, idx.y, idx.z), 'g', 6)));
        // At a voxel centre the interpolated deformed value is that voxel's value too.
        const glm::dvec3 centre = g.indexToPhysical(glm::dvec3(20, 21, 24));
        const CursorSample atVoxel = CursorInfo::sample(*f.volume, nullptr, 3, centre);
        QVERIFY(atVoxel.deformedValue);
        QCOMPARE(*atVoxel.deformedValue, f.volume->value(20, 21, 24));

        // Deformed: the rest position is φ⁻¹(y) by the view's k iterations, and its voxel's value is shown.
        f.window.workspace()->grab(f.centreBox(), 12.0, glm::dvec3(6.0, 3.0, 0.0));
        const DisplacementField &field = f.window.workspace()->deformation().field();
        const glm::dvec3 y = DeformationGrid::lpsFromBoxMm(g, f.centreBox() + glm::dvec3(4.0, 2.0, 0.0));
        const QPointF ypx = axial->lpsToWidget(y);
        QTest::mouseMove(axial, ypx.toPoint());
        QTRY_VERIFY(info->last() && info->last()->deformedLps != s.deformedLps);
        const CursorSample d = *info->last();
        const glm::dvec3 yShown = d.deformedLps;
        const glm::dvec3 restBox = field.inverse(DeformationGrid::boxMmFromLps(g, yShown), axial->inverseIterations());
        const glm::dvec3 restLps = DeformationGrid::lpsFromBoxMm(g, restBox);
        QVERIFY(glm::length(d.restLps - restLps) < 1e-9);
        QVERIFY2(glm::length(d.restLps - d.deformedLps) > 1.0, "the tissue under the cursor did not move");
        const glm::ivec3 restIdx = nearest(g.physicalToIndex(restLps));
        QCOMPARE(d.restIndex, restIdx);
        QCOMPARE(*d.restValue, f.volume->value(restIdx.x, restIdx.y, restIdx.z));
        QVERIFY(d.restIndex != d.deformedIndex);
        QVERIFY(info->text().contains(QStringLiteral("Rest")));
    }

    void rulerRestLengthIgnoresTheDeformation()
    {
        Fixture f;
        QVERIFY(QTest::qWaitForWindowExposed(&f.window));
        SliceView *axial = f.slice("axialSliceView");
        const VolumeGeometry &g = f.volume->geometry();
        const QPointF a
            = axial->lpsToWidget(DeformationGrid::lpsFromBoxMm(g, f.centreBox() - glm::dvec3(15.0, 0.0, 0.0)));
        const QPointF b
            = axial->lpsToWidget(DeformationGrid::lpsFromBoxMm(g, f.centreBox() + glm::dvec3(15.0, 0.0, 0.0)));
        QTest::mousePress(axial, Qt::LeftButton, Qt::ControlModifier, a.toPoint());
        QMouseEvent move(
            QEvent::MouseMove, b, axial->mapToGlobal(b), Qt::NoButton, Qt::LeftButton, Qt::ControlModifier);
        QApplication::sendEvent(axial, &move);
        QTest::mouseRelease(axial, Qt::LeftButton, Qt::ControlModifier, b.toPoint());
        QVERIFY(axial->ruler().isValid());
        const DisplacementField *field = &f.window.workspace()->deformation().field();
        const double rest0 = axial->ruler().restLengthMm();
        const double def0 = axial->ruler().deformedLengthMm(field);
        const double mmPerPixel = glm::length(axial->widgetToLps(QPointF(1, 0)) - axial->widgetToLps(QPointF(0, 0)));
        QVERIFY2(
            std::abs(rest0 - 30.0) < 2.0 * mmPerPixel, qPrintable(QString::number(rest0))); // clicks land on pixels
        QCOMPARE(def0, rest0);
        QVERIFY(axial->rulerText().contains(QStringLiteral("rest")));

        // Stretch the tissue at one end: the deformed length changes, the rest length is the same number.
        f.window.workspace()->grab(f.centreBox() + glm::dvec3(15.0, 0.0, 0.0), 10.0, glm::dvec3(5.0, 0.0, 0.0));
        const double rest1 = axial->ruler().restLengthMm();
        const double def1 = axial->ruler().deformedLengthMm(field);
        QCOMPARE(rest1, rest0);
        QVERIFY2(def1 - def0 > 1.0, qPrintable(QStringLiteral("deformed %1 -> %2").arg(def0).arg(def1)));

        QTest::keyClick(axial, Qt::Key_Delete);
        QVERIFY(!axial->ruler().isValid());
    }

    void exportsViewsAsPng()
    {
        Fixture f;
        QTemporaryDir dir;
        QString error;
        const QImage slice = ScreenshotAction::renderView(
            f.layout, f.window.workspace(), ViewLayout::ViewCoronal, QSize(321, 123), &error);
        QCOMPARE(slice.size(), QSize(321, 123));
        const QString path = dir.filePath(QStringLiteral("coronal.png"));
        QVERIFY2(ScreenshotAction::savePng(slice, path, &error), qPrintable(error));
        QCOMPARE(QImage(path).size(), QSize(321, 123));
        QVERIFY(!ScreenshotAction::savePng(slice, dir.filePath(QStringLiteral("no/dir/x.png")), &error));
        QVERIFY(error.contains(QStringLiteral("x.png")));
        QVERIFY(ScreenshotAction::renderView(f.layout, f.window.workspace(), 0, QSize(0, 10), &error).isNull());

        const QImage threeD
            = ScreenshotAction::renderView(f.layout, f.window.workspace(), ViewLayout::View3D, QSize(96, 64), &error);
        if (threeD.isNull())
            QSKIP(qPrintable(QStringLiteral("no offscreen GL here: ") + error));
        QCOMPARE(threeD.size(), QSize(96, 64));
        QVERIFY(f.window.findChild<QAction *>(QStringLiteral("actionExportScreenshot")));
    }

    void preferencesPersist()
    {
        Preferences p;
        p.gridNodes = 20;
        p.targetFrameMs = 25.0;
        p.inverseIterations = 5;
        p.background = QColor(10, 20, 30);
        p.save();
        QCOMPARE(Preferences::load(), p);
        {
            QSettings s;
            s.setValue(QStringLiteral("preferences/gridNodes"), 9999);
        }
        QCOMPARE(Preferences::load().gridNodes, Preferences().gridNodes);
        p.save();

        // A new window starts from them: render settings, slice k and the grid of a new volume.
        Fixture f;
        const RenderSettings &rs = f.window.volumeView()->renderSettings();
        QCOMPARE(rs.inverseIterations, 5);
        QCOMPARE(rs.targetFrameMs, 25.0);
        QCOMPARE(f.slice("axialSliceView")->inverseIterations(), 5);
        QVERIFY(std::abs(rs.background.b - 30.0f / 255.0f) < 1e-6f);
        QCOMPARE(f.window.workspace()->defaultGridNodes(), 20);
        QCOMPARE(f.window.workspace()->deformation().nodes().x, 20);
        QVERIFY(f.window.findChild<QAction *>(QStringLiteral("actionPreferences")));
        QSettings().remove(QStringLiteral("preferences"));

        // The dialog edits the same values.
        PreferencesDialog dialog(p);
        QCOMPARE(dialog.preferences(), p);
        dialog.findChild<QSpinBox *>(QStringLiteral("gridNodesSpin"))->setValue(48);
        dialog.findChild<QSpinBox *>(QStringLiteral("inverseIterationsSpin"))->setValue(2);
        dialog.findChild<QDoubleSpinBox *>(QStringLiteral("targetFrameSpin"))->setValue(40.0);
        const Preferences edited = dialog.preferences();
        QCOMPARE(edited.gridNodes, 48);
        QCOMPARE(edited.inverseIterations, 2);
        QCOMPARE(edited.targetFrameMs, 40.0);
        QCOMPARE(edited.background, p.background);
    }

    void dropOpensFilesAndRemembersThem()
    {
        Fixture f;
        QTemporaryDir dir;
        VolumePtr small = test::patternVolume(12, 1.5);
        const QString path = dir.filePath(QStringLiteral("dropped.raw"));
        QVERIFY(writeRawVolume(*small, path, RawHeaderKind::Nhdr).ok());
        const QString header = dir.filePath(QStringLiteral("dropped.nhdr"));

        QMimeData mime;
        mime.setUrls({ QUrl::fromLocalFile(header) });
        QDragEnterEvent enter(QPoint(100, 100), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&f.window, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(100, 100), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&f.window, &drop);
        QVERIFY(drop.isAccepted());
        QTRY_COMPARE(f.window.workspace()->volume()->dims(), glm::ivec3(12));
        QCOMPARE(f.window.workspace()->source(), header);

        RecentFiles *recent = f.window.findChild<RecentFiles *>(QStringLiteral("recentFiles"));
        QVERIFY(recent);
        QCOMPARE(recent->files().value(0), QFileInfo(header).absoluteFilePath());
        recent->add(QStringLiteral("phantom:shell:32"));
        QCOMPARE(recent->files().value(0), QStringLiteral("phantom:shell:32"));
        QCOMPARE(recent->files().value(1), QFileInfo(header).absoluteFilePath());
        recent->add(QFileInfo(header).absoluteFilePath());
        QCOMPARE(recent->files().size(), 3); // "pattern", then the two; no duplicates
        QCOMPARE(recent->files().value(0), QFileInfo(header).absoluteFilePath());
        recent->clear();
        QVERIFY(recent->files().isEmpty());
    }
};

PALPATE_GUI_TEST_MAIN(TestInspect)
#include "tst_inspect.moc"
