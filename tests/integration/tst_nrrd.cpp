// SPDX-License-Identifier: MIT
// NRRD reader (teem) on hand-written files: encodings, detached data, LPS/RAS spaces, spacings, 2D,
// and truncated or inconsistent files, which must give a message, not a crash.
#include "core/io/geometryfrommatrix.h"
#include "core/io/nrrdreader.h"

#include "common/ioclinicalreference.h"
#include "common/iofixtures.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

using namespace palpate;

namespace {

const QString kMake = QStringLiteral(PALPATE_SOURCE_DIR "/tests/integration/scripts/make_nrrd.py");

} // namespace

class TestNrrd : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    test::ReferenceRun m_made; // the files, written with numpy
    QJsonObject m_expected;

private Q_SLOTS:
    void initTestCase()
    {
        // Every test here reads the files this makes: numpy absent skips them all, the script failing fails.
        m_made = test::runPythonReference(kMake, { m_dir.path() });
        PALPATE_REQUIRE_REFERENCE(m_made);
        m_expected = m_made.json.object();
    }

    void files_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("type");
        QTest::newRow("LPS raw short") << QStringLiteral("lps_raw.nrrd") << int(VoxelType::Int16);
        QTest::newRow("RAS gzip float") << QStringLiteral("ras_gzip.nrrd") << int(VoxelType::Float32);
        QTest::newRow("detached big-endian spacings") << QStringLiteral("detached.nhdr") << int(VoxelType::UInt16);
        QTest::newRow("2D") << QStringLiteral("image2d.nrrd") << int(VoxelType::UInt8);
    }
    void files()
    {
        QFETCH(QString, file);
        QFETCH(int, type);
        const QString path = m_dir.filePath(file);
        QVERIFY(looksLikeNrrd(path));
        const LoadResult r = readNrrd(path);
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QCOMPARE(int(r.volume->voxelType()), type);
        const QJsonObject e = m_expected[file].toObject();
        const glm::dmat4 lps = lpsAffine(r.volume->geometry());
        const QJsonArray aff = e[QLatin1String("affine")].toArray();
        for (int row = 0; row < 3; ++row)
            for (int c = 0; c < 4; ++c) {
                if (file == u"image2d.nrrd" && c == 2)
                    continue; // the normal of a 2D image is the reader's choice
                QVERIFY2(std::abs(lps[c][row] - aff[row].toArray()[c].toDouble()) < 1e-6,
                    qPrintable(QStringLiteral("affine[%1][%2] = %3").arg(row).arg(c).arg(lps[c][row])));
            }
        const QJsonArray values = e[QLatin1String("values")].toArray();
        QCOMPARE(values.size(), qsizetype(r.volume->voxelCount()));
        for (int i = 0; i < values.size(); ++i)
            QCOMPARE(float(r.volume->value(i)), float(values[i].toDouble()));
        if (file == u"lps_raw.nrrd")
            QCOMPARE(r.volume->metadata.value(QStringLiteral("modality")), QStringLiteral("CT"));
    }

    void malformed_data()
    {
        QTest::addColumn<QString>("what");
        for (const char *w : { "raw cut", "raw header only", "gzip cut", "detached data missing", "detached data short",
                 "sizes mismatch dimension", "huge sizes", "unknown type", "no blank line", "vector axis", "5D",
                 "garbage after magic", "bad space directions" })
            QTest::newRow(w) << QString::fromLatin1(w);
    }
    void malformed()
    {
        QFETCH(QString, what);
        QTemporaryDir dir;
        QString path = dir.filePath(QStringLiteral("bad.nrrd"));
        QByteArray raw = test::readFileBytes(m_dir.filePath(QStringLiteral("lps_raw.nrrd")));
        const QByteArray gz = test::readFileBytes(m_dir.filePath(QStringLiteral("ras_gzip.nrrd")));
        const qsizetype headerEnd = raw.indexOf("\n\n") + 2;
        QByteArray bytes;
        auto header = [&](const char *lines) { return QByteArray("NRRD0004\n") + lines + "\n\n"; };
        if (what == u"raw cut")
            bytes = raw.left(raw.size() - 5);
        else if (what == u"raw header only")
            bytes = raw.left(headerEnd);
        else if (what == u"gzip cut")
            bytes = gz.left(gz.size() - 20);
        else if (what == u"detached data missing") {
            bytes = header(
                "type: short\ndimension: 3\nsizes: 4 4 4\nendian: little\nencoding: raw\ndata file: nothere.raw");
            path = dir.filePath(QStringLiteral("bad.nhdr"));
        } else if (what == u"detached data short") {
            bytes = header(
                "type: short\ndimension: 3\nsizes: 4 4 4\nendian: little\nencoding: raw\ndata file: short.raw");
            QVERIFY(test::writeFileBytes(dir.filePath(QStringLiteral("short.raw")), QByteArray(100, 'x')));
            path = dir.filePath(QStringLiteral("bad.nhdr"));
        } else if (what == u"sizes mismatch dimension")
            bytes = header("type: uchar\ndimension: 3\nsizes: 4 4\nencoding: raw") + QByteArray(16, 'a');
        else if (what == u"huge sizes")
            bytes = header("type: float\ndimension: 3\nsizes: 100000 100000 100000\nendian: little\nencoding: raw")
                + QByteArray(64, 'a');
        else if (what == u"unknown type")
            bytes = header("type: quaternion\ndimension: 3\nsizes: 2 2 2\nencoding: raw") + QByteArray(8, 'a');
        else if (what == u"no blank line")
            bytes = QByteArray("NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n");
        else if (what == u"vector axis")
            bytes = header("type: uchar\ndimension: 4\nsizes: 3 2 2 2\nencoding: raw") + QByteArray(24, 'a');
        else if (what == u"5D")
            bytes = header("type: uchar\ndimension: 5\nsizes: 1 2 2 2 2\nencoding: raw") + QByteArray(16, 'a');
        else if (what == u"garbage after magic")
            bytes = QByteArray("NRRD0004\n\x01\x02\x03 nonsense ::: \n\n") + QByteArray(10, 'a');
        else if (what == u"bad space directions")
            bytes = header("type: uchar\ndimension: 3\nspace: LPS\nsizes: 2 2 2\nspace directions: (1,0,0) (0,0,0) "
                           "(0,0,1)\nencoding: raw")
                + QByteArray(8, 'a');
        QVERIFY(test::writeFileBytes(path, bytes));
        const LoadResult r = readNrrd(path);
        QVERIFY2(!r.ok(), "a damaged file must not load");
        QVERIFY(!r.error.isEmpty());
        qInfo().noquote() << what << "->" << r.error;
    }
};

QTEST_GUILESS_MAIN(TestNrrd)
#include "tst_nrrd.moc"
