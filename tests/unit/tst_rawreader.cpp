// SPDX-License-Identifier: MIT
// RAW reading (byte order, header skip, spacing, float64, exact size check, progress/cancel), Open SciVis
// names, and the RAW writer round trip through both header kinds.
#include "common/iofixtures.h"
#include "core/io/rawparametertext.h"
#include "core/io/rawreader.h"
#include "core/io/rawwriter.h"
#include "core/io/scivisname.h"
#include "core/io/volumeloader.h"

#include <QTemporaryDir>
#include <QtTest>

using namespace palpate;
using palpate::test::appendValue;
using palpate::test::writeTestFile;

namespace {

// 3×2×2 int16 voxels with value 100·i + 10·j + k − 50, so sign, byte order and axis order all show.
QByteArray int16Block(bool bigEndian)
{
    QByteArray b;
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 3; ++i)
                appendValue<qint16>(b, qint16(100 * i + 10 * j + k - 50), bigEndian);
    return b;
}

RawLayout int16Layout()
{
    RawLayout l;
    l.dims = glm::ivec3(3, 2, 2);
    l.type = VoxelType::Int16;
    return l;
}

void checkInt16Block(const Volume &v)
{
    QCOMPARE(v.dims(), glm::ivec3(3, 2, 2));
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 3; ++i)
                QCOMPARE(v.value(i, j, k), double(100 * i + 10 * j + k - 50));
}

} // namespace

class TestRawReader : public QObject
{
    Q_OBJECT
private:
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void littleEndian()
    {
        const QString path = writeTestFile(m_dir.path(), QStringLiteral("le.raw"), int16Block(false));
        const LoadResult r = readRawVolume(path, int16Layout());
        QVERIFY2(r.ok(), qPrintable(r.message()));
        checkInt16Block(*r.volume);
        QCOMPARE(r.volume->metadata.value(QStringLiteral("byteOrder")), QStringLiteral("little-endian"));
    }

    void bigEndianIsSwappedInPlace()
    {
        const QString path = writeTestFile(m_dir.path(), QStringLiteral("be.raw"), int16Block(true));
        RawLayout l = int16Layout();
        l.bigEndian = true;
        const LoadResult r = readRawVolume(path, l);
        QVERIFY2(r.ok(), qPrintable(r.message()));
        checkInt16Block(*r.volume);
        // The same bytes read as little-endian give different numbers: the swap really happens.
        const LoadResult wrong = readRawVolume(path, int16Layout());
        QVERIFY(wrong.ok());
        QVERIFY(wrong.volume->value(1, 0, 0) != 50.0);
    }

    void headerSkipAndSpacing()
    {
        const QString path
            = writeTestFile(m_dir.path(), QStringLiteral("skip.raw"), QByteArray(17, 'h') + int16Block(false));
        RawLayout l = int16Layout();
        l.headerSkip = 17;
        l.spacing = glm::dvec3(0.5, 0.75, 2.5);
        const LoadResult r = readRawVolume(path, l);
        QVERIFY2(r.ok(), qPrintable(r.message()));
        checkInt16Block(*r.volume);
        QCOMPARE(r.volume->geometry().spacing, glm::dvec3(0.5, 0.75, 2.5));
        // NRRD's "byte skip: -1": the data is the tail of the file.
        l.headerSkip = -1;
        const LoadResult tail = readRawVolume(path, l);
        QVERIFY2(tail.ok(), qPrintable(tail.message()));
        checkInt16Block(*tail.volume);
    }

    void float64IsNarrowed()
    {
        QByteArray b;
        for (int i = 0; i < 8; ++i)
            appendValue<double>(b, 0.5 * i - 1.0, true);
        const QString path = writeTestFile(m_dir.path(), QStringLiteral("f64.raw"), b);
        RawLayout l;
        l.dims = glm::ivec3(2, 2, 2);
        l.type = VoxelType::Float32;
        l.float64Source = true;
        l.bigEndian = true;
        const LoadResult r = readRawVolume(path, l);
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QCOMPARE(r.volume->value(std::int64_t(7)), 2.5);
        QCOMPARE(r.volume->value(std::int64_t(0)), -1.0);
        QVERIFY(!r.warnings.isEmpty());
    }

    void sizeMismatchNamesBothSizes()
    {
        const QString path = writeTestFile(m_dir.path(), QStringLiteral("short.raw"), int16Block(false).left(20));
        const LoadResult r = readRawVolume(path, int16Layout());
        QVERIFY(!r.ok());
        QVERIFY2(r.message().contains(path), qPrintable(r.message()));
        QVERIFY2(r.error.contains(u"expected 24 bytes") && r.error.contains(u"actual 20 bytes"), qPrintable(r.error));
        const QString longer = writeTestFile(m_dir.path(), QStringLiteral("long.raw"), int16Block(false) + "x");
        const LoadResult r2 = readRawVolume(longer, int16Layout());
        QVERIFY2(r2.error.contains(u"actual 25 bytes"), qPrintable(r2.error));
    }

    void refusesNonsenseLayouts()
    {
        const QString path = writeTestFile(m_dir.path(), QStringLiteral("any.raw"), int16Block(false));
        RawLayout l = int16Layout();
        l.headerSkip = 1000;
        QVERIFY2(readRawVolume(path, l).error.contains(u"larger than the file"), "header larger than file");
        l = int16Layout();
        l.dims = glm::ivec3(0, 2, 2);
        QVERIFY2(readRawVolume(path, l).error.contains(u"positive"), "zero dims");
        l.dims = glm::ivec3(2147483647, 2147483647, 2147483647);
        QVERIFY2(readRawVolume(path, l).error.contains(u"overflow"), "overflowing dims");
        l = int16Layout();
        l.spacing.x = -1.0;
        QVERIFY(!readRawVolume(path, l).ok());
        const LoadResult missing = readRawVolume(m_dir.filePath(QStringLiteral("nope.raw")), int16Layout());
        QVERIFY(missing.error.contains(u"does not exist"));
    }

    void progressAndCancel()
    {
        const QString path = writeTestFile(m_dir.path(), QStringLiteral("p.raw"), int16Block(false));
        LoadOptions options;
        double last = -1.0;
        options.progress = [&](double p) {
            last = p;
            return true;
        };
        QVERIFY(readRawVolume(path, int16Layout(), options).ok());
        QCOMPARE(last, 1.0);
        options.progress = [](double) { return false; };
        const LoadResult cancelled = readRawVolume(path, int16Layout(), options);
        QVERIFY(cancelled.cancelled);
        QVERIFY(!cancelled.ok());
    }

    void sciVisNames()
    {
        const auto n = parseSciVisName(QStringLiteral("/data/boston_teapot_256x256x178_uint8.raw"));
        QVERIFY(n);
        QCOMPARE(n->name, QStringLiteral("boston_teapot"));
        QCOMPARE(n->dims, glm::ivec3(256, 256, 178));
        QCOMPARE(n->type, VoxelType::UInt8);
        const auto f = parseSciVisName(QStringLiteral("x_2x3x4_float64.raw"));
        QVERIFY(f && f->float64 && f->type == VoxelType::Float32);
        QCOMPARE(parseSciVisName(QStringLiteral("stag_beetle_832x832x494_UINT16.RAW"))->type, VoxelType::UInt16);
        QVERIFY(!parseSciVisName(QStringLiteral("skull.raw")));
        QVERIFY(!parseSciVisName(QStringLiteral("a_0x4x4_uint8.raw")));
        QVERIFY(!parseSciVisName(QStringLiteral("a_99999999999x4x4_uint8.raw")));
        QVERIFY(!parseSciVisName(QStringLiteral("a_4x4x4_complex.raw")));
        QVERIFY(!parseSciVisName(QStringLiteral("a_4x4x4_uint8.raw.gz")));
    }

    void parameterText()
    {
        QCOMPARE(*parseRawDims(QStringLiteral("256x256x225")), glm::ivec3(256, 256, 225));
        QCOMPARE(*parseRawDims(QStringLiteral("4, 5, 6")), glm::ivec3(4, 5, 6));
        QVERIFY(!parseRawDims(QStringLiteral("4x5")));
        QVERIFY(!parseRawDims(QStringLiteral("4x0x5")));
        QVERIFY(!parseRawDims(QStringLiteral("4x5x99999999999")));
        QCOMPARE(*parseRawSpacing(QStringLiteral("0.5")), glm::dvec3(0.5));
        QCOMPARE(*parseRawSpacing(QStringLiteral("0.7,0.7,1.25")), glm::dvec3(0.7, 0.7, 1.25));
        QVERIFY(!parseRawSpacing(QStringLiteral("0,1,1")));
        QCOMPARE(*parseRawBigEndian(QStringLiteral("big")), true);
        QCOMPARE(*parseRawBigEndian(QStringLiteral("LE")), false);
        QVERIFY(!parseRawBigEndian(QStringLiteral("middle")));
        QVERIFY(!parseRawSkip(QStringLiteral("-4")));
        RawParameters p;
        QString error;
        QVERIFY(setRawParameter(p, QStringLiteral("dims"), QStringLiteral("3x2x2"), &error));
        QVERIFY(setRawParameter(p, QStringLiteral("type"), QStringLiteral("int16"), &error));
        QVERIFY(p.complete());
        QVERIFY(!setRawParameter(p, QStringLiteral("type"), QStringLiteral("complex"), &error));
        QVERIFY2(error.contains(u"--raw-type") && error.contains(u"complex"), qPrintable(error));
        QVERIFY(!setRawParameter(p, QStringLiteral("colour"), QStringLiteral("red"), &error));
    }

    void sciVisFloat64ThroughLoader()
    {
        QByteArray b;
        for (int i = 0; i < 8; ++i)
            appendValue<double>(b, i * 1.5);
        const QString path = writeTestFile(m_dir.path(), QStringLiteral("d_2x2x2_float64.raw"), b);
        const LoadResult r = loadVolume(path);
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QCOMPARE(r.volume->voxelType(), VoxelType::Float32);
        QCOMPARE(r.volume->value(1, 1, 1), 10.5);
    }

    void writerRoundTrip_data()
    {
        QTest::addColumn<int>("kind");
        QTest::newRow("nhdr") << int(RawHeaderKind::Nhdr);
        QTest::newRow("dat") << int(RawHeaderKind::VoreenDat);
    }

    void writerRoundTrip()
    {
        QFETCH(int, kind);
        const auto headerKind = RawHeaderKind(kind);
        VolumeGeometry g;
        g.dims = glm::ivec3(5, 4, 3);
        g.spacing = glm::dvec3(0.5, 0.7, 1.5);
        g.origin = glm::dvec3(-10, 20, 30.5);
        VolumePtr v = Volume::create(g, VoxelType::Float32);
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 4; ++j)
                for (int i = 0; i < 5; ++i)
                    v->setValue(i, j, k, 0.25 * i - j + 3.0 * k);
        v->metadata.insert(QStringLiteral("modality"), QStringLiteral("MR"));
        const QString raw = m_dir.filePath(QStringLiteral("round%1.raw").arg(kind));
        const WriteResult w = writeRawVolume(*v, raw, headerKind);
        QVERIFY2(w.ok(), qPrintable(w.message()));
        QVERIFY(QFileInfo::exists(w.headerPath));
        QCOMPARE(QFileInfo(raw).size(), v->byteSize());

        for (const QString &open : { w.headerPath, raw }) { // the header, and the raw file found through it
            const LoadResult r = loadVolume(open);
            QVERIFY2(r.ok(), qPrintable(r.message()));
            QCOMPARE(r.volume->dims(), g.dims);
            QCOMPARE(r.volume->voxelType(), VoxelType::Float32);
            QCOMPARE(r.volume->geometry().spacing, g.spacing);
            QCOMPARE(r.volume->metadata.value(QStringLiteral("modality")), QStringLiteral("MR"));
            if (headerKind == RawHeaderKind::Nhdr)
                QCOMPARE(r.volume->geometry().origin, g.origin); // .dat has no origin
            QCOMPARE(std::memcmp(r.volume->data(), v->data(), std::size_t(v->byteSize())), 0);
        }
    }

    void writerReportsUnwritablePath()
    {
        VolumeGeometry g;
        g.dims = glm::ivec3(2);
        VolumePtr v = Volume::create(g, VoxelType::UInt8);
        const WriteResult w = writeRawVolume(*v, QStringLiteral("/nonexistent-dir/x.raw"), RawHeaderKind::Nhdr);
        QVERIFY(!w.ok());
        QVERIFY(w.message().contains(u"/nonexistent-dir/x.raw"));
    }
};

QTEST_GUILESS_MAIN(TestRawReader)
#include "tst_rawreader.moc"
