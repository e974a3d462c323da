// SPDX-License-Identifier: MIT
// File ▸ Save/Open Session: a round trip restores the volume (source and loader parameters), transfer function,
// camera, render settings, the deformation bit for bit, the crosshair and the window layout; a session whose
// volume moved asks for it; a malformed session changes nothing.
#include "core/session/sessionfile.h"
#include "ui/files/sessionactions.h"
#include "ui/views/crosshair.h"
#include "ui/views/viewlayout.h"
#include "ui/views/volumeview.h"
#include "ui/window/mainwindow.h"
#include "ui/window/workspace.h"

#include "common/guiinspect.h"
#include "common/guitestmain.h"

#include <QComboBox>
#include <QDialog>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QPushButton>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTimer>

using namespace palpate;

namespace {

// A headerless RAW, so the loader needs the parameters the session must carry.
QString writeHeaderless(const Volume &v, const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return {};
    f.write(QByteArray(17, 'h')); // a header to skip
    f.write(static_cast<const char *>(v.data()), v.byteSize());
    return path;
}

LoadOptions headerlessOptions(const Volume &v)
{
    LoadOptions o;
    o.raw.dims = v.dims();
    o.raw.type = v.voxelType();
    o.raw.bigEndian = false;
    o.raw.headerSkip = 17;
    o.raw.spacing = glm::dvec3(1.5, 1.25, 2.0);
    return o;
}

SessionActions *actions(MainWindow &w)
{
    return w.findChild<SessionActions *>(QStringLiteral("sessionActions"));
}

ViewLayout *layoutOf(MainWindow &w)
{
    return w.findChild<ViewLayout *>(QStringLiteral("viewLayout"));
}

} // namespace

class TestSessionActions : public QObject
{
    Q_OBJECT
private:
    QTemporaryDir m_settings;

    // A window with every piece of state changed from its default.
    void setUp(MainWindow &w, const QString &rawPath, const Volume &v)
    {
        QVERIFY(w.openVolumeQuietly(rawPath, headerlessOptions(v)).ok());
        TransferFunction tf = w.workspace()->transferFunction();
        tf.addPoint({ 1234.5, { 0.2f, 0.7f, 0.1f }, 0.3125 });
        tf.setStiffnessCurve({ { 900.0, 0.25 }, { 1500.0, 0.9 } });
        w.workspace()->setTransferFunction(tf);
        VolumeView *view = w.volumeView();
        RenderSettings rs = view->renderSettings();
        rs.blendMode = BlendMode::Maximum;
        rs.shading = true;
        rs.inverseIterations = 4;
        rs.sampleDistance = 0.75;
        rs.crop = { true, { 0.1, 0.0, 0.2 }, { 1.0, 0.9, 0.8 } };
        rs.background = { 0.25f, 0.5f, 0.75f };
        view->setRenderSettings(rs);
        view->camera().orbit(33.0, -12.0);
        view->camera().zoom(1.7);
        view->cameraChanged();
        const glm::dvec3 c = v.geometry().boxSizeMm() * 0.5;
        w.workspace()->grab(c, 8.0, glm::dvec3(2.5, -1.0, 0.5));
        w.workspace()->grab(c + glm::dvec3(6.0, 0.0, 3.0), 6.0, glm::dvec3(0.0, 1.5, 0.0));
        layoutOf(w)->crosshair()->setPosition(v.geometry().indexToPhysical(glm::dvec3(3.0, 11.0, 7.0)));
        layoutOf(w)->setMaximised(ViewLayout::ViewCoronal);
        w.findChild<QDockWidget *>(QStringLiteral("metadataDock"))->setFloating(true);
    }

private Q_SLOTS:
    void initTestCase() { test::isolateSettings(m_settings.path()); }

    void roundTripRestoresEverything()
    {
        QTemporaryDir dir;
        VolumePtr v = test::patternVolume(20, 1.0);
        const QString raw = writeHeaderless(*v, dir.filePath(QStringLiteral("tissue.bin")));
        QVERIFY(!raw.isEmpty());

        MainWindow a;
        a.resize(800, 600);
        a.show();
        QVERIFY(QTest::qWaitForWindowExposed(&a));
        setUp(a, raw, *v);
        const QString path = dir.filePath(QStringLiteral("case.palpate"));
        QString error;
        QVERIFY2(actions(a)->saveSession(path, &error), qPrintable(error));
        QVERIFY(QFile::exists(SessionFile::deformationPathFor(path)));
        QVERIFY(QFile(path).open(QIODevice::ReadOnly));

        MainWindow b;
        b.resize(640, 480);
        b.show();
        QVERIFY(QTest::qWaitForWindowExposed(&b));
        QVERIFY2(actions(b)->openSession(path, &error), qPrintable(error));

        const Workspace *wa = a.workspace(), *wb = b.workspace();
        QCOMPARE(wb->source(), QFileInfo(raw).absoluteFilePath());
        QCOMPARE(wb->loadOptions().raw.dims, wa->loadOptions().raw.dims);
        QCOMPARE(wb->loadOptions().raw.type, wa->loadOptions().raw.type);
        QCOMPARE(wb->loadOptions().raw.headerSkip, std::optional<std::int64_t>(17));
        QCOMPARE(wb->loadOptions().raw.spacing, wa->loadOptions().raw.spacing);
        QCOMPARE(wb->volume()->geometry().spacing, glm::dvec3(1.5, 1.25, 2.0));
        QCOMPARE(std::memcmp(wb->volume()->data(), v->data(), std::size_t(v->byteSize())), 0);
        QVERIFY(wb->transferFunction() == wa->transferFunction());
        QVERIFY(b.volumeView()->camera() == a.volumeView()->camera());
        QVERIFY(b.volumeView()->renderSettings() == a.volumeView()->renderSettings());
        QVERIFY2(wb->deformation().field() == wa->deformation().field(), "the deformation is not bit-exact");
        QVERIFY(!wb->deformation().field().isZero());
        QVERIFY(wb->deformation().params() == wa->deformation().params());
        QCOMPARE(wb->deformation().strokes().size(), wa->deformation().strokes().size());
        QVERIFY(layoutOf(b)->crosshair()->position() == layoutOf(a)->crosshair()->position());
        QCOMPARE(layoutOf(b)->maximised(), int(ViewLayout::ViewCoronal));
        QVERIFY(b.findChild<QDockWidget *>(QStringLiteral("metadataDock"))->isFloating());
        // saveState() bytes also hold the floating dock's frame, which the window system may place anew.
        QCOMPARE(b.findChild<QDockWidget *>(QStringLiteral("metadataDock"))->isVisible(),
            a.findChild<QDockWidget *>(QStringLiteral("metadataDock"))->isVisible());
        QCOMPARE(b.size(), a.size());
        QVERIFY(!wb->hasUnsavedChanges());
        QCOMPARE(actions(b)->currentPath(), path);
    }

    void rawImportAnswersReachTheSession()
    {
        // File ▸ Open on a headerless file asks for its layout; the answers are what the session must keep.
        QTemporaryDir dir;
        VolumePtr v = test::patternVolume(10, 1.0);
        const QString raw = writeHeaderless(*v, dir.filePath(QStringLiteral("scan.bin")));
        MainWindow w;
        bool answered = false;
        std::function<void()> answer = [&] {
            auto *dialog = qobject_cast<QDialog *>(QApplication::activeModalWidget());
            if (!dialog || dialog->objectName() != QStringLiteral("rawImportDialog")) {
                QTimer::singleShot(20, answer);
                return;
            }
            for (const char *axis : { "X", "Y", "Z" })
                dialog->findChild<QSpinBox *>(QStringLiteral("rawDim") + QLatin1String(axis))->setValue(10);
            dialog->findChild<QDoubleSpinBox *>(QStringLiteral("rawSpacingZ"))->setValue(2.5);
            auto *type = dialog->findChild<QComboBox *>(QStringLiteral("rawType"));
            type->setCurrentIndex(type->findText(QStringLiteral("uint16")));
            dialog->findChild<QSpinBox *>(QStringLiteral("rawHeaderSkip"))->setValue(17);
            dialog->findChild<QPushButton *>(QStringLiteral("rawOpenButton"))->click();
            answered = true;
        };
        QTimer::singleShot(0, answer);
        QVERIFY(w.openVolume(raw));
        QVERIFY(answered);
        const RawParameters &p = w.workspace()->loadOptions().raw;
        QCOMPARE(p.dims, std::optional<glm::ivec3>(glm::ivec3(10)));
        QCOMPARE(p.type, std::optional<VoxelType>(VoxelType::UInt16));
        QCOMPARE(p.headerSkip, std::optional<std::int64_t>(17));
        QVERIFY(p.spacing && p.spacing->z == 2.5);

        QString error;
        const QString path = dir.filePath(QStringLiteral("scan.palpate"));
        QVERIFY2(actions(w)->saveSession(path, &error), qPrintable(error));
        MainWindow b;
        QVERIFY2(actions(b)->openSession(path, &error), qPrintable(error)); // no dialog: the session knows
        QCOMPARE(b.workspace()->volume()->geometry().spacing.z, 2.5);
        QCOMPARE(std::memcmp(b.workspace()->volume()->data(), v->data(), std::size_t(v->byteSize())), 0);
    }

    void movedVolumeAsksForItsNewLocation()
    {
        QTemporaryDir dir;
        VolumePtr v = test::patternVolume(16, 1.0);
        QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("old")));
        const QString oldPath = writeHeaderless(*v, dir.filePath(QStringLiteral("old/tissue.bin")));
        MainWindow a;
        setUp(a, oldPath, *v);
        const QString path = dir.filePath(QStringLiteral("case.palpate"));
        QString error;
        QVERIFY2(actions(a)->saveSession(path, &error), qPrintable(error));

        QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("new")));
        const QString newPath = dir.filePath(QStringLiteral("new/tissue-moved.bin"));
        QVERIFY(QFile::rename(oldPath, newPath));

        // Giving up: nothing changes.
        MainWindow b;
        QVERIFY(b.openVolumeQuietly(QStringLiteral("phantom:shell:24")).ok());
        QStringList asked;
        actions(b)->setVolumeLocator([&](const QString &missing) {
            asked << missing;
            return QString();
        });
        QVERIFY(!actions(b)->openSession(path, &error));
        QVERIFY2(error.contains(QStringLiteral("missing")), qPrintable(error));
        QCOMPARE(asked, QStringList { QFileInfo(oldPath).absoluteFilePath() });
        QCOMPARE(b.workspace()->source(), QStringLiteral("phantom:shell:24"));

        // Answering: the volume comes from the new place with the session's loader parameters and deformation.
        actions(b)->setVolumeLocator([&](const QString &) { return newPath; });
        QVERIFY2(actions(b)->openSession(path, &error), qPrintable(error));
        QCOMPARE(b.workspace()->source(), newPath);
        QCOMPARE(b.workspace()->volume()->geometry().spacing, glm::dvec3(1.5, 1.25, 2.0));
        QVERIFY(b.workspace()->deformation().field() == a.workspace()->deformation().field());
    }

    void malformedSessionKeepsCurrentState()
    {
        QTemporaryDir dir;
        MainWindow w;
        QVERIFY(w.openVolumeQuietly(QStringLiteral("phantom:shell:24")).ok());
        const glm::dvec3 c = w.workspace()->volume()->geometry().boxSizeMm() * 0.5;
        w.workspace()->grab(c, 6.0, glm::dvec3(1.0, 0.0, 0.0));
        const DisplacementField field = w.workspace()->deformation().field();
        const TransferFunction tf = w.workspace()->transferFunction();
        const Camera cam = w.volumeView()->camera();

        const QString bad = dir.filePath(QStringLiteral("bad.palpate"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(
            R"({"format": "palpate-session", "version": 1, "volume": {"source": "phantom:orbital:16"}, "camera": {"position": "x"}})");
        f.close();
        QString error;
        QVERIFY(!actions(w)->openSession(bad, &error));
        QVERIFY2(error.contains(bad) && error.contains(QStringLiteral("camera.position")), qPrintable(error));

        // A good session whose deformation file is damaged: refused before anything is replaced.
        Session s;
        s.volumeSource = QStringLiteral("phantom:orbital:16");
        s.transferFunction = tf;
        const QString broken = dir.filePath(QStringLiteral("broken.palpate"));
        DeformationState state = w.workspace()->deformation().state();
        QVERIFY(SessionFile::save(broken, s, &state, &error));
        QFile nrrd(SessionFile::deformationPathFor(broken));
        QVERIFY(nrrd.open(QIODevice::ReadWrite));
        nrrd.resize(nrrd.size() / 2);
        nrrd.close();
        QVERIFY(!actions(w)->openSession(broken, &error));
        QVERIFY2(error.contains(QStringLiteral("deformation")), qPrintable(error));

        QCOMPARE(w.workspace()->source(), QStringLiteral("phantom:shell:24"));
        QVERIFY(w.workspace()->deformation().field() == field);
        QVERIFY(w.workspace()->transferFunction() == tf);
        QVERIFY(w.volumeView()->camera() == cam);
        QVERIFY(w.findChild<QAction *>(QStringLiteral("actionOpenSession")));
        QVERIFY(w.findChild<QAction *>(QStringLiteral("actionSaveSession")));
    }
};

PALPATE_GUI_TEST_MAIN(TestSessionActions)
#include "tst_sessionactions.moc"
