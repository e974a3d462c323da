// SPDX-License-Identifier: MIT
// loadVolume: dispatch to each reader, and every malformed variant answered with a message naming the file.
#include "common/iofixtures.h"
#include "core/io/volumeloader.h"

#include <QDir>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QtTest>

using namespace palpate;
using palpate::test::appendValue;
using palpate::test::levoyHeader;
using palpate::test::writeTestFile;

namespace {

QByteArray ramp(int n)
{
    QByteArray b;
    for (int i = 0; i < n; ++i)
        b.append(char(i));
    return b;
}

} // namespace

class TestVolumeLoader : public QObject
{
    Q_OBJECT
private:
    QTemporaryDir m_dir;

    QString file(const char *name, const QByteArray &bytes)
    {
        return writeTestFile(m_dir.path(), QString::fromLatin1(name), bytes);
    }

    // Loads and checks the failure: a message, the file named, no volume.
    LoadResult expectFailure(const QString &path, const LoadOptions &options = {})
    {
        const LoadResult r = loadVolume(path, options);
        [&] {
            QVERIFY2(!r.ok() && !r.volume, qPrintable(path));
            QVERIFY2(!r.error.isEmpty(), qPrintable(path));
            QVERIFY2(r.message().contains(path), qPrintable(r.message()));
        }();
        return r;
    }

private Q_SLOTS:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void dispatchesSciVisName()
    {
        const QString path = file("fuel_4x3x2_uint8.raw", ramp(24));
        const LoadResult r = loadVolume(path);
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QCOMPARE(r.volume->dims(), glm::ivec3(4, 3, 2));
        QCOMPARE(r.volume->value(3, 2, 1), 23.0);
        QCOMPARE(r.volume->metadata.value(QStringLiteral("description")), QStringLiteral("fuel"));
        QCOMPARE(r.path, path);
    }

    void dispatchesLevoyWhateverTheExtension()
    {
        const QString path = file("head.raw", levoyHeader(4, 3, 2, 24, true) + ramp(24));
        const LoadResult r = loadVolume(path);
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QVERIFY(r.volume->metadata.value(QStringLiteral("format")).contains(u"Levoy"));
    }

    void dispatchesVoreenText()
    {
        QByteArray voxels;
        for (int i = 0; i < 24; ++i)
            appendValue<qint16>(voxels, qint16(i - 12), true);
        file("data.bin", voxels);
        const QString dat = file("text.dat",
            "ObjectFileName: data.bin\nResolution: 4 3 2\nSliceThickness: 0.5 0.5 2\n"
            "Format: SHORT\nByteOrder: big-endian\nModality: CT\n");
        const LoadResult r = loadVolume(dat);
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QCOMPARE(r.volume->voxelType(), VoxelType::Int16);
        QCOMPARE(r.volume->value(0, 0, 0), -12.0);
        QCOMPARE(r.volume->value(3, 2, 1), 11.0);
        QCOMPARE(r.volume->geometry().spacing.z, 2.0);
        QCOMPARE(r.volume->metadata.value(QStringLiteral("modality")), QStringLiteral("CT"));
    }

    void dispatchesDetachedNhdr()
    {
        file("vox.bin", QByteArray(5, 'x') + ramp(24));
        const QString nhdr = file("vol.nhdr",
            "NRRD0004\ntype: unsigned char\ndimension: 3\nsizes: 4 3 2\n"
            "space: right-anterior-superior\nspace directions: (2,0,0) (0,2,0) (0,0,3)\n"
            "space origin: (10,20,30)\nencoding: raw\nbyte skip: 5\ndata file: vox.bin\n");
        const LoadResult r = loadVolume(nhdr);
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QCOMPARE(r.volume->geometry().spacing, glm::dvec3(2, 2, 3));
        QCOMPARE(r.volume->geometry().origin, glm::dvec3(-10, -20, 30)); // RAS → LPS
        QCOMPARE(r.volume->geometry().direction[0], glm::dvec3(-1, 0, 0));
        QCOMPARE(r.volume->value(1, 0, 0), 1.0);
    }

    void explicitRawParametersWin()
    {
        QByteArray voxels;
        for (int i = 0; i < 6; ++i)
            appendValue<quint16>(voxels, quint16(i * 300), true);
        const QString path = file("plain.bin", QByteArray(3, '\0') + voxels);
        LoadOptions options;
        options.raw.dims = glm::ivec3(3, 2, 1);
        options.raw.type = VoxelType::UInt16;
        options.raw.bigEndian = true;
        options.raw.headerSkip = 3;
        options.raw.spacing = glm::dvec3(0.25, 0.5, 4);
        const LoadResult r = loadVolume(path, options);
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QCOMPARE(r.volume->value(2, 1, 0), 1500.0);
        QCOMPARE(r.volume->geometry().spacing, glm::dvec3(0.25, 0.5, 4));
        // The same parameters over a SciVis name override the name.
        const QString named = file("thing_9x9x9_uint8.raw", QByteArray(3, '\0') + voxels);
        QVERIFY(loadVolume(named, options).ok());
    }

    void headerlessAsksForParameters()
    {
        const QString path = file("mystery.raw", ramp(100));
        const LoadResult r = expectFailure(path);
        QVERIFY(r.needsRawParameters);
        QVERIFY2(r.error.contains(u"100 bytes"), qPrintable(r.error));
        // Only a type: still incomplete.
        LoadOptions options;
        options.raw.type = VoxelType::UInt8;
        QVERIFY(expectFailure(path, options).needsRawParameters);
    }

    void malformed()
    {
        LoadOptions huge;
        huge.raw.dims = glm::ivec3(2147483647);
        huge.raw.type = VoxelType::Float32;
        LoadOptions zero;
        zero.raw.dims = glm::ivec3(4, 0, 4);
        zero.raw.type = VoxelType::UInt8;
        LoadOptions skip;
        skip.raw.dims = glm::ivec3(2, 2, 2);
        skip.raw.type = VoxelType::UInt8;
        skip.raw.headerSkip = 4096;

        struct Case
        {
            const char *what;
            QString path;
            LoadOptions options;
            const char *reason;
        };
        const Case cases[] = {
            { "truncated SciVis raw", file("trunc_4x4x4_uint8.raw", ramp(63)), {}, "actual 63 bytes" },
            { "oversized SciVis raw", file("big_4x4x4_uint8.raw", ramp(65)), {}, "expected 64 bytes" },
            { "truncated Levoy", file("trunc.den", levoyHeader(4, 4, 4, 64, false) + ramp(10)), {},
                "expects 126 bytes" },
            { "wrong magic", file("magic.den", QByteArray("\x09\x09", 2) + ramp(80)), {}, "not a DEN file" },
            { "Levoy zero dims", file("zerodims.den", levoyHeader(4, 0, 4, 0, false) + ramp(8)), {}, "positive" },
            { "Levoy map_length", file("maplen.den", levoyHeader(2, 2, 2, 9, false) + ramp(8)), {}, "map_length 9" },
            { "overflowing dims", file("ovf.bin", ramp(8)), huge, "overflow" },
            { "zero dims", file("zero.bin", ramp(8)), zero, "positive" },
            { "size mismatch", file("mismatch.bin", ramp(9)), skip, "larger than the file" },
            { "empty file", file("empty.den", QByteArray()), {}, "empty" },
            { "directory", m_dir.path(), {}, "no DICOM images found" },
            { "missing file", m_dir.filePath(QStringLiteral("missing.raw")), {}, "does not exist" },
            { "device", QStringLiteral("/dev/null"), {}, "not a regular file" },
            { "dat without data file",
                file("nodata.dat", "ObjectFileName: gone.raw\nResolution: 2 2 2\nFormat: UCHAR\n"), {},
                "does not exist" },
            { "dat with bad resolution",
                file("badres.dat", "ObjectFileName: x.raw\nResolution: 2 two 2\nFormat: UCHAR\n"), {}, "Resolution" },
            { "dat with unknown format",
                file("badfmt.dat", "ObjectFileName: x.raw\nResolution: 2 2 2\nFormat: COMPLEX\n"), {}, "Format" },
            { "nhdr gzip",
                file("gz.nhdr",
                    "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: gzip\ndata file: x.raw.gz\n"),
                {}, "x.raw.gz" },
            { "nhdr overflowing sizes",
                file("ovf.nhdr",
                    "NRRD0004\ntype: float\ndimension: 3\nsizes: 2000000000 2000000000 2000000000\nendian: "
                    "little\nencoding: raw\ndata file: ovf.bin\n"),
                {}, "too large" },
            { "nhdr zero size",
                file("zero.nhdr",
                    "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 0 2\nencoding: raw\ndata file: ovf.bin\n"),
                {}, "size is zero" },
        };
        for (const Case &c : cases) {
            const LoadResult r = expectFailure(c.path, c.options);
            QVERIFY2(r.error.contains(QString::fromUtf8(c.reason)),
                qPrintable(QStringLiteral("%1: %2").arg(QString::fromLatin1(c.what), r.message())));
        }
    }

    void randomBytesNeverCrash()
    {
        // Not a fuzzer (issue 9 brings one), but every suffix and many sizes through every probe.
        QRandomGenerator rng(20261212);
        const char *suffixes[] = { "den", "dat", "raw", "nhdr", "bin" };
        for (int n = 0; n < 150; ++n) {
            QByteArray bytes(int(rng.bounded(1, 300)), Qt::Uninitialized);
            for (char &b : bytes)
                b = char(rng.bounded(256));
            if (n % 5 == 0)
                bytes.replace(0, 2, QByteArray("\x01\x00", 2)); // Levoy magic on random rest
            if (n % 7 == 0)
                bytes.prepend("NRRD0004\n");
            const QString path = writeTestFile(
                m_dir.path(), QStringLiteral("random%1.%2").arg(n).arg(QLatin1String(suffixes[n % 5])), bytes);
            const LoadResult r = loadVolume(path);
            QVERIFY2(r.ok() || r.message().contains(path), qPrintable(r.message()));
        }
    }
};

QTEST_GUILESS_MAIN(TestVolumeLoader)
#include "tst_volumeloader.moc"
