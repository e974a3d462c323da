// SPDX-License-Identifier: MIT
// palpate FILE --strokes S.json --save-deformation OUT.nrrd through the built app (PALPATE_APP): a good script
// writes a state the engine reads back with its strokes and a field that moved; every error exits 2 with a
// message naming the stroke, and writes nothing.
#include "core/deform/deformationstatefile.h"

#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

class TestStrokesCli : public QObject
{
    Q_OBJECT

private:
    static QString app() { return qEnvironmentVariable("PALPATE_APP"); }
    QTemporaryDir m_dir;

    struct Run
    {
        int code = -1;
        QString err;
    };
    Run run(const QByteArray &script, const QStringList &extra = {})
    {
        const QString path = m_dir.filePath(QStringLiteral("strokes.json"));
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
            return {};
        f.write(script);
        f.close();
        QProcess p;
        p.setProcessEnvironment(env());
        p.start(app(),
            QStringList { QStringLiteral("phantom:shepp-logan:64"), QStringLiteral("--strokes"), path,
                QStringLiteral("--save-deformation"), out() }
                + extra);
        if (!p.waitForFinished(120000))
            return {};
        return { p.exitCode(), QString::fromLocal8Bit(p.readAllStandardError()) };
    }
    QString out() const { return m_dir.filePath(QStringLiteral("state.nrrd")); }
    QProcessEnvironment env() const
    {
        QProcessEnvironment e = QProcessEnvironment::systemEnvironment();
        e.insert(QStringLiteral("XDG_CONFIG_HOME"), m_dir.filePath(QStringLiteral("config"))); // no user preferences
        return e;
    }

private Q_SLOTS:
    void initTestCase()
    {
        if (!QFileInfo(app()).isExecutable())
            QSKIP("PALPATE_APP does not name the palpate executable (CTest sets it)");
        QVERIFY(m_dir.isValid());
    }

    void scriptWritesALoadableState()
    {
        // The 64^3 phantom spans 256 mm; its right side is near x = -88 mm (LPS).
        const QByteArray script = R"({"strokes": [
            {"tool": "grab", "at": [-87, 0, 0], "drag": [0, 0, 12], "radius": 20},
            {"tool": "push", "from": [-103, 0, 20], "to": [-93, 0, 20], "radius": 15, "influence": 50}
        ]})";
        const QString png = m_dir.filePath(QStringLiteral("after.png"));
        const QString field = m_dir.filePath(QStringLiteral("field.nii.gz"));
        const Run r = run(script,
            { QStringLiteral("--render"), png, QStringLiteral("--size"), QStringLiteral("96x96"),
                QStringLiteral("--export-field"), field });
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QString error;
        const auto state = palpate::DeformationStateFile::load(out(), &error);
        QVERIFY2(state, qPrintable(error));
        QVERIFY(!state->field.isZero());
        QVERIFY(state->field.maxMagnitude() > 5.0f);
        int grabs = 0, pushes = 0;
        for (const palpate::Stroke &s : state->strokes.strokes()) {
            grabs += s.kind == palpate::Stroke::Kind::Grab;
            pushes += s.kind == palpate::Stroke::Kind::Push;
        }
        QCOMPARE(grabs, 1);
        QVERIFY(pushes >= 1);
        QVERIFY(QFileInfo(png).size() > 0);
        QVERIFY(QFileInfo(field).size() > 0);
    }

    void errorsExit2AndWriteNothing_data()
    {
        QTest::addColumn<QByteArray>("script");
        QTest::addColumn<QString>("message");
        QTest::newRow("malformed") << QByteArray("{\"strokes\": [ {\"tool\": ") << QStringLiteral("not valid JSON");
        QTest::newRow("unknown tool") << QByteArray(
            R"({"strokes": [{"tool": "poke", "at": [0, 0, 0], "drag": [1, 0, 0], "radius": 5}]})")
                                      << QStringLiteral("stroke 1 (poke)");
        QTest::newRow("outside") << QByteArray(
            R"({"strokes": [{"tool": "grab", "at": [0, 0, 0], "drag": [1, 0, 0], "radius": 5},
                                                               {"tool": "grab", "at": [500, 0, 0], "drag": [1, 0, 0], "radius": 5}]})")
                                 << QStringLiteral("stroke 2 (grab): \"at\"");
        QTest::newRow("radius") << QByteArray(
            R"({"strokes": [{"tool": "push", "from": [0, 0, 0], "to": [1, 0, 0], "radius": -2}]})")
                                << QStringLiteral("stroke 1 (push): \"radius\"");
    }
    void errorsExit2AndWriteNothing()
    {
        QFETCH(QByteArray, script);
        QFETCH(QString, message);
        QFile::remove(out());
        const Run r = run(script);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QVERIFY(!QFileInfo::exists(out()));
    }

    void missingFileAndOptions()
    {
        QProcess p;
        p.start(app(),
            { QStringLiteral("--strokes"), m_dir.filePath(QStringLiteral("none.json")),
                QStringLiteral("--save-deformation"), out() });
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 2);
        p.start(app(), { QStringLiteral("--strokes"), m_dir.filePath(QStringLiteral("none.json")) });
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 2);
        QVERIFY(QString::fromLocal8Bit(p.readAllStandardError()).contains(QLatin1String("--save-deformation")));
    }
};

QTEST_GUILESS_MAIN(TestStrokesCli)
#include "tst_strokescli.moc"
