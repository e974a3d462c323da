// SPDX-License-Identifier: MIT
// The PACS client (core/pacs) against a real DICOM server: Orthanc on free loopback ports, filled by C-STORE with a
// generated CT series and pydicom's test files. Echo, C-FIND by name, date and modality, C-GET and C-MOVE compared
// voxel for voxel with reading the same files from disk, and everything that must leave no partial series behind.
#include "common/orthancserver.h"
#include "common/pacstestdata.h"

#include "core/io/volumeloader.h"
#include "core/pacs/pacscache.h"
#include "core/pacs/pacsclient.h"
#include "core/pacs/pacsretriever.h"

#include <QDir>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTest>

#include <atomic>

using namespace palpate;
using palpate::test::OrthancServer;
using palpate::test::PacsTestData;

namespace {

const QString kCtScript = QStringLiteral(PALPATE_SOURCE_DIR "/tests/integration/scripts/make_ct_series.py");

QStringList patientNames(const PacsFindResult &r)
{
    QStringList names;
    for (const PacsStudy &s : r.studies)
        names << s.patientName;
    names.sort();
    return names;
}

const PacsStudy *studyOf(const PacsFindResult &r, const QString &patient)
{
    for (const PacsStudy &s : r.studies) {
        if (s.patientName == patient)
            return &s;
    }
    return nullptr;
}

// Everything loaded from `retrieved` equals what the reader makes of `original`: geometry and every voxel.
void compareVolumes(const QString &retrieved, const QString &original)
{
    const LoadResult a = loadVolume(retrieved);
    QVERIFY2(a.ok(), qPrintable(a.message()));
    const LoadResult b = loadVolume(original);
    QVERIFY2(b.ok(), qPrintable(b.message()));
    QCOMPARE(a.volume->dims(), b.volume->dims());
    QCOMPARE(a.volume->voxelType(), b.volume->voxelType());
    QCOMPARE(a.volume->geometry().spacing, b.volume->geometry().spacing);
    QCOMPARE(a.volume->geometry().origin, b.volume->geometry().origin);
    QCOMPARE(a.volume->byteSize(), b.volume->byteSize());
    const auto *x = static_cast<const char *>(a.volume->data());
    const auto *y = static_cast<const char *>(b.volume->data());
    QVERIFY2(std::equal(x, x + a.volume->byteSize(), y), "the retrieved voxels differ from the files on disk");
}

// After a failed or cancelled retrieve: no series folder, no partial folder, nothing in the cache that loads.
void verifyNothingKept(const QString &cacheRoot, const QString &seriesUid)
{
    const PacsCache cache(cacheRoot);
    QVERIFY2(!QDir(cache.seriesFolder(seriesUid)).exists(), "a failed retrieve left a series folder");
    QVERIFY2(!QDir(cache.partialFolder(seriesUid)).exists(), "a failed retrieve left its partial folder");
    QVERIFY(!loadVolume(cacheRoot).ok());
}

} // namespace

class TestPacs : public QObject
{
    Q_OBJECT

    std::unique_ptr<OrthancServer> m_orthanc;
    QTemporaryDir m_data;
    PacsTestData m_set;

    // A fresh Orthanc holding only the generated CT series (for the tests that kill or misconfigure it).
    QString startCtOnly(OrthancServer &orthanc)
    {
        if (QString e = orthanc.start(); !e.isEmpty())
            return e;
        return orthanc.store({ m_set.ctFolder });
    }

private Q_SLOTS:
    void initTestCase()
    {
        if (const QString missing = OrthancServer::missingTools(); !missing.isEmpty())
            QSKIP(qPrintable(missing));
        QVERIFY(m_data.isValid());
        const QString ct = m_data.filePath(QStringLiteral("ct"));
        QVERIFY(QDir().mkpath(ct));
        bool absent = false;
        const QString generated = m_set.generate(kCtScript, ct, 24, &absent);
        if (absent)
            QSKIP(qPrintable(generated));
        QVERIFY2(generated.isEmpty(), qPrintable(generated));
        m_orthanc = std::make_unique<OrthancServer>();
        const QString started = m_orthanc->start();
        QVERIFY2(started.isEmpty(), qPrintable(started));
        const QString stored = m_orthanc->store(QStringList { ct } + PacsTestData::pydicomFiles());
        QVERIFY2(stored.isEmpty(), qPrintable(stored));
    }

    void echo() { QCOMPARE(PacsClient(m_orthanc->server()).echo(), QString()); }

    void unreachablePortFailsQuickly()
    {
        PacsServer s = m_orthanc->server();
        s.port = OrthancServer::freePort();
        QElapsedTimer t;
        t.start();
        const QString error = PacsClient(s).echo();
        QVERIFY2(t.elapsed() < 10000, qPrintable(QString::number(t.elapsed())));
        QVERIFY2(error.contains(QStringLiteral("cannot connect")), qPrintable(error));
        QVERIFY2(error.contains(QString::number(s.port)), qPrintable(error));
        const PacsFindResult r = PacsClient(s).findStudies({});
        QVERIFY(!r.ok());
        QVERIFY(r.studies.isEmpty());
    }

    void findByPatientNameWildcard()
    {
        PacsQuery q;
        q.patientName = QStringLiteral("Compressed*");
        PacsFindResult r = PacsClient(m_orthanc->server()).findStudies(q);
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(patientNames(r),
            (QStringList { QStringLiteral("CompressedSamples^CT1"), QStringLiteral("CompressedSamples^MR1") }));
        q.patientName = QStringLiteral("Palpate^Phan?om");
        r = PacsClient(m_orthanc->server()).findStudies(q);
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(patientNames(r), QStringList { QStringLiteral("Palpate^Phantom") });
        QCOMPARE(r.studies.front().studyUid, m_set.ctStudyUid);
        QCOMPARE(r.studies.front().studyDescription, QStringLiteral("Generated phantom"));
        QCOMPARE(r.studies.front().accessionNumber, QStringLiteral("ACC-PALP-1"));
        r = PacsClient(m_orthanc->server()).findStudies({});
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(r.studies.size(), 4);
    }

    void findWithoutMatchesIsEmptyNotAnError()
    {
        PacsQuery q;
        q.patientName = QStringLiteral("Nobody*");
        const PacsFindResult r = PacsClient(m_orthanc->server()).findStudies(q);
        QVERIFY2(r.ok(), qPrintable(r.error));
        QVERIFY(r.studies.isEmpty());
    }

    void findByDateRange()
    {
        PacsQuery q;
        QVERIFY(q.setStudyDateRange(QStringLiteral("20040101-20041231")));
        PacsFindResult r = PacsClient(m_orthanc->server()).findStudies(q);
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(patientNames(r),
            (QStringList { QStringLiteral("CompressedSamples^CT1"), QStringLiteral("CompressedSamples^MR1") }));
        QVERIFY(q.setStudyDateRange(QStringLiteral("20260301-")));
        r = PacsClient(m_orthanc->server()).findStudies(q);
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(patientNames(r), QStringList { QStringLiteral("Palpate^Phantom") });
        QVERIFY(q.setStudyDateRange(QStringLiteral("-20031231")));
        r = PacsClient(m_orthanc->server()).findStudies(q);
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(patientNames(r), QStringList { QStringLiteral("Lastname^Firstname") });
    }

    void findByModality()
    {
        PacsQuery q;
        q.modality = QStringLiteral("MR");
        PacsFindResult r = PacsClient(m_orthanc->server()).findStudies(q);
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(patientNames(r), QStringList { QStringLiteral("CompressedSamples^MR1") });
        q.modality = QStringLiteral("CT");
        r = PacsClient(m_orthanc->server()).findStudies(q);
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(patientNames(r),
            (QStringList { QStringLiteral("CompressedSamples^CT1"), QStringLiteral("Palpate^Phantom") }));
    }

    void seriesAndInstanceCounts()
    {
        const PacsFindResult r = PacsClient(m_orthanc->server()).findStudies({});
        QVERIFY2(r.ok(), qPrintable(r.error));
        const PacsStudy *ct = studyOf(r, QStringLiteral("Palpate^Phantom"));
        QVERIFY(ct);
        QCOMPARE(ct->series.size(), 1);
        QCOMPARE(ct->series.front().seriesUid, m_set.ctSeriesUid);
        QCOMPARE(ct->series.front().modality, QStringLiteral("CT"));
        QCOMPARE(ct->series.front().seriesDescription, QStringLiteral("Generated CT ball"));
        QCOMPARE(ct->series.front().instances, m_set.ctInstances);
        const PacsStudy *mr = studyOf(r, QStringLiteral("CompressedSamples^MR1"));
        QVERIFY(mr);
        QCOMPARE(mr->series.size(), 1);
        QCOMPARE(mr->series.front().instances, 1);
        QCOMPARE(mr->series.front().seriesUid, QString::fromLatin1(PacsTestData::kMrSeriesUid));
        const PacsStudy *dose = studyOf(r, QStringLiteral("Lastname^Firstname"));
        QVERIFY(dose);
        QCOMPARE(dose->series.front().modality, QStringLiteral("RTDOSE"));
    }

    void retrieveMatchesDisk_data()
    {
        QTest::addColumn<bool>("move");
        QTest::newRow("C-GET") << false;
        QTest::newRow("C-MOVE") << true;
    }

    void retrieveMatchesDisk()
    {
        QFETCH(bool, move);
        QTemporaryDir cache;
        const PacsServer server
            = m_orthanc->server(move ? PacsServer::RetrieveMethod::Move : PacsServer::RetrieveMethod::Get);
        int lastReceived = 0, lastExpected = -1;
        PacsRetrieveRequest request;
        request.seriesUid = m_set.ctSeriesUid;
        request.cacheRoot = cache.path();
        const PacsRetrieveResult r = PacsRetriever(server).retrieveSeries(request, [&](int received, int expected) {
            lastReceived = received;
            lastExpected = expected;
        });
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(r.received, m_set.ctInstances);
        QCOMPARE(lastReceived, m_set.ctInstances);
        QCOMPARE(lastExpected, m_set.ctInstances);
        QCOMPARE(r.folder, PacsCache(cache.path()).seriesFolder(m_set.ctSeriesUid));
        QCOMPARE(QDir(r.folder).entryList(QDir::Files).size(), m_set.ctInstances);
        compareVolumes(r.folder, m_set.ctFolder);

        // pydicom's MR_small, by the study UID the query found, against the file itself.
        request.seriesUid = QString::fromLatin1(PacsTestData::kMrSeriesUid);
        const PacsRetrieveResult mr = PacsRetriever(server).retrieveSeries(request);
        QVERIFY2(mr.ok(), qPrintable(mr.error));
        QCOMPARE(mr.received, 1);
        compareVolumes(mr.folder, PacsTestData::pydicomFiles().at(1));
    }

    void cancelLeavesNoPartialSeries_data() { retrieveMatchesDisk_data(); }

    void cancelLeavesNoPartialSeries()
    {
        QFETCH(bool, move);
        QTemporaryDir cache;
        const PacsServer server
            = m_orthanc->server(move ? PacsServer::RetrieveMethod::Move : PacsServer::RetrieveMethod::Get);
        PacsRetrieveRequest request;
        request.seriesUid = m_set.ctSeriesUid;
        request.cacheRoot = cache.path();
        std::atomic<int> seen { 0 };
        const PacsRetrieveResult r = PacsRetriever(server).retrieveSeries(
            request, [&](int received, int) { seen = received; }, [&] { return seen >= 3; });
        QVERIFY(r.cancelled);
        QVERIFY(!r.ok());
        QVERIFY(r.folder.isEmpty());
        QVERIFY2(r.received >= 3 && r.received < m_set.ctInstances, qPrintable(QString::number(r.received)));
        QVERIFY2(r.error.contains(QStringLiteral("cancelled")) && r.error.contains(QString::number(r.received)),
            qPrintable(r.error));
        verifyNothingKept(cache.path(), m_set.ctSeriesUid);
        // The server is fine afterwards and the next retrieve is complete.
        const PacsRetrieveResult again = PacsRetriever(server).retrieveSeries(request);
        QVERIFY2(again.ok(), qPrintable(again.error));
    }

    void serverKilledMidTransfer_data() { retrieveMatchesDisk_data(); }

    void serverKilledMidTransfer()
    {
        QFETCH(bool, move);
        OrthancServer orthanc;
        const QString started = startCtOnly(orthanc);
        QVERIFY2(started.isEmpty(), qPrintable(started));
        QTemporaryDir cache;
        const PacsServer server
            = orthanc.server(move ? PacsServer::RetrieveMethod::Move : PacsServer::RetrieveMethod::Get);
        PacsRetrieveRequest request;
        request.seriesUid = m_set.ctSeriesUid;
        request.cacheRoot = cache.path();
        QElapsedTimer t;
        t.start();
        const PacsRetrieveResult r = PacsRetriever(server).retrieveSeries(request, [&](int received, int) {
            if (received == 3)
                orthanc.kill();
        });
        QVERIFY2(t.elapsed() < 40000, qPrintable(QString::number(t.elapsed())));
        QVERIFY(!r.ok());
        QVERIFY(!r.cancelled);
        QVERIFY2(r.received >= 3 && r.received < m_set.ctInstances, qPrintable(r.error));
        QVERIFY2(
            r.error.contains(QStringLiteral("%1 of %2").arg(r.received).arg(m_set.ctInstances)), qPrintable(r.error));
        verifyNothingKept(cache.path(), m_set.ctSeriesUid);
    }

    void wrongCalledAeTitleIsRefused()
    {
        OrthancServer::Options options;
        options.checkCalledAet = true;
        OrthancServer orthanc(options);
        const QString started = orthanc.start();
        QVERIFY2(started.isEmpty(), qPrintable(started));
        PacsServer wrong = orthanc.server();
        wrong.calledAeTitle = QStringLiteral("NOTORTHANC");
        QElapsedTimer t;
        t.start();
        const QString error = PacsClient(wrong).echo();
        QVERIFY2(t.elapsed() < 10000, qPrintable(QString::number(t.elapsed())));
        QVERIFY2(
            error.contains(QStringLiteral("refused the association")) && error.contains(QStringLiteral("NOTORTHANC")),
            qPrintable(error));
        const PacsFindResult r = PacsClient(wrong).findStudies({});
        QVERIFY(!r.ok());
        // The right title still works with the check on: the refusal was the title's.
        QCOMPARE(PacsClient(orthanc.server()).echo(), QString());
    }

    void storagePortInUseIsReported()
    {
        QTemporaryDir cache;
        PacsServer server = m_orthanc->server(PacsServer::RetrieveMethod::Move);
        server.movePort = m_orthanc->dicomPort(); // Orthanc listens there
        PacsRetrieveRequest request;
        request.seriesUid = m_set.ctSeriesUid;
        request.cacheRoot = cache.path();
        QElapsedTimer t;
        t.start();
        const PacsRetrieveResult r = PacsRetriever(server).retrieveSeries(request);
        QVERIFY2(t.elapsed() < 10000, qPrintable(QString::number(t.elapsed())));
        QVERIFY(!r.ok());
        QVERIFY2(
            r.error.contains(QStringLiteral("cannot listen on port %1").arg(server.movePort)), qPrintable(r.error));
        verifyNothingKept(cache.path(), m_set.ctSeriesUid);
    }

    void unknownMoveDestinationIsShownInWords()
    {
        QTemporaryDir cache;
        PacsServer server = m_orthanc->server(PacsServer::RetrieveMethod::Move);
        server.moveAeTitle = QStringLiteral("NOBODYKNOWS");
        PacsRetrieveRequest request;
        request.seriesUid = m_set.ctSeriesUid;
        request.cacheRoot = cache.path();
        const PacsRetrieveResult r = PacsRetriever(server).retrieveSeries(request);
        QVERIFY(!r.ok());
        // Orthanc answers 0xC000 (unable to process) rather than 0xA801; either way the status is said in words.
        QVERIFY2(r.error.contains(QStringLiteral("ended the retrieve with status 0x"))
                && r.error.contains(QStringLiteral("0 of 24")),
            qPrintable(r.error));
        verifyNothingKept(cache.path(), m_set.ctSeriesUid);
    }

    void unknownSeriesIsAnError()
    {
        QTemporaryDir cache;
        PacsRetrieveRequest request;
        request.seriesUid = QStringLiteral("1.2.3.4.5.6.7.8.9");
        request.cacheRoot = cache.path();
        const PacsRetrieveResult r = PacsRetriever(m_orthanc->server()).retrieveSeries(request);
        QVERIFY(!r.ok());
        QVERIFY2(r.error.contains(QStringLiteral("has no series")), qPrintable(r.error));
    }

    void cleanupTestCase() { m_orthanc.reset(); }
};

QTEST_GUILESS_MAIN(TestPacs)
#include "tst_pacs.moc"
