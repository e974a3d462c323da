// SPDX-License-Identifier: MIT
// DEN: the 62-byte Levoy/VolPack header in both byte orders with its map_length check, and the 6-byte
// KCT / Voreen variants told apart by file size (formats.md §1).
#include "common/iofixtures.h"
#include "core/io/denreader.h"
#include "core/io/volumeloader.h"

#include <QTemporaryDir>
#include <QtTest>

using namespace palpate;
using palpate::test::appendValue;
using palpate::test::levoyHeader;
using palpate::test::writeTestFile;

namespace {

QByteArray byteVoxels(int count)
{
    QByteArray b;
    for (int i = 0; i < count; ++i)
        b.append(char(i * 7 + 3));
    return b;
}

QByteArray sixByteHeader(int a, int b, int c)
{
    QByteArray h;
    appendValue<quint16>(h, quint16(a));
    appendValue<quint16>(h, quint16(b));
    appendValue<quint16>(h, quint16(c));
    return h;
}

} // namespace

class TestDenReader : public QObject
{
    Q_OBJECT
private:
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void levoyBothByteOrders_data()
    {
        QTest::addColumn<bool>("bigEndian");
        QTest::newRow("little-endian (magic 1)") << false;
        QTest::newRow("big-endian (magic 0x0100)") << true;
    }

    void levoyBothByteOrders()
    {
        QFETCH(bool, bigEndian);
        const QString path = writeTestFile(m_dir.path(), QStringLiteral("head%1.den").arg(int(bigEndian)),
            levoyHeader(5, 4, 3, 60, bigEndian) + byteVoxels(60));
        QString why;
        const auto h = probeDenHeader(path, &why);
        QVERIFY2(h, qPrintable(why));
        QCOMPARE(h->variant, DenVariant::Levoy);
        const LoadResult r = readDen(path);
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QCOMPARE(r.volume->dims(), glm::ivec3(5, 4, 3));
        QCOMPARE(r.volume->voxelType(), VoxelType::UInt8);
        // Voxel (i, j, k) is byte i + 5 (j + 4 k) after the 62-byte header, x fastest.
        QCOMPARE(r.volume->value(2, 1, 2), double(quint8((2 + 5 * (1 + 4 * 2)) * 7 + 3)));
        QCOMPARE(r.volume->value(0, 0, 0), 3.0);
        QVERIFY(r.volume->metadata.value(QStringLiteral("format"))
                    .contains(bigEndian ? QStringLiteral("big-endian") : QStringLiteral("little-endian")));
    }

    void levoyMapLengthMustMatch()
    {
        const QString path = writeTestFile(
            m_dir.path(), QStringLiteral("badlength.den"), levoyHeader(5, 4, 3, 61, false) + byteVoxels(60));
        const LoadResult r = readDen(path);
        QVERIFY(!r.ok());
        QVERIFY2(r.error.contains(u"map_length 61"), qPrintable(r.error));
        QVERIFY(r.message().contains(path));
    }

    void levoyTruncatedAndZeroDims()
    {
        const QString truncated
            = writeTestFile(m_dir.path(), QStringLiteral("trunc.den"), levoyHeader(5, 4, 3, 60, false).left(40));
        QVERIFY2(readDen(truncated).error.contains(u"shorter than the 62-byte header"),
            qPrintable(readDen(truncated).error));
        const QString zero
            = writeTestFile(m_dir.path(), QStringLiteral("zero.den"), levoyHeader(0, 4, 3, 0, false) + "xx");
        QVERIFY2(readDen(zero).error.contains(u"positive"), qPrintable(readDen(zero).error));
        const QString negative
            = writeTestFile(m_dir.path(), QStringLiteral("neg.den"), levoyHeader(-5, 4, 3, -60, true) + byteVoxels(10));
        QVERIFY(!readDen(negative).ok());
    }

    void bigheadHeaderOnSmallFile()
    {
        // bighead.den's header (256×256×225, map_length 14 745 600) with only 1000 voxels behind it.
        const QString path = writeTestFile(m_dir.path(), QStringLiteral("bighead.den"),
            levoyHeader(256, 256, 225, 14745600, false) + byteVoxels(1000));
        const LoadResult r = readDen(path);
        QVERIFY(!r.ok());
        QVERIFY2(r.error.contains(u"14745662") && r.error.contains(u"1062"), qPrintable(r.error));
        const LoadResult viaLoader = loadVolume(path);
        QVERIFY(!viaLoader.ok());
        QVERIFY2(viaLoader.message().contains(path) && viaLoader.error.contains(u"14745662"),
            qPrintable(viaLoader.message()));
    }

    void sixByteVariantsToldApartBySize_data()
    {
        QTest::addColumn<int>("elementBytes");
        QTest::addColumn<int>("type");
        QTest::newRow("1 byte: uint8") << 1 << int(VoxelType::UInt8);
        QTest::newRow("2 bytes: uint16") << 2 << int(VoxelType::UInt16);
        QTest::newRow("4 bytes: float32") << 4 << int(VoxelType::Float32);
        QTest::newRow("8 bytes: float64 as float32") << 8 << int(VoxelType::Float32);
    }

    void sixByteVariantsToldApartBySize()
    {
        QFETCH(int, elementBytes);
        QFETCH(int, type);
        // KCT order: dimy, dimx, dimz. dimx = 4, dimy = 3, dimz = 2.
        QByteArray data = sixByteHeader(3, 4, 2);
        for (int n = 0; n < 24; ++n) {
            switch (elementBytes) {
            case 1:
                appendValue<quint8>(data, quint8(n));
                break;
            case 2:
                appendValue<quint16>(data, quint16(n * 1000));
                break;
            case 4:
                appendValue<float>(data, float(n) * 0.5f);
                break;
            default:
                appendValue<double>(data, double(n) * 0.25);
                break;
            }
        }
        const QString path = writeTestFile(m_dir.path(), QStringLiteral("kct%1.den").arg(elementBytes), data);
        const LoadResult r = loadVolume(path);
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QCOMPARE(r.volume->dims(), glm::ivec3(4, 3, 2));
        QCOMPARE(int(r.volume->voxelType()), type);
        const double expected[] = { 0, 23.0, 23000.0, 0, 11.5, 0, 0, 0, 5.75 };
        QCOMPARE(r.volume->value(3, 2, 1), expected[elementBytes]);
        QVERIFY(r.volume->metadata.value(QStringLiteral("format")).contains(u"KCT"));
    }

    void kctWidth256LooksLikeSwappedLevoy()
    {
        // dimy = 256 is stored as bytes 00 01: the byte-swapped Levoy magic. The size decides.
        QByteArray data = sixByteHeader(256, 2, 1) + QByteArray(512, '\x05');
        const QString path = writeTestFile(m_dir.path(), QStringLiteral("wide.den"), data);
        const LoadResult r = loadVolume(path);
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QCOMPARE(r.volume->dims(), glm::ivec3(2, 256, 1));
        QCOMPARE(r.volume->value(1, 255, 0), 5.0);
    }

    void voreenBinaryDat()
    {
        QByteArray data = sixByteHeader(4, 3, 2);
        for (int n = 0; n < 24; ++n)
            appendValue<quint16>(data, quint16(n));
        const QString path = writeTestFile(m_dir.path(), QStringLiteral("vol.dat"), data);
        const LoadResult r = loadVolume(path);
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QCOMPARE(r.volume->dims(), glm::ivec3(4, 3, 2)); // Voreen order x, y, z
        QCOMPARE(r.volume->voxelType(), VoxelType::UInt16);
        QCOMPARE(r.volume->value(3, 0, 0), 3.0);
        QCOMPARE(r.volume->value(0, 1, 0), 4.0);
    }

    void wrongMagic()
    {
        const QString path
            = writeTestFile(m_dir.path(), QStringLiteral("junk.den"), QByteArray("\x07\x07junkjunkjunk", 14));
        const LoadResult r = readDen(path);
        QVERIFY(!r.ok());
        QVERIFY2(r.error.contains(u"not a DEN file") && r.error.contains(u"0x0707"), qPrintable(r.error));
        const LoadResult viaLoader = loadVolume(path);
        QVERIFY(!viaLoader.ok());
        QVERIFY(viaLoader.needsRawParameters);
        QVERIFY2(viaLoader.error.contains(u"not a DEN file"), qPrintable(viaLoader.error));
    }
};

QTEST_GUILESS_MAIN(TestDenReader)
#include "tst_denreader.moc"
