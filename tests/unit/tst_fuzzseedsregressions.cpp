// SPDX-License-Identifier: MIT
// Hostile inputs of the kind the fuzzers produce, kept as regressions: headers that claim more memory than the
// machine has or than their data can fill, and number fields whose conversion to int would be undefined. Each
// must be refused with a message that says why, before anything large is allocated.
#include "core/deform/deformationengine.h"
#include "core/deform/deformationstatefile.h"
#include "core/io/allocationlimit.h"
#include "core/io/volumeloader.h"
#include "core/io/volumewriter.h"
#include "core/session/sessionfile.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <QtEndian>

#include <zlib.h>

using namespace palpate;

namespace {

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

bool writeAll(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

bool writeGzip(const QString &path, const QByteArray &bytes)
{
    gzFile gz = gzopen(QFile::encodeName(path).constData(), "wb");
    if (!gz)
        return false;
    const bool ok = gzwrite(gz, bytes.constData(), unsigned(bytes.size())) == bytes.size();
    return gzclose(gz) == Z_OK && ok;
}

// A valid 4×4×4 uint8 NIfTI-1 file whose dim[1..3] are then overwritten.
QByteArray niftiClaiming(const QTemporaryDir &dir, int nx, int ny, int nz)
{
    VolumeGeometry g;
    g.dims = glm::ivec3(4);
    VolumePtr v = Volume::create(g, VoxelType::UInt8);
    std::memset(v->data(), 7, std::size_t(v->byteSize()));
    const QString path = dir.filePath(QStringLiteral("valid.nii"));
    if (!saveVolume(*v, path))
        return {};
    QByteArray bytes = readAll(path);
    qToLittleEndian<qint16>(qint16(nx), bytes.data() + 42);
    qToLittleEndian<qint16>(qint16(ny), bytes.data() + 44);
    qToLittleEndian<qint16>(qint16(nz), bytes.data() + 46);
    return bytes;
}

} // namespace

class TestFuzzSeedsRegressions : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void init() { qunsetenv("PALPATE_MAX_VOLUME_MB"); }
    void cleanup() { qunsetenv("PALPATE_MAX_VOLUME_MB"); }

    void volumeLargerThanTheLimitIsRefused()
    {
        QVERIFY(volumeByteLimit() > (std::int64_t(64) << 20)); // physical memory: any test machine has 64 MiB
        qputenv("PALPATE_MAX_VOLUME_MB", "1");
        QCOMPARE(volumeByteLimit(), std::int64_t(1) << 20);
        VolumeGeometry g;
        g.dims = glm::ivec3(128, 128, 64); // 1 MiB of uint8: fits exactly
        QVERIFY(Volume::create(g, VoxelType::UInt8));
        QString error;
        QVERIFY(!Volume::create(g, VoxelType::Int16, &error));
        QVERIFY2(error.contains(u"2.0 MiB") && error.contains(u"1.0 MiB") && error.contains(u"PALPATE_MAX_VOLUME_MB"),
            qPrintable(error));
    }

    void nrrdHeaderBeyondMemoryIsRefused()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("huge.nrrd"));
        QVERIFY(writeAll(path,
            "NRRD0004\ntype: float\ndimension: 3\nsizes: 60000 60000 60000\nencoding: raw\nendian: little\n\n1234"));
        const LoadResult r = loadVolume(path);
        QVERIFY(!r.ok());
        QVERIFY2(r.error.contains(u"MiB") && r.error.contains(u"NRRD array"), qPrintable(r.error));
    }

    void nrrdGzipTooSmallToExpandIsRefused()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("bomb.nrrd"));
        // 512³ bytes (128 MiB, within memory) from a few bytes of gzip: deflate cannot expand that far.
        QVERIFY(writeAll(
            path, "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 512 512 512\nencoding: gzip\n\n\x1f\x8b\x08\x00"));
        const LoadResult r = loadVolume(path);
        QVERIFY(!r.ok());
        QVERIFY2(r.error.contains(u"cannot expand"), qPrintable(r.error));
    }

    void nrrdDataFileThatIsADeviceIsRefused()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("device.nhdr"));
        QVERIFY(writeAll(
            path, "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 4 4 4\nencoding: gzip\ndata file: /dev/zero\n\n"));
        const LoadResult r = loadVolume(path);
        QVERIFY(!r.ok());
        QVERIFY2(r.error.contains(u"not a regular file"), qPrintable(r.error));
    }

    void niftiHeaderBeyondMemoryIsRefused()
    {
        QTemporaryDir dir;
        const QByteArray bytes = niftiClaiming(dir, 30000, 30000, 30000);
        QVERIFY(!bytes.isEmpty());
        const QString path = dir.filePath(QStringLiteral("huge.nii"));
        QVERIFY(writeAll(path, bytes));
        const LoadResult r = loadVolume(path);
        QVERIFY(!r.ok());
        QVERIFY2(r.error.contains(u"PALPATE_MAX_VOLUME_MB"), qPrintable(r.error));
    }

    void niftiGzipTooSmallToExpandIsRefused()
    {
        QTemporaryDir dir;
        const QByteArray bytes
            = niftiClaiming(dir, 800, 800, 300); // 183 MiB of uint8 from a file of a few hundred bytes
        QVERIFY(!bytes.isEmpty());
        const QString path = dir.filePath(QStringLiteral("bomb.nii.gz"));
        QVERIFY(writeGzip(path, bytes));
        const LoadResult r = loadVolume(path);
        QVERIFY(!r.ok());
        QVERIFY2(r.error.contains(u"cannot hold"), qPrintable(r.error));
    }

    void niftiVolumeCountThatOverflowsIsRefused()
    {
        // fuzz/regressions/fuzz_nifti/crash-240a*: a NIfTI-2 header (64-bit dims) whose 4th to 7th dimensions multiply
        // past 2^63; the count of volumes overflowed (UBSan) before the size check ran. Each product is checked now.
        const QDir regressions(QStringLiteral(PALPATE_SOURCE_DIR "/fuzz/regressions/fuzz_nifti"));
        const QStringList files = regressions.entryList({ QStringLiteral("crash-*") }, QDir::Files);
        QVERIFY(files.contains(QStringLiteral("crash-240a702237857c45e1a3c439084690d6a3add126")));
        QTemporaryDir dir;
        for (const QString &f : files) {
            const QString path = dir.filePath(f + QStringLiteral(".nii"));
            QVERIFY(QFile::copy(regressions.filePath(f), path));
            // Each loads or is refused without a sanitizer report; the overflowing header is refused in words.
            const LoadResult r = loadVolume(path);
            qInfo("%s: %s", qPrintable(f), r.ok() ? "loads" : qPrintable(r.message()));
            if (f.startsWith(QLatin1String("crash-240a"))) {
                QVERIFY(!r.ok());
                QVERIFY2(r.error.contains(u"overflows"), qPrintable(r.error));
            }
        }
    }

    void deformationStateHeaderBeyondTheGridIsRefused()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("state.nrrd"));
        QVERIFY(writeAll(path,
            "NRRD0004\ntype: float\ndimension: 4\nsizes: 3 100000 100000 100000\nencoding: raw\nendian: little\n"
            "palpate_deformation_state:=1\n\n"));
        QString error;
        QVERIFY(!DeformationStateFile::load(path, &error));
        QVERIFY2(error.contains(u"outside 4..128"), qPrintable(error));
    }

    void deformationStateNumbersOutOfIntRangeAreRefused()
    {
        // A valid state whose relax-iteration and stroke-count fields are then set beyond int's range: the casts
        // would be undefined behaviour (UBSan: float-cast-overflow).
        QTemporaryDir dir;
        VolumeGeometry g;
        g.dims = glm::ivec3(16);
        const QString path = dir.filePath(QStringLiteral("state.nrrd"));
        QString error;
        QVERIFY2(DeformationStateFile::save(path, DeformationEngine(g, 4).state(), &error), qPrintable(error));
        const QByteArray relax = "chainmail_relax_iterations:=" + QByteArray::number(ChainMailParams().relaxIterations);
        for (const QByteArray &key : { relax, QByteArray("stroke_count:=0") }) {
            QByteArray bytes = readAll(path);
            const qsizetype at = bytes.indexOf(key);
            QVERIFY(at > 0);
            const QByteArray name = key.left(key.indexOf(":=") + 2);
            bytes.replace(at, key.size(), name + "1e300");
            const QString bad = dir.filePath(QStringLiteral("bad.nrrd"));
            QVERIFY(writeAll(bad, bytes));
            QVERIFY(!DeformationStateFile::load(bad, &error));
            QVERIFY2(error.contains(u"out of range"), qPrintable(error));
        }
    }

    void deflatedDicomElementBeyondItsDataIsRefused()
    {
        // fuzz/regressions/fuzz_dicom/oom-*: a 10 KB deflated DICOM whose element claims 3 GB. DCMTK, inflating as it
        // parsed, allocated that before reading (libFuzzer's malloc limit caught it); the reader now inflates the
        // file first (within deflate's ratio) and DCMTK checks the length against the bytes there are.
        const QDir regressions(QStringLiteral(PALPATE_SOURCE_DIR "/fuzz/regressions/fuzz_dicom"));
        const QStringList files = regressions.entryList({ QStringLiteral("oom-*") }, QDir::Files);
        QVERIFY(!files.isEmpty());
        for (const QString &f : files) {
            const LoadResult r = loadVolume(regressions.filePath(f));
            QVERIFY2(!r.ok() && !r.message().isEmpty(), qPrintable(f + QStringLiteral(": ") + r.message()));
            qInfo("%s: %s", qPrintable(f), qPrintable(r.message()));
        }
    }

    void sessionThatWouldNotSaveAgainIsRefused()
    {
        // fuzz/regressions/fuzz_session/crash-*: material.ambient and background[0] of 1e300 loaded (as float
        // infinity), and File ▸ Save Session then wrote JSON that no longer loaded. Refused now, naming the field.
        const QDir regressions(QStringLiteral(PALPATE_SOURCE_DIR "/fuzz/regressions/fuzz_session"));
        const QStringList files = regressions.entryList(QDir::Files);
        QVERIFY(!files.isEmpty());
        for (const QString &f : files) {
            QString error;
            const std::optional<Session> s = SessionFile::load(regressions.filePath(f), &error);
            if (s) {
                // Anything the fuzzer kept that does load must round-trip, as the harness demands.
                const std::optional<Session> again = Session::fromJson(s->toJson(), &error);
                QVERIFY2(again && *again == *s, qPrintable(f + QStringLiteral(": ") + error));
                continue;
            }
            QVERIFY2(error.contains(f), qPrintable(error));
        }
        QString error;
        QVERIFY(!SessionFile::load(regressions.filePath(files.filter(QStringLiteral("crash-")).value(0)), &error));
        QVERIFY2(error.contains(u"out of range") || error.contains(u"renderSettings.background"), qPrintable(error));
    }
};

QTEST_GUILESS_MAIN(TestFuzzSeedsRegressions)
#include "tst_fuzzseedsregressions.moc"
