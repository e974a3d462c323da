// SPDX-License-Identifier: MIT
// Writes the fuzzers' seed corpora (scripts/fuzz.sh reads build/fuzz-seeds/<harness>/): small valid files of every
// format the harnesses feed, and checks that each one loads through the same entry point its harness calls. A seed
// that does not load would start its fuzzer on the error path only, so this test fails instead.
#include "common/iofixtures.h"

#include "core/deform/deformationengine.h"
#include "core/deform/deformationstatefile.h"
#include "core/io/rawwriter.h"
#include "core/io/volumeloader.h"
#include "core/io/volumewriter.h"
#include "core/session/sessionfile.h"
#include "core/tf/tfpresets.h"
#include "core/tf/transferfunction.h"
#include "fuzz/rawfuzzinput.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTest>

using namespace palpate;
using palpate::test::appendValue;
using palpate::test::levoyHeader;

namespace {

QString seedRoot()
{
    return QStringLiteral(PALPATE_BINARY_DIR "/fuzz-seeds");
}

QString harnessDir(const char *harness)
{
    const QString dir = seedRoot() + QLatin1Char('/') + QLatin1String(harness);
    QDir().mkpath(dir);
    return dir;
}

QByteArray ramp(int n, int bytesPerVoxel)
{
    QByteArray out;
    for (int i = 0; i < n; ++i)
        for (int b = 0; b < bytesPerVoxel; ++b)
            out.append(char((i * 7 + b * 3) & 0xff));
    return out;
}

VolumePtr smallVolume(VoxelType type)
{
    VolumeGeometry g;
    g.dims = glm::ivec3(6, 5, 4);
    g.spacing = glm::dvec3(0.8, 0.9, 1.5);
    g.origin = glm::dvec3(-3.0, 2.0, 10.0);
    VolumePtr v = Volume::create(g, type);
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 6; ++i)
                v->setValue(i, j, k, i * 10 + j * 3 - k);
    v->markModified();
    return v;
}

} // namespace

class TestFuzzSeeds : public QObject
{
    Q_OBJECT

    // Loads `path` as the harness would and fails with the reader's words when it does not load.
    static bool loads(const QString &path, const LoadOptions &options = {})
    {
        const LoadResult r = loadVolume(path, options);
        if (!r.ok())
            qWarning("%s", qPrintable(r.message()));
        return r.ok();
    }

private Q_SLOTS:
    void initTestCase()
    {
        QDir(seedRoot()).removeRecursively(); // seeds from an older layout would mislead the fuzzers
        QVERIFY(QDir().mkpath(seedRoot() + QStringLiteral("/data")));
    }

    void raw()
    {
        // fuzz_raw: prefix (import dialog parameters) + file bytes; each seed must load with those parameters.
        struct Case
        {
            glm::ivec3 dims;
            int type;
            bool big;
            int skip;
            int bytes;
        };
        const Case cases[] = { { { 4, 3, 2 }, 2, false, 0, 2 }, { { 5, 5, 1 }, 0, false, 3, 1 },
            { { 3, 2, 2 }, 6, true, 0, 4 }, { { 2, 2, 2 }, 5, true, 8, 4 } };
        int n = 0;
        for (const Case &c : cases) {
            const auto prefix = fuzz::rawPrefixFor(c.dims, c.type, c.big, c.skip);
            QVERIFY(prefix);
            const QByteArray file = QByteArray(c.skip, 'H') + ramp(c.dims.x * c.dims.y * c.dims.z, c.bytes);
            const QByteArray seed
                = QByteArray(reinterpret_cast<const char *>(prefix->data()), int(prefix->size())) + file;
            const QString dir = harnessDir("fuzz_raw");
            QVERIFY(!test::writeTestFile(dir, QStringLiteral("seed%1").arg(n++), seed).isEmpty());
            const QString probe
                = test::writeTestFile(seedRoot() + QStringLiteral("/data"), QStringLiteral("rawcheck.raw"), file);
            LoadOptions o;
            o.raw = *fuzz::rawParametersFromPrefix(
                reinterpret_cast<const std::uint8_t *>(seed.constData()), std::size_t(seed.size()));
            QVERIFY(loads(probe, o));
        }
    }

    void scivis()
    {
        // fuzz_scivis names its input input_8x6x5_uint16.raw: a seed is exactly 8*6*5 uint16.
        const QString dir = harnessDir("fuzz_scivis");
        const QString path = test::writeTestFile(dir, QStringLiteral("seed_8x6x5_uint16.raw"), ramp(8 * 6 * 5, 2));
        QVERIFY(loads(path));
    }

    void voreenDat()
    {
        // The .dat names a data file by absolute path, so the fuzzer (running elsewhere) mutates a header that
        // still finds its voxels.
        const QString data
            = test::writeTestFile(seedRoot() + QStringLiteral("/data"), QStringLiteral("dat_6x5x4.raw"), ramp(120, 2));
        QVERIFY(!data.isEmpty());
        const QString dir = harnessDir("fuzz_voreen_dat");
        const QByteArray text = QStringLiteral(
            "ObjectFileName: %1\nTaggedFileName: ---\nResolution: 6 5 4\n"
            "SliceThickness: 0.5 0.5 1.25\nFormat: USHORT\nNbrTags: 0\nObjectType: TEXTURE_VOLUME_OBJECT\n"
            "ObjectModel: I\nGridType: EQUIDISTANT\n")
                                    .arg(data)
                                    .toUtf8();
        QVERIFY(loads(test::writeTestFile(dir, QStringLiteral("seed.dat"), text)));
        // The 6-byte binary header of Voreen's own .dat (x, y, z as uint16, then 16-bit voxels).
        QByteArray bin;
        for (int v : { 6, 5, 4 })
            appendValue<quint16>(bin, quint16(v));
        QVERIFY(loads(test::writeTestFile(dir, QStringLiteral("seed6.dat"), bin + ramp(120, 2))));
    }

    void den()
    {
        const QString dir = harnessDir("fuzz_den");
        for (bool big : { false, true })
            QVERIFY(loads(test::writeTestFile(dir, QStringLiteral("levoy_%1.den").arg(big ? "be" : "le"),
                levoyHeader(5, 4, 3, 60, big) + ramp(60, 1))));
        QByteArray kct;
        for (int v : { 4, 5, 3 }) // KCT order: y, x, z
            appendValue<quint16>(kct, quint16(v));
        QVERIFY(loads(test::writeTestFile(dir, QStringLiteral("kct6.den"), kct + ramp(60, 2))));
    }

    void nrrd()
    {
        const VolumePtr v = smallVolume(VoxelType::Int16);
        QString error;
        const QString attached = harnessDir("fuzz_nrrd") + QStringLiteral("/gzip.nrrd");
        QVERIFY2(saveVolume(*v, attached, &error), qPrintable(error));
        QVERIFY(loads(attached));
        // A raw-encoded attached NRRD (teem's other main path) by hand.
        QByteArray rawNrrd
            = "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 4 3 2\nencoding: raw\n"
              "space: left-posterior-superior\nspace directions: (1,0,0) (0,1,0) (0,0,2)\nspace origin: (0,0,0)\n\n";
        rawNrrd += ramp(24, 1);
        QVERIFY(loads(test::writeTestFile(harnessDir("fuzz_nrrd"), QStringLiteral("raw.nrrd"), rawNrrd)));
        // Detached: .nhdr + .raw, through writeRawVolume; the seed header names its data by absolute path.
        const QString rawPath = seedRoot() + QStringLiteral("/data/detached.raw");
        const WriteResult w = writeRawVolume(*v, rawPath, RawHeaderKind::Nhdr);
        QVERIFY2(w.ok(), qPrintable(w.message()));
        QFile h(w.headerPath);
        QVERIFY(h.open(QIODevice::ReadOnly));
        QByteArray header = h.readAll();
        const qsizetype at = header.indexOf("data file: ");
        QVERIFY(at >= 0);
        header.replace(at, header.indexOf('\n', at) - at, "data file: " + rawPath.toUtf8());
        QVERIFY(loads(test::writeTestFile(harnessDir("fuzz_nhdr"), QStringLiteral("detached.nhdr"), header)));
        QVERIFY(loads(test::writeTestFile(harnessDir("fuzz_nhdr"), QStringLiteral("attached.nhdr"), rawNrrd)));
    }

    void nifti()
    {
        QString error;
        for (VoxelType t : { VoxelType::UInt8, VoxelType::Int16, VoxelType::Float32 }) {
            const VolumePtr v = smallVolume(t);
            const QString name = voxelTypeName(t);
            const QString nii = harnessDir("fuzz_nifti") + QStringLiteral("/%1.nii").arg(name);
            QVERIFY2(saveVolume(*v, nii, &error), qPrintable(error));
            QVERIFY(loads(nii));
            const QString gz = harnessDir("fuzz_nifti_gz") + QStringLiteral("/%1.nii.gz").arg(name);
            QVERIFY2(saveVolume(*v, gz, &error), qPrintable(error));
            QVERIFY(loads(gz));
        }
    }

    void dicom()
    {
        // Real files from Debian's python3-pydicom: several transfer syntaxes, multi-frame RT dose, Enhanced MR.
        const QString src = QStringLiteral("/usr/lib/python3/dist-packages/pydicom/data/test_files");
        if (!QFileInfo(src).isDir())
            QSKIP("python3-pydicom is not installed (scripts/setup.sh installs it)");
        const char *files[] = { "CT_small.dcm", "MR_small.dcm", "MR_small_implicit.dcm", "MR_small_bigendian.dcm",
            "MR_small_RLE.dcm", "MR_small_jpeg_ls_lossless.dcm", "JPEG-lossy.dcm", "image_dfl.dcm", "rtdose.dcm",
            "rtdose_1frame.dcm", "liver_1frame.dcm" };
        const QString dir = harnessDir("fuzz_dicom");
        int copied = 0;
        for (const char *f : files) {
            const QString from = src + QLatin1Char('/') + QLatin1String(f);
            if (!QFileInfo::exists(from))
                continue;
            const QString to = dir + QLatin1Char('/') + QLatin1String(f);
            QFile::remove(to);
            QVERIFY(QFile::copy(from, to));
            // The fuzzer names its input input.dcm: load through the same extension.
            QVERIFY2(loads(to), f);
            ++copied;
        }
        QVERIFY2(copied >= 8, "pydicom's test files are missing");
    }

    void deformationState()
    {
        VolumeGeometry g;
        g.dims = glm::ivec3(20, 16, 12);
        g.spacing = glm::dvec3(1.0, 1.2, 2.0);
        DeformationEngine e(g, 6);
        e.grab(glm::dvec3(10.0, 9.0, 12.0), 6.0, glm::dvec3(1.5, -0.5, 0.25));
        const QString dir = harnessDir("fuzz_deformstate");
        QString error;
        for (const auto &[name, state] :
            { std::pair { "zero.nrrd", DeformationEngine(g, 4).state() }, std::pair { "grab.nrrd", e.state() } }) {
            const QString path = dir + QLatin1Char('/') + QLatin1String(name);
            QVERIFY2(DeformationStateFile::save(path, state, &error), qPrintable(error));
            QVERIFY2(DeformationStateFile::load(path, &error), qPrintable(error));
        }
    }

    void session()
    {
        // A minimal phantom session and one with every field set (RAW import parameters, DICOM series, crop,
        // clip, crosshair, window state, a deformation file beside it), as File ▸ Save Session writes them.
        const QString dir = harnessDir("fuzz_session");
        Session minimal;
        minimal.volumeSource = QStringLiteral("phantom:shepp-logan");
        Session rich;
        rich.volumeSource = QStringLiteral("head_64x64x32_int16.raw");
        rich.loadOptions.raw.dims = glm::ivec3(64, 64, 32);
        rich.loadOptions.raw.type = VoxelType::Int16;
        rich.loadOptions.raw.bigEndian = true;
        rich.loadOptions.raw.headerSkip = 512;
        rich.loadOptions.raw.spacing = glm::dvec3(0.9, 0.9, 2.5);
        rich.loadOptions.seriesId = QStringLiteral("1.2.840.99.1|ct");
        Histogram h;
        h.lo = -1000;
        h.hi = 2000;
        h.counts.assign(256, 1);
        rich.transferFunction = TransferFunction::defaultRamp(h);
        rich.transferFunction.setStiffnessCurve({ { -100.0, 0.1 }, { 300.0, 1.0 } });
        rich.camera.position = { 10.0, -250.0, 17.0 };
        rich.camera.orthographic = true;
        rich.camera.parallelScale = 80.0;
        RenderSettings &r = rich.renderSettings;
        r.blendMode = BlendMode::Isosurface;
        r.isoValue = 300.0;
        r.shading = true;
        r.material = { 0.1f, 0.6f, 0.45f, 33.0f };
        r.crop = { true, { 0.1, 0.2, 0.3 }, { 0.9, 0.8, 0.7 } };
        r.clip = { true, { 10.0, -20.0, 30.0 }, { 0.0, 0.6, 0.8 } };
        r.inverseIterations = 5;
        r.background = { 0.1f, 0.2f, 0.3f };
        rich.deformationFile = QStringLiteral("head.deformation.nrrd");
        rich.crosshair = glm::dvec3(-12.25, 40.5, 99.0);
        rich.windowGeometry = QByteArray("\x01\xd9\xd0\xcb\x00\x03", 6);
        rich.windowState = QByteArray(40, '\x7f');
        rich.maximisedView = 2;
        for (const auto &[name, s] : { std::pair { "minimal.palpate", minimal }, std::pair { "rich.palpate", rich } }) {
            const QString path = test::writeTestFile(dir, QLatin1String(name), s.toJson());
            QVERIFY(!path.isEmpty());
            QString error;
            QVERIFY2(SessionFile::load(path, &error), qPrintable(error));
        }
    }

    void transferFunctionJson()
    {
        const QString dir = harnessDir("fuzz_tfjson");
        Histogram h;
        h.lo = -1000;
        h.hi = 2000;
        h.counts.assign(256, 1);
        int n = 0;
        for (const TfPresetInfo &p : TfPresets::list()) {
            QString error;
            const auto tf = TfPresets::load(p.id, h, &error);
            QVERIFY2(tf, qPrintable(error));
            const QString path = test::writeTestFile(dir, p.id + QStringLiteral(".json"), tf->toJson());
            QVERIFY(TransferFunction::fromJson(tf->toJson()));
            QVERIFY(!path.isEmpty());
            ++n;
        }
        QVERIFY(n >= 2);
    }
};

QTEST_GUILESS_MAIN(TestFuzzSeeds)
#include "tst_fuzzseeds.moc"
