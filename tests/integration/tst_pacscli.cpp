// SPDX-License-Identifier: MIT
// palpate --pacs-echo / --pacs-find / --pacs-get against Orthanc, through the built app (PALPATE_APP): exit codes
// 0 (success), 1 (network or server failure, with a message) and 2 (bad arguments), and the --json form.
#include "common/orthancserver.h"
#include "common/pacstestdata.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using namespace palpate;
using palpate::test::OrthancServer;
using palpate::test::PacsTestData;

namespace {

const QString kCtScript = QStringLiteral(PALPATE_SOURCE_DIR "/tests/integration/scripts/make_ct_series.py");

struct Run
{
    int exitCode = -1;
    QByteArray out;
    QString err;
};

Run runApp(const QStringList &args)
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    static QTemporaryDir home; // the app's cache and settings stay out of the user's
    env.insert(QStringLiteral("XDG_CACHE_HOME"), home.filePath(QStringLiteral("cache")));
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), home.filePath(QStringLiteral("config")));
    p.setProcessEnvironment(env);
    p.start(qEnvironmentVariable("PALPATE_APP"), args);
    Run r;
    if (!p.waitForFinished(60000)) {
        p.kill();
        p.waitForFinished();
        r.err = QStringLiteral("did not finish within 60 s");
        return r;
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = p.readAllStandardOutput();
    r.err = QString::fromLocal8Bit(p.readAllStandardError());
    return r;
}

QJsonArray findJson(const QStringList &args)
{
    const Run r = runApp(QStringList { QStringLiteral("--json") } + args);
    if (r.exitCode != 0) {
        qWarning("exit %d: %s", r.exitCode, qPrintable(r.err));
        return {};
    }
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(r.out, &error);
    if (!doc.isArray())
        qWarning("not a JSON list (%s): %s", qPrintable(error.errorString()), r.out.constData());
    return doc.array();
}

QStringList patients(const QJsonArray &studies)
{
    QStringList out;
    for (const QJsonValue &v : studies)
        out << v.toObject().value(QStringLiteral("patient_name")).toString();
    out.sort();
    return out;
}

} // namespace

class TestPacsCli : public QObject
{
    Q_OBJECT

    std::unique_ptr<OrthancServer> m_orthanc;
    QTemporaryDir m_data;
    PacsTestData m_set;
    QString m_address;

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY2(QFileInfo(qEnvironmentVariable("PALPATE_APP")).isExecutable(), "PALPATE_APP must name the built app");
        if (const QString missing = OrthancServer::missingTools(); !missing.isEmpty())
            QSKIP(qPrintable(missing));
        const QString ct = m_data.filePath(QStringLiteral("ct"));
        QVERIFY(QDir().mkpath(ct));
        bool absent = false;
        const QString generated = m_set.generate(kCtScript, ct, 12, &absent);
        if (absent)
            QSKIP(qPrintable(generated));
        QVERIFY2(generated.isEmpty(), qPrintable(generated));
        m_orthanc = std::make_unique<OrthancServer>();
        const QString started = m_orthanc->start();
        QVERIFY2(started.isEmpty(), qPrintable(started));
        const QString stored = m_orthanc->store(QStringList { ct } + PacsTestData::pydicomFiles());
        QVERIFY2(stored.isEmpty(), qPrintable(stored));
        m_address = m_orthanc->server().address();
    }

    void echo()
    {
        Run r = runApp({ QStringLiteral("--pacs-echo"), m_address });
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        r = runApp(
            { QStringLiteral("--pacs-echo"), m_address, QStringLiteral("--calling-aet"), QStringLiteral("SOMEONE") });
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        r = runApp({ QStringLiteral("--pacs-echo"),
            QStringLiteral("ORTHANCTEST@127.0.0.1:%1").arg(OrthancServer::freePort()) });
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(QStringLiteral("cannot connect")), qPrintable(r.err));
    }

    void badArgumentsExitTwo_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("no address") << QStringList { QStringLiteral("--pacs-echo"), QStringLiteral("127.0.0.1:104") };
        QTest::newRow("bad port") << QStringList { QStringLiteral("--pacs-echo"), QStringLiteral("A@h:0") };
        QTest::newRow("long AE title") << QStringList { QStringLiteral("--pacs-echo"),
            QStringLiteral("ABCDEFGHIJKLMNOPQ@h:104") };
        QTest::newRow("get without series") << QStringList { QStringLiteral("--pacs-get"), QStringLiteral("A@h:104") };
        QTest::newRow("series not a UID") << QStringList { QStringLiteral("--pacs-get"), QStringLiteral("A@h:104"),
            QStringLiteral("--series"), QStringLiteral("../../etc") };
        QTest::newRow("bad date") << QStringList { QStringLiteral("--pacs-find"), QStringLiteral("A@h:104"),
            QStringLiteral("--study-date"), QStringLiteral("2026-03-15") };
        QTest::newRow("find with --out") << QStringList { QStringLiteral("--pacs-find"), QStringLiteral("A@h:104"),
            QStringLiteral("--out"), QStringLiteral("/tmp") };
        QTest::newRow("two modes") << QStringList { QStringLiteral("--pacs-echo"), QStringLiteral("A@h:104"),
            QStringLiteral("--pacs-find"), QStringLiteral("A@h:104") };
        QTest::newRow("move-port range") << QStringList { QStringLiteral("--pacs-get"), QStringLiteral("A@h:104"),
            QStringLiteral("--series"), QStringLiteral("1.2.3"), QStringLiteral("--move-port"),
            QStringLiteral("70000") };
        QTest::newRow("patient alone") << QStringList { QStringLiteral("--patient"), QStringLiteral("X*") };
    }

    void badArgumentsExitTwo()
    {
        QFETCH(QStringList, args);
        const Run r = runApp(args);
        QCOMPARE(r.exitCode, 2);
        QVERIFY(!r.err.isEmpty());
    }

    void findJsonByNameDateAndModality()
    {
        QJsonArray studies = findJson(
            { QStringLiteral("--pacs-find"), m_address, QStringLiteral("--patient"), QStringLiteral("Palpate*") });
        QCOMPARE(studies.size(), 1);
        const QJsonObject s = studies.at(0).toObject();
        QCOMPARE(s.value(QStringLiteral("patient_name")).toString(), QStringLiteral("Palpate^Phantom"));
        QCOMPARE(s.value(QStringLiteral("patient_id")).toString(), QStringLiteral("PALP-CT-1"));
        QCOMPARE(s.value(QStringLiteral("study_uid")).toString(), m_set.ctStudyUid);
        QCOMPARE(s.value(QStringLiteral("study_date")).toString(), QStringLiteral("20260315"));
        QCOMPARE(s.value(QStringLiteral("study_description")).toString(), QStringLiteral("Generated phantom"));
        const QJsonArray series = s.value(QStringLiteral("series")).toArray();
        QCOMPARE(series.size(), 1);
        const QJsonObject r = series.at(0).toObject();
        QCOMPARE(r.value(QStringLiteral("series_uid")).toString(), m_set.ctSeriesUid);
        QCOMPARE(r.value(QStringLiteral("modality")).toString(), QStringLiteral("CT"));
        QCOMPARE(r.value(QStringLiteral("series_description")).toString(), QStringLiteral("Generated CT ball"));
        QCOMPARE(r.value(QStringLiteral("instances")).toInt(), 12);

        studies = findJson({ QStringLiteral("--pacs-find"), m_address, QStringLiteral("--study-date"),
            QStringLiteral("20040101-20041231") });
        QCOMPARE(patients(studies),
            (QStringList { QStringLiteral("CompressedSamples^CT1"), QStringLiteral("CompressedSamples^MR1") }));
        studies = findJson(
            { QStringLiteral("--pacs-find"), m_address, QStringLiteral("--modality"), QStringLiteral("RTDOSE") });
        QCOMPARE(patients(studies), QStringList { QStringLiteral("Lastname^Firstname") });
        studies = findJson(
            { QStringLiteral("--pacs-find"), m_address, QStringLiteral("--patient-id"), QStringLiteral("4MR1") });
        QCOMPARE(patients(studies), QStringList { QStringLiteral("CompressedSamples^MR1") });
        studies = findJson(
            { QStringLiteral("--pacs-find"), m_address, QStringLiteral("--patient"), QStringLiteral("Nobody*") });
        QVERIFY(studies.isEmpty());
    }

    void findText()
    {
        const Run r = runApp(
            { QStringLiteral("--pacs-find"), m_address, QStringLiteral("--patient"), QStringLiteral("Palpate*") });
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(r.out.contains(m_set.ctSeriesUid.toLatin1()));
        QVERIFY(r.out.contains("12 instances"));
    }

    void get_data()
    {
        QTest::addColumn<bool>("move");
        QTest::newRow("C-GET") << false;
        QTest::newRow("C-MOVE") << true;
    }

    void get()
    {
        QFETCH(bool, move);
        QTemporaryDir out;
        QStringList args { QStringLiteral("--pacs-get"), m_address, QStringLiteral("--series"), m_set.ctSeriesUid,
            QStringLiteral("--out"), out.path() };
        if (move)
            args << QStringLiteral("--move-port") << QString::number(m_orthanc->movePort())
                 << QStringLiteral("--move-aet") << QString::fromLatin1(OrthancServer::kMoveAeTitle);
        const Run r = runApp(args);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QString folder = QDir(out.path()).filePath(m_set.ctSeriesUid);
        QCOMPARE(QString::fromLocal8Bit(r.out).trimmed(), folder);
        QCOMPARE(QDir(folder).entryList(QDir::Files).size(), 12);
        // The retrieved folder opens like any folder.
        const Run info = runApp({ QStringLiteral("--info"), folder });
        QVERIFY2(info.exitCode == 0, qPrintable(info.err));
        QVERIFY2(info.out.contains("48") && info.out.contains("12"), info.out.constData());
    }

    void getFailuresExitOne()
    {
        QTemporaryDir out;
        Run r = runApp({ QStringLiteral("--pacs-get"), m_address, QStringLiteral("--series"),
            QStringLiteral("1.2.3.4.5"), QStringLiteral("--out"), out.path() });
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(QStringLiteral("has no series")), qPrintable(r.err));
        // C-MOVE to a destination Orthanc does not know.
        r = runApp({ QStringLiteral("--pacs-get"), m_address, QStringLiteral("--series"), m_set.ctSeriesUid,
            QStringLiteral("--out"), out.path(), QStringLiteral("--move-port"),
            QString::number(OrthancServer::freePort()), QStringLiteral("--move-aet"), QStringLiteral("STRANGER") });
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(QStringLiteral("ended the retrieve with status")), qPrintable(r.err));
        QVERIFY(QDir(out.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot).isEmpty());
    }

    void cleanupTestCase() { m_orthanc.reset(); }
};

QTEST_GUILESS_MAIN(TestPacsCli)
#include "tst_pacscli.moc"
