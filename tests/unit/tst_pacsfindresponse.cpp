// SPDX-License-Identifier: MIT
// C-FIND response identifiers -> rows (PacsFindResponse), on datasets built the way a server sends them, including
// the hostile ones: a UID that would name a path outside the cache, overlong and multi-valued texts, a count that
// is not a number, Latin-1 text. Each dataset is also written as a seed for fuzz/fuzz_pacsfind.cpp
// (build/fuzz-seeds/fuzz_pacsfind/, read by scripts/fuzz.sh) in its record form (fuzz/pacsfindfuzzinput.h), and the
// seed decodes back to the same row.
#include "dcmtk/config/osconfig.h" // DCMTK requires its configuration first

#include "core/pacs/pacsfindresponse.h"
#include "fuzz/pacsfindfuzzinput.h"

#include "dcmtk/dcmdata/dctk.h"

#include <QDir>
#include <QFile>
#include <QTest>

using namespace palpate;

namespace {

void writeSeed(const char *name, DcmDataset &ds)
{
    const QString dir = QStringLiteral(PALPATE_BINARY_DIR "/fuzz-seeds/fuzz_pacsfind");
    QDir().mkpath(dir);
    QFile f(dir + QLatin1Char('/') + QLatin1String(name));
    const QByteArray bytes = fuzz::encodePacsFindInput(ds);
    QVERIFY2(!bytes.isEmpty() && f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size(), name);
    DcmDataset decoded;
    fuzz::decodePacsFindInput(
        reinterpret_cast<const std::uint8_t *>(bytes.constData()), std::size_t(bytes.size()), decoded);
    DcmDataset a(ds), b(decoded);
    QCOMPARE(PacsFindResponse::study(b), PacsFindResponse::study(a));
    DcmDataset c(ds), d(decoded);
    QCOMPARE(PacsFindResponse::series(d), PacsFindResponse::series(c));
}

void studyKeys(DcmDataset &ds, const char *uid)
{
    ds.putAndInsertString(DCM_SpecificCharacterSet, "ISO_IR 192");
    ds.putAndInsertString(DCM_QueryRetrieveLevel, "STUDY");
    ds.putAndInsertString(DCM_StudyInstanceUID, uid);
    ds.putAndInsertString(DCM_PatientName, "Palpate^Phantom");
    ds.putAndInsertString(DCM_PatientID, "PALP-CT-1");
    ds.putAndInsertString(DCM_StudyDate, "20260315");
    ds.putAndInsertString(DCM_StudyTime, "101500");
    ds.putAndInsertString(DCM_StudyDescription, "Generated phantom");
    ds.putAndInsertString(DCM_AccessionNumber, "ACC-PALP-1");
    ds.putAndInsertString(DCM_ModalitiesInStudy, "CT\\MR");
}

void seriesKeys(DcmDataset &ds, const char *uid, const char *instances)
{
    ds.putAndInsertString(DCM_QueryRetrieveLevel, "SERIES");
    ds.putAndInsertString(DCM_StudyInstanceUID, "1.2.826.0.1.3680043.8.498.1");
    ds.putAndInsertString(DCM_SeriesInstanceUID, uid);
    ds.putAndInsertString(DCM_Modality, "CT");
    ds.putAndInsertString(DCM_SeriesDescription, "Generated CT ball");
    ds.putAndInsertString(DCM_SeriesNumber, "3");
    ds.putAndInsertString(DCM_NumberOfSeriesRelatedInstances, instances);
}

} // namespace

class TestPacsFindResponse : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void studyRow()
    {
        DcmDataset ds;
        studyKeys(ds, "1.2.826.0.1.3680043.8.498.1");
        writeSeed("study", ds);
        const std::optional<PacsStudy> s = PacsFindResponse::study(ds);
        QVERIFY(s);
        QCOMPARE(s->studyUid, QStringLiteral("1.2.826.0.1.3680043.8.498.1"));
        QCOMPARE(s->patientName, QStringLiteral("Palpate^Phantom"));
        QCOMPARE(s->patientId, QStringLiteral("PALP-CT-1"));
        QCOMPARE(s->studyDate, QStringLiteral("20260315"));
        QCOMPARE(s->studyDescription, QStringLiteral("Generated phantom"));
        QCOMPARE(s->accessionNumber, QStringLiteral("ACC-PALP-1"));
        QCOMPARE(s->modalitiesInStudy, QStringLiteral("CT, MR"));
    }

    void seriesRow()
    {
        DcmDataset ds;
        seriesKeys(ds, "1.2.826.0.1.3680043.8.498.2", "24");
        writeSeed("series", ds);
        const std::optional<PacsSeries> s = PacsFindResponse::series(ds);
        QVERIFY(s);
        QCOMPARE(s->seriesUid, QStringLiteral("1.2.826.0.1.3680043.8.498.2"));
        QCOMPARE(s->modality, QStringLiteral("CT"));
        QCOMPARE(s->seriesDescription, QStringLiteral("Generated CT ball"));
        QCOMPARE(s->seriesNumber, QStringLiteral("3"));
        QCOMPARE(s->instances, 24);
    }

    void instanceCountThatIsNotACountIsUnknown_data()
    {
        QTest::addColumn<QString>("count");
        QTest::newRow("text") << QStringLiteral("many");
        QTest::newRow("negative") << QStringLiteral("-5");
        QTest::newRow("huge") << QStringLiteral("99999999999");
        QTest::newRow("empty") << QString();
    }

    void instanceCountThatIsNotACountIsUnknown()
    {
        QFETCH(QString, count);
        DcmDataset ds;
        seriesKeys(ds, "1.2.3", count.toLatin1().constData());
        writeSeed(qPrintable(QStringLiteral("series-count-") + QString::fromLatin1(QTest::currentDataTag())), ds);
        const std::optional<PacsSeries> s = PacsFindResponse::series(ds);
        QVERIFY(s);
        QCOMPARE(s->instances, -1);
    }

    void badUidsAreDropped_data()
    {
        QTest::addColumn<QString>("uid");
        QTest::newRow("missing") << QString();
        QTest::newRow("path") << QStringLiteral("../../home");
        QTest::newRow("dot") << QStringLiteral(".");
        QTest::newRow("empty component") << QStringLiteral("1.2..3");
        QTest::newRow("letters") << QStringLiteral("1.2.abc");
        QTest::newRow("slash") << QStringLiteral("1.2/3");
        QTest::newRow("too long") << QStringLiteral("1.") + QString(64, u'2');
    }

    void badUidsAreDropped()
    {
        QFETCH(QString, uid);
        DcmDataset study, series;
        studyKeys(study, uid.toLatin1().constData());
        seriesKeys(series, uid.toLatin1().constData(), "2");
        writeSeed(
            qPrintable(QStringLiteral("bad-uid-") + QString::fromLatin1(QTest::currentDataTag()).replace(u' ', u'-')),
            study);
        QString why;
        QVERIFY(!PacsFindResponse::study(study, &why));
        QVERIFY(why.contains(QStringLiteral("Study Instance UID")));
        QVERIFY(!PacsFindResponse::series(series, &why));
        QVERIFY(why.contains(QStringLiteral("Series Instance UID")));
    }

    void textIsCutAndCleaned()
    {
        DcmDataset ds;
        studyKeys(ds, "1.2.3");
        const std::string longText(1000, 'x');
        ds.putAndInsertString(DCM_StudyDescription, longText.c_str());
        ds.putAndInsertString(DCM_PatientID, "A\tB\nC");
        writeSeed("long-text", ds);
        const std::optional<PacsStudy> s = PacsFindResponse::study(ds);
        QVERIFY(s);
        QCOMPARE(s->studyDescription.size(), PacsFindResponse::kMaxTextLength);
        QVERIFY(s->studyDescription.endsWith(QChar(0x2026)));
        QCOMPARE(s->patientId, QStringLiteral("A B C"));
    }

    void latin1TextIsDecoded()
    {
        DcmDataset ds;
        studyKeys(ds, "1.2.3");
        ds.putAndInsertString(DCM_SpecificCharacterSet, "ISO_IR 100");
        ds.putAndInsertString(DCM_PatientName, "M\xFCller^J\xF6rg");
        writeSeed("latin1", ds);
        const std::optional<PacsStudy> s = PacsFindResponse::study(ds);
        QVERIFY(s);
        QCOMPARE(s->patientName, QStringLiteral("Müller^Jörg"));
    }

    void validUids()
    {
        QVERIFY(PacsFindResponse::isValidUid(QStringLiteral("1.2.840.10008.5.1.4.1.1.2")));
        QVERIFY(PacsFindResponse::isValidUid(QStringLiteral("0")));
        QVERIFY(!PacsFindResponse::isValidUid(QStringLiteral("1.2.")));
        QVERIFY(!PacsFindResponse::isValidUid(QStringLiteral("١.٢"))); // Arabic-Indic digits are digits to QChar
    }
};

QTEST_GUILESS_MAIN(TestPacsFindResponse)
#include "tst_pacsfindresponse.moc"
