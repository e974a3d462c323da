// SPDX-License-Identifier: MIT
// NIfTI reader against mricron-data's ch2.nii.gz and nibabel-written files, with nibabel as the reference.
#include "core/io/geometryfrommatrix.h"
#include "core/io/niftireader.h"

#include "common/ioclinicalreference.h"
#include "common/iofixtures.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

using namespace palpate;

namespace {

const QString kRef = QStringLiteral(PALPATE_SOURCE_DIR "/tests/integration/scripts/nibabel_reference.py");
const QString kMake = QStringLiteral(PALPATE_SOURCE_DIR "/tests/integration/scripts/make_nifti.py");

void compareAffine(const VolumeGeometry &g, const QJsonArray &affine, double tol)
{
    const glm::dmat4 ras = rasAffine(g);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            const double want = affine[r].toArray()[c].toDouble();
            if (std::abs(ras[c][r] - want) > tol)
                QFAIL(qPrintable(
                    QStringLiteral("affine[%1][%2] = %3, nibabel says %4").arg(r).arg(c).arg(ras[c][r]).arg(want)));
        }
}

} // namespace

class TestNifti : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    test::ReferenceRun m_made; // the files make_nifti.py writes with nibabel

private Q_SLOTS:
    void initTestCase()
    {
        m_made = test::runPythonReference(kMake, { m_dir.path() }); // colin27 needs none of it: each test checks
    }

    void colin27()
    {
        const QString path = test::mricronTemplates() + QStringLiteral("/ch2.nii.gz");
        if (!QFileInfo::exists(path))
            QSKIP("mricron-data's ch2.nii.gz is not installed");
        const LoadResult r = readNifti(path);
        QVERIFY2(r.ok(), qPrintable(r.message()));
        const QStringList voxels { QStringLiteral("90,108,90"), QStringLiteral("0,0,0"), QStringLiteral("60,150,100"),
            QStringLiteral("120,80,40"), QStringLiteral("180,216,180"), QStringLiteral("91,60,130") };
        const test::ReferenceRun nibabel = test::runPythonReference(kRef, QStringList { path } + voxels);
        PALPATE_REQUIRE_REFERENCE(nibabel);
        const QJsonObject ref = nibabel.json.object();
        const QJsonArray shape = ref[QLatin1String("shape")].toArray();
        QCOMPARE(r.volume->dims(), glm::ivec3(shape[0].toInt(), shape[1].toInt(), shape[2].toInt()));
        compareAffine(r.volume->geometry(), ref[QLatin1String("affine")].toArray(), 1e-4);
        for (int i = 0; i < voxels.size(); ++i) {
            const QStringList ijk = voxels[i].split(QLatin1Char(','));
            QCOMPARE(r.volume->value(ijk[0].toInt(), ijk[1].toInt(), ijk[2].toInt()),
                ref[QLatin1String("values")].toArray()[i].toDouble());
        }
        QVERIFY(r.volume->maxValue() > 0);
    }

    void nibabelFiles_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("type");
        QTest::addColumn<bool>("warns");
        QTest::newRow("scl_slope int16") << QStringLiteral("scaled.nii") << int(VoxelType::Float32) << false;
        QTest::newRow("qform only gz") << QStringLiteral("qform_only.nii.gz") << int(VoxelType::Float32) << false;
        QTest::newRow("hdr/img pair") << QStringLiteral("pair.hdr") << int(VoxelType::UInt8) << false;
        QTest::newRow("NIfTI-2") << QStringLiteral("nifti2.nii") << int(VoxelType::Int32) << false;
        QTest::newRow("4D") << QStringLiteral("four_d.nii") << int(VoxelType::UInt16) << true;
    }
    void nibabelFiles()
    {
        PALPATE_REQUIRE_REFERENCE(m_made);
        QFETCH(QString, file);
        QFETCH(int, type);
        QFETCH(bool, warns);
        const QString path = m_dir.filePath(file);
        const LoadResult r = readNifti(path);
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QCOMPARE(int(r.volume->voxelType()), type);
        QCOMPARE(!r.warnings.isEmpty(), warns);
        const test::ReferenceRun nibabel = test::runPythonReference(kRef, { path });
        PALPATE_REQUIRE_REFERENCE(nibabel);
        const QJsonObject ref = nibabel.json.object();
        compareAffine(r.volume->geometry(), ref[QLatin1String("affine")].toArray(), 1e-5);
        const QJsonArray values = ref[QLatin1String("values")].toArray();
        QCOMPARE(values.size(), qsizetype(r.volume->voxelCount()));
        for (int i = 0; i < values.size(); ++i)
            QVERIFY(std::abs(r.volume->value(i) - values[i].toDouble())
                < 1e-5 * std::max(1.0, std::abs(values[i].toDouble())));
    }

    void malformed_data()
    {
        QTest::addColumn<QString>("what");
        for (const char *w : { "header only", "half data", "one byte short", "gzip cut", "dim0 zero", "negative dim",
                 "huge dims", "complex type", "bad sizeof_hdr", "empty", "img missing" })
            QTest::newRow(w) << QString::fromLatin1(w);
    }
    void malformed()
    {
        PALPATE_REQUIRE_REFERENCE(m_made);
        QFETCH(QString, what);
        QByteArray nii = test::readFileBytes(m_dir.filePath(QStringLiteral("nifti2.nii")));
        QByteArray n1 = test::readFileBytes(m_dir.filePath(QStringLiteral("scaled.nii")));
        QVERIFY(n1.size() > 352);
        QTemporaryDir dir;
        QString path = dir.filePath(QStringLiteral("bad.nii"));
        auto setI16 = [&](int off, qint16 v) { std::memcpy(n1.data() + off, &v, 2); };
        if (what == u"header only")
            n1 = n1.left(352);
        else if (what == u"half data")
            n1 = n1.left(352 + (n1.size() - 352) / 2);
        else if (what == u"one byte short")
            n1.chop(1);
        else if (what == u"gzip cut") {
            n1 = test::readFileBytes(m_dir.filePath(QStringLiteral("qform_only.nii.gz")));
            n1 = n1.left(n1.size() / 2);
            path = dir.filePath(QStringLiteral("bad.nii.gz"));
        } else if (what == u"dim0 zero")
            setI16(40, 0);
        else if (what == u"negative dim")
            setI16(42, -5);
        else if (what == u"huge dims") {
            setI16(42, 32000);
            setI16(44, 32000);
            setI16(46, 32000);
        } else if (what == u"complex type")
            setI16(70, 32);
        else if (what == u"bad sizeof_hdr")
            n1[0] = 17;
        else if (what == u"empty")
            n1.clear();
        else if (what == u"img missing") {
            QVERIFY(test::writeFileBytes(dir.filePath(QStringLiteral("lonely.hdr")),
                test::readFileBytes(m_dir.filePath(QStringLiteral("pair.hdr")))));
            path = dir.filePath(QStringLiteral("lonely.hdr"));
        }
        Q_UNUSED(nii);
        if (what != u"img missing")
            QVERIFY(test::writeFileBytes(path, n1));
        const LoadResult r = readNifti(path);
        QVERIFY2(!r.ok(), "a damaged file must not load");
        QVERIFY(!r.error.isEmpty());
        QCOMPARE(r.path, path);
        qInfo().noquote() << what << "->" << r.error;
    }

    void probe()
    {
        QVERIFY(looksLikeNifti(QStringLiteral("x.nii.gz")));
        QVERIFY(looksLikeNifti(QStringLiteral("x.HDR")));
        QVERIFY(!looksLikeNifti(QStringLiteral(PALPATE_SOURCE_DIR "/CMakeLists.txt")));
    }

    void probeByContent()
    {
        PALPATE_REQUIRE_REFERENCE(m_made);
        const QString renamed = m_dir.filePath(QStringLiteral("noext"));
        QVERIFY(QFile::copy(m_dir.filePath(QStringLiteral("scaled.nii")), renamed));
        QVERIFY(looksLikeNifti(renamed));
    }
};

QTEST_GUILESS_MAIN(TestNifti)
#include "tst_nifti.moc"
