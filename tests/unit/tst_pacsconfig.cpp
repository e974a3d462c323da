// SPDX-License-Identifier: MIT
// What the PACS client is told before it connects: AET@HOST:PORT addresses, AE titles, study date ranges, the server
// list in QSettings, and the cache's all-or-nothing folders.
#include "core/pacs/pacscache.h"
#include "core/pacs/pacsquery.h"
#include "core/pacs/pacsserver.h"
#include "core/pacs/pacsserversettings.h"

#include <QDir>
#include <QFile>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

using namespace palpate;

class TestPacsConfig : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void addresses()
    {
        QString error;
        const std::optional<PacsServer> s
            = PacsServer::fromAddress(QStringLiteral("ORTHANC@pacs.example.org:4242"), &error);
        QVERIFY2(s, qPrintable(error));
        QCOMPARE(s->calledAeTitle, QStringLiteral("ORTHANC"));
        QCOMPARE(s->host, QStringLiteral("pacs.example.org"));
        QCOMPARE(s->port, 4242);
        QCOMPARE(s->callingAeTitle, QStringLiteral("PALPATE"));
        QCOMPARE(s->address(), QStringLiteral("ORTHANC@pacs.example.org:4242"));
        QCOMPARE(PacsServer::fromAddress(QStringLiteral("A@::1:104"))->host, QStringLiteral("::1"));
        for (const char *bad : { "", "ORTHANC", "@host:104", "A@:104", "A@host", "A@host:", "A@host:0", "A@host:65536",
                 "A@host:x", "ABCDEFGHIJKLMNOPQ@host:104", "A\\B@host:104" }) {
            QVERIFY2(!PacsServer::fromAddress(QString::fromLatin1(bad), &error), bad);
            QVERIFY(error.contains(QStringLiteral("AET@HOST:PORT")));
        }
    }

    void aeTitles()
    {
        QVERIFY(PacsServer::isValidAeTitle(QStringLiteral("PALPATE")));
        QVERIFY(PacsServer::isValidAeTitle(QStringLiteral("A B")));
        QVERIFY(PacsServer::isValidAeTitle(QString(16, u'X')));
        QVERIFY(!PacsServer::isValidAeTitle(QString(17, u'X')));
        QVERIFY(!PacsServer::isValidAeTitle(QStringLiteral("   ")));
        QVERIFY(!PacsServer::isValidAeTitle(QStringLiteral("MÜLLER")));
        PacsServer s;
        s.calledAeTitle = QStringLiteral("ORTHANC");
        s.host = QStringLiteral("localhost");
        QCOMPARE(s.validationError(), QString());
        s.retrieveMethod = PacsServer::RetrieveMethod::Move;
        s.movePort = 0;
        QVERIFY(s.validationError().contains(QStringLiteral("C-MOVE")));
    }

    void studyDates()
    {
        PacsQuery q;
        QCOMPARE(q.studyDateRange(), QString());
        QVERIFY(q.setStudyDateRange(QStringLiteral("20040101-20041231")));
        QCOMPARE(q.studyDateRange(), QStringLiteral("20040101-20041231"));
        QVERIFY(q.setStudyDateRange(QStringLiteral("20260301-")));
        QCOMPARE(q.studyDateRange(), QStringLiteral("20260301-"));
        QVERIFY(q.setStudyDateRange(QStringLiteral("-20031231")));
        QCOMPARE(q.studyDateRange(), QStringLiteral("-20031231"));
        QVERIFY(q.setStudyDateRange(QStringLiteral("20260315")));
        QCOMPARE(q.studyDateRange(), QStringLiteral("20260315"));
        for (const char *bad : { "", "-", "2026-03-15", "20261301", "20260230-", "2026031", "20260315--20260316" })
            QVERIFY2(!q.setStudyDateRange(QString::fromLatin1(bad)), bad);
        q.studyDateFrom = QStringLiteral("20260316");
        q.studyDateTo = QStringLiteral("20260315");
        QVERIFY(q.validationError().contains(QStringLiteral("ends before")));
        q = {};
        q.patientName = QStringLiteral("A\\B");
        QVERIFY(q.validationError().contains(QStringLiteral("backslash")));
    }

    void serverListRoundTrips()
    {
        QTemporaryDir dir;
        QSettings settings(dir.filePath(QStringLiteral("s.ini")), QSettings::IniFormat);
        PacsServer a = *PacsServer::fromAddress(QStringLiteral("ORTHANC@localhost:4242"));
        a.name = QStringLiteral("Orthanc");
        PacsServer b = *PacsServer::fromAddress(QStringLiteral("DCM4CHEE@10.0.0.5:11112"));
        b.name = QStringLiteral("Hospital");
        b.callingAeTitle = QStringLiteral("WS12");
        b.retrieveMethod = PacsServer::RetrieveMethod::Move;
        b.moveAeTitle = QStringLiteral("WS12STORE");
        b.movePort = 11113;
        PacsServerSettings::save(settings, { a, b });
        QCOMPARE(PacsServerSettings::load(settings), (QList<PacsServer> { a, b }));
        PacsServerSettings::save(settings, { b });
        QCOMPARE(PacsServerSettings::load(settings), QList<PacsServer> { b });
        // A hand-edited entry that cannot be used is dropped, not offered.
        settings.setValue(QStringLiteral("pacs/servers/1/port"), 0);
        QCOMPARE(PacsServerSettings::load(settings), QList<PacsServer> {});
    }

    void cacheIsAllOrNothing()
    {
        QTemporaryDir dir;
        PacsCache cache(dir.path());
        const QString uid = QStringLiteral("1.2.3.4");
        QString error;
        QVERIFY(cache.begin(QStringLiteral("../x"), &error).isEmpty());
        QVERIFY(!error.isEmpty());
        const QString partial = cache.begin(uid, &error);
        QCOMPARE(partial, dir.filePath(QStringLiteral("1.2.3.4.partial")));
        QFile f(partial + QStringLiteral("/IM00001.dcm"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.close();
        QVERIFY(!cache.hasSeries(uid));
        QVERIFY(cache.commit(uid, &error));
        QVERIFY(cache.hasSeries(uid));
        QVERIFY(!QDir(partial).exists());
        // A stale partial folder (a crash) is replaced by the next fetch; a discarded one leaves the old copy alone.
        QVERIFY(QDir().mkpath(partial + QStringLiteral("/junk")));
        QCOMPARE(cache.begin(uid, &error), partial);
        QVERIFY(QDir(partial).isEmpty());
        cache.discard(uid);
        QVERIFY(!QDir(partial).exists());
        QVERIFY(QFile::exists(cache.seriesFolder(uid) + QStringLiteral("/IM00001.dcm")));
    }
};

QTEST_GUILESS_MAIN(TestPacsConfig)
#include "tst_pacsconfig.moc"
