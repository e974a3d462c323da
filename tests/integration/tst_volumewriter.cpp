// SPDX-License-Identifier: MIT
// saveVolume: NRRD and NIfTI round trips with oblique LPS geometry and data units, nibabel reading what we
// write (RAS affine), DICOM -> NRRD/NIfTI conversion, and failed saves that leave nothing half-written.
#include "core/io/dicomreader.h"
#include "core/io/geometryfrommatrix.h"
#include "core/io/niftireader.h"
#include "core/io/nrrdreader.h"
#include "core/io/volumewriter.h"

#include "common/ioclinicalreference.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

using namespace palpate;

namespace {

VolumePtr makeVolume(VoxelType type)
{
    VolumeGeometry g;
    g.dims = glm::ivec3(5, 4, 3);
    g.spacing = glm::dvec3(0.7, 1.1, 2.5);
    g.origin = glm::dvec3(-12.5, 30.25, -7.0);
    const double c = std::cos(0.3), s = std::sin(0.3);
    g.direction = glm::dmat3(glm::dvec3(c, s, 0), glm::dvec3(-s, c, 0), glm::dvec3(0, 0, 1));
    VolumePtr v = Volume::create(g, type);
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 5; ++i)
                v->setValue(i, j, k,
                    type == VoxelType::Float32 ? 0.25 * (i - 7 * j + 13 * k) : (i * 100 - j * 37 + k * 1000 - 1024));
    v->metadata.insert(QStringLiteral("Modality"), QStringLiteral("CT"));
    v->markModified();
    return v;
}

void compareVolumes(const Volume &a, const Volume &b)
{
    QCOMPARE(b.dims(), a.dims());
    QVERIFY(b.geometry().sameGrid(a.geometry(), 1e-4));
    for (std::int64_t i = 0; i < a.voxelCount(); ++i)
        QVERIFY2(std::abs(a.value(i) - b.value(i)) < 1e-6,
            qPrintable(QStringLiteral("voxel %1: %2 vs %3").arg(i).arg(a.value(i)).arg(b.value(i))));
}

} // namespace

class TestVolumeWriter : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void roundTrip_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("type");
        for (const char *n : { "v.nrrd", "v.nii", "v.nii.gz" })
            for (VoxelType t : { VoxelType::Int16, VoxelType::Float32, VoxelType::UInt8 })
                QTest::newRow(qPrintable(QStringLiteral("%1 %2").arg(QLatin1String(n), voxelTypeName(t))))
                    << QString::fromLatin1(n) << int(t);
    }
    void roundTrip()
    {
        QFETCH(QString, name);
        QFETCH(int, type);
        VolumePtr v = makeVolume(VoxelType(type));
        if (VoxelType(type) == VoxelType::UInt8)
            for (std::int64_t i = 0; i < v->voxelCount(); ++i)
                v->dataAs<std::uint8_t>()[i] = std::uint8_t(i * 3);
        QTemporaryDir dir;
        const QString path = dir.filePath(name);
        QString error;
        QVERIFY2(saveVolume(*v, path, &error), qPrintable(error));
        const LoadResult r = name.endsWith(QLatin1String(".nrrd")) ? readNrrd(path) : readNifti(path);
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QCOMPARE(r.volume->voxelType(), v->voxelType());
        compareVolumes(*v, *r.volume);
        if (name.endsWith(QLatin1String(".nrrd"))) {
            QCOMPARE(r.volume->metadata.value(QStringLiteral("Modality")), QStringLiteral("CT"));
            QFile f(path);
            QVERIFY(f.open(QIODevice::ReadOnly));
            const QByteArray head = f.read(600);
            QVERIFY(head.contains("space: left-posterior-superior"));
            QVERIFY(head.contains("encoding: gzip"));
        }
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList { name }); // no temporary left behind
    }

    void nibabelReadsOurNifti()
    {
        VolumePtr v = makeVolume(VoxelType::Int16);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("check.nii.gz"));
        QVERIFY(saveVolume(*v, path));
        const test::ReferenceRun nibabel = test::runPythonReference(
            QStringLiteral(PALPATE_SOURCE_DIR "/tests/integration/scripts/nibabel_reference.py"), { path });
        PALPATE_REQUIRE_REFERENCE(nibabel);
        const QJsonObject ref = nibabel.json.object();
        // nibabel's affine is RAS: LPS x and y negated.
        const glm::dmat4 lps = lpsAffine(v->geometry());
        const QJsonArray aff = ref[QLatin1String("affine")].toArray();
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) {
                const double want = (r < 2 ? -1.0 : 1.0) * lps[c][r];
                QVERIFY2(std::abs(aff[r].toArray()[c].toDouble() - want) < 1e-4,
                    qPrintable(QStringLiteral("affine[%1][%2]").arg(r).arg(c)));
            }
        const QJsonArray values = ref[QLatin1String("values")].toArray();
        for (std::int64_t i = 0; i < v->voxelCount(); ++i)
            QCOMPARE(values[int(i)].toDouble(), v->value(i));
    }

    void dicomConversion_data()
    {
        QTest::addColumn<QString>("ext");
        QTest::newRow("nrrd") << QStringLiteral("nrrd");
        QTest::newRow("nii.gz") << QStringLiteral("nii.gz");
    }
    void dicomConversion()
    {
        // A DICOM series written out keeps geometry and HU, so other tools see the same volume.
        QFETCH(QString, ext);
        const QString src = test::pydicomTestFiles() + QStringLiteral("/dicomdirtests/98892001/CT5N");
        if (!QFileInfo::exists(src))
            QSKIP("python3-pydicom's test files are not installed");
        const LoadResult in = readDicom(src);
        QVERIFY2(in.ok(), qPrintable(in.message()));
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("ct.") + ext);
        QString error;
        QVERIFY2(saveVolume(*in.volume, path, &error), qPrintable(error));
        const LoadResult out = ext == u"nrrd" ? readNrrd(path) : readNifti(path);
        QVERIFY2(out.ok(), qPrintable(out.message()));
        compareVolumes(*in.volume, *out.volume);
    }

    void failedSaveLeavesNothing()
    {
        VolumePtr v = makeVolume(VoxelType::Int16);
        QTemporaryDir dir;
        QString error;
        // Unknown extension.
        QVERIFY(!saveVolume(*v, dir.filePath(QStringLiteral("v.xyz")), &error));
        QVERIFY(error.contains(QLatin1String("extension")));
        // Parent is a file, so the target cannot be created.
        QFile blocker(dir.filePath(QStringLiteral("blocker")));
        QVERIFY(blocker.open(QIODevice::WriteOnly));
        blocker.close();
        QVERIFY(!saveVolume(*v, dir.filePath(QStringLiteral("blocker/v.nrrd")), &error));
        QVERIFY(!error.isEmpty());
        // The target is a folder: the final rename fails, and the folder stays as it was.
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("taken.nii.gz")));
        QVERIFY(!saveVolume(*v, dir.filePath(QStringLiteral("taken.nii.gz")), &error));
        QVERIFY(QFileInfo(dir.filePath(QStringLiteral("taken.nii.gz"))).isDir());
        // An existing file survives a failed save of an invalid volume unchanged.
        const QString keep = dir.filePath(QStringLiteral("keep.nrrd"));
        QVERIFY(saveVolume(*v, keep));
        const QByteArray before = [&] {
            QFile f(keep);
            f.open(QIODevice::ReadOnly);
            return f.readAll();
        }();
        VolumeGeometry bad = v->geometry();
        Volume &mutableV = *v;
        bad.spacing.x = 0.0;
        mutableV.setGeometry(bad);
        QVERIFY(!saveVolume(*v, keep, &error));
        QFile after(keep);
        QVERIFY(after.open(QIODevice::ReadOnly));
        QCOMPARE(after.readAll(), before);
        const QStringList left = QDir(dir.path()).entryList(QDir::Files);
        QCOMPARE(left, QStringList({ QStringLiteral("blocker"), QStringLiteral("keep.nrrd") }));
    }
};

QTEST_GUILESS_MAIN(TestVolumeWriter)
#include "tst_volumewriter.moc"
