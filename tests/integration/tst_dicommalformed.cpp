// SPDX-License-Identifier: MIT
// Every file in python3-pydicom's test set, and truncated copies of real files, must give a volume or a
// clear message, never a crash.
#include "core/io/dicomreader.h"
#include "core/io/dicomscanner.h"

#include "common/ioclinicalreference.h"

#include <QDir>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QtTest>

using namespace palpate;

namespace {
QString tf(const QString &name)
{
    return test::pydicomTestFiles() + QLatin1Char('/') + name;
}
}

class TestDicomMalformed : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase()
    {
        if (!QFileInfo::exists(tf(QStringLiteral("CT_small.dcm"))))
            QSKIP("python3-pydicom's test files are not installed");
    }

    void everyPydicomFile_data()
    {
        QTest::addColumn<QString>("file");
        const QDir dir(test::pydicomTestFiles());
        for (const QString &f : dir.entryList(QDir::Files, QDir::Name))
            QTest::newRow(qPrintable(f)) << dir.filePath(f);
        for (const char *f : { "DICOMDIR", "DICOMDIR-bigEnd", "DICOMDIR-implicit", "DICOMDIR-nooffset",
                 "DICOMDIR-reordered", "DICOMDIR-nopatient", "DICOMDIR-empty.dcm", "TINY_ALPHA/DICOMDIR" })
            QTest::newRow(f) << tf(QStringLiteral("dicomdirtests/") + QLatin1String(f));
    }
    void everyPydicomFile()
    {
        QFETCH(QString, file);
        const LoadResult r = readDicom(file);
        if (r.ok()) {
            QVERIFY(r.volume->geometry().isValid());
            QVERIFY(r.error.isEmpty());
        } else {
            QVERIFY2(!r.error.isEmpty(), "a failure must say why");
            QCOMPARE(r.path, file);
            QVERIFY(!r.volume);
        }
        qInfo().noquote() << QFileInfo(file).fileName()
                          << (r.ok() ? QStringLiteral("loaded %1x%2x%3")
                                           .arg(r.volume->dims().x)
                                           .arg(r.volume->dims().y)
                                           .arg(r.volume->dims().z)
                                     : r.error);
    }

    void specificMessages_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("expected");
        QTest::newRow("JPEG2000") << QStringLiteral("JPEG2000.dcm") << QStringLiteral("JPEG 2000");
        QTest::newRow("jp2k lossless") << QStringLiteral("MR_small_jp2klossless.dcm")
                                       << QStringLiteral("not supported");
        QTest::newRow("rtplan") << QStringLiteral("rtplan.dcm") << QStringLiteral("no pixel data");
        QTest::newRow("rtstruct") << QStringLiteral("rtstruct.dcm") << QStringLiteral("no pixel data");
        QTest::newRow("SR") << QStringLiteral("test-SR.dcm") << QStringLiteral("no pixel data");
        QTest::newRow("rgb") << QStringLiteral("SC_rgb_rle.dcm") << QStringLiteral("colour");
        QTest::newRow("truncated") << QStringLiteral("MR_truncated.dcm") << QString();
        QTest::newRow("rtplan truncated") << QStringLiteral("rtplan_truncated.dcm") << QString();
        QTest::newRow("DICOMDIR no images")
            << QStringLiteral("dicomdirtests/TINY_ALPHA/DICOMDIR") << QStringLiteral("no DICOM images");
    }
    void specificMessages()
    {
        QFETCH(QString, file);
        QFETCH(QString, expected);
        const LoadResult r = readDicom(tf(file));
        QVERIFY2(!r.ok(), "must not load");
        QVERIFY2(r.error.contains(expected, Qt::CaseInsensitive), qPrintable(r.error));
    }

    void headerClaimsHugeImage()
    {
        // The header says 65535×65535×1000 pixels; the file holds 64×64. No allocation of that size may follow.
        QTemporaryDir dir;
        const test::ReferenceRun made = test::runPythonReference(
            QStringLiteral(PALPATE_SOURCE_DIR "/tests/integration/scripts/make_mr_series.py"),
            { dir.path(), QStringLiteral("liar") });
        PALPATE_REQUIRE_REFERENCE(made);
        const LoadResult r = readDicom(dir.filePath(QStringLiteral("IM0000")));
        QVERIFY(!r.ok());
        // Either refusal is right, whichever check comes first: the memory limit (the claimed size exceeds what
        // this machine can give a volume) or the file being far shorter than the pixels it claims.
        QVERIFY2(r.error.contains(QLatin1String("truncated")) || r.error.contains(QLatin1String("more than")),
            qPrintable(r.error));
    }

    void truncatedCopies_data()
    {
        QTest::addColumn<QString>("source");
        QTest::addColumn<double>("fraction");
        for (const char *f : { "CT_small.dcm", "MR_small_RLE.dcm", "MR_small_jpeg_ls_lossless.dcm", "rtdose.dcm",
                 "JPGExtended.dcm", "MR_small_bigendian.dcm" })
            for (double frac : { 0.1, 0.5, 0.9, 0.99 })
                QTest::newRow(qPrintable(QStringLiteral("%1 %2").arg(QLatin1String(f)).arg(frac)))
                    << QString::fromLatin1(f) << frac;
    }
    void truncatedCopies()
    {
        QFETCH(QString, source);
        QFETCH(double, fraction);
        QFile in(tf(source));
        QVERIFY(in.open(QIODevice::ReadOnly));
        const QByteArray bytes = in.readAll();
        QTemporaryDir dir;
        QFile out(dir.filePath(QStringLiteral("cut.dcm")));
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(bytes.left(qsizetype(bytes.size() * fraction)));
        out.close();
        const LoadResult r = readDicom(out.fileName());
        QVERIFY2(!r.ok(), "a truncated file must not load as if complete");
        QVERIFY(!r.error.isEmpty());
        // A folder holding only the damaged file scans to a message too.
        const LoadResult folder = readDicom(dir.path());
        QVERIFY(!folder.ok() && !folder.error.isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestDicomMalformed)
#include "tst_dicommalformed.moc"
