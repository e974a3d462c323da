// SPDX-License-Identifier: MIT
// Built-in phantoms: values at known points, geometry, and the phantom: sources of loadVolume.
#include "core/io/volumeloader.h"
#include "core/phantom/hydrogenorbital.h"
#include "core/phantom/phantomgrid.h"
#include "core/phantom/shepplogan.h"
#include "core/phantom/sphericalshell.h"

#include <QtTest>

#include <cmath>

using namespace palpate;

namespace {

// The phantom coordinate of voxel (i, j, k) of an n³ Shepp–Logan volume: row j runs towards posterior.
glm::dvec3 sheppPoint(int i, int j, int k, int n)
{
    return { phantomCoordinate(i, n), -phantomCoordinate(j, n), phantomCoordinate(k, n) };
}

} // namespace

class TestPhantom : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void sheppLoganKnownPoints()
    {
        QCOMPARE(sheppLoganHU(glm::dvec3(0.0)), 30.0); // brain
        QCOMPARE(sheppLoganHU(glm::dvec3(0.95, 0.95, 0.95)), -1000.0); // air
        QCOMPARE(sheppLoganHU(glm::dvec3(0.0, 0.89, 0.0)), 1000.0); // skull, anterior
        QCOMPARE(sheppLoganHU(glm::dvec3(0.0, -0.9, 0.0)), 1000.0); // skull, posterior
        QCOMPARE(sheppLoganHU(glm::dvec3(0.0, 0.0, 0.795)), 1000.0); // skull, vertex
        // Ventricle centre: phantom3d's centre (0.22, 0, 0) is in the frame rotated by phi + psi = −8°.
        const double a = glm::radians(-8.0);
        QCOMPARE(sheppLoganHU(glm::dvec3(0.22 * std::cos(a), 0.22 * std::sin(a), 0.0)), 5.0);
        QCOMPARE(sheppLoganHU(glm::dvec3(0.0, 0.35, -0.15)), 50.0); // the large lesion
        QCOMPARE(sheppLoganHU(glm::dvec3(0.0, -0.606, 0.0)), 50.0); // small lesion
        QCOMPARE(sheppLoganHU(glm::dvec3(0.0, 0.1, 0.25)), 50.0);
    }

    void sheppLoganVolume()
    {
        const int n = 48;
        QString error;
        VolumePtr v = sheppLogan3D(n, &error);
        QVERIFY2(v, qPrintable(error));
        QCOMPARE(v->voxelType(), VoxelType::Int16);
        QCOMPARE(v->dims(), glm::ivec3(n));
        QVERIFY(qFuzzyCompare(v->geometry().spacing.x, 256.0 / n));
        // Centred box: the middle of the voxel grid is the LPS origin.
        const glm::dvec3 centre = v->geometry().indexToPhysical(glm::dvec3((n - 1) / 2.0));
        QVERIFY(glm::length(centre) < 1e-9);
        for (int k = 0; k < n; k += 5)
            for (int j = 0; j < n; j += 3)
                for (int i = 0; i < n; i += 2)
                    QCOMPARE(v->value(i, j, k), sheppLoganHU(sheppPoint(i, j, k, n)));
        QCOMPARE(v->value(0, 0, 0), -1000.0);
        QCOMPARE(v->value(n / 2, n / 2, n / 2), 30.0);
        QCOMPARE(v->minValue(), -1000.0);
        QCOMPARE(v->maxValue(), 1000.0);
        // Anterior (phantom +y) is LPS −y, i.e. low j: the large lesion at phantom y = 0.35 sits in front.
        const glm::dvec3 lesion = v->geometry().physicalToIndex(glm::dvec3(0.0, -0.35 * 128.0, -0.15 * 128.0));
        QCOMPARE(v->value(int(std::lround(lesion.x)), int(std::lround(lesion.y)), int(std::lround(lesion.z))), 50.0);
        QCOMPARE(v->metadata.value(QStringLiteral("modality")), QStringLiteral("CT"));
        QVERIFY(!v->metadata.value(QStringLiteral("description")).isEmpty());
    }

    void sheppLoganIsSymmetricLeftRightWhereTheTableIs()
    {
        VolumePtr v = sheppLogan3D(32);
        // Ellipsoids 1, 2 and 5 are symmetric in x; at |x| ≈ 0.53 no other one reaches.
        for (int j = 0; j < 32; ++j)
            for (int k = 4; k < 28; k += 3)
                QCOMPARE(v->value(7, j, k), v->value(24, j, k));
    }

    void shell()
    {
        QCOMPARE(int(sphericalShellValue(glm::dvec3(0.0))), 40);
        QCOMPARE(int(sphericalShellValue(glm::dvec3(0.7, 0.0, 0.0))), 200);
        QCOMPARE(int(sphericalShellValue(glm::dvec3(0.0, 0.0, -0.75))), 200);
        QCOMPARE(int(sphericalShellValue(glm::dvec3(0.6, 0.6, 0.0))), 0); // r ≈ 0.85
        VolumePtr v = sphericalShell(40);
        QVERIFY(v);
        QCOMPARE(v->voxelType(), VoxelType::UInt8);
        QCOMPARE(v->value(20, 20, 20), 40.0);
        QCOMPARE(v->value(0, 0, 0), 0.0);
        QCOMPARE(v->value(34, 20, 20), 200.0); // u = 0.725
        QCOMPARE(v->maxValue(), 200.0);
    }

    void orbital()
    {
        QCOMPARE(hydrogenOrbitalDensity(glm::dvec3(0.0)), 0.0);
        QVERIFY(qFuzzyCompare(hydrogenOrbitalDensity(glm::dvec3(0, 0, 6)), 1.0));
        QVERIFY(qFuzzyCompare(hydrogenOrbitalDensity(glm::dvec3(0, 0, -6)), 1.0));
        QVERIFY(qFuzzyCompare(hydrogenOrbitalDensity(glm::dvec3(6, 0, 0)), 0.25));
        QVERIFY(hydrogenOrbitalDensity(glm::dvec3(0, 0, 5.5)) < 1.0);
        // Nodal cone: cos²θ = 1/3.
        const double r = 6.0, z = r / std::sqrt(3.0), xy = std::sqrt(r * r - z * z);
        QVERIFY(std::abs(hydrogenOrbitalDensity(glm::dvec3(xy, 0, z))) < 1e-12);
        VolumePtr v = hydrogenOrbital(40);
        QVERIFY(v);
        QCOMPARE(v->voxelType(), VoxelType::Float32);
        QVERIFY(v->maxValue() <= 1.0 && v->maxValue() > 0.9);
        QVERIFY(v->minValue() >= 0.0);
        // Voxel (i, j, k) evaluates the density at u · 20 Bohr radii.
        auto bohr = [](int i) { return phantomCoordinate(i, 40) * 20.0; };
        QCOMPARE(v->value(7, 30, 26), double(float(hydrogenOrbitalDensity(glm::dvec3(bohr(7), bohr(30), bohr(26))))));
    }

    void phantomSources()
    {
        QVERIFY(isPhantomSource(QStringLiteral("phantom:shepp-logan")));
        QVERIFY(!isPhantomSource(QStringLiteral("/tmp/phantom.raw")));
        const LoadResult sl = loadVolume(QStringLiteral("phantom:shepp-logan:24"));
        QVERIFY2(sl.ok(), qPrintable(sl.message()));
        QCOMPARE(sl.volume->dims(), glm::ivec3(24));
        QCOMPARE(sl.volume->metadata.value(QStringLiteral("source")), QStringLiteral("phantom:shepp-logan:24"));
        QCOMPARE(loadVolume(QStringLiteral("phantom:shell:16")).volume->dims(), glm::ivec3(16));
        QCOMPARE(loadVolume(QStringLiteral("phantom:orbital:16")).volume->dims(), glm::ivec3(16));
        QCOMPARE(loadVolume(QStringLiteral("phantom:shell")).volume->dims(), glm::ivec3(128));
        for (const char *bad : { "phantom:teapot", "phantom:shell:0", "phantom:shell:-3", "phantom:shell:5000",
                 "phantom:shell:abc", "phantom:", "phantom:shell:8:9" }) {
            const LoadResult r = loadVolume(QString::fromLatin1(bad));
            QVERIFY2(!r.ok() && !r.error.isEmpty() && r.message().contains(QString::fromLatin1(bad)), bad);
        }
    }
};

QTEST_GUILESS_MAIN(TestPhantom)
#include "tst_phantom.moc"
