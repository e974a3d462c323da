// SPDX-License-Identifier: MIT
// The Volume model: allocation and its refusals, voxel access, interpolation, statistics, revision.
#include "core/volume.h"

#include <QtTest>

using namespace palpate;

namespace {

VolumeGeometry grid(int x, int y, int z)
{
    VolumeGeometry g;
    g.dims = glm::ivec3(x, y, z);
    return g;
}

// v(i,j,k) = i + 10 j + 100 k: linear, so trilinear interpolation must reproduce it exactly.
VolumePtr ramp()
{
    VolumePtr v = Volume::create(grid(4, 3, 2), VoxelType::Int16);
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 4; ++i)
                v->setValue(i, j, k, i + 10 * j + 100 * k);
    v->markModified();
    return v;
}

} // namespace

class TestVolume : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void create()
    {
        QString error;
        VolumeGeometry g = grid(4, 3, 2);
        g.spacing = glm::dvec3(0.5, 1.0, 2.0);
        VolumePtr v = Volume::create(g, VoxelType::Int16, &error);
        QVERIFY2(v, qPrintable(error));
        QCOMPARE(v->dims(), glm::ivec3(4, 3, 2));
        QCOMPARE(v->voxelCount(), 24);
        QCOMPARE(v->byteSize(), 48);
        QCOMPARE(v->voxelType(), VoxelType::Int16);
        QCOMPARE(v->geometry().spacing.z, 2.0);
        QVERIFY(v->data() != nullptr);
        QCOMPARE(v->linearIndex(3, 2, 1), 3 + 4 * (2 + 3 * 1));
    }

    void refusesOverflowAndNonsense()
    {
        QString error;
        QCOMPARE(Volume::requiredBytes(glm::ivec3(1 << 30, 1 << 30, 1 << 30), VoxelType::Int32), -1);
        QVERIFY(!Volume::create(grid(1 << 30, 1 << 30, 1 << 30), VoxelType::Int32, &error));
        QVERIFY2(error.contains(u"overflow"), qPrintable(error));
        error.clear();
        QVERIFY(!Volume::create(grid(0, 4, 4), VoxelType::UInt8, &error));
        QVERIFY(!error.isEmpty());
        error.clear();
        QVERIFY(!Volume::create(grid(-2, 4, 4), VoxelType::UInt8, &error));
        QVERIFY(!error.isEmpty());
        VolumeGeometry g = grid(2, 2, 2);
        g.spacing.y = 0.0;
        QVERIFY(!Volume::create(g, VoxelType::UInt8, &error));
        QCOMPARE(Volume::requiredBytes(glm::ivec3(512), VoxelType::Int16), std::int64_t(256) << 20);
    }

    void valueAndSetValueClampAndRound()
    {
        VolumePtr u8 = Volume::create(grid(2, 1, 1), VoxelType::UInt8);
        u8->setValue(0, 0, 0, 300.0);
        u8->setValue(1, 0, 0, -5.0);
        QCOMPARE(u8->value(0, 0, 0), 255.0);
        QCOMPARE(u8->value(1, 0, 0), 0.0);
        u8->setValue(1, 0, 0, 2.6);
        QCOMPARE(u8->value(1, 0, 0), 3.0);
        VolumePtr s16 = Volume::create(grid(1, 1, 1), VoxelType::Int16);
        s16->setValue(0, 0, 0, -40000.0);
        QCOMPARE(s16->value(0, 0, 0), -32768.0);
        VolumePtr f = Volume::create(grid(1, 1, 1), VoxelType::Float32);
        f->setValue(0, 0, 0, 0.25);
        QCOMPARE(f->value(0, 0, 0), 0.25);
        QCOMPARE(f->value(0), 0.25);
    }

    void sampleLinear()
    {
        VolumePtr v = ramp();
        QCOMPARE(v->sampleLinear(glm::dvec3(1, 2, 1)), 121.0);
        QVERIFY(qFuzzyCompare(v->sampleLinear(glm::dvec3(0.5, 1.25, 0.75)), 0.5 + 12.5 + 75.0));
        // Clamped to the border, not extrapolated.
        QCOMPARE(v->sampleLinear(glm::dvec3(-3, -1, -1)), 0.0);
        QCOMPARE(v->sampleLinear(glm::dvec3(10, 10, 10)), 3.0 + 20.0 + 100.0);
    }

    void statistics()
    {
        VolumePtr v = ramp();
        QCOMPARE(v->minValue(), 0.0);
        QCOMPARE(v->maxValue(), 123.0);
        const Histogram &h = v->histogram();
        QCOMPARE(h.counts.size(), std::size_t(256));
        QCOMPARE(h.total(), std::uint64_t(24));
        QCOMPARE(h.lo, 0.0);
        QCOMPARE(h.hi, 123.0);
        // Half the voxels are in slice k = 0 (values ≤ 23), the others ≥ 100.
        const double median = h.percentile(0.5);
        QVERIFY2(median >= 23.0 && median <= 100.5, qPrintable(QString::number(median)));
        QVERIFY(h.percentile(0.0) <= 0.5);
        QVERIFY(h.percentile(1.0) >= 122.0);

        VolumePtr constant = Volume::create(grid(3, 3, 3), VoxelType::Float32);
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j)
                for (int i = 0; i < 3; ++i)
                    constant->setValue(i, j, k, 7.0);
        QCOMPARE(constant->minValue(), 7.0);
        QCOMPARE(constant->maxValue(), 7.0);
        QCOMPARE(constant->histogram().total(), std::uint64_t(27));
    }

    void revisionAndCacheInvalidation()
    {
        VolumePtr v = ramp();
        const std::uint64_t r0 = v->revision();
        QCOMPARE(v->maxValue(), 123.0);
        v->setValue(0, 0, 0, 500.0);
        QCOMPARE(v->maxValue(), 123.0); // statistics are cached until markModified()
        v->markModified();
        QVERIFY(v->revision() > r0);
        QCOMPARE(v->maxValue(), 500.0);
        const std::uint64_t r1 = v->revision();
        VolumeGeometry g = v->geometry();
        g.spacing = glm::dvec3(2.0);
        v->setGeometry(g);
        QVERIFY(v->revision() > r1);
        QCOMPARE(v->geometry().spacing.x, 2.0);
    }
};

QTEST_GUILESS_MAIN(TestVolume)
#include "tst_volume.moc"
