// SPDX-License-Identifier: MIT
// Crash recovery: the work is autosaved after every stroke, a clean exit removes it, a crashed session's work is
// offered at the next start ("recoveryPrompt") and restored exactly. The last case drives the real executable:
// it makes strokes through the test-script hook, is killed with SIGKILL, and a second run restores the recovery
// file; its field must be bit-identical to the same strokes made here in-process.
#include "core/deform/deformationstatefile.h"
#include "core/io/volumeloader.h"
#include "core/recovery/recoverystore.h"
#include "ui/window/mainwindow.h"
#include "ui/window/recoverycontroller.h"
#include "ui/window/recoverytestscript.h"
#include "ui/window/workspace.h"

#include "common/guitestmain.h"

#include <QDir>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTimer>

#include <cstring>

using namespace palpate;

namespace {

const QString kSource = QStringLiteral("phantom:shell:32");

// The strokes both the in-process reference and the scripted app make, in box mm of the 32³ shell.
const QStringList kStrokes = {
    QStringLiteral("grab 16 16 16 6 2.5 -1.25 0.75"),
    QStringLiteral("push 10 20 14 3"),
    QStringLiteral("grab 20 12 18 5 -1 0.5 1.5"),
};

TransferFunction scriptedTf()
{
    TransferFunction tf;
    tf.setPoints({{0.0, glm::vec3(0.0f), 0.0}, {40.0, glm::vec3(1.0f, 0.5f, 0.25f), 0.125}, {255.0, glm::vec3(1.0f), 0.5}});
    return tf;
}

bool bitIdentical(const DisplacementField &a, const DisplacementField &b)
{
    return a.nodes() == b.nodes() && a.values().size() == b.values().size()
        && std::memcmp(a.values().data(), b.values().data(), a.values().size() * sizeof(glm::vec3)) == 0;
}

// The reference: the same volume, TF and strokes through a Workspace in this process.
DeformationState expectedState()
{
    MainWindow window;
    window.openVolumeQuietly(kSource);
    window.workspace()->setTransferFunction(scriptedTf());
    QString error;
    if (!RecoveryTestScript::run(&window, kStrokes, &error))
        qWarning("%s", qPrintable(error));
    return window.workspace()->deformation().state();
}

QStringList sessionFolders(const QString &root)
{
    return QDir(root).entryList({QStringLiteral("session-*")}, QDir::Dirs | QDir::NoDotAndDotDot);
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

QProcessEnvironment appEnvironment(const QString &root, const QString &script)
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("PALPATE_RECOVERY_DIR"), root);
    env.insert(QStringLiteral("PALPATE_TEST_SCRIPT"), script);
    env.remove(QStringLiteral("PALPATE_RECOVERY_ANSWER"));
    return env;
}

QString writeScript(const QString &path, const QStringList &lines)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(lines.join(QLatin1Char('\n')).toUtf8() + '\n') <= 0)
        return {};
    return path;
}

} // namespace

class TestRecovery : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void init()
    {
        QVERIFY(m_dir.isValid());
        m_root = m_dir.filePath(QStringLiteral("recovery-%1").arg(++m_case));
        qputenv("PALPATE_RECOVERY_DIR", m_root.toUtf8());
        qunsetenv("PALPATE_RECOVERY_ANSWER");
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
        s.deformation = expectedState();
        QVERIFY2(live.save(s, &error), qPrintable(error));
        RecoveryStore other(m_root);
        QVERIFY(other.orphans().isEmpty()); // its lock is held: a running session, not a crashed one
        live.discard();
        QVERIFY(sessionFolders(m_root).isEmpty());
    }

    void autosavesEveryStrokeAndCleansUpOnExit()
    {
        QString folder;
        {
            MainWindow window;
            window.openVolumeQuietly(kSource);
            auto *c = new RecoveryController(&window, m_root);
            folder = c->folder();
            QVERIFY(QFileInfo(folder).isDir());
            QVERIFY2(c->saveNow(), qPrintable(c->lastError()));
            QVERIFY(!QFileInfo::exists(QDir(folder).filePath(QStringLiteral("session.json")))); // nothing to lose yet
            QString error;
            QVERIFY2(RecoveryTestScript::run(&window, {kStrokes[0]}, &error), qPrintable(error));
            // Saved at once by the stroke (the undo index moved), not by the timer.
            QVERIFY(QFileInfo::exists(QDir(folder).filePath(QStringLiteral("session.json"))));
            const auto s = RecoveryStore::load(folder, &error);
            QVERIFY2(s, qPrintable(error));
            QVERIFY(bitIdentical(s->deformation.field, window.workspace()->deformation().field()));
            QCOMPARE(s->deformation.strokes.size(), 1);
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
            QCOMPARE(QDir(folder).entryList({QStringLiteral("deformation-*")}, QDir::Files).size(), 1); // old states go
        }
        QVERIFY2(!QFileInfo::exists(folder), "a clean exit must remove the recovery files");
    }

    void promptsAndRestoresInProcess()
    {
        const DeformationState expected = expectedState();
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
        answerPrompt(QStringLiteral("recoveryRestoreButton"), &seen);
        QVERIFY(c->offerRestore());
        QVERIFY(seen);
        QCOMPARE(window.workspace()->source(), kSource);
        QVERIFY(window.workspace()->transferFunction() == scriptedTf());
        QVERIFY(bitIdentical(window.workspace()->deformation().field(), expected.field));
        QCOMPARE(window.workspace()->deformation().strokes().size(), expected.strokes.size());
        QCOMPARE(sessionFolders(m_root), QStringList{QFileInfo(c->folder()).fileName()}); // the orphan is gone
    }

    void declinedRecoveryIsRemoved()
    {
        {
            RecoveryStore dead(m_root);
            QString error;
            QVERIFY(dead.open(&error));
            RecoverySnapshot s;
            s.source = kSource;
            s.deformation = expectedState();
            QVERIFY(dead.save(s, &error));
        }
        MainWindow window;
        window.openVolumeQuietly(QStringLiteral("phantom:orbital:16"));
        auto *c = new RecoveryController(&window, m_root);
        bool seen = false;
        answerPrompt(QStringLiteral("recoveryDiscardButton"), &seen);
        QVERIFY(!c->offerRestore());
        QVERIFY(seen);
        QCOMPARE(window.workspace()->source(), QStringLiteral("phantom:orbital:16"));
        QVERIFY(RecoveryStore(m_root).orphans().isEmpty());
    }

    void killedAppIsRestoredExactly()
    {
        const QString app = qEnvironmentVariable("PALPATE_APP");
        if (app.isEmpty() || !QFileInfo(app).isExecutable())
            QSKIP("PALPATE_APP does not name the palpate executable (CTest sets it)");
        const QString tfPath = m_dir.filePath(QStringLiteral("scripted-tf.json"));
        QVERIFY(scriptedTf().saveToFile(tfPath));
        const QString done = m_dir.filePath(QStringLiteral("strokes-done"));
        const QString script1 = writeScript(m_dir.filePath(QStringLiteral("strokes.txt")),
                                            QStringList{QStringLiteral("tf ") + tfPath} + kStrokes + QStringList{QStringLiteral("touch ") + done});
        QVERIFY(!script1.isEmpty());

        // Run 1: strokes, then SIGKILL (no clean-up code runs).
        QProcess first;
        first.setProcessEnvironment(appEnvironment(m_root, script1));
        first.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        first.start(app, {kSource});
        QVERIFY2(first.waitForStarted(10000), qPrintable(first.errorString()));
        QTRY_VERIFY_WITH_TIMEOUT(QFileInfo::exists(done) || first.state() == QProcess::NotRunning, 120000);
        QVERIFY2(first.state() == QProcess::Running, "the app exited before its strokes were done");
        first.kill(); // SIGKILL
        QVERIFY(first.waitForFinished(10000));
        QCOMPARE(first.exitStatus(), QProcess::CrashExit);

        const QStringList orphans = RecoveryStore(m_root).orphans();
        QCOMPARE(orphans.size(), 1);
        const DeformationState expected = expectedState();
        QString error;
        const auto snapshot = RecoveryStore::load(orphans.front(), &error);
        QVERIFY2(snapshot, qPrintable(error));
        QCOMPARE(snapshot->source, kSource);
        QVERIFY(snapshot->transferFunction == scriptedTf());
        QVERIFY2(bitIdentical(snapshot->deformation.field, expected.field), "the recovery file differs from the strokes made");

        // Run 2: a different start volume; the prompt is answered "restore"; the restored field is saved and the
        // app quits cleanly.
        const QString restored = m_dir.filePath(QStringLiteral("restored.nrrd"));
        const QString script2 = writeScript(m_dir.filePath(QStringLiteral("after.txt")),
                                            {QStringLiteral("save-state ") + restored, QStringLiteral("quit")});
        QProcess second;
        QProcessEnvironment env = appEnvironment(m_root, script2);
        env.insert(QStringLiteral("PALPATE_RECOVERY_ANSWER"), QStringLiteral("restore"));
        second.setProcessEnvironment(env);
        second.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        second.start(app, {QStringLiteral("phantom:orbital:16")});
        QVERIFY2(second.waitForStarted(10000), qPrintable(second.errorString()));
        QVERIFY(second.waitForFinished(120000));
        QCOMPARE(second.exitStatus(), QProcess::NormalExit);
        QCOMPARE(second.exitCode(), 0);
        const auto state = DeformationStateFile::load(restored, &error);
        QVERIFY2(state, qPrintable(error));
        QVERIFY2(state->volume.dims == expected.volume.dims, "restore did not load the volume from its source");
        QVERIFY2(bitIdentical(state->field, expected.field), "the restored field differs from the one before the kill");
        QCOMPARE(state->strokes.size(), expected.strokes.size());
        QVERIFY2(sessionFolders(m_root).isEmpty(), "restored and clean exit: no recovery files may remain");
    }

private:
    QTemporaryDir m_dir;
    QString m_root;
    int m_case = 0;
};

PALPATE_GUI_TEST_MAIN(TestRecovery)
#include "tst_recovery.moc"
