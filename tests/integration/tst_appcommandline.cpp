// SPDX-License-Identifier: MIT
// The palpate executable's own command line as a user meets it first: --help names the program it is.
#include <QFileInfo>
#include <QProcess>
#include <QtTest>

class TestAppCommandLine : public QObject
{
    Q_OBJECT

private:
    static QString app() { return qEnvironmentVariable("PALPATE_APP"); }

private Q_SLOTS:
    void initTestCase()
    {
        // CTest always sets it; run by hand without it, the test has nothing to run.
        if (!QFileInfo(app()).isExecutable())
            QSKIP("PALPATE_APP does not name the palpate executable (CTest sets it)");
    }

    void helpNamesTheExecutable()
    {
        QProcess p;
        p.start(app(), { QStringLiteral("--help") });
        QVERIFY(p.waitForFinished(30000));
        QCOMPARE(p.exitCode(), 0);
        const QString out = QString::fromLocal8Bit(p.readAllStandardOutput());
        QVERIFY2(
            out.startsWith(QStringLiteral("Usage: %1 ").arg(QFileInfo(app()).fileName())), qPrintable(out.left(200)));
        QVERIFY2(!out.contains(QLatin1String("<executable_name>")), qPrintable(out.left(200)));
        QVERIFY(out.contains(QLatin1String("--render")));
    }

    void unknownOptionSaysHowToGetHelp()
    {
        QProcess p;
        p.start(app(), { QStringLiteral("--no-such-option") });
        QVERIFY(p.waitForFinished(30000));
        QCOMPARE(p.exitCode(), 2);
        QVERIFY(QString::fromLocal8Bit(p.readAllStandardError()).contains(QLatin1String("--help")));
    }
};

QTEST_GUILESS_MAIN(TestAppCommandLine)
#include "tst_appcommandline.moc"
