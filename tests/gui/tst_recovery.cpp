// SPDX-License-Identifier: MIT
// Crash recovery: the work is autosaved after every stroke, a clean exit removes it, a crashed session's work is
// offered at the next start ("recoveryPrompt") and restored exactly, and nothing is offered when there was no
// work. The strokes are a user's: mouse drags of the Grab and Push tools on the 3D view. Two cases run a second
// process (this executable with --recovery-child, the app's own RecoveryController::install and
// quitCleanlyOnTermination): one is killed with SIGKILL, one is sent SIGTERM as a logout would; both must leave
// the recovery file bit-identical to the state the process had.
#include "core/deform/deformationstatefile.h"
#include "core/io/volumeloader.h"
#include "core/recovery/recoverystore.h"
#include "core/tf/initialtransferfunction.h"
#include "ui/tools/toolcontroller.h"
#include "ui/views/volumeview.h"
#include "ui/window/mainwindow.h"
#include "ui/window/recoverycontroller.h"
#include "ui/window/terminationwatcher.h"
#include "ui/window/workspace.h"

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <cstdio>
#include <cstring>

using namespace palpate;

namespace {

const QString kSource = QStringLiteral("phantom:shell:32");

TransferFunction scriptedTf()
{
    TransferFunction tf;
    tf.setPoints({ { 0.0, glm::vec3(0.0f), 0.0 }, { 40.0, glm::vec3(1.0f, 0.5f, 0.25f), 0.125 },
        { 255.0, glm::vec3(1.0f), 0.5 } });
    return tf;
}

bool bitIdentical(const DisplacementField &a, const DisplacementField &b)
{
    return a.nodes() == b.nodes() && a.values().size() == b.values().size()
        && std::memcmp(a.values().data(), b.values().data(), a.values().size() * sizeof(glm::vec3)) == 0;
}

// The window as a user has it, small (fast) with the docks out of the way, on the shell.
bool openWindow(MainWindow &window, const QString &source = kSource)
{
    window.resize(420, 380);
    for (QDockWidget *dock : window.findChildren<QDockWidget *>())
        dock->hide();
    window.show();
    if (!QTest::qWaitForWindowExposed(&window))
        return false;
    if (!window.openVolumeQuietly(source).ok())
        return false;
    window.workspace()->setDeformationResolution(glm::ivec3(16));
    return true;
}

// Strokes as a user makes them, through the tools and the mouse: a grab across the shell's near wall, a push
// pressed in with the wheel and moved sideways, another grab. Each release is one undo step. Returns how many
// strokes landed on the undo stack.
int makeStrokes(MainWindow &window, int count)
{
    VolumeView *view = window.volumeView();
    ToolController *tools = window.toolController();
    QUndoStack *undo = window.workspace()->undoStack();
    const int before = undo->count();
    const QPoint centre = view->rect().center();
    // Where a user would press: the nearest pixel to `near` that shows tissue (the TF decides what is visible).
    auto onTissue = [view](QPoint near) {
        for (int r = 0; r < 40; r += 2)
            for (int dy = -r; dy <= r; dy += 2)
                for (int dx = -r; dx <= r; dx += 2)
                    if ((std::abs(dx) == r || std::abs(dy) == r) && view->pickFirstVisible(near + QPoint(dx, dy)))
                        return near + QPoint(dx, dy);
        return near;
    };
    auto grab = [&](QPoint from, QPoint by) {
        from = onTissue(from);
        tools->setTool(ToolController::Tool::Grab);
        tools->setRadiusMm(7.0);
        QTest::mousePress(view, Qt::LeftButton, {}, from);
        for (int i = 1; i <= 5; ++i)
            QTest::mouseMove(view, from + by * i / 5);
        QTest::mouseRelease(view, Qt::LeftButton, {}, from + by);
    };
    auto push = [&](QPoint at) {
        at = onTissue(at);
        tools->setTool(ToolController::Tool::Push);
        tools->setRadiusMm(4.0);
        QTest::mousePress(view, Qt::LeftButton, {}, at);
        QWheelEvent wheel(QPointF(at), view->mapToGlobal(QPointF(at)), QPoint(), QPoint(0, 240), Qt::LeftButton,
            Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(view, &wheel);
        for (int i = 1; i <= 4; ++i)
            QTest::mouseMove(view, at + QPoint(4 * i, 2 * i));
        QTest::mouseRelease(view, Qt::LeftButton, {}, at + QPoint(16, 8));
    };
    for (int n = 0; n < count; ++n) {
        if (n % 3 == 0)
            grab(centre, QPoint(30, -20));
        else if (n % 3 == 1)
            push(centre + QPoint(-15, 10));
        else
            grab(centre + QPoint(10, 15), QPoint(-20, 12));
    }
    tools->setTool(ToolController::Tool::Rotate);
    return undo->count() - before;
}

QStringList sessionFolders(const QString &root)
{
    return QDir(root).entryList({ QStringLiteral("session-*") }, QDir::Dirs | QDir::NoDotAndDotDot);
}

// Clicks `button` of the recovery prompt as soon as it is shown.
void answerPrompt(const QString &button, bool *seen)
{
    QTimer::singleShot(20, [button, seen] {
        auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
        if (box && box->objectName() == u"recoveryPrompt") {
            *seen = true;
            if (auto *b = box->findChild<QPushButton *>(button))
                b->click();
            return;
        }
        answerPrompt(button, seen);
    });
}

// A state with real strokes in it, made in this process.
DeformationState strokedState(int strokes)
{
    MainWindow window;
    if (!openWindow(window) || makeStrokes(window, strokes) != strokes)
        qWarning("the strokes for the reference state did not all land");
    return window.workspace()->deformation().state();
}

// The second process: the app's recovery set-up on `root`, a TF edit and three strokes, then its own state into
// `stateOut` and `done` written; it then runs until it is killed ("kill") or sent SIGTERM ("term").
int runChild(const QString &mode, const QString &root, const QString &stateOut, const QString &done)
{
    MainWindow window;
    if (!openWindow(window))
        return 3;
    TerminationWatcher *termination = mode == u"term" ? watchTermination(&window) : nullptr;
    RecoveryController *recovery = RecoveryController::install(&window, root);
    if (termination)
        quitCleanlyOnTermination(termination, recovery);
    window.workspace()->setTransferFunction(scriptedTf());
    if (makeStrokes(window, 3) != 3) {
        std::fprintf(stderr, "recovery child: the strokes did not all land\n");
        return 4;
    }
    QString why;
    if (!DeformationStateFile::save(stateOut, window.workspace()->deformation().state(), &why)) {
        std::fprintf(stderr, "recovery child: %s\n", qPrintable(why));
        return 5;
    }
    QFile f(done);
    if (!f.open(QIODevice::WriteOnly) || f.write("done\n") != 5)
        return 6;
    f.close();
    return QApplication::exec();
}

} // namespace

class TestRecovery : public QObject
{
    Q_OBJECT

private:
    // Runs this executable as the second process and waits until its strokes are made and saved.
    bool startChild(QProcess &child, const QString &mode, const QString &stateOut, const QString &done)
    {
        child.setProcessChannelMode(QProcess::ForwardedChannels);
        child.start(QCoreApplication::applicationFilePath(),
            { QStringLiteral("--recovery-child"), mode, m_root, stateOut, done });
        if (!child.waitForStarted(10000))
            return false;
        QElapsedTimer t;
        t.start();
        while (!QFileInfo::exists(done) && child.state() == QProcess::Running && t.elapsed() < 120000)
            QTest::qWait(50);
        return QFileInfo::exists(done) && child.state() == QProcess::Running;
    }

private Q_SLOTS:
    void init()
    {
        QVERIFY(m_dir.isValid());
        m_root = m_dir.filePath(QStringLiteral("recovery-%1").arg(++m_case));
    }

    void snapshotRoundTrip()
    {
        RecoverySnapshot s;
        s.source = QStringLiteral("/data/head_256x256x225_uint8.raw");
        s.loadOptions.raw.dims = glm::ivec3(256, 256, 225);
        s.loadOptions.raw.type = VoxelType::UInt16;
        s.loadOptions.raw.bigEndian = true;
        s.loadOptions.raw.headerSkip = 62;
        s.loadOptions.raw.spacing = glm::dvec3(0.5, 0.5, 1.0 / 3.0);
        s.loadOptions.seriesId = QStringLiteral("1.2.3|4");
        s.transferFunction = scriptedTf();
        QString name, error;
        const auto back = RecoverySnapshot::fromJson(s.toJson(QStringLiteral("deformation-3.nrrd")), &name, &error);
        QVERIFY2(back, qPrintable(error));
        QCOMPARE(name, QStringLiteral("deformation-3.nrrd"));
        QCOMPARE(back->source, s.source);
        QCOMPARE(*back->loadOptions.raw.dims, *s.loadOptions.raw.dims);
        QCOMPARE(*back->loadOptions.raw.type, *s.loadOptions.raw.type);
        QCOMPARE(*back->loadOptions.raw.bigEndian, true);
        QCOMPARE(*back->loadOptions.raw.headerSkip, 62);
        QVERIFY(*back->loadOptions.raw.spacing == *s.loadOptions.raw.spacing);
        QCOMPARE(back->loadOptions.seriesId, s.loadOptions.seriesId);
        QVERIFY(back->transferFunction == s.transferFunction);
        QVERIFY(!RecoverySnapshot::fromJson("{\"format\": \"something else\"}", &name, &error));
        QVERIFY(error.contains(u"not a Palpate recovery file"));
    }

    void liveSessionIsNoOrphan()
    {
        RecoveryStore live(m_root);
        QString error;
        QVERIFY2(live.open(&error), qPrintable(error));
        RecoverySnapshot s;
        s.source = kSource;
        s.deformation = strokedState(1);
        QVERIFY2(live.save(s, &error), qPrintable(error));
        RecoveryStore other(m_root);
        QVERIFY(other.orphans().isEmpty()); // its lock is held: a running session, not a crashed one
        live.discard();
        QVERIFY(sessionFolders(m_root).isEmpty());
    }

    void nothingToKeepWithoutWork()
    {
        // The head phantom opens with its own preset, not the percentile ramp: that alone is no work to recover.
        MainWindow window;
        QVERIFY(openWindow(window, QStringLiteral("phantom:shepp-logan:48")));
        const ConstVolumePtr v = window.workspace()->volume();
        QVERIFY(!(window.workspace()->transferFunction() == TransferFunction::defaultRamp(v->histogram())));
        auto *c = new RecoveryController(&window, m_root);
        QVERIFY(!c->hasWorkToKeep());
        QVERIFY2(c->saveNow(), qPrintable(c->lastError()));
        QVERIFY(!QFileInfo::exists(QDir(c->folder()).filePath(QStringLiteral("session.json"))));
        // A TF changed from the one it opened with is work; changed back, it is not.
        window.workspace()->setTransferFunction(scriptedTf());
        QVERIFY(c->hasWorkToKeep());
        window.workspace()->setTransferFunction(initialTransferFunction(*v));
        QVERIFY(!c->hasWorkToKeep());
        // And so is a stroke.
        QCOMPARE(makeStrokes(window, 1), 1);
        QVERIFY(c->hasWorkToKeep());
    }

    void autosavesEveryStrokeAndCleansUpOnExit()
    {
        QString folder;
        {
            MainWindow window;
            QVERIFY(openWindow(window));
            auto *c = new RecoveryController(&window, m_root);
            folder = c->folder();
            QVERIFY(QFileInfo(folder).isDir());
            QVERIFY2(c->saveNow(), qPrintable(c->lastError()));
            QVERIFY(!QFileInfo::exists(QDir(folder).filePath(QStringLiteral("session.json")))); // nothing to lose yet
            QCOMPARE(makeStrokes(window, 1), 1);
            // Saved at once by the stroke (the undo index moved), not by the timer.
            QVERIFY(QFileInfo::exists(QDir(folder).filePath(QStringLiteral("session.json"))));
            QString error;
            const auto s = RecoveryStore::load(folder, &error);
            QVERIFY2(s, qPrintable(error));
            QVERIFY(bitIdentical(s->deformation.field, window.workspace()->deformation().field()));
            QCOMPARE(s->deformation.strokes.userStrokeCount(), 1);
            // Undo is an edit too.
            window.workspace()->undoStack()->undo();
            QVERIFY(!QFileInfo::exists(QDir(folder).filePath(QStringLiteral("session.json"))));
            // A TF edit outside the undo stack is saved by the timer.
            window.workspace()->setTransferFunction(scriptedTf());
            QTRY_VERIFY_WITH_TIMEOUT(QFileInfo::exists(QDir(folder).filePath(QStringLiteral("session.json"))),
                RecoveryController::kSaveDelayMs * 3);
            const auto t = RecoveryStore::load(folder, &error);
            QVERIFY2(t, qPrintable(error));
            QVERIFY(t->transferFunction == scriptedTf());
            QCOMPARE(
                QDir(folder).entryList({ QStringLiteral("deformation-*") }, QDir::Files).size(), 1); // old states go
        }
        QVERIFY2(!QFileInfo::exists(folder), "a clean exit must remove the recovery files");
    }

    void promptsAndRestoresInProcess()
    {
        const DeformationState expected = strokedState(2);
        {
            // A session that died: its folder holds a snapshot and nobody holds its lock.
            RecoveryStore dead(m_root);
            QString error;
            QVERIFY(dead.open(&error));
            RecoverySnapshot s;
            s.source = kSource;
            s.transferFunction = scriptedTf();
            s.deformation = expected;
            QVERIFY2(dead.save(s, &error), qPrintable(error));
        } // the destructor releases the lock but keeps the files, as a killed process would
        QCOMPARE(RecoveryStore(m_root).orphans().size(), 1);

        MainWindow window;
        window.openVolumeQuietly(QStringLiteral("phantom:orbital:16"));
        auto *c = new RecoveryController(&window, m_root);
        bool seen = false;
        answerPrompt(QStringLiteral("recoveryRestoreButton"), &seen); // the real message box, clicked
        QVERIFY(c->offerRestore());
        QVERIFY(seen);
        QCOMPARE(window.workspace()->source(), kSource);
        QVERIFY(window.workspace()->transferFunction() == scriptedTf());
        QVERIFY(bitIdentical(window.workspace()->deformation().field(), expected.field));
        QCOMPARE(window.workspace()->deformation().strokes().size(), expected.strokes.size());
        QCOMPARE(sessionFolders(m_root), QStringList { QFileInfo(c->folder()).fileName() }); // the orphan is gone
    }

    void declinedRecoveryIsRemoved()
    {
        {
            RecoveryStore dead(m_root);
            QString error;
            QVERIFY(dead.open(&error));
            RecoverySnapshot s;
            s.source = kSource;
            s.deformation = strokedState(1);
            QVERIFY(dead.save(s, &error));
        }
        MainWindow window;
        window.openVolumeQuietly(QStringLiteral("phantom:orbital:16"));
        auto *c = new RecoveryController(&window, m_root);
        int asked = 0;
        c->setPrompt([&asked](const RecoverySnapshot &s, const QString &) {
            ++asked;
            return s.deformation.strokes.userStrokeCount() == 1 ? RecoveryController::Answer::Discard
                                                                : RecoveryController::Answer::Restore;
        });
        QVERIFY(!c->offerRestore());
        QCOMPARE(asked, 1);
        QCOMPARE(window.workspace()->source(), QStringLiteral("phantom:orbital:16"));
        QVERIFY(RecoveryStore(m_root).orphans().isEmpty());
    }

    void killedAppIsRestoredExactly()
    {
        const QString state = m_dir.filePath(QStringLiteral("killed-state.nrrd"));
        const QString done = m_dir.filePath(QStringLiteral("killed-done"));
        QProcess child;
        QVERIFY2(startChild(child, QStringLiteral("kill"), state, done), "the second process did not make its strokes");
        child.kill(); // SIGKILL: no clean-up code runs
        QVERIFY(child.waitForFinished(10000));
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);

        QString error;
        const auto before = DeformationStateFile::load(state, &error); // what the process had when it died
        QVERIFY2(before, qPrintable(error));
        QVERIFY(before->strokes.size() >= 3); // three undo steps; the push logs its follow-up moves as well
        QVERIFY(!before->field.isZero());
        const QStringList orphans = RecoveryStore(m_root).orphans();
        QCOMPARE(orphans.size(), 1);
        const auto snapshot = RecoveryStore::load(orphans.front(), &error);
        QVERIFY2(snapshot, qPrintable(error));
        QCOMPARE(snapshot->source, kSource);
        QVERIFY(snapshot->transferFunction == scriptedTf());
        QCOMPARE(snapshot->deformation.strokes.size(), before->strokes.size());
        QVERIFY2(bitIdentical(snapshot->deformation.field, before->field),
            "the recovery file differs from the strokes made");

        // The next start, on another volume: the prompt is answered "restore" and the work is back, exactly.
        MainWindow window;
        window.openVolumeQuietly(QStringLiteral("phantom:orbital:16"));
        auto *c = new RecoveryController(&window, m_root);
        c->setPrompt([](const RecoverySnapshot &, const QString &) { return RecoveryController::Answer::Restore; });
        c->setErrorReport([](const QString &message) { QFAIL(qPrintable(message)); });
        QVERIFY(c->offerRestore());
        QCOMPARE(window.workspace()->source(), kSource);
        QVERIFY2(window.workspace()->deformation().volumeGeometry().dims == before->volume.dims,
            "restore did not load the volume from its source");
        QVERIFY2(bitIdentical(window.workspace()->deformation().field(), before->field),
            "the restored field differs from the one before the kill");
        QCOMPARE(window.workspace()->deformation().strokes().size(), before->strokes.size());
        QVERIFY(window.workspace()->transferFunction() == scriptedTf());
    }

    void terminatedAppKeepsItsWork()
    {
        // SIGTERM (a desktop logout) ends the app as a quit does, but keeps the work no one was asked about.
        const QString state = m_dir.filePath(QStringLiteral("terminated-state.nrrd"));
        const QString done = m_dir.filePath(QStringLiteral("terminated-done"));
        QProcess child;
        QVERIFY2(startChild(child, QStringLiteral("term"), state, done), "the second process did not make its strokes");
        const QStringList running = sessionFolders(m_root);
        QCOMPARE(running.size(), 1);
        const QString folder = QDir(m_root).filePath(running.front());
        QVERIFY(QFileInfo::exists(QDir(folder).filePath(QStringLiteral("lock"))));
        child.terminate(); // SIGTERM
        QVERIFY(child.waitForFinished(30000));
        QCOMPARE(child.exitStatus(), QProcess::NormalExit);
        QCOMPARE(child.exitCode(), 0);
        QVERIFY2(!QFileInfo::exists(QDir(folder).filePath(QStringLiteral("lock"))), "the lock must go, as on a quit");

        QString error;
        const auto before = DeformationStateFile::load(state, &error);
        QVERIFY2(before, qPrintable(error));
        const QStringList orphans = RecoveryStore(m_root).orphans();
        QCOMPARE(orphans.size(), 1);
        const auto snapshot = RecoveryStore::load(orphans.front(), &error);
        QVERIFY2(snapshot, qPrintable(error));
        QVERIFY(snapshot->transferFunction == scriptedTf());
        QCOMPARE(snapshot->deformation.strokes.size(), before->strokes.size());
        QVERIFY2(
            bitIdentical(snapshot->deformation.field, before->field), "the kept work differs from the strokes made");
    }

    void appQuitsCleanlyOnSigterm()
    {
        // The real executable, as a desktop logout ends it: a normal exit with status 0 and no lock left behind.
        const QString app = qEnvironmentVariable("PALPATE_APP");
        if (!QFileInfo(app).isExecutable())
            QSKIP("PALPATE_APP does not name the palpate executable (CTest sets it)");
        const QString data = m_dir.filePath(QStringLiteral("xdg-data-%1").arg(m_case));
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("XDG_DATA_HOME"), data); // RecoveryStore::defaultRoot() below this, not the user's
        QProcess p;
        p.setProcessEnvironment(env);
        p.setProcessChannelMode(QProcess::ForwardedChannels);
        p.start(app, { QStringLiteral("phantom:shell:32") });
        QVERIFY2(p.waitForStarted(10000), qPrintable(p.errorString()));
        const QString root = QDir(data).filePath(QStringLiteral("Palpate/Palpate/recovery"));
        auto lock = [&root] {
            const QStringList s = sessionFolders(root);
            return s.isEmpty() ? QString() : QDir(root).filePath(s.front() + QStringLiteral("/lock"));
        };
        QTRY_VERIFY_WITH_TIMEOUT(!lock().isEmpty() && QFileInfo::exists(lock()), 60000); // running, recovery on
        const QString held = lock();
        p.terminate(); // SIGTERM
        QVERIFY(p.waitForFinished(30000));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 0);
        QVERIFY2(!QFileInfo::exists(held), "the lock must go, as on a quit");
    }

private:
    QTemporaryDir m_dir;
    QString m_root;
    int m_case = 0;
};

int main(int argc, char **argv)
{
    // As PALPATE_GUI_TEST_MAIN (common/guitestmain.h), and the second process's entry point.
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    QSurfaceFormat::setDefaultFormat(format);
    if (qgetenv("QT_QPA_PLATFORM") == "offscreen" && !qgetenv("DISPLAY").isEmpty())
        qputenv("QT_QPA_PLATFORM", "xcb");
    QApplication app(argc, argv);
    const QStringList args = QCoreApplication::arguments();
    if (args.size() == 6 && args[1] == u"--recovery-child")
        return runChild(args[2], args[3], args[4], args[5]);
    TestRecovery test;
    QTEST_SET_MAIN_SOURCE_PATH
    return QTest::qExec(&test, argc, argv);
}
#include "tst_recovery.moc"
