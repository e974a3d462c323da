// SPDX-License-Identifier: MIT
// DICOM reader against real files from Debian's python3-pydicom, with pydicom itself as the reference.
#include "core/io/dicomreader.h"
#include "core/io/dicomscanner.h"

#include "common/ioclinicalreference.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

using namespace palpate;

namespace {

QString tf(const QString &name)
{
    return test::pydicomTestFiles() + QLatin1Char('/') + name;
}
const QString kSeriesScript = QStringLiteral(PALPATE_SOURCE_DIR "/tests/integration/scripts/make_mr_series.py");
const QString kScript = QStringLiteral(PALPATE_SOURCE_DIR "/tests/integration/scripts/pydicom_reference.py");

// pydicom's reading of the files; a test that uses it calls PALPATE_REQUIRE_REFERENCE on the run first.
test::ReferenceRun reference(const QStringList &files)
{
    return test::runPythonReference(kScript, files);
}

glm::dvec3 vec3(const QJsonValue &v)
{
    const QJsonArray a = v.toArray();
    return { a[0].toDouble(), a[1].toDouble(), a[2].toDouble() };
}

// Compares one slice (or all frames) of the volume with pydicom's pixels in data units.
void compareSlice(const Volume &v, int k, const QJsonArray &values, int offset, double tol)
{
    const int nx = v.dims().x, ny = v.dims().y;
    QVERIFY(values.size() >= offset + nx * ny);
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const double want = values[offset + j * nx + i].toDouble();
            const double got = v.value(i, j, k);
            if (std::abs(got - want) > tol)
                QFAIL(qPrintable(
                    QStringLiteral("voxel (%1,%2,%3): %4, pydicom says %5").arg(i).arg(j).arg(k).arg(got).arg(want)));
        }
}

} // namespace

class TestDicomReader : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase()
    {
        if (!QFileInfo::exists(tf(QStringLiteral("CT_small.dcm"))))
            QSKIP("python3-pydicom's test files are not installed");
    }

    void ctSmall()
    {
        const LoadResult r = readDicom(tf(QStringLiteral("CT_small.dcm")));
        QVERIFY2(r.ok(), qPrintable(r.message()));
        const test::ReferenceRun pydicom = reference({ tf(QStringLiteral("CT_small.dcm")) });
        PALPATE_REQUIRE_REFERENCE(pydicom);
        const QJsonObject ref = pydicom.json.array()[0].toObject();
        QVERIFY(ref.contains(QLatin1String("values")));
        const Volume &v = *r.volume;
        QCOMPARE(v.dims(), glm::ivec3(128, 128, 1));
        QCOMPARE(v.voxelType(), VoxelType::Int16); // HU after intercept -1024 fits int16
        const QJsonArray ps = ref[QLatin1String("PixelSpacing")].toArray();
        QCOMPARE(v.geometry().spacing.x, ps[1].toDouble()); // column spacing
        QCOMPARE(v.geometry().spacing.y, ps[0].toDouble()); // row spacing
        const glm::dvec3 ipp = vec3(ref[QLatin1String("ImagePositionPatient")]);
        QVERIFY(glm::length(v.geometry().origin - ipp) < 1e-6);
        QVERIFY(glm::length(v.geometry().direction[0] - glm::dvec3(1, 0, 0)) < 1e-9);
        compareSlice(v, 0, ref[QLatin1String("values")].toArray(), 0, 0.0);
        QCOMPARE(v.metadata.value(QStringLiteral("Modality")), QStringLiteral("CT"));
        QCOMPARE(v.metadata.value(QStringLiteral("Units")), QStringLiteral("HU"));
        QVERIFY(v.minValue() < -800.0); // HU: the intercept -1024 was applied
    }

    void mrTransferSyntaxes_data()
    {
        QTest::addColumn<QString>("file");
        for (const char *f : { "MR_small.dcm", "MR_small_implicit.dcm", "MR_small_bigendian.dcm", "MR_small_expb.dcm",
                 "MR_small_RLE.dcm", "MR_small_jpeg_ls_lossless.dcm", "MR_small_padded.dcm" })
            QTest::newRow(f) << QString::fromLatin1(f);
    }
    void mrTransferSyntaxes()
    {
        // Every lossless syntax must give exactly the pixels pydicom decodes from the uncompressed original.
        QFETCH(QString, file);
        const test::ReferenceRun pydicom = reference({ tf(QStringLiteral("MR_small.dcm")) });
        PALPATE_REQUIRE_REFERENCE(pydicom);
        const QJsonObject ref = pydicom.json.array()[0].toObject();
        const LoadResult r = readDicom(tf(file));
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QCOMPARE(r.volume->dims(), glm::ivec3(64, 64, 1));
        compareSlice(*r.volume, 0, ref[QLatin1String("values")].toArray(), 0, 0.0);
        QCOMPARE(r.volume->metadata.value(QStringLiteral("WindowCenter")), QStringLiteral("600"));
        QCOMPARE(r.volume->metadata.value(QStringLiteral("WindowWidth")), QStringLiteral("1600"));
        QVERIFY(std::abs(r.volume->geometry().spacing.x - 0.3125) < 1e-9);
    }

    void deflate()
    {
        const test::ReferenceRun pydicom = reference({ tf(QStringLiteral("image_dfl.dcm")) });
        PALPATE_REQUIRE_REFERENCE(pydicom);
        const QJsonObject ref = pydicom.json.array()[0].toObject();
        const LoadResult r = readDicom(tf(QStringLiteral("image_dfl.dcm")));
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QCOMPARE(
            r.volume->dims(), glm::ivec3(ref[QLatin1String("cols")].toInt(), ref[QLatin1String("rows")].toInt(), 1));
        compareSlice(*r.volume, 0, ref[QLatin1String("values")].toArray(), 0, 0.0);
    }

    void jpegLossy_data()
    {
        QTest::addColumn<QString>("file");
        QTest::newRow("JPGExtended") << QStringLiteral("JPGExtended.dcm");
        QTest::newRow("JPEG-lossy") << QStringLiteral("JPEG-lossy.dcm");
    }
    void jpegLossy()
    {
        // pydicom on Debian cannot decode JPEG, so only the header is the reference here.
        QFETCH(QString, file);
        const test::ReferenceRun pydicom = reference({ tf(file) });
        PALPATE_REQUIRE_REFERENCE(pydicom);
        const QJsonObject ref = pydicom.json.array()[0].toObject();
        const LoadResult r = readDicom(tf(file));
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QCOMPARE(r.volume->dims().x, ref[QLatin1String("cols")].toInt());
        QCOMPARE(r.volume->dims().y, ref[QLatin1String("rows")].toInt());
        QVERIFY(r.volume->maxValue() > r.volume->minValue());
    }

    void rtDose()
    {
        const test::ReferenceRun pydicom = reference({ tf(QStringLiteral("rtdose.dcm")) });
        PALPATE_REQUIRE_REFERENCE(pydicom);
        const QJsonObject ref = pydicom.json.array()[0].toObject();
        const LoadResult r = readDicom(tf(QStringLiteral("rtdose.dcm")));
        QVERIFY2(r.ok(), qPrintable(r.message()));
        const Volume &v = *r.volume;
        QCOMPARE(v.dims(), glm::ivec3(10, 10, 15));
        QCOMPARE(v.voxelType(), VoxelType::Float32); // DoseGridScaling 1e-6 is not integral
        QCOMPARE(v.geometry().spacing.z, 5.0); // from GridFrameOffsetVector
        QVERIFY(glm::length(v.geometry().origin - vec3(ref[QLatin1String("ImagePositionPatient")])) < 1e-6);
        const QJsonArray values = ref[QLatin1String("values")].toArray();
        for (int k = 0; k < 15; ++k)
            compareSlice(v, k, values, k * 100, 1e-6 * std::max(1.0, v.maxValue()));
        QCOMPARE(v.metadata.value(QStringLiteral("Units")), QStringLiteral("RELATIVE")); // DoseUnits as written
    }

    void enhancedMultiFrame()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("enhanced.dcm"));
        const test::ReferenceRun made = test::runPythonReference(
            QStringLiteral(PALPATE_SOURCE_DIR "/tests/integration/scripts/make_enhanced_mr.py"), { file });
        PALPATE_REQUIRE_REFERENCE(made);
        const QJsonDocument &doc = made.json;
        const LoadResult r = readDicom(file);
        QVERIFY2(r.ok(), qPrintable(r.message()));
        const Volume &v = *r.volume;
        QCOMPARE(v.dims(), glm::ivec3(4, 3, 3));
        QCOMPARE(v.voxelType(), VoxelType::Float32); // per-frame slopes differ
        QCOMPARE(v.geometry().spacing, glm::dvec3(0.25, 0.5, 2.0));
        QVERIFY(glm::length(v.geometry().origin - glm::dvec3(10, 20, 30)) < 1e-9);
        QVERIFY(glm::length(v.geometry().direction[2] - glm::dvec3(-1, 0, 0)) < 1e-9);
        const QJsonArray values = doc.object()[QLatin1String("values")].toArray();
        const int frameOrder[3] = { 0, 2, 1 }; // along the normal
        for (int k = 0; k < 3; ++k)
            compareSlice(v, k, values[frameOrder[k]].toArray(), 0, 1e-6);
    }

    void dicomdirSeries()
    {
        const QString dicomdir = tf(QStringLiteral("dicomdirtests/DICOMDIR"));
        DicomScanReport report;
        const auto viaIndex = scanDicom(dicomdir, {}, &report);
        QVERIFY2(!viaIndex.empty(), qPrintable(report.error));
        const auto viaFolder = scanDicom(tf(QStringLiteral("dicomdirtests/98892001")));
        // The Scout UID holds two orientations, so it splits into two series of one image.
        auto ct5 = std::find_if(
            viaIndex.begin(), viaIndex.end(), [](const DicomSeriesInfo &s) { return s.sliceCount == 5; });
        QVERIFY(ct5 != viaIndex.end());
        QCOMPARE(ct5->modality, QStringLiteral("CT"));
        QCOMPARE(std::count_if(viaFolder.begin(), viaFolder.end(),
                     [](const DicomSeriesInfo &s) { return s.id.contains(QLatin1Char('#')); }),
            2);

        // Several series and no choice: an error that names them.
        const LoadResult none = readDicom(dicomdir);
        QVERIFY(!none.ok());
        QVERIFY2(none.error.contains(QLatin1String("series found")), qPrintable(none.error));

        LoadOptions o;
        o.seriesId = ct5->id;
        const LoadResult r = readDicom(dicomdir, o);
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QCOMPARE(r.volume->dims(), glm::ivec3(16, 16, 5));
        QVERIFY(std::abs(r.volume->geometry().spacing.z - 2.5) < 1e-4);
        QVERIFY(r.warnings.isEmpty());
        // Slice k must be the file at the k-th position along the normal (z ascending for axial).
        const test::ReferenceRun pydicom = reference(ct5->files);
        PALPATE_REQUIRE_REFERENCE(pydicom);
        const QJsonArray refs = pydicom.json.array();
        for (const QJsonValue &f : refs) {
            const glm::dvec3 ipp = vec3(f.toObject()[QLatin1String("ImagePositionPatient")]);
            const glm::dvec3 idx = r.volume->geometry().physicalToIndex(ipp);
            const int k = int(std::lround(idx.z));
            QVERIFY(std::abs(idx.z - k) < 1e-3 && std::abs(idx.x) < 1e-3);
            compareSlice(*r.volume, k, f.toObject()[QLatin1String("values")].toArray(), 0, 0.0);
        }
        QVERIFY(std::abs(r.volume->geometry().origin.z - (-1.2375)) < 1e-4);
    }

    void irregularStacksWarn()
    {
        // CT2 in pydicom's DICOMDIR set has gaps of 202.5, 1.25 and 1.25 mm.
        const auto series = scanDicom(tf(QStringLiteral("dicomdirtests/77654033")));
        auto ct2
            = std::find_if(series.begin(), series.end(), [&](const DicomSeriesInfo &s) { return s.sliceCount == 4; });
        QVERIFY(ct2 != series.end());
        LoadOptions o;
        o.seriesId = ct2->id;
        LoadResult r = readDicom(tf(QStringLiteral("dicomdirtests/77654033")), o);
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QVERIFY2(r.warnings.join(QLatin1Char(' ')).contains(QLatin1String("missing slice")),
            qPrintable(r.warnings.join(QLatin1Char('|'))));

        QTemporaryDir dir;
        const test::ReferenceRun made
            = test::runPythonReference(kSeriesScript, { dir.path(), QStringLiteral("samepos") });
        PALPATE_REQUIRE_REFERENCE(made);
        r = readDicom(dir.path());
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QCOMPARE(r.volume->dims().z, 3);
        QVERIFY2(r.warnings.join(QLatin1Char(' ')).contains(QLatin1String("share one position")),
            qPrintable(r.warnings.join(QLatin1Char('|'))));
    }

    void obliqueSeriesWithPerSliceSlope()
    {
        QTemporaryDir dir;
        const test::ReferenceRun made
            = test::runPythonReference(kSeriesScript, { dir.path(), QStringLiteral("uniform") });
        PALPATE_REQUIRE_REFERENCE(made);
        const LoadResult r = readDicom(dir.path());
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QVERIFY2(r.warnings.isEmpty(), qPrintable(r.warnings.join(QLatin1Char('|'))));
        const Volume &v = *r.volume;
        QCOMPARE(v.dims(), glm::ivec3(64, 64, 5));
        QCOMPARE(v.voxelType(), VoxelType::Float32); // one slice has slope 2
        QVERIFY(std::abs(v.geometry().spacing.z - 3.0) < 1e-4);
        const test::ReferenceRun pydicom = reference({ tf(QStringLiteral("MR_small.dcm")) });
        PALPATE_REQUIRE_REFERENCE(pydicom);
        const QJsonArray mr = pydicom.json.array()[0].toObject()[QLatin1String("values")].toArray();
        for (const QJsonValue &f : made.json.array()) {
            const QJsonObject o = f.toObject();
            const glm::dvec3 idx = v.geometry().physicalToIndex(vec3(o[QLatin1String("ipp")]));
            QVERIFY2(glm::length(idx - glm::dvec3(0, 0, std::round(idx.z))) < 1e-3, "slice origin off the grid");
            QJsonArray want;
            for (const QJsonValue &x : mr)
                want.append(
                    x.toDouble() * o[QLatin1String("slope")].toDouble() + o[QLatin1String("intercept")].toDouble());
            compareSlice(v, int(std::lround(idx.z)), want, 0, 1e-3);
        }
        QVERIFY(std::abs(glm::determinant(v.geometry().direction) - 1.0) < 1e-6);
    }

    void progressAndCancel()
    {
        LoadOptions o;
        o.seriesId = QStringLiteral("none");
        int calls = 0;
        o.progress = [&calls](double) { return ++calls < 3; };
        const LoadResult r = readDicom(tf(QStringLiteral("dicomdirtests")), o);
        QVERIFY(r.cancelled);
        QVERIFY(!r.ok());
    }
};

QTEST_GUILESS_MAIN(TestDicomReader)
#include "tst_dicomreader.moc"
